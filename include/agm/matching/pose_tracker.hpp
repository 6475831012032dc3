#pragma once
// Positioning while mapping: each scan's pose is predicted from the previous one by the
// odometry increment, then matched against the map built so far (scan_matcher.hpp). The
// caller inserts the scan at the returned pose, so the map and the poses grow together.
//
// Which scans go into the map matched against is a choice (MapUpdateRule). The default
// (kDefaultMapUpdate) is Hector SLAM's map update thresholds with one more trigger: the map
// takes a scan once the robot has moved 0.4 m or turned 15 degrees since the last one it took,
// or when 1 % of the scan's points fall in cells it does not know. A scan inserted at a
// slightly wrong pose moves the walls the next scan is matched to, so fewer insertions mean
// fewer such steps; what the robot sees for the first time still goes in at once.

#include "agm/core/angle.hpp"
#include "agm/core/error.hpp"
#include "agm/matching/scan_matcher.hpp"
#include "agm/sensor/laser_scan.hpp"
#include "agm/sensor/pose2d.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace agm {

// The beam model's miss probability for a map kept to track against (hit as the default's; the
// maps a user keeps need not change). With the default 0.4, every ray that passes a far wall at
// a shallow angle erodes it between the cells its own beams hit, so the next scan fits best
// where the last one stood, and along an aisle the tracked pose lags the robot (the warehouse
// with perfect odometry: 3.5 m RMS; 0.13 m with this map, evidence scores and the degeneracy
// check). Nearer 0.5 keeps the walls whole (Cartographer's misses are 0.49); free cells are
// then barely below 0.5, which MatchValue::Evidence scores as 0. Scans thinned to one a metre
// fare worse with all three (README.md: the corrected logs).
inline constexpr double kTrackingMissProbability = 0.49;

// When the map the tracker matches against takes a scan: every scan (both thresholds 0), or the
// first and then each one whose pose is at least 'distance' metres or 'angle' radians from the
// pose of the last one taken, or, with 'new_space' > 0, whose points at its tracked pose fall
// in cells the map classifies unknown (never seen, or neither free nor occupied yet) for at
// least that share of them.
//
// Why the last: between thresholds the map lacks what the robot sees for the first time, and a
// scan matched against a map without it can lag the robot: the warehouse with the paper's Q and
// 0.2 m / 10 degrees came out at 1.1-1.7 m RMS on three noise draws, against 0.018-0.096 m with
// every scan (0.4 m / 15 degrees alone: 2.6-3.1 m); with 0.4 m / 15 degrees and 1 %
// (`--map-update 0.4,15,0.01`) at 0.013-0.081 m, while where everything is in view the
// thresholds rule (docs/matching/README.md has the runs). A point outside the map counts as
// unknown, so near the map's edge the rule may take every scan.
struct MapUpdateRule {
  double distance = 0.0;
  double angle = 0.0;
  double new_space = 0.0;  // A share in [0, 1]; 0: off.

  [[nodiscard]] bool everyScan() const { return !(distance > 0.0) && !(angle > 0.0); }
};

// The tracker's rule by default (PoseTracker, MapRequest, `agm map|log --pose matched|graph`,
// Python): 0.4 m, 15 degrees, 1 %. Against every scan (MapUpdateRule(), `--map-update 0,0`), on
// five noise draws of each of the six simulated worlds with the paper's Q (2026-12-25): better
// by a millimetre or more on 23 of the 30, within a millimetre on 4, worse on 3 (office50's);
// all three of issue 12's targets (0.05 m, 1 degree, 99 % agreement) met on 12 draws against 3;
// with loops closed (before 2026-12-25's loop edges) better on 11 of 18 draws, worse on 6; the
// MIT CSAIL log 0.0755 m against 0.0780 m matched, 0.0888 m against 0.0733 m with loops closed
// (0.0686 m against 0.0716 m with the loop edges of 2026-12-25, loop_closure.hpp).
// docs/matching/README.md has the runs, and the thresholds without the share (which lose the
// warehouse and office50).
inline constexpr double kDefaultMapUpdateDegrees = 15.0;  // kDefaultMapUpdate's angle, as written.
inline constexpr MapUpdateRule kDefaultMapUpdate{0.4, radians(kDefaultMapUpdateDegrees), 0.01};

