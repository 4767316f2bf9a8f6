// The registry and parameter validation: unknown names and wrong types name the method, the
// parameter and what is accepted.
#include <gtest/gtest.h>

#include "harness/core/error.hpp"
#include "harness/runner/registry.hpp"

using namespace rgbd;

namespace {
struct NullMethod : RegistrationMethod {
  static constexpr const char* kKey = "null_method";
  static constexpr const char* kSummary = "does nothing";
  static constexpr const char* kPaper = "none";
  static std::vector<ParamSpec> param_specs() {
    return {{"iterations", ParamSpec::Type::Int, "3", "how many"},
            {"mode", ParamSpec::Type::String, "fast", "which", {"fast", "slow"}},
            {"scale", ParamSpec::Type::Double, "0.5", "how much"},
            {"verbose", ParamSpec::Type::Bool, "false", "talk"}};
  }
  explicit NullMethod(const Params& p) : iterations(p.get_int("iterations")), mode(p.get_string("mode")) {}
  std::unique_ptr<PreparedFrame> prepare(const RgbdFrame&, const Intrinsics&, StageTimes&) const override {
    return std::make_unique<PreparedFrame>();
  }
  PairResult register_pair(const PreparedFrame&, const PreparedFrame&, const PairContext&) const override { return {}; }
  int iterations;
  std::string mode;
};

std::string config_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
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
            std::string::npos) << msg;
  msg = config_error([&] { r.create("null_method", {{"iterations", "3.5"}}); });
  EXPECT_NE(msg.find("'iterations' = '3.5' is not a valid int"), std::string::npos) << msg;
  msg = config_error([&] { r.create("null_method", {{"scale", "half"}}); });
  EXPECT_NE(msg.find("is not a valid double"), std::string::npos) << msg;
  msg = config_error([&] { r.create("null_method", {{"verbose", "maybe"}}); });
  EXPECT_NE(msg.find("is not a valid bool"), std::string::npos) << msg;
  msg = config_error([&] { r.create("null_method", {{"mode", "medium"}}); });
  EXPECT_NE(msg.find("(one of: fast, slow)"), std::string::npos) << msg;
}
