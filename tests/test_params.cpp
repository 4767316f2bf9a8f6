// One declaration per parameter (harness/method/params.hpp): the table gives the specs, builds the
// Setting from a config's text (each value parsed once, each bound and rule checked once, defaults taken
// from the Setting itself), and checks bounds for a Setting built in code.
#include <gtest/gtest.h>

#include "harness/core/error.hpp"
#include "harness/method/params.hpp"
#include "test_support.hpp"

using namespace rgbd;

namespace {

struct Toy {
  struct Inner {
    double radius = 0.05;
  } inner;
  enum class Mode { Fast, Exact };
  Mode mode = Mode::Exact;
  int iterations = 30;
  bool verbose = false;
  std::string path = "auto";
  std::vector<int> levels{20, 10, 5};
};

const ParamTable<Toy>& toy_table() {
  static const auto t =
      ParamTable<Toy>("toy")
          .add("radius", RGBD_FIELD(inner.radius), "a nested field", tuned::kDesign, Range::above(0))
          .choice("mode", RGBD_FIELD(mode), {{"fast", Toy::Mode::Fast}, {"exact", Toy::Mode::Exact}}, "an option",
                  tuned::kPaper)
          .add("iterations", RGBD_FIELD(iterations), "an int", tuned::kLibrary, Range::at_least(1))
          .add("verbose", RGBD_FIELD(verbose), "a flag", tuned::kDesign)
          .add("path", RGBD_FIELD(path), "a free string", tuned::kDesign)
          .add("levels", RGBD_FIELD(levels), "a list", tuned::kLibrary, Range::at_least(0))
          .rule([](const Toy& s) { return s.levels.size() <= 4 ? std::string() : "at most 4 levels"; });
  return t;
}

std::string config_error(const std::function<void()>& f) { return test::config_error_message(f); }

}  // namespace

TEST(ParamTable, SpecsCarryDefaultsTypesChoicesBoundsAndProvenance) {
  const auto specs = toy_table().specs();
  ASSERT_EQ(specs.size(), 6u);
  EXPECT_EQ(specs[0].name, "radius");
  EXPECT_EQ(specs[0].type, ParamSpec::Type::Double);
  EXPECT_EQ(specs[0].default_value, "0.05");
  EXPECT_EQ(specs[0].range.describe(), "> 0");
  EXPECT_EQ(specs[1].type, ParamSpec::Type::String);
  EXPECT_EQ(specs[1].default_value, "exact");
  EXPECT_EQ(specs[1].choices, (std::vector<std::string>{"fast", "exact"}));
  EXPECT_EQ(specs[1].tuned_on, "paper");
  EXPECT_EQ(specs[2].type, ParamSpec::Type::Int);
  EXPECT_EQ(specs[2].default_value, "30");
  EXPECT_EQ(specs[3].default_value, "false");
  EXPECT_EQ(specs[5].type, ParamSpec::Type::List);
  EXPECT_EQ(specs[5].default_value, "20,10,5");
}

TEST(ParamTable, BuildsTheSettingFromConfigStrings) {
  const auto& t = toy_table();
  const Toy s = t.build({{"radius", "0.2"},
                         {"mode", "fast"},
                         {"iterations", "7"},
                         {"verbose", "yes"},
                         {"path", "/x/landmarks.txt"},
                         {"levels", "3,2"}});
  EXPECT_DOUBLE_EQ(s.inner.radius, 0.2);
  EXPECT_EQ(s.mode, Toy::Mode::Fast);
  EXPECT_EQ(s.iterations, 7);
  EXPECT_TRUE(s.verbose);
  EXPECT_EQ(s.path, "/x/landmarks.txt");
  EXPECT_EQ(s.levels, (std::vector<int>{3, 2}));
  EXPECT_EQ(t.values(s).at("mode"), "fast");
  // Defaults where the config is silent.
  const Toy d = t.build({});
  EXPECT_EQ(d.mode, Toy::Mode::Exact);
  EXPECT_EQ(d.levels, (std::vector<int>{20, 10, 5}));
}

