// rgbd-bench room-width: paper 002 Table 1, wall-to-wall widths of the synthetic rooms' fused maps.
#include <filesystem>
#include <iostream>
#include <memory>

#include "apps/analysis/room_width.hpp"
#include "apps/cli/command.hpp"

namespace rgbd::cli {

Command add_room_width(CLI::App& app, Context& ctx) {
  struct Options {
    std::string dir;
    int places = 10;
  };
  auto o = std::make_shared<Options>();
  auto* c =
      app.add_subcommand("room-width", "paper 002 Table 1: wall-to-wall widths of the synthetic rooms' fused maps");
  c->add_option("results", o->dir, "results folder with maps/ (experiments/paper002_table1.yaml)")->required();
  c->add_option("--places", o->places, "measurements per wall pair")->capture_default_str();
  return {c, [o, &ctx] {
            RoomWidthSetting ws;
            ws.places = o->places;
            const RoomWidthCounts n = room_width_report(o->dir, ctx.data_root(), ws);
            std::cout << "room widths of " << n.measured << " map(s)"
                      << (n.failed ? ", " + std::to_string(n.failed) + " not measured" : std::string()) << ": "
                      << (std::filesystem::path(o->dir) / "room_width.md").string() << "\n";
            // Exit 2 when any map was not measured (each is named in the table), as mesh and localise do.
            return int(n.failed || !n.measured ? kSomeFailed : kOk);
          }};
}

}  // namespace rgbd::cli
