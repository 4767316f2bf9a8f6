#pragma once
// Method parameters, declared once. A method binds each field of its `Setting` (the plain struct it runs
// with, small_gicp style) to a name, a type, bounds, a line of documentation and the provenance of its
// default, in one table (libpointmatcher's ParametersDoc: name, doc, default, min, max):
//
//   const ParamTable<SurfNdt::Setting>& SurfNdt::parameters() {
//     static const auto table = ParamTable<Setting>(kKey)
//       .add("ratio", RGBD_FIELD(matching.ratio), "Lowe's ratio test", tuned::kTuneSplit, Range::in(0, 1))
//       .choice("match_filter", RGBD_FIELD(match_filter), {{"homography", MatchFilter::Homography},
//               {"none", MatchFilter::None}}, "the paper's filter, or none", tuned::kPaper);
//     return table;
//   }
//
// Everything else reads that table: the registry's specs (`rgbd-bench methods`), the Setting a config's
// text builds (build(): each value parsed once into its field, each bound and rule checked once, defaults
// from Setting{} itself), and validated(), which guards a Setting built in code (`SurfNdt(Setting)`).
// Options are enums, parsed once here, never strings compared per pair.
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "harness/core/error.hpp"

namespace rgbd {

/// Where a default comes from (ParamSpec::tuned_on). A measured default names the split of
/// experiments/splits.yaml it was measured on; never a test split (tests/test_registry.cpp checks).
namespace tuned {
inline constexpr const char* kPaper = "paper";              ///< the paper states the value
inline constexpr const char* kLibrary = "library default";  ///< the wrapped library's own default
inline constexpr const char* kDesign = "design";   ///< chosen by reasoning (units, sensor limits), not by measuring
inline constexpr const char* kTuneSplit = "tune";  ///< measured on the tune split (experiments/tuning/)
}  // namespace tuned

/// What a method is: its key in configs and results, one line on what it is, and what it implements (paper,
/// section). A method's parameter table carries it, so that one declaration says all of it.
struct MethodAbout {
  std::string key, summary, paper;
};

/// Closed or half-open numeric bounds of a parameter.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  ///< lo itself is excluded (> lo rather than >= lo)

  static Range any() { return {}; }
  static Range at_least(double v) { return {v, std::numeric_limits<double>::infinity(), false}; }
  static Range above(double v) { return {v, std::numeric_limits<double>::infinity(), true}; }
  static Range in(double a, double b) { return {a, b, false}; }
  bool bounded() const { return std::isfinite(lo) || std::isfinite(hi); }
  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && v <= hi; }
  std::string describe() const;  ///< "> 0", ">= 1", "in [0, 1]"; "" when unbounded
};

struct ParamSpec {
  enum class Type { Int, Double, Bool, String, List };  ///< List: comma-separated numbers
  std::string name;
  Type type = Type::Double;
  std::string default_value;
  std::string help;                  ///< what it is and where its value comes from (paper, section)
  std::vector<std::string> choices;  ///< allowed values of a String parameter; empty = any
  Range range;                       ///< numeric bounds (Int, Double, and each List element)
  std::string tuned_on;              ///< provenance of the default: see namespace tuned
};

const char* type_name(ParamSpec::Type t);
/// The type a name written by type_name() denotes (the plug-in ABI and the subprocess protocol send it as
/// text); nullopt for an unknown name.
std::optional<ParamSpec::Type> type_from_name(const std::string& name);

/// A parameter's values by name as a config or a command line gives them, before parsing.
using RawParams = std::map<std::string, std::string>;

/// A default as ParamSpec text, for display ("0.05", "12"): six significant digits, or as many more as the
/// value needs to read back as itself.
std::string default_string(double value);
/// "true" / "false", as a Bool ParamSpec default.
std::string default_flag(bool value);
/// "20,10,5": a List parameter's text.
std::string list_string(const std::vector<double>& values);
/// Parses a List parameter; ConfigError naming `what` when an item is not a number or the list is empty.
std::vector<double> parse_list(const std::string& text, const std::string& what);
bool parse_bool(const std::string& text, bool& out);
/// Whether `text` is an integer (`integer`) or a number in full, nothing left over.
bool is_number(const std::string& text, bool integer);

/// For a method known only by its specs (a plug-in, a subprocess): checks every given name against them
/// and every value against its type, choices and range, and fills in the specs' defaults; ConfigError
/// names the method, the parameter and the accepted names or values. In-tree methods parse their values
/// in ParamTable::build instead.
RawParams resolve_params(const std::string& method, const std::vector<ParamSpec>& specs, const RawParams& given);

/// "method 'M': unknown parameter 'N'; accepted: A, B" and "method 'M': parameter 'N' = 'V' WHY": the
/// messages a bad parameter gets, from ParamTable::build and resolve_params alike.
std::string unknown_parameter_message(const std::string& method, const std::string& name,
                                      const std::vector<std::string>& accepted);
