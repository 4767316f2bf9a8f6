// The review page's C++ parts (issue 54): the PLY reader, the display copies (decimation, and the
// compressed copy decoded back to the quantisation's step), the leaderboard's text columns, finding the
// meshes of a folder (meshes/index.json and the folders of today), and the page saying what is missing.
#include <gtest/gtest.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "harness/core/error.hpp"
#include "harness/io/ply_reader.hpp"
#include "harness/io/ply_writer.hpp"
#include "harness/report/display_mesh.hpp"
#include "harness/report/html_page.hpp"
#include "harness/report/html_report.hpp"
#include "harness/report/leaderboard.hpp"
#include "harness/report/review_index.hpp"
#include "test_support.hpp"

namespace rgbd {
namespace {

namespace fs = std::filesystem;

/// An n x n grid of unit squares (two triangles each) in z = 0, coloured by position, error = x / 100.
DisplayMesh review_grid(int n) {
  DisplayMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      m.positions.emplace_back(float(i), float(j), 0.0f);
      m.colours.push_back({uint8_t(i * 255 / n), uint8_t(j * 255 / n), 7});
      m.error_m.push_back(float(i) / 100.0f);
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const uint32_t p = uint32_t(j * (n + 1) + i), w = uint32_t(n + 1);
      m.indices.insert(m.indices.end(), {p, p + 1, p + w + 1, p, p + w + 1, p + w});
    }
  return m;
}

TEST(PlyReader, ReadsWhatThePlyWriterWrites) {
  const std::string dir = test::scratch_dir("ply");
  std::vector<ColoredPoint> v(4);
  for (int i = 0; i < 4; ++i)
    v[i].xyz = Eigen::Vector3f(float(i), float(i * i), -1.5f), v[i].r = uint8_t(10 * i), v[i].b = 200;
  write_ply_mesh(dir + "/m.ply", v, {Triangle{{0, 1, 2}}, Triangle{{2, 3, 0}}});
  const PlyData d = read_ply(dir + "/m.ply");
  ASSERT_EQ(d.vertices.size(), 4u);
  ASSERT_EQ(d.faces.size(), 2u);
  EXPECT_TRUE(d.has_colour);
  EXPECT_EQ(d.vertices[3].xyz, Eigen::Vector3f(3, 9, -1.5f));
  EXPECT_EQ(d.vertices[2].r, 20);
  EXPECT_EQ(d.vertices[2].b, 200);
  EXPECT_EQ(d.faces[1].v, (std::array<uint32_t, 3>{2, 3, 0}));
  EXPECT_TRUE(d.scalar.empty());
}

TEST(PlyReader, AsciiBigEndianPolygonsAndAScalarProperty) {
  const std::string dir = test::scratch_dir("ply");
  // ASCII, doubles, a quad (fanned into two triangles), an extra element, the error property.
  std::ofstream(dir + "/a.ply") << "ply\nformat ascii 1.0\ncomment x\nelement vertex 4\nproperty double x\n"
                                   "property double y\nproperty double z\nproperty float error_m\nelement face 1\n"
                                   "property list uchar int vertex_indices\nelement edge 1\nproperty int a\n"
                                   "end_header\n0 0 0 0.01\n1 0 0 0.02\n1 1 0 0.03\n0 1 0 0.04\n4 0 1 2 3\n7\n";
  const PlyData a = read_ply(dir + "/a.ply", "error_m");
  ASSERT_EQ(a.faces.size(), 2u);
  EXPECT_EQ(a.faces[1].v, (std::array<uint32_t, 3>{0, 2, 3}));
  EXPECT_FALSE(a.has_colour);
  ASSERT_EQ(a.scalar.size(), 4u);
  EXPECT_FLOAT_EQ(a.scalar[3], 0.04f);
  // Big-endian floats and a short index list type.
  std::string big =
      "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar ushort vertex_indices\nend_header\n";
  for (float f : {1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f, 8.0f, 9.0f}) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    for (int s = 24; s >= 0; s -= 8) big += char(u >> s & 0xff);
  }
  big += std::string("\x03\x00\x00\x00\x01\x00\x02", 7);
  std::ofstream(dir + "/b.ply", std::ios::binary) << big;
  const PlyData b = read_ply(dir + "/b.ply");
  EXPECT_EQ(b.vertices[2].xyz, Eigen::Vector3f(7, 8, 9));
  EXPECT_EQ(b.faces[0].v, (std::array<uint32_t, 3>{0, 1, 2}));
}

