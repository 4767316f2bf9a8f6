#pragma once
// Method parameters: each method declares its parameters (name, type, default, help); an experiment
// config gives values as strings; resolve_params validates them and fills in defaults.
#include <map>
#include <string>
#include <vector>

namespace rgbd {

struct ParamSpec {
  enum class Type { Int, Double, Bool, String };
  std::string name;
  Type type = Type::Double;
  std::string default_value;
  std::string help;                  ///< what it is and where its value comes from (paper, section)
  std::vector<std::string> choices;  ///< allowed values of a String parameter; empty = any
};

const char* type_name(ParamSpec::Type t);

/// A default value as a ParamSpec string ("0.05", "12"): methods build their specs from a default Setting.
std::string default_string(double value);
/// "true" / "false", as a Bool ParamSpec default.
std::string default_flag(bool value);

/// Validated parameter values of one method instance.
class Params {
 public:
  Params() = default;
  explicit Params(std::map<std::string, std::string> values) : values_(std::move(values)) {}

  int get_int(const std::string& name) const;
  double get_double(const std::string& name) const;
  bool get_bool(const std::string& name) const;
  const std::string& get_string(const std::string& name) const;
  const std::map<std::string, std::string>& values() const { return values_; }

 private:
  const std::string& raw(const std::string& name) const;
  std::map<std::string, std::string> values_;
};

/// Checks every given name against the specs and every value against its type / choices; ConfigError
/// names the method, the parameter and the accepted names or values. Missing names take defaults.
Params resolve_params(const std::string& method, const std::vector<ParamSpec>& specs,
                      const std::map<std::string, std::string>& given);

}  // namespace rgbd
