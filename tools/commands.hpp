#pragma once
// The agm subcommands. Each add*Command() registers its flags on 'app' and returns the
// function to run when the subcommand was given; failures throw agm::Error (one line).

#include "agm/core/error.hpp"
#include "agm/io/atomic_file.hpp"
#include "agm/mapping/build_maps.hpp"
#include "streams.hpp"

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <system_error>
#include <vector>

namespace agm::cli {

using CommandRunner = std::function<void(const Streams& streams)>;

// A CLI11 check for a finite number that 'accepts' takes; otherwise the message is "expected
// 'expected', got 'TEXT'". 'form' names the value in the help.
template <class Accepts>
CLI::Validator finiteNumberWhere(Accepts accepts, const std::string& expected, const std::string& form) {
  return CLI::Validator(
      [accepts, expected](std::string& text) -> std::string {
        double value = 0.0;
        if (parseFiniteNumber(text, value) && accepts(value)) return {};
        return "expected " + expected + ", got '" + text + "'";
      },
      form);
}

// A CLI11 check for a finite number above 0 (or, with 'allow_zero', at least 0). Its message
// says what was expected, where CLI::PositiveNumber prints a range up to DBL_MAX in full.
inline CLI::Validator finiteNumber(bool allow_zero) {
  return finiteNumberWhere([allow_zero](double value) { return allow_zero ? value >= 0.0 : value > 0.0; },
                           allow_zero ? "a non-negative number" : "a positive number",
                           allow_zero ? "NON-NEGATIVE" : "POSITIVE");
}

// A CLI11 check for --resolution: a finite number of metres, at least the library's floor
// (mapping::kMinMapResolution, 5 mm; explore's map is held to it too).
inline CLI::Validator cellSize() {
  return finiteNumberWhere([](double value) { return value >= mapping::kMinMapResolution; },
                           "a cell size of at least " + shortestNumber(mapping::kMinMapResolution) + " m", "METRES");
}

// Whether all of 'text' is a whole number from 0 to 2^64 - 1, digits only, put in 'value'
// (CLI11's own conversion to an unsigned type takes "-3" and wraps it, and takes an empty value
// as 0).
inline bool wholeNumber(const std::string& text, std::uint64_t& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  return !text.empty() && error == std::errc() && ptr == end;
}

// A CLI11 check for a seed: wholeNumber().
inline CLI::Validator seedNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        if (wholeNumber(text, value)) return {};
        return "expected a whole number from 0 to " + std::to_string(std::numeric_limits<std::uint64_t>::max()) +
               ", got '" + text + "'";
      },
      "N");
}

// --seed N: the simulator's seed (lidar and odometry noise), overriding the world file's
// `seed:`, so one world gives other draws of its noise without a copy of the file. Sets
// 'seed' when given; 'given' says whether it was.
inline void addSeedOption(CLI::App& command, std::uint64_t& seed, bool& given) {
  command
      .add_option_function<std::uint64_t>(
          "--seed",
          [&seed, &given](const std::uint64_t& value) {
            seed = value;
            given = true;
          },
          "The simulator's seed (its lidar and odometry noise), overriding the world's seed:")
      ->check(seedNumber());
}

// The comma-separated numbers of 'text', each finite; empty if any is not ("1,-2.5" -> 1, -2.5).
inline std::vector<double> finiteNumbers(const std::string& text) {
  std::vector<double> numbers;
  for (std::size_t from = 0;;) {
    const std::size_t comma = text.find(',', from);
    double value = 0.0;
    if (!parseFiniteNumber(text.substr(from, comma - from), value)) return {};
    numbers.push_back(value);
    if (comma == std::string::npos) return numbers;
    from = comma + 1;
  }
}

// Makes the folder that holds the output file 'path' (and its parents) when it is missing.
// Call it just before writing, so a run that fails earlier leaves nothing. Throws agm::Error
// naming the folder when it is a file or cannot be made.
inline void makeParentFolder(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) return;
  const std::string dir = parent.string();
  std::error_code error;
  if (std::filesystem::exists(dir, error) && !std::filesystem::is_directory(dir, error)) {
    throw Error("output folder '" + dir + "' is a file, expected a folder");
  }
  std::filesystem::create_directories(dir, error);
  if (error) throw Error("cannot make output folder '" + dir + "': " + error.message());
}

CommandRunner addMapCommand(CLI::App& app);
CommandRunner addLogCommand(CLI::App& app);
CommandRunner addInfoCommand(CLI::App& app);
CommandRunner addRenderCommand(CLI::App& app);
CommandRunner addExportCommand(CLI::App& app);
CommandRunner addImportCommand(CLI::App& app);
CommandRunner addExploreCommand(CLI::App& app);
CommandRunner addPlanCommand(CLI::App& app);

}  // namespace agm::cli
