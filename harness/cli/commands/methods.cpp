// rgbd-bench methods: every registered method, the paper it implements, and its parameter table.
#include <iostream>

#include "harness/cli/command.hpp"

namespace rgbd::cli {

Command add_methods(CLI::App& app, Context& ctx) {
  auto* c = app.add_subcommand("methods", "list registered methods and their parameters (default, bounds, provenance)");
  return {c, [&ctx] {
            for (const auto& key : ctx.registry.keys()) {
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