TEST(PlyReader, BadFilesNameTheFileAndTheFault) {
  const std::string dir = test::scratch_dir("ply");
  auto fails_with = [&](const std::string& name, const std::string& text, const std::string& why) {
    std::ofstream(dir + "/" + name, std::ios::binary) << text;
    try {
      read_ply(dir + "/" + name);
      ADD_FAILURE() << name << ": read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(dir + "/" + name), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  const std::string head =
      "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
      "property float z\n";
  fails_with("text.ply", "hello\n", "not a PLY file");
  fails_with("noend.ply", "ply\nformat ascii 1.0\n", "no end_header");
  fails_with("short.ply", head + "end_header\n" + std::string(12, '\0'), "truncated");
  fails_with("huge.ply",
             "ply\nformat binary_little_endian 1.0\nelement vertex 999999999\nproperty float x\n"
             "property float y\nproperty float z\nend_header\n" +
                 std::string(12, '\0'),
             "more than the file holds");
  fails_with("huge_ascii.ply",
             "ply\nformat ascii 1.0\nelement vertex 999999999\nproperty float x\nproperty float y\n"
             "property float z\nend_header\n0 0 0\n",
             "more than the file holds");
  fails_with("index.ply",
             head + "element face 1\nproperty list uchar int vertex_indices\nend_header\n" + std::string(24, '\0') +
                 std::string("\x03\x00\x00\x00\x00\x01\x00\x00\x00\x09\x00\x00\x00", 13),
             "refers to vertex 9 of 2");
  EXPECT_THROW(read_ply(dir + "/missing.ply"), InputError);
}

TEST(DisplayMesh, DecimatesToTheFaceBudgetWithNoUnusedVertex) {
  const DisplayMesh full = review_grid(200);  // 80,000 faces
  const DisplayMesh shown = decimate_for_display(full, 10000, 0);
  EXPECT_LE(shown.faces(), 10000u);
  EXPECT_GE(shown.faces(), 5000u);  // the budget is used, not a token copy
  std::vector<bool> used(shown.positions.size(), false);
  for (uint32_t i : shown.indices) {
    ASSERT_LT(i, shown.positions.size());
    used[i] = true;
  }
  EXPECT_TRUE(std::all_of(used.begin(), used.end(), [](bool u) { return u; }));
  ASSERT_EQ(shown.colours.size(), shown.positions.size());
  for (size_t i = 0; i < shown.positions.size(); ++i)  // colours and errors stay with their vertex
    EXPECT_FLOAT_EQ(shown.error_m[i], shown.positions[i].x() / 100.0f);
  // Under the budget nothing is dropped; a cloud keeps every k-th point.
  EXPECT_EQ(decimate_for_display(review_grid(10), 10000, 0).faces(), 200u);
  DisplayMesh cloud = review_grid(99);
  cloud.indices.clear();
  EXPECT_EQ(decimate_for_display(cloud, 0, 1000).positions.size(), 1000u);
}

std::vector<unsigned char> decode_base64(const std::string& s) {
  const std::string table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> out;
  uint32_t acc = 0;
  int bits = 0;
  for (char c : s) {
    if (c == '=') break;
    acc = acc << 6 | uint32_t(table.find(c));
    if ((bits += 6) >= 8) out.push_back(uint8_t(acc >> (bits -= 8)));
  }
  return out;
}

TEST(DisplayMesh, TheCompressedCopyDecodesToTheQuantisationStep) {
  DisplayMesh m = review_grid(20);
  for (auto& p : m.positions) p = p * 0.137f + Eigen::Vector3f(-3.0f, 2.0f, 0.5f);
  m.error_m[5] = NAN;  // a vertex without an error
  const std::string js = display_mesh_script(m, "k");
  ASSERT_EQ(js.rfind("(window.rgbdReviewData = window.rgbdReviewData || {})[\"k\"] = {\"head\": ", 0), 0u)
      << js.substr(0, 80);
  const size_t h = js.find("{\"head\": ") + 9, d = js.find(",\n\"data\": \"");
  const nlohmann::json head = nlohmann::json::parse(js.substr(h, d - h));
  const auto bytes = decode_base64(js.substr(d + 11, js.rfind("\"}") - d - 11));
  const size_t n = head["vertices"];
  ASSERT_EQ(n, m.positions.size());
  std::vector<uint16_t> q(n * 4), e(n * 2);
  std::vector<uint8_t> rgba(n * 4);
  std::vector<uint32_t> idx(head["indices"].get<size_t>());
  size_t at = 0;
  auto stream = [&](const char* name) {
    const size_t b = head[name]["bytes"];
    at += b;
    return bytes.data() + at - b;
  };
  const size_t pos_bytes = head["position"]["bytes"], col_bytes = head["colour"]["bytes"],
               err_bytes = head["error"]["bytes"];
  ASSERT_EQ(meshopt_decodeVertexBuffer(q.data(), n, 8, stream("position"), pos_bytes), 0);
  ASSERT_EQ(meshopt_decodeVertexBuffer(rgba.data(), n, 4, stream("colour"), col_bytes), 0);
  ASSERT_EQ(meshopt_decodeVertexBuffer(e.data(), n, 4, stream("error"), err_bytes), 0);
  ASSERT_EQ(meshopt_decodeIndexBuffer(idx.data(), idx.size(), 4, stream("index"), head["index"]["bytes"]), 0);
  ASSERT_EQ(at, bytes.size());
  const double step = head["position"]["step"][0], estep = head["error"]["step"], elo = head["error"]["lo"];
  // Each decoded vertex is one of the grid's (found by position), with its colour and error.
  for (size_t i = 0; i < n; ++i) {
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k)
      p[k] = head["position"]["offset"][k].get<double>() + q[i * 4 + k] * head["position"]["step"][k].get<double>();
    const Eigen::Vector3d g = (p - Eigen::Vector3d(-3, 2, 0.5)) / 0.137;
    const int gi = int(std::lround(g.x())), gj = int(std::lround(g.y()));
    const size_t o = size_t(gj * 21 + gi);
    EXPECT_LE((p - m.positions[o].cast<double>()).cwiseAbs().maxCoeff(), step / 2 + 1e-6) << i;
    EXPECT_EQ(rgba[i * 4], m.colours[o][0]);
    EXPECT_EQ(rgba[i * 4 + 1], m.colours[o][1]);
    if (o == 5)
      EXPECT_EQ(e[i * 2], 65535);
    else
      EXPECT_NEAR(elo + e[i * 2] * estep, m.error_m[o], estep / 2 + 1e-7) << o;
  }
  std::vector<int> seen(n, 0);
  for (uint32_t i : idx) seen.at(i)++;
  EXPECT_EQ(idx.size(), m.indices.size());
}

LeaderboardRow board_row(const std::string& method, double ate, double speedup, double lo) {
  LeaderboardRow r;
  r.method = method, r.dataset = "synthetic", r.status = "ok", r.ate_m = ate, r.ate_lo_m = ate * 0.9,
  r.ate_hi_m = ate * 1.1;
  r.pairs_gt_ok = 9, r.pairs_with_gt = 10, r.frames_per_s = {{1, 3.5}, {2, 6.25}};
  r.speedup = speedup, r.speedup_lo = lo, r.speedup_hi = std::isfinite(lo) ? lo + 0.2 : NAN, r.speedup_threads = 2;
  r.heap_mib = 68.6, r.child_rss_mib = NAN;
  return r;
}

TEST(Leaderboard, ColumnsSizedToTheirContentAndTheQualifierAFootnote) {
  const std::string text =
      format_leaderboard({board_row("a_rather_long_method_name", 0.0123, 1.11, NAN), board_row("b", 0.05, 1.8, 1.7)});
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 4u) << text;
  // The memory column starts where its header does, two spaces after the widest speedup cell.
  const size_t memory = lines[0].find("memory [MiB]");
  ASSERT_NE(memory, std::string::npos) << text;
  EXPECT_EQ(lines[1].find("heap 68.6"), memory) << text;
  EXPECT_EQ(lines[2].find("heap 68.6"), memory) << text;
  EXPECT_NE(lines[1].find("1.11x *  "), std::string::npos) << text;
  EXPECT_NE(lines[2].find("1.80x (1.70-1.90)  "), std::string::npos) << text;
  EXPECT_NE(lines[0].find("speedup @2t"), std::string::npos) << text;
  EXPECT_EQ(lines[3].rfind("* speedup without an interval", 0), 0u) << text;
  EXPECT_EQ(format_leaderboard({board_row("b", 0.05, 1.8, 1.7)}).find("*"), std::string::npos);
  const LeaderboardTable t = leaderboard_table({board_row("b", 0.05, 1.8, 1.7)});
  EXPECT_DOUBLE_EQ(t.values[0][2], 5.0);  // the number behind "5.00 (4.50-5.50)", for sorting
  EXPECT_EQ(t.cells[0][2], "5.00 (4.50-5.50)");
}