// How much better (in the match's score, a mean in [0, 1]) the match from the constant-velocity
// prediction must score than the match from the odometry's before it is taken (PoseTracker).
// Where the odometry stalls or catches up, its prediction is far off and its match scores far
// worse. Where both predictions fit about as well (an aisle, whose direction the degeneracy
// check leaves to the prediction), the last increment is no evidence: it may hold a match's
// own correction, and taken again it is repeated scan after scan (in an experiment with another
// matching change, office50 with perfect odometry ran 1.9 m along an aisle in 13 scans, 0.15 m a
// scan, the first correction's size). Before the point refinement, with no margin office50 with
// the paper's Q scored 0.41 m RMS and the warehouse 0.18 m; with 0.1, 0.29 m and 0.13 m, the
// MIT CSAIL log 0.073 m instead of 0.083 m, and the Intel log thinned to a scan every 0.67 m
// 0.65 m instead of 7.05 m (docs/matching/README.md has every run).
inline constexpr double kSteadyPredictionMargin = 0.1;

class PoseTracker {
 public:
  // Throws agm::Error for a steady margin that is negative or not finite, or MatchOptions::points
  // out of range (pointRefineProblem).
  explicit PoseTracker(MatchOptions options = MatchOptions(), MapUpdateRule map_update = kDefaultMapUpdate,
                       double steady_margin = kSteadyPredictionMargin)
      : options_(options), map_update_(map_update), steady_margin_(steady_margin), point_map_(options.points.voxel, options.points.max_voxel_points) {
    if (const std::string problem = pointRefineProblem(options.points); !problem.empty()) {
      throw Error("PoseTracker: MatchOptions::points." + problem);
    }
    if (!(map_update.new_space >= 0.0 && map_update.new_space <= 1.0)) {
      throw Error("PoseTracker: MapUpdateRule::new_space must be a share in [0, 1], got " +
                  shortestNumber(map_update.new_space));
    }
    if (const std::string problem = matchOptionsProblem(options); !problem.empty()) {
      throw Error("PoseTracker: MatchOptions::" + problem);
    }
    if (!std::isfinite(steady_margin) || steady_margin < 0.0) {
      throw Error("PoseTracker: the steady prediction's margin must be a finite score >= 0, got " +
                  shortestNumber(steady_margin));
    }
  }

