#include "harness/report/mesh_report.hpp"

#include <filesystem>
#include <set>
#include <vector>

#include "harness/io/atomic_file.hpp"
#include "harness/io/csv.hpp"
#include "harness/io/markdown_table.hpp"

namespace rgbd {

namespace fs = std::filesystem;

std::string mesh_report_section(const std::string& results_dir, const std::string& image_prefix) {
  const fs::path stats = fs::path(results_dir) / "meshes" / "mesh_stats.csv";
  if (!fs::exists(stats)) return "";
  const CsvTable t = read_csv(stats.string());
  auto col = [&](const std::vector<std::string>& r, const std::string& c) {
    const int i = t.column(c);
    return i < 0 ? std::string() : r[i];
  };
  MarkdownTable table({"dataset", "method", "algorithm", "vertices", "faces", "boundary edges", "non-manifold edges",
                       "components", "area [m²]", "time [s]", "peak RSS [MiB]", "to ground truth: mean / RMS / 95% [cm]"},
                      "lllrrrrrrrrl");
  auto cm = [](const std::string& m) { return m.empty() ? std::string("–") : format_fixed(parse_number(m) * 100, 2); };
  std::set<std::string> datasets;
  for (const auto& r : t.rows) {
    datasets.insert(col(r, "dataset"));
    if (col(r, "status") != "ok") {
      std::vector<std::string> cells(12);
      cells[0] = col(r, "dataset"), cells[1] = col(r, "method"), cells[2] = col(r, "algorithm");
      cells[3] = "failed: " + col(r, "note");
      table.row(cells);
      continue;
    }
    const double secs = parse_number(col(r, "normals_s")) + parse_number(col(r, "mesh_s"));
    table.row({col(r, "dataset"), col(r, "method"), col(r, "algorithm"), col(r, "vertices"), col(r, "faces"),
               col(r, "boundary_edges"), col(r, "non_manifold_edges"), col(r, "components"), col(r, "area_m2"),
               format_fixed(secs, 2), col(r, "peak_rss_mib"),
               col(r, "gt_mean_m").empty()
                   ? "n/a (no true surface)"
                   : cm(col(r, "gt_mean_m")) + " / " + cm(col(r, "gt_rms_m")) + " / " + cm(col(r, "gt_p95_m"))});
  }
  std::string md = "\n## Meshes (`rgbd-bench mesh`; files in meshes/)\n\n" + table.str();
  md += "\nTime: normals (Poisson only) plus reconstruction, without reading and writing. The ground-truth distance "
        "samples the mesh uniformly by area and measures each sample's distance to the synthetic scene's surfaces, "
        "the map placed in the scene by the first frame's true pose (so drift after it shows); `mesh_stats.csv` "
        "has the same for the map's own points (`map_gt_*`). Advancing front and scale space give the same mesh in every "
        "run; Poisson does not yet: CGAL's Delaunay refinement and surface mesher order by heap address, and two runs "
        "of the same maps differed by up to 7% in faces (see algorithms/blocks/meshing/poisson.hpp).\n";
  for (const auto& d : datasets) {
    md += "\n### " + d + ": side by side (from behind the cameras, from above, oblique)\n\n";
    for (const auto& r : t.rows)
      if (col(r, "dataset") == d && !col(r, "preview").empty() &&
          fs::exists(fs::path(results_dir) / "meshes" / col(r, "preview")))  // a committed run keeps only some
        md += "**" + col(r, "method") + "**, " + col(r, "algorithm") + "\n\n![" + col(r, "method") + "](" + image_prefix +
              col(r, "preview") + ")\n\n";
  }
  return md;
}

void write_mesh_page(const std::string& results_dir) {
  const std::string section = mesh_report_section(results_dir, "");
  if (!section.empty())
    write_file_atomic((fs::path(results_dir) / "meshes" / "meshes.md").string(), "# Meshes: " + results_dir + "\n" + section);
}

}  // namespace rgbd
