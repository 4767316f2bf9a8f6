// The results contract (harness/results/results_schema.hpp): the writer refuses a row with an undeclared
// column or without a required one, an older folder is refused in one line, and every column of the
// committed reference runs is declared.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "harness/io/csv.hpp"
#include "harness/results/results_schema.hpp"
#include "harness/results/results_summary.hpp"

namespace rgbd {
namespace {

std::map<std::string, std::string> a_run_row() {
  return {{"method", "m"}, {"method_key", "m"}, {"dataset", "d"},       {"split", "test"},           {"threads", "2"},
          {"repeat", "0"}, {"status", "ok"},    {"ate_rmse_m", "0.01"}, {"ms_per_frame.load", "3.0"}};
}

TEST(ResultsSchema, ADeclaredRowPassesAndFamiliesMatchByPrefix) {
  EXPECT_NO_THROW(check_row(runs_schema(), a_run_row()));
  ASSERT_NE(find_column(runs_schema(), "global.clouds_accepted"), nullptr);
  EXPECT_EQ(find_column(runs_schema(), "global.clouds_accepted")->name, "global.");
  EXPECT_EQ(find_column(runs_schema(), "global."), nullptr);  // a family needs a NAME after its dot
  EXPECT_TRUE(find_column(runs_schema(), "ate_rmse_m")->deterministic);
  EXPECT_FALSE(find_column(runs_schema(), "total_s")->deterministic);
}

TEST(ResultsSchema, AnUndeclaredColumnIsTheWritersBug) {
  auto row = a_run_row();
  row["ate_rmse_cm"] = "1.0";
  try {
    check_row(runs_schema(), row);
    FAIL() << "an undeclared column was accepted";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("'ate_rmse_cm' is not declared"), std::string::npos) << e.what();
  }
}

TEST(ResultsSchema, ARowWithoutARequiredColumnIsTheWritersBug) {
  auto row = a_run_row();
  row.erase("split");
  EXPECT_THROW(check_row(runs_schema(), row), std::logic_error);
  EXPECT_THROW(check_row(pairs_schema(), {{"method", "m"}}), std::logic_error);
}

TEST(ResultsSchema, AnOlderFolderIsRefusedInOneLineAndACurrentOneRead) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "rgbd_schema_old";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "runs.csv") << "method,dataset,threads,ate_rmse_m\nm,d,1,0.01\n";
  const std::string why = results_schema_problem(dir.string());
  EXPECT_NE(why.find("no 'split' column"), std::string::npos) << why;
  EXPECT_EQ(why.find('\n'), std::string::npos);
  std::ofstream(dir / "runs.csv") << "method,dataset,split,threads,ate_rmse_m\nm,d,test,1,0.01\n";
  EXPECT_EQ(results_schema_problem(dir.string()), "");
  // A sweep written before version 2: the swept value is in the label only.
  std::ofstream(dir / "runs.csv") << "method,dataset,split,threads,ate_rmse_m\nm@delta=40,d,test,1,0.01\n";
  const std::string sweep = results_schema_problem(dir.string());
  EXPECT_NE(sweep.find("no sweep_of column"), std::string::npos) << sweep;
  std::ofstream(dir / "meta.json") << nlohmann::json{{"results_schema_version", 1}}.dump();
  EXPECT_NE(results_schema_problem(dir.string()).find("no sweep_of column"), std::string::npos);
  std::ofstream(dir / "runs.csv") << "method,dataset,split,sweep_of,sweep_parameter,sweep_value,threads,ate_rmse_m\n"
                                     "m@delta=40,d,test,m,delta,40,1,0.01\n";
  EXPECT_EQ(results_schema_problem(dir.string()), "");
  std::ofstream(dir / "meta.json") << nlohmann::json{{"results_schema_version", kResultsSchemaVersion + 1}}.dump();
  EXPECT_NE(results_schema_problem(dir.string()).find("newer than this build's"), std::string::npos);
  fs::remove_all(dir);
}

