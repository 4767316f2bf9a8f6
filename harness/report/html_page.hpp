#pragma once
// Standalone HTML pages from what the harness and the scripts write in Markdown: report.html's sections
// (html_report.hpp) and any Markdown file, such as paper/REPRODUCTION.md (`rgbd-bench report FILE.md`).
// Markdown goes through md4c's HTML renderer (GitHub tables); the page carries its style sheet and its
// scripts inline (web/dist/, built from web/src/ with esbuild), so it opens from file:// with no server and
// no network, and sorting a table by a column is the only thing its script does to the numbers.
#include <string>

namespace rgbd {

std::string html_escape(const std::string& text);

/// The HTML of a Markdown text (md4c, GitHub dialect). InputError if md4c refuses it.
std::string markdown_to_html(const std::string& markdown);

enum class PageScript { tables, review };  ///< sortable tables; the same and the 3D review panel

/// A whole page: the title, the style sheet, the body and the script, all inline; `head`: more of <head>.
std::string html_document(const std::string& title, const std::string& body, PageScript script,
                          const std::string& head = "");

/// JSON for a <script type="application/json"> block: "</" written as "<\/", so that no string in it can
/// close the block.
std::string json_for_script(const std::string& json);

/// FILE.md -> FILE.html beside it (or `html_path`), written atomically; returns the path written.
std::string write_markdown_page(const std::string& markdown_path, const std::string& html_path = "");

}  // namespace rgbd
