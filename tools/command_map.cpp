// agm map WORLD.yaml -o OUT_DIR: simulate a world, map every scan.
#include "commands.hpp"
#include "mapping_session.hpp"

#include "agm/mapping/runs.hpp"
#include "agm/sim/world_file.hpp"

#include <iostream>
#include <memory>

namespace agm::cli {

CommandRunner addMapCommand(CLI::App& app) {
  struct State {
    std::string world;
    MappingOptions options;
    std::string odometry;  // "paper", "default", "none"; empty: the world's own.
    std::uint64_t seed = 0;
    bool seed_given = false;
  };
  auto state = std::make_shared<State>();
  CLI::App* command = app.add_subcommand(
      "map", "Simulate WORLD.yaml (a Turtlebot2 with an RPLIDAR A2 on its tour) and map every scan.\n"
             "Writes OUT/map.agm, map.png, map_cells.png, summary.json and poses.csv (a pose a scan);\n"
             "with --compare or --tree uniform also side_by_side.png, with --compare table1.txt.\n"
             "No-return beams clear free space to the lidar's range_max (the simulated lidar has no\n"
             "false no-returns).");
  command->add_option("world", state->world, "World file (worlds/*.yaml)")->required()->check(CLI::ExistingFile);
  state->options.addTo(*command);
  command->add_option("--odometry", state->odometry,
                      "Odometry noise, overriding the world's: paper (the paper's full Q), default (Q at "
                      "a hundredth) or none")
      ->check(CLI::IsMember(odometryPresetNames()));
  addSeedOption(*command, state->seed, state->seed_given);
  return [state](const Streams& streams) {
    state->options.validate();
    sim::World world = sim::loadWorld(state->world);
    if (!state->odometry.empty()) world.odometry = *sim::OdometryNoise::preset(state->odometry);
    if (state->seed_given) world.seed = state->seed;
    // The scans are simulated as they are mapped: memory does not grow with the tour.
    runMapping(mapping::simulatedRun(world, state->world), state->options, streams);
  };
}

}  // namespace agm::cli
