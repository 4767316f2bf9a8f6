#include "harness/method/params.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace rgbd {

bool is_number(const std::string& v, bool integer) {
  size_t used = 0;
  try {
    if (integer)
      std::stoll(v, &used);
    else
      std::stod(v, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == v.size();
}

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

/// Why `v` is not a valid value of `spec`; "" if it is.
std::string invalid_because(const ParamSpec& spec, const std::string& v) {
  const std::string not_a = std::string("is not a valid ") + type_name(spec.type);
  switch (spec.type) {
    case ParamSpec::Type::Int:
    case ParamSpec::Type::Double:
      if (!is_number(v, spec.type == ParamSpec::Type::Int)) return not_a;
      if (!spec.range.contains(std::stod(v))) return "is out of range (" + spec.range.describe() + ")";
      return "";
    case ParamSpec::Type::Bool: {
      bool b;
      return parse_bool(v, b) ? "" : not_a;
    }
    case ParamSpec::Type::String:
      if (spec.choices.empty() || std::find(spec.choices.begin(), spec.choices.end(), v) != spec.choices.end())
        return "";
      return not_a + " (one of: " + join(spec.choices) + ")";
    case ParamSpec::Type::List:
      try {
        for (double x : parse_list(v, spec.name))
          if (!spec.range.contains(x)) return "has an item out of range (" + spec.range.describe() + ")";
      } catch (const ConfigError&) {
        return "is not a comma-separated list of numbers";
      }
      return "";
  }
  return not_a;
}

}  // namespace

std::string Range::describe() const {
  std::ostringstream s;
  if (std::isfinite(lo) && std::isfinite(hi))
    s << "in [" << lo << ", " << hi << "]";
  else if (std::isfinite(lo))
    s << (lo_open ? "> " : ">= ") << lo;
  else if (std::isfinite(hi))
    s << "<= " << hi;
  return s.str();
}

bool parse_bool(const std::string& s, bool& out) {
  if (s == "true" || s == "1" || s == "yes" || s == "on") return out = true, true;
  if (s == "false" || s == "0" || s == "no" || s == "off") return out = false, true;
  return false;
}

std::string default_flag(bool value) { return value ? "true" : "false"; }

std::string default_string(double value) {
  std::ostringstream s;
  s << value;
  // Six digits where they read back as the value (every default so far), else up to 17, so that what
  // `rgbd-bench methods` prints is the default itself.
  for (int digits = 7; digits <= 17 && std::isfinite(value) && std::stod(s.str()) != value; ++digits) {
    s.str("");
    s << std::setprecision(digits) << value;
  }
  return s.str();
}

std::string list_string(const std::vector<double>& values) {
  std::string s;
  for (double v : values) s += (s.empty() ? "" : ",") + default_string(v);
  return s;
}

std::vector<double> parse_list(const std::string& text, const std::string& what) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!is_number(item, false)) throw ConfigError(what + ": '" + text + "' is not a comma-separated list of numbers");
    v.push_back(std::stod(item));
  }
  if (v.empty()) throw ConfigError(what + ": empty list");
  return v;
}

const char* type_name(ParamSpec::Type t) {
  switch (t) {
    case ParamSpec::Type::Int:
      return "int";
    case ParamSpec::Type::Double:
      return "double";
    case ParamSpec::Type::Bool:
      return "bool";
    case ParamSpec::Type::String:
      return "string";
    case ParamSpec::Type::List:
      return "list";
  }
  return "?";
}

std::optional<ParamSpec::Type> type_from_name(const std::string& name) {
  for (auto t : {ParamSpec::Type::Int, ParamSpec::Type::Double, ParamSpec::Type::Bool, ParamSpec::Type::String,
                 ParamSpec::Type::List})
    if (name == type_name(t)) return t;
  return std::nullopt;
}

std::string unknown_parameter_message(const std::string& method, const std::string& name,
                                      const std::vector<std::string>& accepted) {
  return "method '" + method + "': unknown parameter '" + name + "'; accepted: " + join(accepted);
}

std::string invalid_parameter_message(const std::string& method, const std::string& name, const std::string& value,
                                      const std::string& why) {
  return "method '" + method + "': parameter '" + name + "' = '" + value + "' " + why;
}

RawParams resolve_params(const std::string& method, const std::vector<ParamSpec>& specs, const RawParams& given) {
  std::vector<std::string> names;
  for (const auto& s : specs) names.push_back(s.name);
  for (const auto& [name, value] : given) {
    const std::string& key = name;  // C++17 lambdas cannot capture a structured binding (clang refuses it)
    auto it = std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == key; });
    if (it == specs.end()) throw ConfigError(unknown_parameter_message(method, name, names));
    if (const std::string why = invalid_because(*it, value); !why.empty())
      throw ConfigError(invalid_parameter_message(method, name, value, why));
  }
  RawParams values;
  for (const auto& s : specs) {
    auto g = given.find(s.name);
    values[s.name] = g != given.end() ? g->second : s.default_value;
  }
  return values;
}

}  // namespace rgbd
