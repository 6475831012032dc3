#pragma once
// Feeding a run's scans into one map: the pose each scan is inserted at (the truth, the
// odometry, or the odometry corrected by scan-to-map matching), the insertion, and its time and
// statistics. The one loop the CLI, the benchmarks and the tests map with.

#include "agm/matching/pose_tracker.hpp"
#include "agm/sensor/beam_model.hpp"
#include "agm/sensor/laser_scan.hpp"
#include "agm/sensor/scan_inserter.hpp"

#include <chrono>
#include <optional>
#include <string_view>
#include <vector>

namespace agm::mapping {

// Which of a record's poses a scan is inserted at.
enum class PoseSource {
  Truth,     // ScanRecord::true_pose: ground truth (simulation) or the log's corrected pose.
  Odometry,  // ScanRecord::odometry_pose: dead reckoning.
  Matched,   // The odometry increment from the last tracked pose, then matched to the map.
  Graph,     // Matched, then loops closed over keyframes (loop_closure.hpp): a pass of its own.
};

[[nodiscard]] constexpr std::string_view poseSourceName(PoseSource source) {
  switch (source) {
    case PoseSource::Odometry: return "odometry";
    case PoseSource::Matched: return "matched";
    case PoseSource::Graph: return "graph";
    case PoseSource::Truth: break;
  }
  return "truth";
}
// Whether poses from 'source' come from the pose tracker (scan matching), which then has a
// match for each scan.
[[nodiscard]] constexpr bool isTracked(PoseSource source) {
  return source == PoseSource::Matched || source == PoseSource::Graph;
}
inline constexpr PoseSource kPoseSources[] = {PoseSource::Truth, PoseSource::Odometry, PoseSource::Matched,
                                              PoseSource::Graph};
[[nodiscard]] constexpr std::optional<PoseSource> parsePoseSource(std::string_view name) {
  for (const PoseSource source : kPoseSources) {
    if (poseSourceName(source) == name) return source;
  }
  return std::nullopt;
}

// Inserts a scan into a map matched against: with the tracking map's own beam model when there
// is one (MapRequest::tracking_miss_probability), else with the maps' model.
template <class Map, class Model>
void insertTracking(Map& tracking, const Pose2D& pose, const LaserScan& scan,
                    std::optional<ScanInserter<BeamModel>>& own, ScanInserter<Model>& maps) {
  if (own) {
    (void)own->insertScan(tracking, pose, scan);
  } else {
    (void)maps.insertScan(tracking, pose, scan);
  }
}

// Inserts records into one map, one at a time, timing the insertion (and with Matched, the
// matching) alone. Graph poses need the whole run first (buildMaps makes them and hands them to
// insertAt()); insert() with PoseSource::Graph tracks as Matched does.
template <class Map, class Model = BeamModel>
class RunInserter {
 public:
  // With Matched and a MapUpdateRule other than every scan, or a 'tracking_model', the scans
  // are matched against a tracking map of their own (of Map's type and config) that takes only
  // the rule's scans, inserted with 'tracking_model' when one is given (else with 'model');
  // 'map' still takes every scan, with 'model'.
  RunInserter(Map& map, const Model& model = Model(), InsertOptions insert = InsertOptions(),
              PoseSource pose = PoseSource::Truth, MapUpdateRule map_update = kDefaultMapUpdate,
              MatchOptions match = MatchOptions(), std::optional<BeamModel> tracking_model = std::nullopt)
      : map_(map), inserter_(model, insert), pose_(pose), tracker_(match, map_update) {
    if (tracking_model) tracking_inserter_.emplace(*tracking_model, insert);
  }

  // Inserts 'record' and returns the pose it was inserted at.
  Pose2D insert(const ScanRecord& record) {
    const auto start = std::chrono::steady_clock::now();
    if (!isTracked(pose_)) {
      return insertTimed(record, pose_ == PoseSource::Odometry ? record.odometry_pose : record.true_pose, start);
    }
    // Matched against 'map' itself (every scan goes into it anyway), or against the tracking map.
    if ((tracking_inserter_ || !tracker_.mapUpdateRule().everyScan()) && !tracking_) tracking_.emplace(map_.config());
    Map& against = tracking_ ? *tracking_ : map_;
    const Pose2D pose = tracker_.track(against, record.scan, record.odometry_pose);
    if (tracking_ && tracker_.mapUpdateDue()) insertTracking(*tracking_, pose, record.scan, tracking_inserter_, inserter_);
    return insertTimed(record, pose, start);
  }

  // Inserts 'record' at 'pose' (whatever the PoseSource) and returns it.
  Pose2D insertAt(const ScanRecord& record, const Pose2D& pose) {
    return insertTimed(record, pose, std::chrono::steady_clock::now());
  }

  // The tracker's match of the last scan insert() took (Matched, Graph).
  [[nodiscard]] const MatchResult& lastMatch() const { return tracker_.lastMatch(); }
  [[nodiscard]] const InsertStats& stats() const { return stats_; }
  [[nodiscard]] double seconds() const { return seconds_; }

 private:
  // Inserts at 'pose', adding the time since 'start' (the pose's making included).
  Pose2D insertTimed(const ScanRecord& record, const Pose2D& pose, std::chrono::steady_clock::time_point start) {
    stats_ += inserter_.insertScan(map_, pose, record.scan);
    seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return pose;
  }

  Map& map_;
  ScanInserter<Model> inserter_;
  PoseSource pose_;
  PoseTracker tracker_;
  std::optional<Map> tracking_;
  std::optional<ScanInserter<BeamModel>> tracking_inserter_;
  InsertStats stats_;
  double seconds_ = 0.0;
};

// Inserts every record into 'map' at the 'pose' poses; returns the statistics.
template <class Map, class Model = BeamModel>
InsertStats insertAll(Map& map, const std::vector<ScanRecord>& records, const Model& model = Model(),
                      InsertOptions insert = InsertOptions(), PoseSource pose = PoseSource::Truth) {
  RunInserter<Map, Model> inserter(map, model, insert, pose);
  for (const ScanRecord& record : records) (void)inserter.insert(record);
  return inserter.stats();
}

}  // namespace agm::mapping
