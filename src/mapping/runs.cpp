#include "agm/mapping/runs.hpp"

#include "agm/core/error.hpp"
#include "agm/sim/odometry.hpp"
#include "agm/sim/simulator.hpp"
#include "fingerprint.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace agm::mapping {

MappingRun simulatedRun(const sim::World& world, const std::string& source) {
  if (world.trajectory.waypoints.empty()) {
    throw Error(source + ": the world has no trajectory, and mapping a simulated world follows its tour; expected "
                "a 'trajectory' with waypoints, or let the robot map the world by itself: agm explore " + source +
                " -o DIR (agm.explore in Python)");
  }
  MappingRun run;
  run.source = source;
  run.read_files = world.files();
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

MappingRun logRun(std::shared_ptr<const io::CarmenLogFile> log, const std::string& source, double margin) {
  MappingRun run;
  run.source = source;
  run.insert.no_return_free_length = -1.0;
  const io::CarmenLog& summary = log->summary();
  run.seconds = summary.duration.value_or(std::numeric_limits<double>::quiet_NaN());
  setExtent(run, summary.poses_box, margin);
  run.expected_records = summary.record_count;
  run.replayable = true;
  run.produce = [log](const RecordSink& sink) {
    log->forEachRecord(sink);
    RunEnd end;
    end.seconds = log->summary().duration.value_or(std::numeric_limits<double>::quiet_NaN());
    return end;
  };
  return run;
}

MappingRun withSimulatedOdometry(MappingRun run, const sim::OdometryNoise& noise, double wheel_base,
                                 std::uint64_t seed) {
  const auto good = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!good(noise.sigma_along) || !good(noise.sigma_across) || !good(noise.sigma_theta) || !good(noise.scale)) {
    throw Error(run.source + ": the odometry noise must be finite and >= 0");
  }
  if (!(std::isfinite(wheel_base) && wheel_base > 0.0)) {
    throw Error(run.source + ": the wheel base must be a finite number of metres > 0");
  }
  run.truth_known = true;
  // Dead-reckons the records in order, from the first one's true pose (where the two agree).
  auto perturb = [noise, wheel_base, seed](auto&& for_each, const RecordSink& sink) {
    std::optional<sim::Odometry> odometry;
    return for_each([&](const ScanRecord& record) {
      ScanRecord noisy = record;
      if (!odometry) odometry.emplace(noise, wheel_base, record.true_pose, seed);
      noisy.odometry_pose = odometry->update(record.true_pose);
      sink(noisy);
    });
  };
  if (run.produce) {
    run.produce = [perturb, produce = run.produce](const RecordSink& sink) {
      return perturb([&](const RecordSink& each) { return produce(each); }, sink);
    };
  } else {
    std::vector<ScanRecord> records;
    records.reserve(run.records.size());
    perturb(
        [&](const RecordSink& each) {
          for (const ScanRecord& record : run.records) each(record);
        },
        [&](const ScanRecord& record) { records.push_back(record); });
    run.records = std::move(records);
  }
  return run;
}

namespace {

// Two 64-bit hashes of a scan's readings, of different construction (FNV-1a, SplitMix): a
// 128-bit key that tells scans apart bit for bit (so -0.0 is not 0.0) without keeping their
// readings.
using ReadingsFingerprint = std::pair<std::uint64_t, std::uint64_t>;
ReadingsFingerprint fingerprintOf(const std::vector<float>& ranges) {
  const std::size_t bytes = ranges.size() * sizeof(float);
  return {detail::fnv1a(ranges.data(), bytes), detail::splitMixHash(ranges.data(), bytes)};
}

// pairReference with the reference's records handed out by 'for_each_reference'.
std::size_t pairWith(MappingRun& run, const std::function<void(const RecordSink&)>& for_each_reference,
                     const std::string& source) {
  // The reference's fingerprints with their indices, sorted: a group of equal readings lists
  // its records in the reference's order, and 'next' counts how many of a group (kept at its
  // first entry) are paired already, so the k-th record of 'run' with some readings pairs with
  // the k-th reference record with them, as "first unpaired" in either order does.
  std::vector<std::pair<ReadingsFingerprint, std::size_t>> by_readings;
  std::vector<Pose2D> poses;
  for_each_reference([&](const ScanRecord& record) {
    by_readings.emplace_back(fingerprintOf(record.scan.ranges), poses.size());
    poses.push_back(record.true_pose);
  });
  std::sort(by_readings.begin(), by_readings.end());
  std::vector<std::uint32_t> next(by_readings.size(), 0);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;  // Reference index, record index.
  std::size_t index = 0;
  (void)run.forEachRecord([&](const ScanRecord& record) {
    const ReadingsFingerprint key = fingerprintOf(record.scan.ranges);
    // The group's first entry: no index is below 0.
    const auto group = std::lower_bound(by_readings.begin(), by_readings.end(), std::make_pair(key, std::size_t{0}));
    if (group != by_readings.end() && group->first == key) {
      const auto first = static_cast<std::size_t>(group - by_readings.begin());
      const std::size_t unpaired = first + next[first];
      if (unpaired < by_readings.size() && by_readings[unpaired].first == key) {
        pairs.emplace_back(by_readings[unpaired].second, index);
        ++next[first];
      }
    }
    ++index;
  });
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [reference_index, record_index] : pairs) run.reference.emplace_back(record_index, poses[reference_index]);
  run.reference_source = source;
  return pairs.size();
}

}  // namespace

std::size_t pairReference(MappingRun& run, const io::CarmenLog& reference, const std::string& source) {
  return pairWith(
      run, [&](const RecordSink& sink) { for (const ScanRecord& record : reference.records) sink(record); }, source);
}

std::size_t pairReference(MappingRun& run, const io::CarmenLogFile& reference, const std::string& source) {
  return pairWith(run, [&](const RecordSink& sink) { reference.forEachRecord(sink); }, source);
}

}  // namespace agm::mapping
