// agm log LOG -o OUT_DIR: map a real CARMEN laser log.
#include "commands.hpp"
#include "mapping_session.hpp"

#include "agm/io/carmen_log.hpp"

#include <iostream>
#include <limits>
#include <map>
#include <memory>

namespace agm::cli {

CommandRunner addLogCommand(CLI::App& app) {
  struct State {
    std::string log;
    MappingOptions options;
    std::optional<double> fov_degrees, angle_min_degrees, max_range;
    double margin = 10.0;
    std::string reference;
  };
  auto state = std::make_shared<State>();
  CLI::App* command = app.add_subcommand(
      "log",
      "Map a CARMEN log (FLASER and ROBOTLASER1 lines with their poses), e.g. the Intel Research Lab.\n"
      "FLASER beams: the first at -90 degrees, 180 degrees of view spread over the beams (pi/n for\n"
      "n = 180 or 360, pi/(n-1) for 181 or 361); --fov and --angle-min override it. Readings at the\n"
      "sensor's ceiling (detected per log: 81.83 / 81.91 m, 50 m, about 51.1 m) are no-returns and\n"
      "are skipped by default: clearing free space along them erases walls other scans see.");
  command->add_option("log", state->log, "CARMEN log file")->required()->check(CLI::ExistingFile);
  state->options.addTo(*command);
  command->add_option("--fov", state->fov_degrees, "FLASER field of view, degrees (default 180)");
  command->add_option("--angle-min", state->angle_min_degrees, "FLASER first beam's bearing, degrees (default -90)");
  command->add_option("--max-range", state->max_range, "No-return ceiling, metres (default: detected per log)")
      ->check(finiteNumber(false));
  command->add_option("--margin", state->margin, "Map margin around the poses, metres")
      ->check(finiteNumber(true))
      ->capture_default_str();
  command->add_option("--reference", state->reference,
                      "A corrected log of the same run: its scans are paired with this log's by identical "
                      "range vectors, and the mapping poses scored against its poses after one rigid alignment")
      ->check(CLI::ExistingFile);
  return [state] {
    state->options.validate();
    constexpr double kDegree = 3.14159265358979323846 / 180.0;
    io::CarmenOptions options;
    if (state->fov_degrees) options.fov = *state->fov_degrees * kDegree;
    if (state->angle_min_degrees) options.angle_min = *state->angle_min_degrees * kDegree;
    options.max_range = state->max_range;
    const io::CarmenLog log = io::readCarmenLog(state->log, options);
    MappingInput input;
    input.source = state->log;
    input.records = log.records;
    for (const std::string& warning : log.warnings) std::cerr << "agm: warning: " << warning << "\n";
    // Only the sane timestamps count; NaN prints "duration unknown".
    input.seconds = log.duration.value_or(std::numeric_limits<double>::quiet_NaN());
    input.insert.no_return_free_length = -1.0;
    // The map covers the poses plus what the laser sees around them.
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = Eigen::Vector2d::Constant(-1e300);
    for (const ScanRecord& record : log.records) {
      lo = lo.cwiseMin(record.true_pose.position());
      hi = hi.cwiseMax(record.true_pose.position());
    }
    input.origin = lo - Eigen::Vector2d::Constant(state->margin);
    input.size = hi - lo + Eigen::Vector2d::Constant(2 * state->margin);
    if (!state->reference.empty()) {
      const io::CarmenLog reference = io::readCarmenLog(state->reference, options);
      // Each reference scan pairs with the first unpaired record whose readings are equal.
      std::map<std::vector<float>, std::vector<std::size_t>> by_ranges;
      for (std::size_t i = log.records.size(); i-- > 0;) by_ranges[log.records[i].scan.ranges].push_back(i);
      for (const ScanRecord& record : reference.records) {
        auto found = by_ranges.find(record.scan.ranges);
        if (found == by_ranges.end() || found->second.empty()) continue;
        input.reference.emplace_back(found->second.back(), record.true_pose);
        found->second.pop_back();
      }
      input.reference_source = state->reference;
      std::cout << "agm: " << state->reference << ": " << input.reference.size() << " of "
                << reference.records.size() << " scans paired with the log's by identical ranges\n";
    }
    std::cout << "agm: " << state->log << ": " << log.records.size() << " scans, no-return ceiling "
              << log.range_max << " m" << (state->max_range ? " (set)" : " (detected)") << "\n";
    runMapping(input, state->options, std::cout);
  };
}

}  // namespace agm::cli
