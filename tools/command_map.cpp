// agm map WORLD.yaml -o OUT_DIR: simulate a world, map every scan.
#include "commands.hpp"
#include "mapping_session.hpp"

#include "agm/sim/simulator.hpp"
#include "agm/sim/world_file.hpp"

#include <iostream>
#include <memory>

namespace agm::cli {

CommandRunner addMapCommand(CLI::App& app) {
  struct State {
    std::string world;
    MappingOptions options;
  };
  auto state = std::make_shared<State>();
  CLI::App* command = app.add_subcommand(
      "map", "Simulate WORLD.yaml (a Turtlebot2 with an RPLIDAR A2 on its tour) and map every scan.\n"
             "Writes OUT/map.agm, map.png, map_cells.png and summary.json. No-return beams clear free\n"
             "space to the lidar's range_max (the simulated lidar has no false no-returns).");
  command->add_option("world", state->world, "World file (worlds/*.yaml)")->required()->check(CLI::ExistingFile);
  state->options.addTo(*command);
  return [state] {
    state->options.validate();
    const sim::World world = sim::loadWorld(state->world);
    MappingInput input;
    input.source = state->world;
    input.origin = world.map.origin;
    input.size = world.map.size;
    input.robot_size = world.robot.diameter;
    input.insert.no_return_free_length = world.lidar.range_max;
    sim::Simulator simulator(world);
    const sim::RunSummary summary = simulator.run([&](const ScanRecord& record) { input.records.push_back(record); });
    input.seconds = summary.duration;
    for (const sim::WaypointEvent& event : summary.events) {
      if (event.kind == sim::WaypointEvent::Kind::Blocked) {
        std::cerr << "agm: warning: " << state->world << ": waypoint " << event.index
                  << " was not reached (blocked)\n";
      }
    }
    runMapping(input, state->options, std::cout);
  };
}

}  // namespace agm::cli