TEST(ParamTable, ConfigValuesOutOfRangeOrOfTheWrongTypeAreRefusedByName) {
  // The same messages from the table (in-tree methods) and from the specs alone (plug-ins, subprocesses).
  const auto& t = toy_table();
  const auto specs = t.specs();
  for (const bool from_specs : {false, true}) {
    auto error = [&](const RawParams& given) {
      return config_error([&] { from_specs ? void(resolve_params("toy", specs, given)) : void(t.build(given)); });
    };
    EXPECT_NE(error({{"radius", "0"}}).find("method 'toy': parameter 'radius' = '0' is out of range (> 0)"),
              std::string::npos);
    EXPECT_NE(error({{"iterations", "0"}}).find("out of range (>= 1)"), std::string::npos);
    EXPECT_NE(error({{"mode", "slow"}}).find("(one of: fast, exact)"), std::string::npos);
    EXPECT_NE(error({{"levels", "3,x"}}).find("comma-separated list"), std::string::npos);
    EXPECT_NE(error({{"levels", "3,-1"}}).find("item out of range"), std::string::npos);
    EXPECT_NE(error({{"iterations", "2.5"}}).find("is not a valid int"), std::string::npos);
    EXPECT_NE(error({{"radius", "0.1x"}}).find("is not a valid double"), std::string::npos);
    EXPECT_NE(error({{"verbose", "maybe"}}).find("is not a valid bool"), std::string::npos);
    EXPECT_NE(error({{"radios", "1"}}).find("unknown parameter 'radios'; accepted: radius, mode, iterations"),
              std::string::npos);
  }
}

// A default is the Setting's own value, not its text: one with more digits than the text shows builds
// exactly, and its text (for `rgbd-bench methods`) reads back as the value.
TEST(ParamTable, DefaultsNeverPassThroughText) {
  struct Fine {
    double tolerance = 0.123456789012;
    float gain = 1.0f / 3.0f;
  };
  const auto t = ParamTable<Fine>("fine")
                     .add("tolerance", RGBD_FIELD(tolerance), "", tuned::kDesign, Range::above(0))
                     .add("gain", RGBD_FIELD(gain), "", tuned::kDesign);
  const Fine f = t.build({});
  EXPECT_EQ(f.tolerance, 0.123456789012);
  EXPECT_EQ(f.gain, 1.0f / 3.0f);
  EXPECT_EQ(std::stod(t.specs()[0].default_value), 0.123456789012);
  EXPECT_EQ(t.specs()[0].default_value, "0.123456789012");
  EXPECT_EQ(default_string(0.05), "0.05");  // six digits where they suffice, as every default so far
}

// build() checks each rule once, however many values were given.
TEST(ParamTable, EveryRuleIsCheckedOncePerBuild) {
  struct Two {
    int a = 1, b = 2;
  };
  static int checks = 0;
  const auto t = ParamTable<Two>("two")
                     .add("a", RGBD_FIELD(a), "", tuned::kDesign, Range::at_least(0))
                     .add("b", RGBD_FIELD(b), "", tuned::kDesign, Range::at_least(0))
                     .rule([](const Two& s) { return ++checks, s.a < s.b ? std::string() : "a < b"; });
  checks = 0;
  EXPECT_EQ(t.build({{"a", "0"}, {"b", "5"}}).b, 5);
  EXPECT_EQ(checks, 1);
  EXPECT_NE(config_error([&] { t.build({{"a", "7"}}); }).find("method 'two': a < b"), std::string::npos);
}

TEST(ParamTable, ASettingBuiltInCodeIsCheckedByTheSameTable) {
  Toy s;
  EXPECT_EQ(config_error([&] { toy_table().validated(s); }), "");
  s.inner.radius = -1;
  EXPECT_NE(
      config_error([&] { toy_table().validated(s); }).find("method 'toy': parameter 'radius' = -1 is out of range"),
      std::string::npos);
  s.inner.radius = 1;
  s.levels = {1, 2, 3, 4, 5};
  EXPECT_NE(config_error([&] { toy_table().validated(s); }).find("at most 4 levels"), std::string::npos);
}