TEST(ResultsSchema, EveryColumnOfTheCommittedReferenceRunsIsDeclared) {
  namespace fs = std::filesystem;
  const fs::path results = fs::path(RGBD_BENCH_SOURCE_DIR) / "results";
  size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(results)) {
    const std::string name = e.path().filename().string();
    const std::string rel = fs::relative(e.path(), results).string();
    if (rel.rfind("tuning", 0) == 0) continue;  // history, not a current results format (results/tuning/README.md)
    const TableSchema* table = name == "runs.csv"     ? &runs_schema()
                               : name == "pairs.csv"  ? &pairs_schema()
                               : name == "frames.csv" ? &frames_schema()
                                                      : nullptr;
    if (!table || e.path().parent_path().filename() == "data") continue;
    ++files;
    for (const auto& column : read_csv(e.path().string()).header)
      EXPECT_NE(find_column(*table, column), nullptr) << rel << ": column " << column;
  }
  EXPECT_GT(files, 5u);
}

TEST(ResultsSchema, TheJsonAndTheMarkdownListTheSameColumns) {
  const auto j = schema_json();
  const std::string md = schema_markdown();
  size_t columns = 0;
  for (const auto& t : j["tables"])
    for (const auto& c : t["columns"]) {
      ++columns;
      std::string name = c["name"].get<std::string>();
      if (c["family"].get<bool>()) name += "NAME";
      EXPECT_NE(md.find("| `" + name + "` |"), std::string::npos) << name;
    }
  EXPECT_GT(columns, 80u);
}

// summary.json: the speedup by the gate's paired definition (the CI figures that made it: 1.886, not the
// 1.42 of the ratio of medians), the accuracy copied once with its interval, a repeat that disagrees flagged.
TEST(ResultsSummary, OneSpeedupDefinitionAndTheAccuracyWithItsInterval) {
  CsvTable runs;
  runs.header = {"method", "method_key", "dataset",       "split",         "threads",     "repeat",
                 "status", "ate_rmse_m", "ate_rmse_lo_m", "ate_rmse_hi_m", "pairs_gt_ok", "total_s"};
  const double serial[] = {8.3, 9.5, 13.3}, parallel[] = {4.4, 7.1, 6.7};
  for (int r = 0; r < 3; ++r) {
    runs.rows.push_back({"m", "m", "d", "test", "1", std::to_string(r), "ok", "0.02", "0.015", "0.025", "9",
                         std::to_string(serial[r])});
    runs.rows.push_back({"m", "m", "d", "test", "2", std::to_string(r), "ok", "0.02", "0.015", "0.025",
                         r == 2 ? "8" : "9", std::to_string(parallel[r])});
  }
  const auto j = results_summary(runs);
  ASSERT_EQ(j["speedups"].size(), 1u);
  EXPECT_NEAR(j["speedups"][0]["speedup"].get<double>(), 8.3 / 4.4, 1e-6);
  EXPECT_EQ(j["speedups"][0]["paired_repeats"].get<int>(), 3);
  EXPECT_LE(j["speedups"][0]["lo"].get<double>(), j["speedups"][0]["speedup"].get<double>());
  ASSERT_EQ(j["cells"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["cells"][0]["accuracy"]["ate_rmse_m"].get<double>(), 0.02);
  EXPECT_DOUBLE_EQ(j["cells"][0]["interval"]["ate_rmse_m"][0].get<double>(), 0.015);
  EXPECT_TRUE(j["cells"][1]["accuracy"]["pairs_gt_ok"]["differs_between_repeats"].get<bool>());
  EXPECT_DOUBLE_EQ(j["cells"][0]["measured"]["total_s"]["median"].get<double>(), 9.5);
  EXPECT_FALSE(j["cells"][0].contains("accuracy") && j["cells"][0]["accuracy"].contains("total_s"));
}

}  // namespace
}  // namespace rgbd
