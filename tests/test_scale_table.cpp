// rgbd-bench scale-table (harness/report/scale_table.hpp) on a planted runs.csv: each column's exponent is the
// one the planted costs were made with, a timed-out length is marked and left out of its method's fit, and an
// exponent above 1.2 is bold.
#include <gtest/gtest.h>

#include <cmath>

#include "harness/core/error.hpp"
#include "harness/report/scale_table.hpp"

namespace rgbd {
namespace {

CsvTable planted_runs() {
  CsvTable runs;
  runs.header = {"method", "dataset", "status", "note", "frame_phase_s", "pair_phase_s", "total_s", "heap_peak_mib"};
  for (const int n : {300, 1000, 2000}) {
    const double x = n;
    // linear frames, quadratic pairs (bold), flat heap
    runs.rows.push_back({"a", "desk_n" + std::to_string(n), "ok", "", std::to_string(0.01 * x),
                         std::to_string(1e-5 * x * x), std::to_string(0.01 * x + 1e-5 * x * x), "100"});
    const bool late = n == 2000;
    runs.rows.push_back({"b", "desk_n" + std::to_string(n), late ? "failed" : "ok",
                         late ? "exceeded the per-cell timeout of 300 s" : "", std::to_string(0.002 * std::pow(x, 1.1)),
                         "", "", ""});
  }
  runs.rows.push_back({"a", "fr1_xyz", "ok", "", "1", "1", "1", "1"});  // no length: not in the table
  return runs;
}

TEST(ScaleTable, ExponentsOfPlantedCostsAndATimedOutLengthLeftOutOfTheFit) {
  const std::string md = scale_table_markdown(planted_runs());
  EXPECT_NE(md.find("| a | exponent | over 300, 1000, 2000 | 1.00 | **2.00** | – |"), std::string::npos) << md;
  EXPECT_NE(md.find("| b | 2000 | timed out |"), std::string::npos) << md;
  EXPECT_NE(md.find("| b | exponent | over 300, 1000 | 1.10 | – | – | – | – |"), std::string::npos) << md;
  EXPECT_EQ(md.find("fr1_xyz"), std::string::npos);
  EXPECT_NE(md.find("heap peak"), std::string::npos);
}

TEST(ScaleTable, ARunsTableWithoutItsColumnsIsAnInputError) {
  CsvTable runs;
  runs.header = {"method", "status"};
  EXPECT_THROW(scale_table_markdown(runs), InputError);
}

}  // namespace
}  // namespace rgbd
