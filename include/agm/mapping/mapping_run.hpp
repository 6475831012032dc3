#pragma once
// A recorded or simulated run, as the mapping pipeline takes it: what its map must cover, how
// its no-return readings are treated, and its scans, held in memory (a benchmark's dataset) or
// produced one at a time (a simulation, a log read from its file), so that memory does not grow
// with its length.

#include "agm/core/grid_config.hpp"
#include "agm/sensor/laser_scan.hpp"
#include "agm/sensor/scan_inserter.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace agm::mapping {

using RecordSink = std::function<void(const ScanRecord&)>;

// What producing a run's scans found out, known only once they are all produced.
struct RunEnd {
  double seconds = std::numeric_limits<double>::quiet_NaN();  // Of data; NaN when unknown.
  std::vector<std::string> warnings;  // One line each, naming the source, without "warning:".
};

struct MappingRun {
  std::string source;                // The world or log file (or a dataset's name).
  std::vector<std::string> read_files;  // Every file the source was read from (no output may be one).
  Eigen::Vector2d origin{0.0, 0.0};  // The map's a x b.
  Eigen::Vector2d size{0.0, 0.0};
  double robot_size = 0.42;          // Metres; the paper's cell-size rule stops at half of it.
  InsertOptions insert;              // The source's default no-return handling.
  bool truth_known = false;          // Whether records' true_pose is ground truth (simulation).

  // The scans: 'records' when they are held; otherwise 'produce' hands each to its sink, in
  // order, and says how the run ended. 'expected_records' is a guess for progress (0: none).
  std::vector<ScanRecord> records;
  double seconds = std::numeric_limits<double>::quiet_NaN();  // Of held records; NaN unknown.
  std::function<RunEnd(const RecordSink&)> produce;
  std::size_t expected_records = 0;
  // Whether 'produce' is cheap to call again (a log re-read from its file): a pipeline that
  // needs the scans more than once then produces them again rather than holding them all. A
  // simulation is not (its whole tour is simulated again), so buildMaps holds it while it fits.
  bool replayable = false;

  // Reference poses for some records (a corrected log's, paired by identical ranges): record
  // index and pose in the reference's own frame. Mapping poses are scored against them after
  // one rigid alignment.
  std::vector<std::pair<std::size_t, Pose2D>> reference;
  std::string reference_source;

  // Hands every scan to 'sink' in order (held or produced) and says how the run ended.
  RunEnd forEachRecord(const RecordSink& sink) const {
    if (produce) return produce(sink);
    for (const ScanRecord& record : records) sink(record);
    RunEnd end;
    end.seconds = seconds;
    return end;
  }

  // The config of a map of this run with cells of 'resolution' metres (0: the paper's rule,
  // cells of at most half the robot for a k x k split). With 'snap_origin' the origin is moved
  // down onto a multiple of the cell size, so that maps with lattices counted from 0 (OctoMap's
  // keys) share the cells; the size is kept.
  [[nodiscard]] GridConfig config(double resolution, int k = 3, bool snap_origin = false) const {
    GridConfig config;
    config.origin = origin;
    config.size = size;
    config.robot_size = robot_size;
    config.resolution = resolution > 0.0 ? resolution : config.resolvedResolution(k);
    if (snap_origin && config.resolution > 0.0 && std::isfinite(config.resolution)) {
      config.origin = (origin / config.resolution).array().floor().matrix() * config.resolution;
    }
    return config;
  }
};

// 'run' with its scans held in memory (a produced run is produced once, here), for timing the
// mapping apart from producing the scans. A held run keeps only the seconds of how producing
// ended, not its warnings.
[[nodiscard]] inline MappingRun heldRun(MappingRun run) {
  if (!run.produce) return run;
  run.seconds = run.produce([&](const ScanRecord& record) { run.records.push_back(record); }).seconds;
  run.produce = nullptr;
  return run;
}

// What a log's map must hold: the box of its poses, or of its poses and every return's end.
enum class BoxOf { Poses, PosesAndReturns };
[[nodiscard]] inline Eigen::AlignedBox2d recordsBox(const std::vector<ScanRecord>& records, BoxOf what) {
  Eigen::AlignedBox2d box;
  for (const ScanRecord& record : records) {
    box.extend(record.true_pose.position());
    if (what == BoxOf::Poses) continue;
    record.scan.requireAnglesMatchRanges("recordsBox");
    const Pose2D sensor = record.true_pose.compose(record.scan.mounting);
    for (std::size_t i = 0; i < record.scan.size(); ++i) {
      const double range = record.scan.ranges[i];
      if (!(range >= record.scan.range_min && range < record.scan.range_max)) continue;
      const double bearing = sensor.theta + record.scan.angle(i);
      box.extend(sensor.position() + range * Eigen::Vector2d(std::cos(bearing), std::sin(bearing)));
    }
  }
  return box;
}

// Sets 'run's extent to 'box' grown by 'margin' metres on every side (an empty box: nothing).
inline void setExtent(MappingRun& run, const Eigen::AlignedBox2d& box, double margin) {
  if (box.isEmpty()) return;
  run.origin = box.min() - Eigen::Vector2d::Constant(margin);
  run.size = box.sizes() + Eigen::Vector2d::Constant(2.0 * margin);
}

}  // namespace agm::mapping
