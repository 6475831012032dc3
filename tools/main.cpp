// agm: adaptive occupancy grid maps from simulated worlds and real laser logs.
#include "commands.hpp"

#include <iostream>
#include <vector>

int main(int argc, char** argv) {
  CLI::App app{"agm: adaptive occupancy grid maps on a multiway tree (Zhou et al.)", "agm"};
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, agm::cli::CommandRunner>> commands;
  auto add = [&](agm::cli::CommandRunner (*make)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    agm::cli::CommandRunner run = make(app);
    commands.emplace_back(app.get_subcommands({})[before], std::move(run));
  };
  add(agm::cli::addMapCommand);
  add(agm::cli::addLogCommand);
  add(agm::cli::addInfoCommand);
  add(agm::cli::addRenderCommand);
  add(agm::cli::addExportCommand);
  add(agm::cli::addImportCommand);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "agm: error: " << e.what() << "\n";
    return 2;
  }
  try {
    for (auto& [command, run] : commands) {
      if (command->parsed()) run();
    }
  } catch (const std::exception& e) {
    std::cerr << "agm: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