std::string invalid_parameter_message(const std::string& method, const std::string& name, const std::string& value,
                                      const std::string& why);

/// `RGBD_FIELD(surf.hessian_threshold)`: the accessor a ParamTable entry binds, a field of the Setting
/// (nested fields included).
#define RGBD_FIELD(member) \
  [](auto& setting_) -> auto& { return setting_.member; }

template <class Setting>
class ParamTable {
 public:
  explicit ParamTable(MethodAbout about) : about_(std::move(about)), method_(about_.key) {}
  explicit ParamTable(std::string method) : ParamTable(MethodAbout{std::move(method), "", ""}) {}

  /// A number, flag or free string (int / size_t / double / float / bool / std::string, or a
  /// std::vector<int|double> as a comma-separated List).
  template <class Field>
  ParamTable& add(std::string name, Field field, std::string help, std::string tuned_on, Range range = {}) {
    using T = std::remove_cv_t<std::remove_reference_t<decltype(field(std::declval<Setting&>()))>>;
    Entry e;
    e.spec.name = std::move(name);
    e.spec.help = std::move(help);
    e.spec.tuned_on = std::move(tuned_on);
    e.spec.range = range;
    const std::string label = method_ + ": " + e.spec.name;
    if constexpr (std::is_same_v<T, bool>) {
      e.spec.type = ParamSpec::Type::Bool;
      e.format = [field](const Setting& s) { return default_flag(field(s)); };
      e.parse = [field](Setting& s, const std::string& v) {
        return parse_bool(v, field(s)) ? std::string() : std::string("is not a valid bool");
      };
    } else if constexpr (std::is_integral_v<T>) {
      e.spec.type = ParamSpec::Type::Int;
      e.format = [field](const Setting& s) { return std::to_string(field(s)); };
      e.parse = [field](Setting& s, const std::string& v) {
        if (!is_number(v, true)) return std::string("is not a valid int");
        const long long x = std::stoll(v);
        if (std::is_unsigned_v<T> && x < 0) return std::string("is out of range (>= 0)");
        field(s) = T(x);
        return std::string();
      };
      e.numbers = [field](const Setting& s) { return std::vector<double>{double(field(s))}; };
    } else if constexpr (std::is_floating_point_v<T>) {
      e.spec.type = ParamSpec::Type::Double;
      e.format = [field](const Setting& s) { return default_string(double(field(s))); };
      e.parse = [field](Setting& s, const std::string& v) {
        if (!is_number(v, false)) return std::string("is not a valid double");
        field(s) = T(std::stod(v));
        return std::string();
      };
      e.numbers = [field](const Setting& s) { return std::vector<double>{double(field(s))}; };
    } else if constexpr (std::is_same_v<T, std::string>) {
      e.spec.type = ParamSpec::Type::String;
      e.format = [field](const Setting& s) { return field(s); };
      e.parse = [field](Setting& s, const std::string& v) {
        field(s) = v;
        return std::string();
      };
    } else {
      static_assert(
          std::is_same_v<T, std::vector<typename T::value_type>> && std::is_arithmetic_v<typename T::value_type>,
          "a ParamTable field is a number, bool, std::string, enum (choice) or vector of numbers");
      using V = typename T::value_type;
      e.spec.type = ParamSpec::Type::List;
      e.format = [field](const Setting& s) {
        const auto& v = field(s);
        return list_string(std::vector<double>(v.begin(), v.end()));
      };
      e.parse = [field, label](Setting& s, const std::string& v) {
        T out;
        try {
          for (double x : parse_list(v, label)) out.push_back(V(x));
        } catch (const ConfigError&) {
          return std::string("is not a comma-separated list of numbers");
        }
        field(s) = out;
        return std::string();
      };
      e.numbers = [field](const Setting& s) {
        const auto& v = field(s);
        return std::vector<double>(v.begin(), v.end());
      };
    }
    entries_.push_back(std::move(e));
    return *this;
  }

  /// The type of the Setting field an accessor binds.
  template <class Field>
  using field_type =
      std::remove_cv_t<std::remove_reference_t<decltype(std::declval<Field>()(std::declval<Setting&>()))>>;

  /// An option: one of `options`' names in configs, the enum value in the Setting.
  template <class Field>
  ParamTable& choice(std::string name, Field field, std::vector<std::pair<std::string, field_type<Field>>> options,
                     std::string help, std::string tuned_on) {
    static_assert(std::is_enum_v<field_type<Field>>, "choice() binds an enum field");
    Entry e;
    e.spec.name = std::move(name);
    e.spec.type = ParamSpec::Type::String;
    e.spec.help = std::move(help);
    e.spec.tuned_on = std::move(tuned_on);
    for (const auto& o : options) e.spec.choices.push_back(o.first);
    e.format = [field, options](const Setting& s) {
      for (const auto& o : options)
        if (o.second == field(s)) return o.first;
      return std::string("?");
    };
    e.parse = [field, options](Setting& s, const std::string& v) {
      std::string names;
      for (const auto& o : options) {
        if (o.first == v) {
          field(s) = o.second;
          return std::string();
        }
        names += (names.empty() ? "" : ", ") + o.first;
      }
      return "is not a valid string (one of: " + names + ")";
    };
    entries_.push_back(std::move(e));
    return *this;
  }

