// rgbd-bench methods: every registered method, the paper it implements, and its parameter table
// (--json: the same for scripts, so that none reads the text back). --plugin / --exec: a method from
// outside the tree, read from the library or the program itself.
#include <cmath>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "apps/cli/command.hpp"
#include "harness/registry/plugin_method.hpp"

namespace rgbd::cli {

namespace {

nlohmann::json bound(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json methods_json(const Registry& registry, const std::vector<std::string>& keys) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& key : keys) {
    const auto& info = registry.find(key);
    nlohmann::json m{
        {"key", key}, {"summary", info.summary}, {"paper", info.paper}, {"parameters", nlohmann::json::array()}};
    for (const auto& p : info.params)
      m["parameters"].push_back({{"name", p.name},
                                 {"type", type_name(p.type)},
                                 {"default", p.default_value},
                                 {"lo", bound(p.range.lo)},
                                 {"hi", bound(p.range.hi)},
                                 {"lo_open", p.range.lo_open},
                                 {"choices", p.choices},
                                 {"tuned_on", p.tuned_on},
                                 {"doc", p.help}});
    out.push_back(m);
  }
  return out;
}

}  // namespace

Command add_methods(CLI::App& app, Context& ctx) {
  auto json = std::make_shared<bool>(false);
  auto plugins = std::make_shared<std::vector<std::string>>();
  auto execs = std::make_shared<std::vector<std::string>>();
  auto* c = app.add_subcommand("methods", "list registered methods and their parameters (default, bounds, provenance)");
  c->add_flag("--json", *json,
              "as JSON: key, summary, paper and per parameter name, type, default, bounds, choices, "
              "tuned_on, doc");
  c->add_option("--plugin", *plugins, "list only this plug-in library's method (PATH.so; repeatable)");
  c->add_option("--exec", *execs, "list only this subprocess method (a command line; repeatable)");
  return {c, [&ctx, json, plugins, execs] {
            std::vector<std::string> keys;
            for (const auto& p : *plugins) keys.push_back(kPluginPrefix + p);
            for (const auto& e : *execs) keys.push_back(kExecPrefix + e);
            if (keys.empty()) keys = ctx.registry.keys();
            if (*json) {
              std::cout << methods_json(ctx.registry, keys).dump(1) << "\n";
              return int(kOk);
            }
            for (const auto& key : keys) {
              const auto& info = ctx.registry.find(key);
              std::cout << key << "\n  " << info.summary << "\n  implements: " << info.paper << "\n  parameters:\n";
              for (const auto& p : info.params) {
                std::cout << "    " << p.name << " (" << type_name(p.type) << ", default " << p.default_value;
                if (const std::string r = p.range.describe(); !r.empty()) std::cout << ", " << r;
                if (!p.choices.empty()) {
                  std::cout << ", one of";
                  for (const auto& ch : p.choices) std::cout << " " << ch;
                }
                std::cout << "; tuned on: " << p.tuned_on << "): " << p.help << "\n";
              }
            }
            return int(kOk);
          }};
}

}  // namespace rgbd::cli
