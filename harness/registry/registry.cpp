#include "harness/registry/registry.hpp"

#include "harness/core/error.hpp"
#include "harness/registry/exec_method.hpp"
#include "harness/registry/plugin_method.hpp"

namespace rgbd {

void Registry::add(MethodInfo info) {
  if (methods_.count(info.key)) throw ConfigError("method '" + info.key + "' is registered twice");
  const std::string key = info.key;
  methods_.emplace(key, std::move(info));
}

const MethodInfo& Registry::find(const std::string& key) const {
  auto it = methods_.find(key);
  const bool is_plugin = key.rfind(kPluginPrefix, 0) == 0, is_exec = key.rfind(kExecPrefix, 0) == 0;
  if (it == methods_.end() && (is_plugin || is_exec)) {
    std::lock_guard<std::mutex> lock(external_->mutex);
    auto ext = external_->methods.find(key);
    if (ext == external_->methods.end()) {
      const std::string rest = key.substr(key.find(':') + 1);
      ext = external_->methods.emplace(key, is_plugin ? load_plugin_method(rest) : exec_method_info(rest)).first;
    }
    return ext->second;
  }
  if (it == methods_.end()) {
    std::string known;
    for (const auto& k : keys()) known += (known.empty() ? "" : ", ") + k;
    throw ConfigError("unknown method '" + key + "'; registered: " + known +
                      " (or plugin:PATH.so, exec:COMMAND for a method outside the tree)");
  }
  return it->second;
}

std::unique_ptr<RegistrationMethod> Registry::create(const std::string& key, const RawParams& params) const {
  return find(key).make(params);
}

std::vector<std::string> Registry::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : methods_) out.push_back(kv.first);
  return out;
}

}  // namespace rgbd
