// agm import MAP.yaml -o MAP.agm: a ROS map_server map into the adaptive tree.
#include "commands.hpp"

#include "agm/io/agm_file.hpp"
#include "agm/io/report.hpp"
#include "agm/io/ros_export.hpp"
#include "agm/io/ros_map.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

namespace agm::cli {

CommandRunner addImportCommand(CLI::App& app) {
  struct State {
    std::string yaml, out, tree = "9";
    bool ml = false;
  };
  auto state = std::make_shared<State>();
  CLI::App* command = app.add_subcommand(
      "import", "Read a ROS map_server map (YAML + PGM/PNG) into the adaptive tree and report the storage ratio");
  command->add_option("map", state->yaml, "ROS map YAML")->required()->check(CLI::ExistingFile);
  command->add_option("-o,--out", state->out, "Map file to write (.agm)")->required();
  command->add_option("--tree", state->tree, "9 or 4")->check(CLI::IsMember({"9", "4"}))->capture_default_str();
  command->add_flag("--ml", state->ml, "Save max-likelihood (classes only)");
  return [state] {
    requireOutputFile(state->out, {state->yaml});
    const io::RosMap ros = io::readRosMap(state->yaml);
    requireOutputFile(state->out, {ros.image_path});  // Known once the YAML is read.
    auto run = [&](auto tree) {
      tree.compact();
      const io::SaveMode mode = state->ml ? io::SaveMode::MaxLikelihood : io::SaveMode::Lossless;
      io::saveMap(tree, state->out, mode);
      const io::StorageComparison storage = io::compareStorage(tree);
      char line[256];
      std::snprintf(line, sizeof line,
                    "%s: %d x %d pixels -> %zu leaves; uniform float grid %s, tree %s in memory (%.1fx smaller), "
                    "file %s\n",
                    state->yaml.c_str(), ros.width(), ros.height(), tree.leafCount(),
                    io::formatBytes(storage.uniform_bytes).c_str(), io::formatBytes(storage.tree_bytes).c_str(),
                    storage.ratio(), io::formatBytes(static_cast<std::size_t>(io::serializedSize(tree, mode))).c_str());
      std::cout << line;
    };
    if (state->tree == "4") {
      run(io::fromRosMap<4>(ros));
    } else {
      run(io::fromRosMap<9>(ros));
    }
  };
}

}  // namespace agm::cli
