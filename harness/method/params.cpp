#include "harness/method/params.hpp"

#include <algorithm>
#include <sstream>

#include "harness/core/error.hpp"

namespace rgbd {
namespace {

bool parse_bool(const std::string& s, bool& out) {
  if (s == "true" || s == "1" || s == "yes" || s == "on") return out = true, true;
  if (s == "false" || s == "0" || s == "no" || s == "off") return out = false, true;
  return false;
}

bool valid_for(const ParamSpec& spec, const std::string& v) {
  size_t used = 0;
  try {
    switch (spec.type) {
      case ParamSpec::Type::Int: std::stoll(v, &used); return used == v.size();
      case ParamSpec::Type::Double: std::stod(v, &used); return used == v.size();
      case ParamSpec::Type::Bool: { bool b; return parse_bool(v, b); }
      case ParamSpec::Type::String:
        return spec.choices.empty() || std::find(spec.choices.begin(), spec.choices.end(), v) != spec.choices.end();
    }
  } catch (const std::exception&) {
  }
  return false;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

std::string default_flag(bool value) { return value ? "true" : "false"; }

std::string default_string(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

const char* type_name(ParamSpec::Type t) {
  switch (t) {
    case ParamSpec::Type::Int: return "int";
    case ParamSpec::Type::Double: return "double";
    case ParamSpec::Type::Bool: return "bool";
    case ParamSpec::Type::String: return "string";
  }
  return "?";
}

Params resolve_params(const std::string& method, const std::vector<ParamSpec>& specs,
                      const std::map<std::string, std::string>& given) {
  std::vector<std::string> names;
  for (const auto& s : specs) names.push_back(s.name);
  for (const auto& [name, value] : given) {
    auto it = std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == name; });
    if (it == specs.end())
      throw ConfigError("method '" + method + "': unknown parameter '" + name + "'; accepted: " + join(names));
    if (!valid_for(*it, value))
      throw ConfigError("method '" + method + "': parameter '" + name + "' = '" + value + "' is not a valid " +
                        type_name(it->type) +
                        (it->choices.empty() ? std::string() : " (one of: " + join(it->choices) + ")"));
  }
  std::map<std::string, std::string> values;
  for (const auto& s : specs) {
    auto g = given.find(s.name);
    values[s.name] = g != given.end() ? g->second : s.default_value;
  }
  return Params(std::move(values));
}

const std::string& Params::raw(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw ConfigError("parameter '" + name + "' was not declared by its method");
  return it->second;
}
int Params::get_int(const std::string& name) const { return std::stoi(raw(name)); }
double Params::get_double(const std::string& name) const { return std::stod(raw(name)); }
bool Params::get_bool(const std::string& name) const {
  bool b = false;
  parse_bool(raw(name), b);
  return b;
}
const std::string& Params::get_string(const std::string& name) const { return raw(name); }

}  // namespace rgbd
