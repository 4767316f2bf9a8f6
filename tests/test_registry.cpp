// The registry and parameter validation: unknown names and wrong types name the method, the
// parameter and what is accepted.
#include <set>

#include <gtest/gtest.h>

#include "algorithms/methods.hpp"
#include "algorithms/surf_ndt/surf_ndt.hpp"
#include "harness/core/error.hpp"
#include "harness/registry/registry.hpp"
#include "test_support.hpp"

using namespace rgbd;

namespace {
struct NullMethod : RegistrationMethod {
  static constexpr const char* kKey = "null_method";
  static constexpr const char* kSummary = "does nothing";
  static constexpr const char* kPaper = "none";
  struct Setting {
    int iterations = 3;
    enum class Mode { Fast, Slow } mode = Mode::Fast;
    double scale = 0.5;
    bool verbose = false;
  };
  static const ParamTable<Setting>& parameters() {
    static const auto t =
        ParamTable<Setting>(kKey)
            .add("iterations", RGBD_FIELD(iterations), "how many", tuned::kDesign)
            .choice("mode", RGBD_FIELD(mode), {{"fast", Setting::Mode::Fast}, {"slow", Setting::Mode::Slow}}, "which",
                    tuned::kDesign)
            .add("scale", RGBD_FIELD(scale), "how much", tuned::kDesign)
            .add("verbose", RGBD_FIELD(verbose), "talk", tuned::kDesign);
    return t;
  }
  NullMethod() : NullMethod(Setting{}) {}
  explicit NullMethod(Setting s) : iterations(s.iterations), mode(s.mode == Setting::Mode::Fast ? "fast" : "slow") {}
  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame&, const Intrinsics&, StageTimes&) const override {
    return std::make_unique<PreparedFrame>();
  }
  PairResult register_pair(const PreparedFrame&, const PreparedFrame&, const PairContext&) const override { return {}; }
  int iterations;
  std::string mode;
};

std::string config_error(const std::function<void()>& f) { return test::config_error_message(f); }
}  // namespace

TEST(Registry, BuiltinsIncludeSiftProjection) {
  Registry r;
  register_builtin_methods(r);
  const auto keys = r.keys();
  EXPECT_NE(std::find(keys.begin(), keys.end(), "sift_projection"), keys.end());
  EXPECT_TRUE(r.create("sift_projection", {}));
  EXPECT_TRUE(r.create("sift_projection", {{"estimator", "rigid"}, {"delta", "80"}}));
}

TEST(Registry, OneLineAddsAMethodWithDefaultsAndOverrides) {
  Registry r;
  r.add<NullMethod>();
  auto m = r.create("null_method", {{"iterations", "7"}});
  auto* nm = dynamic_cast<NullMethod*>(m.get());
  ASSERT_NE(nm, nullptr);
  EXPECT_EQ(nm->iterations, 7);
  EXPECT_EQ(nm->mode, "fast");
  EXPECT_NE(config_error([&] { r.add<NullMethod>(); }).find("registered twice"), std::string::npos);
}

TEST(Registry, UnknownMethodListsTheRegisteredOnes) {
  Registry r;
  register_builtin_methods(r);
  const std::string msg = config_error([&] { r.create("sfit_projection", {}); });
  EXPECT_NE(msg.find("unknown method 'sfit_projection'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("sift_projection"), std::string::npos) << msg;
}

TEST(Params, UnknownNameAndWrongTypesAreNamed) {
  Registry r;
  r.add<NullMethod>();
  std::string msg = config_error([&] { r.create("null_method", {{"iteration", "3"}}); });
  EXPECT_NE(msg.find("method 'null_method': unknown parameter 'iteration'; accepted: iterations, mode, scale, verbose"),
            std::string::npos)
      << msg;
  msg = config_error([&] { r.create("null_method", {{"iterations", "3.5"}}); });
  EXPECT_NE(msg.find("'iterations' = '3.5' is not a valid int"), std::string::npos) << msg;
  msg = config_error([&] { r.create("null_method", {{"scale", "half"}}); });
  EXPECT_NE(msg.find("is not a valid double"), std::string::npos) << msg;
  msg = config_error([&] { r.create("null_method", {{"verbose", "maybe"}}); });
  EXPECT_NE(msg.find("is not a valid bool"), std::string::npos) << msg;
  msg = config_error([&] { r.create("null_method", {{"mode", "medium"}}); });
  EXPECT_NE(msg.find("(one of: fast, slow)"), std::string::npos) << msg;
}

// Every shipped method declares where each default comes from (paper, library default, design, or the
// tune split of experiments/splits.yaml), never a test split, and a Setting out of bounds is refused
// whether it comes from a config or from code.
TEST(Registry, EveryDefaultRecordsItsProvenanceAndNoneNamesATestSplit) {
  Registry r;
  register_builtin_methods(r);
  const std::set<std::string> allowed = {tuned::kPaper, tuned::kLibrary, tuned::kDesign, tuned::kTuneSplit};
  size_t params = 0;
  for (const auto& key : r.keys())
    for (const auto& p : r.find(key).params) {
      ++params;
      EXPECT_TRUE(allowed.count(p.tuned_on)) << key << "." << p.name << ": tuned_on '" << p.tuned_on << "'";
      EXPECT_EQ(p.tuned_on.find("test"), std::string::npos) << key << "." << p.name;
      EXPECT_FALSE(p.help.empty()) << key << "." << p.name;
      // Every default passes its own bounds (a table that contradicts itself would refuse its defaults).
      EXPECT_NO_THROW(r.create(key, {{p.name, p.default_value}})) << key << "." << p.name;
    }
  EXPECT_GT(params, 130u);
}

TEST(Registry, OutOfRangeValuesAreRefusedFromConfigsAndFromCode) {
  Registry r;
  register_builtin_methods(r);
  EXPECT_NE(config_error([&] {
              r.create("surf_ndt", {{"min_pairs", "2"}});
            }).find("out of range (>= 3)"),
            std::string::npos);
  EXPECT_NE(config_error([&] {
              r.create("open3d_colored_icp", {{"voxels", "0.04,0.02"}});
            }).find("one entry per scale"),
            std::string::npos);
  EXPECT_NE(config_error([&] {
              r.create("sift_fpfh_icp", {{"fpfh_radius", "0.01"}});
            }).find("fpfh_radius > normal_radius"),
            std::string::npos);
}

TEST(Registry, ASettingBuiltInCodeIsValidatedByTheSameTable) {
  SurfNdt::Setting s;
  s.ndt.resolution = -0.2;
  EXPECT_NE(config_error([&] { SurfNdt{s}; }).find("'ndt_resolution' = -0.2 is out of range (> 0)"), std::string::npos);
}
