// agm export MAP.agm --ros OUT/NAME | --octomap OUT.bt
#include "commands.hpp"

#include "agm/core/error.hpp"
#include "agm/io/agm_file.hpp"
#include "agm/io/octomap_export.hpp"
#include "agm/io/ros_export.hpp"

#include <iostream>
#include <memory>

namespace agm::cli {

CommandRunner addExportCommand(CLI::App& app) {
  struct State {
    std::string map, ros, octomap;
  };
  auto state = std::make_shared<State>();
  CLI::App* command = app.add_subcommand(
      "export", "Write a map for other tools: --ros OUT/NAME writes NAME.pgm + NAME.yaml (map_server, nav2);\n"
                "--octomap OUT.bt writes an OctoMap binary tree (octovis)");
  command->add_option("map", state->map, "Map file (.agm)")->required()->check(CLI::ExistingFile);
  // One output, exactly: a group of its own, since require_option on the command would count
  // the positional 'map' too.
  CLI::Option_group* output = command->add_option_group("output", "Exactly one of");
  output->add_option("--ros", state->ros, "ROS map base path (without extension)");
  output->add_option("--octomap", state->octomap, "OctoMap .bt file");
  output->require_option(1);
  return [state](const Streams& streams) {
    if (state->ros.empty()) {
      io::checkWritableOutput(state->octomap, {state->map});
    } else {
      io::checkWritableOutput(state->ros);
      io::checkWritableOutput(state->ros + ".pgm", {state->map});
      io::checkWritableOutput(state->ros + ".yaml", {state->map});
    }
    const io::AnyAdaptiveGrid any = io::loadMap(state->map);
    std::visit(
        [&](const auto& grid) {
          if (!state->ros.empty()) {
            const io::RosMap ros = io::toRosMap(grid);
            makeParentFolder(state->ros);
            io::writeRosMap(ros, state->ros);
            streams.out << "wrote " << state->ros << ".pgm and " << state->ros << ".yaml\n";
          } else {
            makeParentFolder(state->octomap);
            io::writeOctomap(grid, state->octomap);
            streams.out << "wrote " << state->octomap << "\n";
          }
        },
        any);
  };
}

}  // namespace agm::cli
