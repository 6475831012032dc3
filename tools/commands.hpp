#pragma once
// The agm subcommands. Each add*Command() registers its flags on 'app' and returns the
// function to run when the subcommand was given; failures throw agm::Error (one line).

#include <CLI/CLI.hpp>

#include <functional>

namespace agm::cli {

using CommandRunner = std::function<void()>;

CommandRunner addMapCommand(CLI::App& app);
CommandRunner addLogCommand(CLI::App& app);
CommandRunner addInfoCommand(CLI::App& app);
CommandRunner addRenderCommand(CLI::App& app);
CommandRunner addExportCommand(CLI::App& app);
CommandRunner addImportCommand(CLI::App& app);

}  // namespace agm::cli
