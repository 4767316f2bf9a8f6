#include "harness/report/html_report.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/core/error.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/io/csv.hpp"
#include "harness/report/html_page.hpp"
#include "harness/report/leaderboard.hpp"

namespace rgbd {
namespace {

namespace fs = std::filesystem;

std::string read_file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

std::string slug(const std::string& heading) {
  std::string s;
  for (char c : heading)
    if (std::isalnum(static_cast<unsigned char>(c)))
      s += char(std::tolower(static_cast<unsigned char>(c)));
    else if (!s.empty() && s.back() != '-')
      s += '-';
  while (!s.empty() && s.back() == '-') s.pop_back();
  return "sec-" + s;
}

/// A number as a data-value attribute, exact (17 digits), so that sorting by it and a test reading it see
/// the value itself rather than its rounded text.
std::string value_attribute(double v) {
  if (!std::isfinite(v)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, " data-value=\"%.17g\"", v);
  return buf;
}

std::string leaderboard_html(const std::string& dir, std::vector<std::string>& warnings) {
  const fs::path runs = fs::path(dir) / "runs.csv", summary = fs::path(dir) / "summary.json";
  std::string html = "<section id=\"leaderboard-section\">\n<h2>Leaderboard</h2>\n";
  if (!fs::exists(summary)) {
    warnings.push_back(summary.string() + ": not found (`rgbd-bench report` writes it from runs.csv)");
    html += "<p class=\"missing\">No <code>summary.json</code> at <code>" + html_escape(summary.string()) +
            "</code>: it is written from runs.csv, which " + (fs::exists(runs) ? "is" : "is not") + " here.</p>\n";
  }
  if (!fs::exists(runs)) {
    warnings.push_back(runs.string() + ": not found: no leaderboard");
    return html + "<p class=\"missing\">No leaderboard: no <code>runs.csv</code> at <code>" +
           html_escape(runs.string()) + "</code> (a pairwise folder, or a run that did not finish).</p>\n</section>\n";
  }
  const LeaderboardTable t = leaderboard_table(leaderboard(read_csv(runs.string())));
  html +=
      "<p>One row per method and dataset: the accuracy of the serial run, frames per second per thread count "
      "(median over repeats), the speedup by the CI gate's definition with its 95% interval, and memory, as "
      "<code>rgbd-bench leaderboard</code> prints them. Click a column's header to sort by it.</p>\n"
      "<table class=\"sortable\" id=\"leaderboard\">\n<thead><tr>";
  for (const auto& h : t.header) html += "<th>" + html_escape(h) + "</th>";
  html += "</tr></thead>\n<tbody>\n";
  for (size_t r = 0; r < t.cells.size(); ++r) {
    html +=
        "<tr data-method=\"" + html_escape(t.cells[r][0]) + "\" data-dataset=\"" + html_escape(t.cells[r][1]) + "\">";
    for (size_t k = 0; k < t.cells[r].size(); ++k)
      html += "<td" + value_attribute(t.values[r][k]) + ">" + html_escape(t.cells[r][k]) + "</td>";
    html += "</tr>\n";
  }
  html += "</tbody>\n</table>\n";
  for (const auto& f : t.footnotes) html += "<p class=\"footnote\">" + html_escape(f) + "</p>\n";
  return html + "</section>\n";
}

/// One matplotlib SVG for inlining: from its <svg> element on, every id prefixed, since all the figures
/// share one document and matplotlib names the same ids in each.
std::string inline_svg(std::string svg, const std::string& prefix) {
  const size_t start = svg.find("<svg");
  if (start == std::string::npos) return "";
  svg.erase(0, start);
  replace_all(svg, " id=\"", " id=\"" + prefix);
  replace_all(svg, "url(#", "url(#" + prefix);
  replace_all(svg, "href=\"#", "href=\"#" + prefix);
  return svg;
}

std::vector<fs::path> files_with(const fs::path& dir, const std::string& ext) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ext) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string plots_html(const std::string& dir, std::vector<std::string>& warnings) {
  const fs::path plots = fs::path(dir) / "plots";
  std::string html = "<section id=\"sec-plots\">\n<h2>Plots</h2>\n";
  if (fs::exists(plots / "failed.txt"))
    html += "<p class=\"missing\">Plotting failed (the tables are unaffected): " +
            html_escape(read_file_text(plots / "failed.txt")) + "</p>\n";
  const auto svgs = files_with(plots, ".svg"), pngs = files_with(plots, ".png");
  int n = 0;
  for (const auto& f : svgs)
    html += "<figure class=\"plot\">" + inline_svg(read_file_text(f), "p" + std::to_string(n++) + "-") +
            "<figcaption>" + html_escape(f.stem().string()) + "</figcaption></figure>\n";
  if (svgs.empty() && !pngs.empty()) {
    html += "<p>No SVG plots here (committed results folders keep the PNGs only); <code>rgbd-bench report " +
            html_escape(dir) + "</code> draws both. The PNGs:</p>\n";
    for (const auto& f : pngs)
      html += "<figure class=\"plot\"><img src=\"plots/" + html_escape(f.filename().string()) + "\" alt=\"" +
              html_escape(f.stem().string()) + "\"><figcaption>" + html_escape(f.stem().string()) +
              "</figcaption></figure>\n";
  }
  if (svgs.empty() && pngs.empty()) {
    warnings.push_back(plots.string() + ": no plots");
    html += "<p class=\"missing\">No plots in <code>" + html_escape(plots.string()) +
            "</code>: <code>rgbd-bench report " + html_escape(dir) +
            "</code> (without <code>--no-plots</code>) draws them.</p>\n";
  }
  return html + "</section>\n";
}

/// The 3D panel's section: the manifest for the script, and in plain HTML what cannot be shown and why.
std::string review_html(const std::string& dir, const ReviewPanel& panel) {
  const auto& datasets = panel.manifest["datasets"];
  std::string html = "<section id=\"sec-3d-review\">\n<h2>3D review</h2>\n";
  if (panel.copies == 0) {
    html += "<p class=\"missing\">No mesh of this folder can be shown: ";
    html += datasets.empty()
                ? std::string("it holds no meshes (meshes/) and no fused maps (maps/).")
                : "none of the PLYs its tables list is here. Committed results folders keep tables and "
                  "previews, not maps or meshes: rerun the experiment, then <code>rgbd-bench mesh " +
                      html_escape(dir) + "</code> and <code>rgbd-bench report " + html_escape(dir) + "</code>.";
    html += "</p>\n";
  } else {
    html +=
        "<p>Per dataset, every method's mesh beside the reference, in views whose cameras move together: drag to "
        "turn, scroll to zoom, right-drag to pan. Each view draws the method's estimated trajectory (orange) and "
        "the ground truth (black). The display copies are decimated (faces shown and in the full mesh are given "
        "per view); the full PLYs are linked where the folder holds them.</p>\n<div id=\"rgbd-review\"></div>\n"
        "<noscript><p class=\"missing\">The 3D views need JavaScript.</p></noscript>\n"
        "<script type=\"application/json\" id=\"rgbd-review-manifest\">" +
        json_for_script(panel.manifest.dump()) + "</script>\n";
  }
  if (!panel.problems.empty()) {
    html += "<details class=\"problems\"" + std::string(panel.copies ? "" : " open") + "><summary>" +
            std::to_string(panel.problems.size()) + " mesh(es) not shown, and why</summary>\n<ul>\n";
    for (const auto& p : panel.problems) html += "<li>" + html_escape(p) + "</li>\n";
    html += "</ul>\n</details>\n";
  }
  return html + "</section>\n";
}

struct Section {
  std::string heading, markdown;
};

/// report.md cut at its "## " headings; the first piece (title and provenance) has no heading.
std::vector<Section> report_sections(const std::string& md) {
  std::vector<Section> out{{"", ""}};
  std::istringstream in(md);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) out.push_back({line.substr(3), ""});
    out.back().markdown += line + "\n";
  }
  return out;
}

