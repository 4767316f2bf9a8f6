#pragma once
// Method registry: key -> factory(params). The built-in list is algorithms/methods.cpp, one line per
// method; tests and users can add their own to any Registry. It depends only on the method interface,
// so it sits in the harness layer and knows no method.
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <vector>

#include "harness/method/method.hpp"
#include "harness/method/params.hpp"

namespace rgbd {

struct MethodInfo {
  std::string key;      ///< stable name used in configs and results
  std::string summary;  ///< one line: what it is
  std::string paper;    ///< what it implements (paper, section)
  std::vector<ParamSpec> params;
  /// The method overrides optimise() (implements_global_step): what `exec:` serving reports. A method from
  /// outside the tree answers for itself (ExternalMethod::has_global_step).
  bool global_step = false;
  /// Builds the method from a config's values by name (unknown names, bad values: ConfigError).
  std::function<std::unique_ptr<RegistrationMethod>(const RawParams&)> make;
};

class Registry {
 public:
  void add(MethodInfo info);

  /// Registers a method type M that provides its parameter table `static const ParamTable<Setting>&
  /// parameters()`, which says what the method is (MethodAbout; or static kKey, kSummary and kPaper), and a
  /// constructor from a config's values
  /// (ConfiguredMethod's), or else from its Setting, which it checks (validated()):
  /// `registry.add<MyMethod>();` is the one line a method needs.
  template <class M>
  void add() {
    const MethodAbout about = method_about<M>();
    MethodInfo info{about.key, about.summary, about.paper, M::parameters().specs(), implements_global_step<M>(), {}};
    if constexpr (std::is_constructible_v<M, const RawParams&>)
      info.make = [](const RawParams& p) { return std::make_unique<M>(p); };
    else
      info.make = [](const RawParams& p) { return std::make_unique<M>(M::parameters().parse(p)); };
    add(std::move(info));
  }

  /// ConfigError naming the key and the registered ones if unknown. A key `plugin:PATH.so` loads that
  /// library, `exec:COMMAND` asks that program to describe itself (harness/registry/plugin_method.hpp);
  /// each is resolved once and kept.
  const MethodInfo& find(const std::string& key) const;
  /// Builds the method from `params` (ConfigError naming a bad one).
  std::unique_ptr<RegistrationMethod> create(const std::string& key, const RawParams& params) const;
  std::vector<std::string> keys() const;

 private:
  std::map<std::string, MethodInfo> methods_;
  struct External {  ///< methods from outside the tree, resolved on first use (shared by copies)
    std::mutex mutex;
    std::map<std::string, MethodInfo> methods;
  };
  std::shared_ptr<External> external_ = std::make_shared<External>();
};

}  // namespace rgbd
