// rgbd-bench serve METHOD: serves a built-in or plug-in method over the subprocess protocol on
// stdin / stdout (harness/registry/exec_server.hpp, docs/external-methods.md). What `--isolate` runs.
#include <memory>

#include "apps/cli/command.hpp"
#include "harness/registry/exec_server.hpp"

namespace rgbd::cli {

Command add_serve(CLI::App& app, Context& ctx) {
  auto key = std::make_shared<std::string>();
  auto* c = app.add_subcommand("serve",
                               "serve one method over the subprocess protocol on stdin/stdout "
                               "(docs/external-methods.md): `exec:\"rgbd-bench serve KEY\"` runs it isolated");
  c->add_option("method", *key, "registry key: a built-in, or plugin:PATH.so")->required();
  return {c, [&ctx, key] { return serve_method(ctx.registry, *key); }};
}

}  // namespace rgbd::cli