std::string page_body(const std::string& dir, const ReviewPanel& panel, std::vector<std::string>& warnings) {
  const fs::path report = fs::path(dir) / "report.md";
  std::vector<Section> sections{{"", "# " + fs::path(dir).filename().string() + "\n"}};
  if (fs::exists(report))
    sections = report_sections(read_file_text(report));
  else
    warnings.push_back(report.string() + ": not found: the page has no tables from it");
  std::string nav = "<nav><a href=\"#leaderboard-section\">Leaderboard</a>", body;
  if (!panel.manifest["datasets"].empty() || panel.copies) nav += " · <a href=\"#sec-3d-review\">3D review</a>";
  bool plots = false;
  for (size_t i = 1; i < sections.size(); ++i) {
    const std::string id = slug(sections[i].heading);
    nav += " · <a href=\"#" + id + "\">" + html_escape(sections[i].heading) + "</a>";
    if (id == "sec-plots")
      body += plots_html(dir, warnings), plots = true;
    else
      body +=
          "<section id=\"" + id + "\" class=\"markdown\">\n" + markdown_to_html(sections[i].markdown) + "</section>\n";
  }
  if (!plots) body += plots_html(dir, warnings), nav += " · <a href=\"#sec-plots\">Plots</a>";
  std::string top =
      "<header class=\"markdown\">\n" + markdown_to_html(sections[0].markdown) + "</header>\n" + nav + "</nav>\n";
  std::string head = leaderboard_html(dir, warnings) + review_html(dir, panel);
  if (!fs::exists(report)) {
    body = "<section class=\"markdown\"><p class=\"missing\">No <code>report.md</code> at <code>" +
           html_escape(report.string()) + "</code>: its tables are not on this page.</p></section>\n" + body;
  }
  std::string missing;
  for (const auto& w : warnings) missing += "<li>" + html_escape(w) + "</li>\n";
  for (const auto& w : panel.problems) missing += "<li>" + html_escape(w) + "</li>\n";
  if (!missing.empty())
    top += "<details class=\"problems\"><summary>What this page lacks, and where it would be</summary>\n<ul>\n" +
           missing + "</ul>\n</details>\n";
  return top + head + body +
         "<footer>Written by <code>rgbd-bench report</code> from the files of this folder; nothing on this page is "
         "computed by its script but the order of a table's rows.</footer>\n";
}

