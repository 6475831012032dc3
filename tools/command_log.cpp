// agm log LOG -o OUT_DIR: map a real CARMEN laser log.
#include "commands.hpp"
#include "agm/core/angle.hpp"
#include "mapping_session.hpp"

#include "agm/io/carmen_log.hpp"
#include "agm/mapping/runs.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>

namespace agm::cli {

CommandRunner addLogCommand(CLI::App& app) {
  struct State {
    std::string log;
    MappingOptions options;
    std::optional<double> fov_degrees, angle_min_degrees, max_range;
    double margin = 10.0;
    std::string reference;
    std::string odometry;  // "paper", "default", "none"; empty: the log's own odometry poses.
    std::uint64_t odometry_seed = 1;
  };
  auto state = std::make_shared<State>();
  CLI::App* command = app.add_subcommand(
      "log",
      "Map a CARMEN log (FLASER and ROBOTLASER1 lines with their poses), e.g. the Intel Research Lab.\n"
      "FLASER beams: the first at -90 degrees, 180 degrees of view spread over the beams (pi/n for\n"
      "n = 180 or 360, pi/(n-1) for 181 or 361); --fov and --angle-min override it. Readings at the\n"
      "sensor's ceiling (detected per log: 81.83 / 81.91 m, 50 m, about 51.1 m) are no-returns and\n"
      "are skipped by default: clearing free space along them erases walls other scans see.\n"
      "Writes OUT/map.agm, map.png, map_cells.png, summary.json and poses.csv (a pose a scan);\n"
      "with --compare or --tree uniform also side_by_side.png, with --compare table1.txt.");
  command->add_option("log", state->log, "CARMEN log file")->required()->check(CLI::ExistingFile);
  state->options.addTo(*command);
  // Checked here, in the degrees the user gave, before they become radians.
  command->add_option("--fov", state->fov_degrees, "FLASER field of view, degrees (default 180)")
      ->check(finiteNumberWhere([](double value) { return value > 0.0 && value <= 360.0; },
                                "a field of view in (0, 360] degrees", "DEGREES"));
  command->add_option("--angle-min", state->angle_min_degrees, "FLASER first beam's bearing, degrees (default -90)")
      ->check(finiteNumberWhere([](double value) { return std::abs(value) <= 360.0; },
                                "a bearing in [-360, 360] degrees", "DEGREES"));
  command->add_option("--max-range", state->max_range, "No-return ceiling, metres (default: detected per log)")
      ->check(finiteNumber(false));
  command->add_option("--margin", state->margin, "Map margin around the poses, metres")
      ->check(finiteNumber(true))
      ->capture_default_str();
  command->add_option("--reference", state->reference,
                      "A corrected log of the same run: its scans are paired with this log's by identical "
                      "range vectors, and the mapping poses scored against its poses after one rigid alignment")
      ->check(CLI::ExistingFile);
  command->add_option("--odometry", state->odometry,
                      "For a corrected log: take its poses as the truth and map with the odometry a robot "
                      "would have measured along them, with paper (the paper's full Q), default (Q at a "
                      "hundredth) or none (no noise) drift; the mapping poses are then scored against the "
                      "log's (default: the log's own odometry poses, unscored)")
      ->check(CLI::IsMember(odometryPresetNames()));
  command->add_option("--odometry-seed", state->odometry_seed, "With --odometry: the noise's seed")
      ->check(seedNumber())
      ->capture_default_str();
  return [state](const Streams& streams) {
    state->options.validate();
    io::CarmenOptions options;
    if (state->fov_degrees) options.fov = radians(*state->fov_degrees);
    if (state->angle_min_degrees) options.angle_min = radians(*state->angle_min_degrees);
    options.max_range = state->max_range;
    // Streamed from the file (read again for each map), so memory does not grow with the log.
    const auto file = std::make_shared<const io::CarmenLogFile>(state->log, options);
    const io::CarmenLog& log = file->summary();
    for (const std::string& warning : log.warnings) streams.err << "agm: warning: " << warning << "\n";
    const std::size_t readings = log.readings;
    const float shortest = log.shortest_reading, longest = std::max(0.0f, log.longest_reading);
    // A log that would map nothing is an error, not an empty map and exit 0.
    if (readings > 0 && log.no_return_readings == readings) {
      throw Error(state->log + ": all " + std::to_string(readings) +
                  " readings are no-returns (at or above the ceiling " +
                  shortestNumber(static_cast<float>(log.range_max)) +
                  " m), so the map would be empty; expected a log with returns" +
                  (state->max_range ? " or a higher --max-range" : ""));
    }
    if (readings > 0 && shortest == longest) {
      streams.err << "agm: warning: " << state->log << ": all " << readings << " readings are "
                << shortestNumber(longest) << " m; no no-return ceiling can be told apart from them, "
                << "so they are mapped as returns (--max-range " << shortestNumber(longest)
                << " would make them no-returns)\n";
    }
    const std::string ceiling =
        "agm: " + state->log + ": " + std::to_string(log.record_count) + " scans, no-return ceiling " +
        (state->max_range || log.detected_max_range ? shortestNumber(static_cast<float>(log.range_max)) + " m"
                                                    : std::string("none")) +
        (state->max_range            ? " (set)"
         : log.detected_max_range ? " (detected)"
                                  : " (none detected: every reading is a return)");
    // The map covers the poses plus what the laser sees around them.
    mapping::MappingRun run = mapping::logRun(file, state->log, state->margin);
    if (!state->odometry.empty()) {
      run = mapping::withSimulatedOdometry(std::move(run), *sim::OdometryNoise::preset(state->odometry),
                                           sim::RobotConfig().wheel_base, state->odometry_seed);
    }
    if (!state->reference.empty()) {
      const io::CarmenLogFile reference(state->reference, options);
      const std::size_t paired = mapping::pairReference(run, reference, state->reference);
      streams.out << "agm: " << state->reference << ": " << paired << " of " << reference.summary().record_count
                  << " scans paired with the log's by identical ranges\n";
    }
    streams.out << ceiling << "\n";
    runMapping(run, state->options, streams);
  };
}

}  // namespace agm::cli
