#pragma once
// The agm subcommands. Each add*Command() registers its flags on 'app' and returns the
// function to run when the subcommand was given; failures throw agm::Error (one line).

#include "agm/core/error.hpp"
#include "agm/io/atomic_file.hpp"
#include "streams.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <string>

namespace agm::cli {

using CommandRunner = std::function<void(const Streams& streams)>;

// A CLI11 check for a finite number above 0 (or, with 'allow_zero', at least 0). Its message
// says what was expected, where CLI::PositiveNumber prints a range up to DBL_MAX in full.
inline CLI::Validator finiteNumber(bool allow_zero) {
  return CLI::Validator(
      [allow_zero](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        const bool number = !text.empty() && end == text.c_str() + text.size() && std::isfinite(value);
        if (number && (allow_zero ? value >= 0.0 : value > 0.0)) return {};
        return std::string("expected a ") + (allow_zero ? "non-negative" : "positive") + " number, got '" +
               text + "'";
      },
      allow_zero ? "NON-NEGATIVE" : "POSITIVE");
}

// Throws agm::Error when the output file 'path' names a folder (an existing one, or a path
// ending in '/'), anything else that is not a regular file (a symbolic link, a device, a FIFO:
// agm never writes through them), or the same file as one of 'inputs' (by
// std::filesystem::equivalent, so other spellings and hard links count), before anything is
// computed or written.
inline void requireOutputFile(const std::string& path, std::initializer_list<std::string> inputs = {}) {
  std::error_code error;
  if ((!path.empty() && path.back() == '/') ||
      (!std::filesystem::is_symlink(path, error) && std::filesystem::is_directory(path, error))) {
    throw Error("output '" + path + "' is a folder, expected a file");
  }
  io::checkWritableOutput(path);
  for (const std::string& input : inputs) {
    if (!input.empty() && std::filesystem::equivalent(path, input, error) && !error) {
      throw Error("output '" + path + "' is the input '" + input +
                  "'; expected a different file, so that the input is not overwritten");
    }
  }
}

// Makes the folder 'dir' (and its parents) if it is missing. Throws agm::Error naming it when
// it is a file, or when it cannot be made (no permission, a file further up).
inline void prepareOutputDir(const std::string& dir) {
  std::error_code error;
  if (std::filesystem::exists(dir, error) && !std::filesystem::is_directory(dir, error)) {
    throw Error("output folder '" + dir + "' is a file, expected a folder");
  }
  std::filesystem::create_directories(dir, error);
  if (error) throw Error("cannot make output folder '" + dir + "': " + error.message());
}

// Makes the folder that holds the output file 'path', as `agm map -o DIR` makes DIR (see
// prepareOutputDir). Call it just before writing, so a run that fails earlier leaves nothing.
inline void makeParentFolder(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) prepareOutputDir(parent.string());
}

CommandRunner addMapCommand(CLI::App& app);
CommandRunner addLogCommand(CLI::App& app);
CommandRunner addInfoCommand(CLI::App& app);
CommandRunner addRenderCommand(CLI::App& app);
CommandRunner addExportCommand(CLI::App& app);
CommandRunner addImportCommand(CLI::App& app);
CommandRunner addExploreCommand(CLI::App& app);

}  // namespace agm::cli
