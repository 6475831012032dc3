#include "agm/mapping/runs.hpp"

#include "agm/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace agm::mapping {

MappingRun simulatedRun(const sim::World& world, const std::string& source) {
  MappingRun run;
  run.source = source;
  run.origin = world.map.origin;
  run.size = world.map.size;
  run.robot_size = world.robot.diameter;
  run.insert.no_return_free_length = world.lidar.range_max;
  run.truth_known = true;
  // A guess for progress bars: the tour's length at full speed, scanned at the lidar's rate.
  double length = 0.0;
  Eigen::Vector2d at = world.map.origin + 0.5 * world.map.size;
  if (!world.trajectory.waypoints.empty()) at = world.trajectory.waypoints.front();
  for (const Eigen::Vector2d& next : world.trajectory.waypoints) {
    length += (next - at).norm();
    at = next;
  }
  const double scans = length / std::max(world.robot.max_speed, 1e-9) * world.lidar.rate;
  run.expected_records = std::isfinite(scans) ? static_cast<std::size_t>(std::min(scans, 1e12)) + 1 : 0;
  run.produce = [world, source](const RecordSink& sink) {
    sim::Simulator simulator(world);
    const sim::RunSummary summary = simulator.run(sink);
    RunEnd end;
    end.seconds = summary.duration;
    for (const sim::WaypointEvent& event : summary.events) {
      if (event.kind == sim::WaypointEvent::Kind::Blocked) {
        end.warnings.push_back(source + ": waypoint " + std::to_string(event.index) + " was not reached (blocked)");
      }
    }
    return end;
  };
  return run;
}

MappingRun logRun(io::CarmenLog log, const std::string& source, BoxOf box, double margin) {
  MappingRun run;
  run.source = source;
  run.insert.no_return_free_length = -1.0;
  run.seconds = log.duration.value_or(std::numeric_limits<double>::quiet_NaN());
  setExtent(run, recordsBox(log.records, box), margin);
  run.records = std::move(log.records);
  return run;
}

std::size_t pairReference(MappingRun& run, const io::CarmenLog& reference, const std::string& source) {
  // Record indices by their readings, last first, so that pop_back() yields the first unpaired.
  std::map<std::vector<float>, std::vector<std::size_t>> by_ranges;
  for (std::size_t i = run.records.size(); i-- > 0;) by_ranges[run.records[i].scan.ranges].push_back(i);
  std::size_t paired = 0;
  for (const ScanRecord& record : reference.records) {
    auto found = by_ranges.find(record.scan.ranges);
    if (found == by_ranges.end() || found->second.empty()) continue;
    run.reference.emplace_back(found->second.back(), record.true_pose);
    found->second.pop_back();
    ++paired;
  }
  run.reference_source = source;
  return paired;
}

}  // namespace agm::mapping