  /// A rule between fields (e.g. coarse-to-fine lists of equal length): returns why a Setting breaks it,
  /// "" when it holds.
  ParamTable& rule(std::function<std::string(const Setting&)> check) {
    rules_.push_back(std::move(check));
    return *this;
  }

  const std::string& method() const { return method_; }
  const MethodAbout& about() const { return about_; }

  /// The specs with their defaults taken from `Setting{}`.
  std::vector<ParamSpec> specs() const {
    const Setting d{};
    std::vector<ParamSpec> out;
    for (const auto& e : entries_) {
      ParamSpec s = e.spec;
      s.default_value = e.format(d);
      out.push_back(std::move(s));
    }
    return out;
  }

  /// The Setting a config's values give: each given name must be declared, each value is parsed once into
  /// its field's type (a choice into its enum), every other field keeps Setting{}'s default (never through
  /// text), and every bound and rule is checked once. ConfigError names the method, the parameter, the value
  /// as given and what is accepted.
  Setting build(const RawParams& given) const { return checked(parse(given), &given); }

  /// The first half of build(): names and types only, for a method whose constructor checks its Setting's
  /// bounds and rules itself (validated()), so that they are checked once.
  Setting parse(const RawParams& given) const {
    Setting s{};
    for (const auto& [name, value] : given) {
      const Entry* e = find(name);
      if (!e) throw ConfigError(unknown_parameter_message(method_, name, names()));
      if (const std::string why = e->parse(s, value); !why.empty())
        throw ConfigError(invalid_parameter_message(method_, name, value, why));
    }
    return s;
  }

  /// `s` unchanged if every bound field is in range and every rule holds; else ConfigError naming the
  /// method, the parameter, its value and its range. Guards a Setting built in code.
  Setting validated(Setting s) const { return checked(std::move(s), nullptr); }

  /// Current values of a Setting by name, as configs spell them (meta and messages).
  std::map<std::string, std::string> values(const Setting& s) const {
    std::map<std::string, std::string> out;
    for (const auto& e : entries_) out[e.spec.name] = e.format(s);
    return out;
  }

 private:
  struct Entry {
    ParamSpec spec;
    std::function<std::string(const Setting&)> format;
    /// Parses a config's text into the field: "" or why the text is not a value of the field's type.
    std::function<std::string(Setting&, const std::string&)> parse;
    std::function<std::vector<double>(const Setting&)> numbers;  ///< for range checks; empty for non-numbers
  };

  const Entry* find(const std::string& name) const {
    for (const auto& e : entries_)
      if (e.spec.name == name) return &e;
    return nullptr;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : entries_) out.push_back(e.spec.name);
    return out;
  }
  /// The bounds and rules, each checked once; a value a config gave is quoted as given.
  Setting checked(Setting s, const RawParams* given) const {
    for (const auto& e : entries_) {
      if (!e.numbers || !e.spec.range.bounded()) continue;
      for (double v : e.numbers(s)) {
        if (e.spec.range.contains(v)) continue;
        const auto it = given ? given->find(e.spec.name) : RawParams::const_iterator();
        if (given && it != given->end())
          throw ConfigError(invalid_parameter_message(
              method_, e.spec.name, it->second,
              std::string(e.spec.type == ParamSpec::Type::List ? "has an item out of range (" : "is out of range (") +
                  e.spec.range.describe() + ")"));
        throw ConfigError("method '" + method_ + "': parameter '" + e.spec.name + "' = " + e.format(s) +
                          " is out of range (" + e.spec.range.describe() + ")");
      }
    }
    for (const auto& r : rules_)
      if (const std::string why = r(s); !why.empty()) throw ConfigError("method '" + method_ + "': " + why);
    return s;
  }
  MethodAbout about_;
  std::string method_;
  std::vector<Entry> entries_;
  std::vector<std::function<std::string(const Setting&)>> rules_;
};

/// What method type M is: its parameter table's MethodAbout, or its static kKey, kSummary and kPaper (the
/// spelling a method from outside the tree may still use).
template <class M, class = void>
struct HasKeyConstant : std::false_type {};
template <class M>
struct HasKeyConstant<M, std::void_t<decltype(M::kKey)>> : std::true_type {};
template <class M>
MethodAbout method_about() {
  if constexpr (HasKeyConstant<M>::value)
    return {M::kKey, M::kSummary, M::kPaper};
  else
    return M::parameters().about();
}

}  // namespace rgbd
