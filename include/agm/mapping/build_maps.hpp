#pragma once
// The mapping pipeline: the maps a request asks for, each built in its own pass over a run's
// scans (so each map's time is its own), with the figures Table 1 reports and the poses' errors
// where a truth or a reference is known. One map is built from each scan as the run produces
// it (the simulator, the log's file) and drops it. With several maps (compare, or a truth-pose map to score other
// poses against) a log is read again for each pass, and a simulation is first simulated into
// memory if its scans fit in MapRequest::held_scan_bytes, or else simulated again for each pass
// (checked to be the same run), so memory does not grow with the run's length.

#include "agm/core/adaptive_grid.hpp"
#include "agm/core/grid_config.hpp"
#include "agm/core/uniform_grid.hpp"
#include "agm/mapping/insert_run.hpp"
#include "agm/mapping/map_kind.hpp"
#include "agm/mapping/mapping_run.hpp"
#include "agm/mapping/report.hpp"
#include "agm/matching/loop_closure.hpp"
#include "agm/matching/scan_matcher.hpp"
#include "agm/matching/trajectory_alignment.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

namespace agm::mapping {

// The inverse sensor model scans are inserted with.
enum class SensorModelKind {
  Beam,   // Log-odds beam model (BeamModel), agm's default.
  Paper,  // The paper's section 3.4 model (PaperModel).
};
[[nodiscard]] constexpr std::string_view sensorModelName(SensorModelKind model) {
  return model == SensorModelKind::Paper ? "paper" : "beam";
}

// MapRequest::resolution's floor: 5 mm, finer than any lidar's range noise. Below it a scan's
// 8 m rays cross thousands of cells each: small_room (8 x 6 m) at 0.1 mm held 4.7 GB past a
// minute of exploring, where it maps in seconds at 5 cm. (The paper's rule, robot_size_rule,
// is not held to it: its cell follows from the robot.)
inline constexpr double kMinMapResolution = 0.005;

// What to build.
struct MapRequest {
  MapKind kind = MapKind::Tree9;  // The map reported, saved and drawn.
  bool compare = false;           // Also build every other kind from the same scans (Table 1).
  SensorModelKind model = SensorModelKind::Beam;
  double resolution = 0.05;       // Finest cell, metres, at least kMinMapResolution; ignored with robot_size_rule.
  bool robot_size_rule = false;   // The paper's rule: cells stop at half the robot's size.
  PoseSource pose = PoseSource::Truth;
  std::optional<double> no_return_free_length;  // Overrides the run's InsertOptions when set.
  LoopClosureOptions loop_closure;  // With PoseSource::Graph.
  // With Matched or Graph: which scans the map matched against takes (pose_tracker.hpp,
  // kDefaultMapUpdate by default; MapUpdateRule() is every scan).
  MapUpdateRule tracking_map_update = kDefaultMapUpdate;
  MatchOptions tracking_match;  // With Matched or Graph: the tracker's matching options.
  // With Matched or Graph: the scans are matched against a tracking map of their own, inserted
  // with the beam model with this miss probability (in (0, 0.5); hit as the default's) whatever
  // model the maps use (kTrackingMissProbability, pose_tracker.hpp, says why). Unset: against
  // the map itself.
  std::optional<double> tracking_miss_probability = kTrackingMissProbability;
  // How many bytes of a produced, not replayable run's scans (a simulation's) may be held for
  // several passes (the records and their vector's capacity); a longer run is produced again
  // for each pass instead. 0: never held.
  std::size_t held_scan_bytes = std::size_t{64} << 20;
};

// Root-mean-square errors of the mapping poses against the true ones.
struct PoseError {
  double position_m = 0.0;
  double heading_deg = 0.0;
};

struct BuiltMaps {
  GridConfig config;
  InsertOptions insert;
  // The kinds built: the requested one, and with compare every one.
  std::optional<UniformGrid> uniform;
  std::optional<AdaptiveGrid<9>> tree9;
  std::optional<AdaptiveGrid<4>> tree4;
  std::vector<MapFigures> rows;  // Table 1's rows, in kMapKinds order; trees compacted.
  std::size_t chosen_row = 0;    // The requested kind's row.
  InsertStats stats;             // The requested map's.
  std::size_t scans = 0;
  std::size_t beams = 0;         // Readings in all scans.
  RunEnd end;                    // Seconds of data and the run's warnings.
  std::optional<PoseError> pose_error;     // When the run's truth is known.
  // The requested map's agreement with a flat grid built from the true poses: when the truth
  // is known and the map was built from other poses.
  std::optional<double> truth_agreement;
  // The mapping poses and the odometry against the run's reference, after one rigid alignment.
  std::optional<AlignedError> against_reference, odometry_against_reference;
  // With PoseSource::Graph: the keyframes and loop edges of the pose graph, and the seconds of
  // the pass that made the poses (matching, loop closure), which each map's build time includes.
  struct GraphFigures {
    std::size_t keyframes = 0;
    std::size_t loops = 0;
    double seconds = 0.0;
  };
  std::optional<GraphFigures> graph;

  [[nodiscard]] const MapFigures& chosen() const { return rows.at(chosen_row); }
};

// Called as the scans go in: 'done' records so far (simulated into memory for the passes, then
// inserted, over every pass), of about 'expected' (0: unknown).
using MappingProgress = std::function<void(std::size_t done, std::size_t expected)>;
// The requested map's pose for each record, in order, as it was inserted; with PoseSource
// Matched or Graph also the tracker's match of that scan ('match', else null): with Graph the
// match before loops were closed, the pose after.
using PoseSink =
    std::function<void(std::size_t index, const ScanRecord& record, const Pose2D& pose, const MatchResult* match)>;

// The config of the requested map: the run's extent and robot, the request's cells. Throws
// agm::Error (GridConfig::validate) when that map cannot be made.
[[nodiscard]] GridConfig mapConfig(const MappingRun& run, const MapRequest& request);

// Builds the requested maps from 'run's scans (see the file comment). 'progress' counts the
// records of every pass. Throws agm::Error when the config
// is invalid or the run has no scans (as a log without laser lines has), and what producing the
// scans throws.
[[nodiscard]] BuiltMaps buildMaps(const MappingRun& run, const MapRequest& request,
                                  const MappingProgress& progress = {}, const PoseSink& on_pose = {});

// A tree holding exactly the flat grid's values (a uniform run still saves a .agm file).
[[nodiscard]] AdaptiveGrid<9> treeOf(const UniformGrid& grid);

}  // namespace agm::mapping