  // The pose to insert 'scan' at, given the robot's odometry pose when it was taken. The first
  // scan is placed at its odometry pose (the map frame is the odometry's); each later one at
  // the previous tracked pose composed with the odometry increment, then matched against 'map'.
  // When the match finds nothing (an empty map, no returns) the prediction is kept.
  //
  // Logged odometry can stall and then catch up (mit-csail.clf repeats one pose for four scans
  // of a turn, then jumps 54 degrees), so when the odometry's prediction and a constant-velocity
  // one (the last tracked increment again) are more than half a window apart, both are matched
  // and the constant-velocity one wins only when it scores better by 'steady_margin'
  // (kSteadyPredictionMargin says why).
  template <class Map>
  Pose2D track(const Map& map, const LaserScan& scan, const Pose2D& odometry) {
    Pose2D guess = odometry;
    if (previous_odometry_) guess = pose_.compose(relativePose(*previous_odometry_, odometry));
    const std::vector<Eigen::Vector2d> points = scanPoints(scan, options_.max_points);
    MatchOptions options = options_;  // The window widened after a stretch of kept directions.
    const double widened = std::min(options_.max_linear_window, options_.kept_window_growth * std::sqrt(kept_distance_));
    if (widened > options.linear_window) options.linear_window = widened;
    last_ = matchPoints(map, points, guess, options);
    Pose2D chosen_guess = guess;
    if (previous_odometry_) {
      const Pose2D steady = pose_.compose(increment_);
      const Pose2D apart = relativePose(guess, steady);
      if (std::hypot(apart.x, apart.y) > 0.5 * options_.linear_window ||
          std::abs(apart.theta) > 0.5 * options_.angular_window) {
        const MatchResult other = matchPoints(map, points, steady, options);
        if (other.found && (!last_.found || other.score > last_.score + steady_margin_)) {
          last_ = other;
          chosen_guess = steady;
        }
      }
    }
    const Pose2D previous = pose_;
    pose_ = last_.found ? last_.pose : chosen_guess;
    // The refinement on the points of the scans tracked before (point_map.hpp): pose() may then
    // differ from lastMatch().pose, the grid match's.
    const bool with_points = options_.points.enabled;
    if (with_points && last_.found) {
      pose_ = refinedWhereMapped(point_map_, points, pose_, options_.points, scan.mounting.position());
    }
    increment_ = previous_odometry_ ? relativePose(previous, pose_) : Pose2D();
    if (last_.found) kept_distance_ = last_.degenerate_directions > 0 ? kept_distance_ + std::hypot(increment_.x, increment_.y) : 0.0;
    previous_odometry_ = odometry;
    ++scans_;
    matched_ += last_.found;
    const Pose2D moved = relativePose(last_update_, pose_);
    map_update_due_ = scans_ == 1 || map_update_.everyScan() ||
                      (map_update_.distance > 0.0 && std::hypot(moved.x, moved.y) >= map_update_.distance) ||
                      (map_update_.angle > 0.0 && std::abs(moved.theta) >= map_update_.angle) ||
                      seesNewSpace(map, points);
    if (map_update_due_) last_update_ = pose_;
    if (with_points && map_update_due_) point_map_.add(pose_, points, map.bounds(), scan.mounting.position());
    return pose_;
  }

  // Whether the scan just tracked should go into the map 'track' matches against (by the
  // MapUpdateRule; the tracker counts it as inserted). A map of every scan at the tracked poses
  // can be kept beside it.
  [[nodiscard]] bool mapUpdateDue() const { return map_update_due_; }
  [[nodiscard]] const MapUpdateRule& mapUpdateRule() const { return map_update_; }

  [[nodiscard]] const MatchResult& lastMatch() const { return last_; }
  [[nodiscard]] const Pose2D& pose() const { return pose_; }
  [[nodiscard]] std::size_t scans() const { return scans_; }
  [[nodiscard]] std::size_t matched() const { return matched_; }

 private:
  // Whether MapUpdateRule::new_space makes the scan of 'points' (robot frame, at pose()) due: the
  // share of them in cells the map's occupancy() calls Unknown.
  template <class Map>
  [[nodiscard]] bool seesNewSpace(const Map& map, const std::vector<Eigen::Vector2d>& points) const {
    if (!(map_update_.new_space > 0.0) || points.empty()) return false;
    std::size_t unknown = 0;
    for (const Eigen::Vector2d& p : points) unknown += map.occupancy(pose_.transform(p)) == Occupancy::Unknown;
    return static_cast<double>(unknown) >= map_update_.new_space * static_cast<double>(points.size());
  }

  MatchOptions options_;
  MapUpdateRule map_update_;
  double steady_margin_;
  std::optional<Pose2D> previous_odometry_;
  Pose2D pose_;
  Pose2D increment_;  // The last tracked motion, for the constant-velocity prediction.
  MatchResult last_;
  Pose2D last_update_;  // The pose of the last scan the matched-against map took.
  bool map_update_due_ = false;
  double kept_distance_ = 0.0;  // Tracked since the last match that kept no direction, metres.
  std::size_t scans_ = 0;
  std::size_t matched_ = 0;
  PointMap point_map_;  // The scans the map update rule took, at their tracked poses.
};

}  // namespace agm