void write_small_mesh(const std::string& path, int n = 3) {
  std::vector<ColoredPoint> v(size_t(n + 2));
  for (size_t i = 0; i < v.size(); ++i) v[i].xyz = Eigen::Vector3f(float(i), float(i % 2), 0);
  std::vector<Triangle> f;
  for (int i = 0; i < n; ++i) f.push_back(Triangle{{uint32_t(i), uint32_t(i + 1), uint32_t(i + 2)}});
  write_ply_mesh(path, v, f);
}

TEST(ReviewIndex, TheFoldersOfTodayWhenThereIsNoIndex) {
  const std::string dir = test::scratch_dir("results");
  fs::create_directories(dir + "/meshes");
  fs::create_directories(dir + "/maps");
  fs::create_directories(dir + "/trajectories");
  std::ofstream(dir + "/meshes/mesh_stats.csv") << "method,dataset,algorithm,status,note,mesh\n"
                                                   "m,room,advancing_front,ok,,m__room__advancing_front.ply\n"
                                                   "m,room,poisson,failed,too few points,\n";
  write_small_mesh(dir + "/meshes/m__room__advancing_front.ply");
  write_small_mesh(dir + "/meshes/n__room__scale_space.ply");
  write_small_mesh(dir + "/maps/m__room__t1_r0.ply");
  std::ofstream(dir + "/trajectories/m__room__t1_r0.txt") << "1 0 0 0 0 0 0 1\n";
  const ReviewIndex idx = find_review_items(dir);
  ASSERT_EQ(idx.datasets.size(), 1u);
  const ReviewDataset& d = idx.datasets[0];
  EXPECT_EQ(d.name, "room");
  EXPECT_FALSE(d.common_frame);  // placed by the first frame's true pose when the page is written
  ASSERT_EQ(d.views.size(), 2u);
  EXPECT_EQ(d.views[0].label, "m");
  ASSERT_EQ(d.views[0].items.size(), 3u);
  EXPECT_EQ(d.views[0].items[0].ply, "meshes/m__room__advancing_front.ply");
  EXPECT_EQ(d.views[0].items[1].problem, "meshing failed: too few points");
  EXPECT_EQ(d.views[0].items[2].algorithm, "map");
  EXPECT_EQ(d.views[0].items[2].ply, "maps/m__room__t1_r0.ply");
  EXPECT_EQ(d.views[0].estimate, "trajectories/m__room__t1_r0.txt");
  EXPECT_EQ(d.views[1].label, "n");
}

