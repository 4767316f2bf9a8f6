#include "harness/method/registry.hpp"

#include "harness/core/error.hpp"

namespace rgbd {

void Registry::add(MethodInfo info) {
  if (methods_.count(info.key)) throw ConfigError("method '" + info.key + "' is registered twice");
  const std::string key = info.key;
  methods_.emplace(key, std::move(info));
}

const MethodInfo& Registry::find(const std::string& key) const {
  auto it = methods_.find(key);
  if (it == methods_.end()) {
    std::string known;
    for (const auto& k : keys()) known += (known.empty() ? "" : ", ") + k;
    throw ConfigError("unknown method '" + key + "'; registered: " + known);
  }
  return it->second;
}

std::unique_ptr<RegistrationMethod> Registry::create(const std::string& key,
                                                     const std::map<std::string, std::string>& params) const {
  const MethodInfo& info = find(key);
  return info.make(resolve_params(key, info.params, params));
}

std::vector<std::string> Registry::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : methods_) out.push_back(kv.first);
  return out;
}

}  // namespace rgbd
