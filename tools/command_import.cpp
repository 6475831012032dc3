// agm import MAP.yaml -o MAP.agm: a ROS map_server map into the adaptive tree.
#include "commands.hpp"

#include "agm/io/agm_file.hpp"
#include "agm/io/format.hpp"
#include "agm/io/ros_export.hpp"
#include "agm/io/ros_map.hpp"
#include "progress_bar.hpp"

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
  return [state](const Streams& streams) {
    io::checkWritableOutput(state->out, {state->yaml});
    const io::RosMap ros = io::readRosMap(state->yaml);
    io::checkWritableOutput(state->out, {ros.image_path});  // Known once the YAML is read.
    ProgressBar bar("importing", static_cast<std::size_t>(ros.height()));
    const auto progress = [&bar](std::size_t rows, std::size_t) { bar.update(rows); };
    auto run = [&](auto tree) {
      bar.finish();
      tree.compact();
      const io::SaveMode mode = state->ml ? io::SaveMode::MaxLikelihood : io::SaveMode::Lossless;
      makeParentFolder(state->out);
      io::saveMap(tree, state->out, mode);
      const io::StorageComparison storage = io::compareStorage(tree);
      streams.out << state->yaml << ": " << ros.width() << " x " << ros.height() << " pixels -> " << tree.leafCount()
                << " leaves; uniform float grid " << io::formatBytes(storage.uniform_bytes) << ", tree "
                << io::formatBytes(storage.tree_bytes) << " in memory ("
                << io::formatSizeRatio(static_cast<double>(storage.uniform_bytes),
                                       static_cast<double>(storage.tree_bytes))
                << "), file " << io::formatBytes(io::serializedSize(tree, mode)) << "\n";
    };
    if (state->tree == "4") {
      run(io::fromRosMap<4>(ros, {}, progress));
    } else {
      run(io::fromRosMap<9>(ros, {}, progress));
    }
  };
}

}  // namespace agm::cli