TEST(ReviewIndex, TheIndexOfTheMeshesContract) {
  const std::string dir = test::scratch_dir("results");
  fs::create_directories(dir + "/meshes");
  std::ofstream(dir + "/meshes/index.json") << R"j({"datasets": {"fr1": {
    "references": [{"label": "reference (all frames)", "meshes": {"tsdf": "ref_tsdf.ply"}, "trajectory": "gt.txt"}],
    "methods": {"b": {"meshes": {"tsdf": {"ply": "meshes/b_tsdf.ply", "error": {"sidecar": "meshes/b_tsdf.err"}},
                                 "advancing_front": {"ply": "b_af.ply", "error": {"property": "error_m"}}},
                      "trajectory": "b.txt", "groundtruth": "gt.txt"},
                "a": {"meshes": {"tsdf": {"status": "failed", "note": "no frames"}}}},
    "heatmap": {"lo_m": 0, "hi_m": 0.05},
    "views": [{"name": "top", "eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0]}]}}})j";
  write_small_mesh(dir + "/meshes/ref_tsdf.ply");
  const ReviewIndex idx = find_review_items(dir);
  ASSERT_TRUE(idx.problems.empty()) << idx.problems[0];
  ASSERT_EQ(idx.datasets.size(), 1u);
  const ReviewDataset& d = idx.datasets[0];
  EXPECT_TRUE(d.common_frame);
  ASSERT_EQ(d.views.size(), 3u);
  EXPECT_TRUE(d.views[0].reference);
  EXPECT_EQ(d.views[0].items[0].ply, "meshes/ref_tsdf.ply");  // a name found under meshes/
  EXPECT_EQ(d.views[1].label, "b");                           // the index's order
  EXPECT_EQ(d.views[1].items[0].error_sidecar, "meshes/b_tsdf.err");
  EXPECT_EQ(d.views[1].items[1].error_property, "error_m");
  EXPECT_EQ(d.views[1].estimate, "b.txt");
  EXPECT_EQ(d.views[2].items[0].problem, "not made: no frames");
  ASSERT_TRUE(d.heat_range_m.has_value());
  EXPECT_DOUBLE_EQ((*d.heat_range_m)[1], 0.05);
  ASSERT_EQ(d.cameras.size(), 1u);
  EXPECT_EQ(d.cameras[0].up, (std::array<double, 3>{0, 1, 0}));
}

TEST(HtmlReport, APageSaysWhatIsMissingAndWhereItWouldBe) {
  const std::string dir = test::scratch_dir("results");
  fs::create_directories(dir + "/meshes");
  std::ofstream(dir + "/meshes/index.json") << R"({"datasets": {"room": {"methods": {
    "good": {"meshes": {"advancing_front": "meshes/good.ply"}},
    "gone": {"meshes": {"advancing_front": "meshes/gone.ply"}},
    "bad": {"meshes": {"advancing_front": "meshes/bad.ply"}}}}}})";
  write_small_mesh(dir + "/meshes/good.ply", 50);
  std::ofstream(dir + "/meshes/bad.ply") << "ply\nformat binary_little_endian 1.0\nelement vertex 100\n";
  HtmlReport page;
  ASSERT_NO_THROW(page = write_html_report(dir, ReviewOptions{}));
  const std::string html = test::read_text(page.path);
  EXPECT_EQ(page.review_copies, 1u);
  EXPECT_TRUE(fs::exists(dir + "/review/room__good__advancing_front.js"));
  for (const std::string& said : std::vector<std::string>{
           dir + "/summary.json: not found", dir + "/runs.csv: not found", "meshes/gone.ply: not in this folder",
           dir + "/meshes/bad.ply: PLY header has no end_header"}) {
    EXPECT_NE(html.find(html_escape(said)), std::string::npos) << said;
    EXPECT_TRUE(std::any_of(page.warnings.begin(), page.warnings.end(), [&](const std::string& w) {
      return w.find(said) != std::string::npos;
    })) << said;
  }
  EXPECT_NE(html.find("id=\"rgbd-review-manifest\""), std::string::npos);
  EXPECT_EQ(html.find("<script type=\"module\""), std::string::npos);  // classic scripts only: file:// refuses modules
}

TEST(HtmlPage, MarkdownTablesAndScriptSafeJson) {
  const std::string html = markdown_to_html("## A\n\n| x | y |\n|---|--:|\n| 1 | `b` |\n");
  EXPECT_NE(html.find("<table>"), std::string::npos) << html;
  EXPECT_NE(html.find("<code>b</code>"), std::string::npos) << html;
  EXPECT_EQ(json_for_script(R"({"a": "</script><b>"})"), R"({"a": "<\/script><b>"})");
  const std::string dir = test::scratch_dir("md");
  std::ofstream(dir + "/R.md") << "# Title & more\n\ntext\n";
  EXPECT_EQ(write_markdown_page(dir + "/R.md"), dir + "/R.html");
  const std::string page = test::read_text(dir + "/R.html");
  EXPECT_NE(page.find("<title>Title &amp; more</title>"), std::string::npos);
  EXPECT_NE(page.find("<h1>Title &amp; more</h1>"), std::string::npos);
}

}  // namespace
}  // namespace rgbd