/// The first dataset's copies as async scripts in <head>: they load while the page and its script are read,
/// not after (the panel's loader finds them by their data-review-key).
std::string first_copies(const ReviewPanel& panel) {
  std::string head;
  for (const auto& d : panel.manifest["datasets"]) {
    if (!d.contains("default_algorithm")) continue;
    const std::string algorithm = d["default_algorithm"];
    for (const auto& v : d["views"])
      if (v["items"].contains(algorithm) && v["items"][algorithm].contains("script"))
        head += "<script async data-review-key=\"" + html_escape(v["items"][algorithm]["key"].get<std::string>()) +
                "\" src=\"" + html_escape(v["items"][algorithm]["script"].get<std::string>()) +
                "\" onerror=\"this.dataset.failed = 1\"></script>\n";
    break;
  }
  return head;
}

}  // namespace

HtmlReport write_html_report(const std::string& dir, const ReviewOptions& options) {
  HtmlReport out;
  const ReviewPanel panel = write_review_panel(dir, options);
  out.review_copies = panel.copies, out.review_bytes = panel.bytes;
  std::string title = fs::path(dir).filename().string();
  const std::string body = page_body(dir, panel, out.warnings);
  const std::string md = fs::exists(fs::path(dir) / "report.md") ? read_file_text(fs::path(dir) / "report.md") : "";
  if (md.rfind("# ", 0) == 0) title = md.substr(2, md.find('\n') - 2);
  out.path = (fs::path(dir) / "report.html").string();
  write_file_atomic(out.path, html_document(title, body, panel.copies ? PageScript::review : PageScript::tables,
                                            first_copies(panel)));
  out.warnings.insert(out.warnings.end(), panel.problems.begin(), panel.problems.end());
  return out;
}

}  // namespace rgbd
