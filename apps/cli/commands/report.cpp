// rgbd-bench report: report.md, the plots and report.html of a results folder; or the HTML page of any
// Markdown file (paper/REPRODUCTION.md).
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/cli/command.hpp"
#include "harness/core/error.hpp"
#include "harness/report/html_page.hpp"
#include "harness/report/html_report.hpp"
#include "harness/report/plots.hpp"
#include "harness/report/report.hpp"
#include "harness/results/result_maps.hpp"
#include "harness/results/results_schema.hpp"
#include "harness/results/results_summary.hpp"

namespace rgbd::cli {
namespace {

/// report.html: what it lacks goes to stderr as warnings, never into the exit code.
void write_page(const std::string& dir, const ReviewOptions& review) {
  const HtmlReport page = write_html_report(dir, review);
  std::cout << "wrote " << page.path;
  if (page.review_copies)
    std::cout << " (" << page.review_copies << " display meshes in " << (std::filesystem::path(dir) / "review").string()
              << ", " << page.review_bytes / 1024 << " KiB)";
  std::cout << "\n";
  const size_t shown = std::min<size_t>(page.warnings.size(), 10);
  for (size_t i = 0; i < shown; ++i) std::cerr << "warning: report.html: " << page.warnings[i] << "\n";
  if (page.warnings.size() > shown)
    std::cerr << "warning: report.html: and " << page.warnings.size() - shown << " more, listed in the page\n";
}

}  // namespace

Command add_report(CLI::App& app, Context& ctx) {
  struct Options {
    std::string dir;
    bool no_plots = false, no_html = false;
    ReviewOptions review;
  };
  auto o = std::make_shared<Options>();
  auto* c = app.add_subcommand("report",
                               "rebuild report.md, the plots and report.html of a results folder (or "
                               "FILE.md -> FILE.html)");
  c->add_option("results", o->dir, "results folder, or a Markdown file")->required();
  c->add_flag("--no-plots", o->no_plots, "skip the plots (plots/*.png, *.svg)");
  c->add_flag("--no-html", o->no_html, "skip report.html and its display meshes (review/)");
  c->add_option("--review-faces", o->review.face_budget, "faces per display mesh in report.html's 3D views")
      ->capture_default_str();
  return {c, [o, &ctx] {
            namespace fs = std::filesystem;
            if (fs::is_regular_file(o->dir) && fs::path(o->dir).extension() == ".md") {
              std::cout << "wrote " << write_markdown_page(o->dir) << "\n";
              return int(kOk);
            }
            if (!fs::is_directory(o->dir)) throw InputError(o->dir + ": not a results folder");
            if (const auto why = results_schema_problem(o->dir); !why.empty()) throw InputError(why);
            o->review.data_root = ctx.data_root();
            // The folder's experiment, read once: the plots' ground truth, the published figures.
            const auto ex = folder_experiment(o->dir, ctx.data_root());
            write_results_summary(o->dir);  // the plots read the speedups from it
            if (!o->no_plots) {
              const auto plots = draw_plots(o->dir, datasets_by_name(ex));
              if (plots.ok)
                std::cout << "plots: " << plots.files.size() << " in " << (fs::path(o->dir) / "plots").string() << "\n";
              else
                std::cerr << "warning: plots not drawn: " << plots.message << "\n";
            }
            if (!fs::exists(fs::path(o->dir) / "runs.csv")) {
              std::cout << "no runs.csv (a pairwise results folder): no report.md\n";
            } else {
              write_report(o->dir, ex ? ex->published : std::vector<PublishedFigure>{});
              std::cout << "wrote " << (fs::path(o->dir) / "report.md").string() << "\n";
            }
            if (!o->no_html) write_page(o->dir, o->review);
            return int(kOk);
          }};
}

}  // namespace rgbd::cli
