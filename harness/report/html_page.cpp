#include "harness/report/html_page.hpp"

#include <md4c-html.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/core/error.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/report/web_assets.hpp"

namespace rgbd {
namespace {

void append(const MD_CHAR* text, MD_SIZE size, void* out) { static_cast<std::string*>(out)->append(text, size); }

/// An inline script's text: "</script" inside it would end the element early.
std::string script_text(const char* js) {
  std::string s(js);
  for (size_t at = s.find("</script"); at != std::string::npos; at = s.find("</script", at + 2))
    s.replace(at, 2, "<\\/");
  return s;
}

}  // namespace

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string markdown_to_html(const std::string& markdown) {
  std::string out;
  if (md_html(markdown.data(), MD_SIZE(markdown.size()), append, &out, MD_DIALECT_GITHUB, 0) != 0)
    throw InputError("Markdown could not be rendered as HTML (md4c)");
  return out;
}

std::string html_document(const std::string& title, const std::string& body, PageScript script,
                          const std::string& head) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         // No request leaves the page: images, styles and scripts come from the page itself or beside it.
         "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'self' 'unsafe-inline' data: blob:; "
         "script-src 'self' 'unsafe-inline' 'wasm-unsafe-eval'; img-src 'self' data: blob:\">\n" +
         head + "<title>" + html_escape(title) + "</title>\n<style>\n" + kPageCss + "\n</style>\n</head>\n<body>\n" +
         body + "\n<script>\n" + script_text(script == PageScript::review ? kReviewJs : kTablesJs) +
         "\n</script>\n</body>\n</html>\n";
}

std::string json_for_script(const std::string& json) {
  std::string s = json;
  for (size_t at = s.find("</"); at != std::string::npos; at = s.find("</", at + 3)) s.replace(at, 2, "<\\/");
  return s;
}

std::string write_markdown_page(const std::string& markdown_path, const std::string& html_path) {
  namespace fs = std::filesystem;
  std::ifstream in(markdown_path);
  if (!in) throw InputError(markdown_path + ": not found");
  std::stringstream md;
  md << in.rdbuf();
  std::string title = fs::path(markdown_path).stem().string();
  const std::string text = md.str();
  if (text.rfind("# ", 0) == 0) title = text.substr(2, text.find('\n') - 2);
  const std::string out = html_path.empty() ? fs::path(markdown_path).replace_extension(".html").string() : html_path;
  write_file_atomic(out, html_document(title, "<main class=\"markdown\">\n" + markdown_to_html(text) + "</main>",
                                       PageScript::tables));
  return out;
}

}  // namespace rgbd
