#pragma once
// Loop closure over a tracked trajectory: scan matching against the map built so far
// (pose_tracker.hpp) drifts slowly, as any incremental estimate does, and a robot coming back
// to a place it has mapped sees the two versions of it side by side. LoopClosingTrajectory
// takes each scan with its tracked pose, keeps keyframes (a scan every keyframe_distance or
// keyframe_angle of tracked motion), joins consecutive keyframes by their tracked motion, and
// matches each new keyframe's scan against a local map of an earlier keyframe's neighbours
// (near in space, far back along the path), then refines the match on their points as the
// tracker does (point_map.hpp): a match scoring at least min_score is a loop edge. The
// keyframes form a pose graph (pose_graph.hpp), solved again after each loop; every scan's
// corrected pose is its keyframe's solved pose composed with its tracked motion since.
// This is the back end Cartographer and Karto put behind their matchers, kept small.

#include "agm/core/angle.hpp"
#include "agm/core/error.hpp"
#include "agm/core/grid_config.hpp"
#include "agm/core/uniform_grid.hpp"
#include "agm/matching/point_map.hpp"
#include "agm/matching/pose_graph.hpp"
#include "agm/matching/pose_tracker.hpp"
#include "agm/matching/scan_matcher.hpp"
#include "agm/sensor/laser_scan.hpp"
#include "agm/sensor/pose2d.hpp"
#include "agm/sensor/scan_inserter.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace agm {

struct LoopClosureOptions {
  // A keyframe every this much tracked motion (metres, radians).
  double keyframe_distance = 0.5;
  double keyframe_angle = radians(20.0);
  // Earlier keyframes tried for a loop: within search_radius metres of the new keyframe's
  // estimate, at least min_path_gap metres back along the path, nearest first, at most
  // max_candidates of them.
  double search_radius = 3.0;
  double min_path_gap = 10.0;
  std::size_t max_candidates = 2;
  // The local map a candidate is matched in: its keyframe and submap_keyframes on each side,
  // in a square of submap_half_size metres about it, at submap_resolution.
  int submap_keyframes = 5;
  double submap_half_size = 10.0;
  double submap_resolution = 0.05;
  // The loop search: its window (wider than the tracker's: the drift is what is being found)
  // and the tracker's prior on the estimate, and the score a match needs to become an edge
  // (the search's score, an occupancy evidence, after the prior's penalty: with 0.5 per m^2 a
  // correction of d metres needs a raw score of min_score + 0.5 d^2). Without the prior,
  // aliased corridors gave loop edges that slid along them (CSAIL: 0.38 m instead of 0.09 m).
  // A match that leaves a direction unconstrained (MatchResult::degenerate_directions, an
  // aisle) is no edge: it would hold the graph to the estimate along the aisle. On CSAIL (with
  // the loop edges before 2026-12-25), min_score 0.4, 0.45, 0.5, 0.55 and 0.6 gave 0.087, 0.081,
  // 0.086, 0.093 and 0.090 m; at 0.5 a drift of 0.76 m (the tests' two laps of the office)
  // kept too few loops to undo it.
  MatchOptions match = loopMatchOptions();
  double min_score = 0.45;
  // Standard deviations of the edges: the tracked motion between keyframes, and a loop.
  // The tracker drifts by a millimetre or two a keyframe (office50 with perfect odometry: 2.6 mm
  // a metre along the path), so 2.5 mm and 0.08 degrees. With the 2 cm and 0.5 degrees of
  // before 2026-12-25 the graph bent the tracked path to fit each loop edge's error: with the
  // loop edges refined as now, Willow Garage's own draw 0.0888 m against 0.0469 m, office50's
  // `--seed 101` 0.4765 m against 0.1734 m (5 mm and 0.15 degrees: 0.0544 and 0.2324 m;
  // docs/matching/README.md, "Loop closure's edges"). Tighter loop edges (2 cm, 0.5 degrees)
  // split the worlds and cost CSAIL 5 mm and Willow Garage's own draw 13 mm.
  double motion_sigma_xy = 0.0025;  // metres
  double motion_sigma_theta = radians(0.08);
  double loop_sigma_xy = 0.05;
  double loop_sigma_theta = radians(1.0);
  // Huber kernel on the loop edges' whitened error, so that a wrong closure pulls with a
  // bounded force.
  double loop_huber = 3.0;
  // A loop edge whose whitened error exceeds this after a solve is dropped as a wrong match,
  // unless it is within the gate when the motion edges' sigmas are gate_motion_scale times
  // larger (1: no second look). A chain as stiff as the tracker's usual drift cannot bend to
  // a right loop after a drift many times larger (the tests' two laps drifting 0.3 degrees a
  // metre: every loop edge was dropped, 0.76 m RMS); with a second look at 4x the sigmas, 80
  // loop edges and 0.11 m. With the default sigmas, the simulated worlds' 18 draws and CSAIL
  // come out the same to the digit with and without it.
  double loop_gate = 5.0;
  double gate_motion_scale = 4.0;

  static MatchOptions loopMatchOptions() {
    MatchOptions options;
    options.linear_window = 1.0;
    options.angular_window = radians(15.0);
    options.max_points = 180;
    return options;
  }
};

class LoopClosingTrajectory {
 public:
  // Throws agm::Error for LoopClosureOptions::match.points out of range (pointRefineProblem).
  explicit LoopClosingTrajectory(LoopClosureOptions options = LoopClosureOptions()) : options_(options) {
    if (const std::string problem = pointRefineProblem(options.match.points); !problem.empty()) {
      throw Error("LoopClosingTrajectory: LoopClosureOptions::match.points." + problem);
    }
  }

  // The next scan, at its tracked pose. Throws agm::Error for a pose that is not finite.
  void add(const LaserScan& scan, const Pose2D& tracked) {
    if (!tracked.isFinite()) throw Error("LoopClosingTrajectory::add: a tracked pose that is not finite");
    tracked_.push_back(tracked);
    if (keyframes_.empty()) {
      graph_.addNode(tracked);
      keyframes_.push_back({tracked, scan, scanPoints(scan, options_.match.max_points), 0.0, 0});
    } else {
      const Pose2D motion = relativePose(keyframes_.back().tracked, tracked);
      if (std::hypot(motion.x, motion.y) >= options_.keyframe_distance ||
          std::abs(motion.theta) >= options_.keyframe_angle) {
        addKeyframe(scan, tracked, motion);
      }
    }
    keyframe_of_.push_back(static_cast<std::uint32_t>(keyframes_.size() - 1));
  }

  // Every scan's corrected pose, in the order added.
  [[nodiscard]] std::vector<Pose2D> correctedPoses() const {
    std::vector<Pose2D> poses(tracked_.size());
    for (std::size_t i = 0; i < tracked_.size(); ++i) {
      const std::size_t k = keyframe_of_[i];
      poses[i] = graph_.nodes()[k].compose(relativePose(keyframes_[k].tracked, tracked_[i]));
    }
    return poses;
  }

  [[nodiscard]] std::size_t keyframes() const { return keyframes_.size(); }
  // Keyframe k's scan: its place among the scans added (the graph's node k).
  [[nodiscard]] std::size_t keyframeScan(std::size_t k) const { return keyframes_.at(k).scan_index; }
  // The loop edges kept: those between keyframes that do not follow each other (motion edges
  // join k - 1 and k).
  [[nodiscard]] std::size_t loops() const {
    return static_cast<std::size_t>(
        std::count_if(graph_.edges().begin(), graph_.edges().end(), [](const PoseGraph::Edge& edge) { return isLoop(edge); }));
  }
  [[nodiscard]] const PoseGraph& graph() const { return graph_; }

 private:
  struct Keyframe {
    Pose2D tracked;
    LaserScan scan;
    // The scan's returns as the loop search matches them (robot frame, at most
    // LoopClosureOptions::match.max_points): worked out once, for its own search and for every
    // local map it is part of.
    std::vector<Eigen::Vector2d> points;
    double path = 0.0;  // Tracked path length from the first keyframe, metres.
    std::size_t scan_index = 0;  // Its scan's place among those added.
  };

  static bool isLoop(const PoseGraph::Edge& edge) { return edge.to > edge.from + 1; }

  // A keyframe after the first, 'motion' on from the last one.
  void addKeyframe(const LaserScan& scan, const Pose2D& tracked, const Pose2D& motion) {
    const std::size_t previous = keyframes_.size() - 1;
    Keyframe keyframe{tracked, scan, scanPoints(scan, options_.match.max_points),
                      keyframes_[previous].path + std::hypot(motion.x, motion.y), tracked_.size() - 1};
    const std::size_t node = graph_.addNode(graph_.nodes()[previous].compose(motion));
    PoseGraph::Edge edge;
    edge.from = previous;
    edge.to = node;
    edge.measured = motion;
    edge.information = information(options_.motion_sigma_xy, options_.motion_sigma_theta);
    graph_.addEdge(edge);
    keyframes_.push_back(std::move(keyframe));
    if (!closeLoops(node)) return;
    (void)graph_.optimize(10, 1e-5);
    // A loop edge the solved graph still disagrees with by more than the gate is taken for a
    // wrong match (an aliased corridor, a repeated shelf) and dropped, unless the graph solved
    // with looser motion edges takes it (gate_motion_scale).
    const auto beyond_gate = [&](const PoseGraph& graph, const PoseGraph::Edge& edge) {
      return isLoop(edge) && graph.whitenedError(edge) > options_.loop_gate;
    };
    if (std::none_of(graph_.edges().begin(), graph_.edges().end(),
                     [&](const PoseGraph::Edge& edge) { return beyond_gate(graph_, edge); })) {
      return;
    }
    std::optional<PoseGraph> loose;  // The same graph with looser motion edges.
    if (options_.gate_motion_scale > 1.0) {
      loose.emplace();
      for (const Pose2D& pose : graph_.nodes()) loose->addNode(pose);
      for (PoseGraph::Edge edge : graph_.edges()) {
        if (!isLoop(edge)) edge.information /= options_.gate_motion_scale * options_.gate_motion_scale;
        loose->addEdge(edge);
      }
      (void)loose->optimize(10, 1e-5);
    }
    const std::size_t dropped = graph_.removeEdgesIf([&](const PoseGraph::Edge& edge) {
      return beyond_gate(graph_, edge) && (!loose || beyond_gate(*loose, edge));
    });
    if (dropped > 0) (void)graph_.optimize(10, 1e-5);
  }

  // Matches keyframe 'node' against the local maps of its candidates; returns whether an edge
  // was added.
  bool closeLoops(std::size_t node) {
    const Keyframe& current = keyframes_[node];
    const Pose2D estimate = graph_.nodes()[node];
    std::vector<std::pair<double, std::size_t>> candidates;  // Distance, keyframe.
    for (std::size_t i = 0; i < node; ++i) {
      if (current.path - keyframes_[i].path < options_.min_path_gap) break;
      const double distance = (graph_.nodes()[i].position() - estimate.position()).norm();
      if (distance <= options_.search_radius) candidates.emplace_back(distance, i);
    }
    std::sort(candidates.begin(), candidates.end());
    bool added = false;
    std::vector<std::size_t> tried;
    for (const auto& [distance, i] : candidates) {
      if (tried.size() == options_.max_candidates) break;
      // Candidates a submap apart: a neighbour of one tried already would see the same map.
      const bool near_tried = std::any_of(tried.begin(), tried.end(), [&, i = i](std::size_t t) {
        return (i > t ? i - t : t - i) <= submapReach();
      });
      if (near_tried) continue;
      tried.push_back(i);
      const std::size_t limit = node > submapReach() ? node - submapReach() : 0;
      const UniformGrid submap = localMap(i, limit);
      const MatchResult match = matchPoints(submap, current.points, estimate, options_.match);
      if (!match.found || match.score < options_.min_score || match.degenerate_directions > 0) continue;
      // Then the tracker's second refinement (point_map.hpp) on the same keyframes' returns: the
      // grid match alone is good to a cell or so, and a loop edge that far off bends the graph.
      Pose2D matched = match.pose;
      if (options_.match.points.enabled) {
        matched = refinedWhereMapped(localPoints(i, limit), current.points, matched, options_.match.points,
                                     current.scan.mounting.position());
      }
      PoseGraph::Edge edge;
      edge.from = i;
      edge.to = node;
      edge.measured = relativePose(graph_.nodes()[i], matched);
      edge.information = information(options_.loop_sigma_xy, options_.loop_sigma_theta);
      edge.huber = options_.loop_huber;
      graph_.addEdge(edge);
      added = true;
    }
    return added;
  }

  [[nodiscard]] std::size_t submapReach() const {
    return static_cast<std::size_t>(std::max(0, options_.submap_keyframes));
  }

  // Calls visit(k) for keyframe 'center' and its neighbours, those before keyframe 'limit' only:
  // never the new keyframe or the ones its own submap would hold (keyframes far apart, from
  // sparse scans, could otherwise put them there).
  template <class Visit>
  void forSubmapKeyframes(std::size_t center, std::size_t limit, Visit visit) const {
    const std::size_t reach = submapReach();
    const std::size_t first = center > reach ? center - reach : 0;
    const std::size_t last = std::min(keyframes_.size() - 1, center + reach);
    for (std::size_t k = first; k <= last; ++k) {
      if (k == center || k < limit) visit(k);
    }
  }

  // Those keyframes' scans inserted at their solved poses with the tracking model (a local map
  // of the default model's eroded walls matched a cell or so off, as the tracker's would).
  [[nodiscard]] UniformGrid localMap(std::size_t center, std::size_t limit) const {
    GridConfig config;
    const Pose2D& pose = graph_.nodes()[center];
    config.origin = pose.position() - Eigen::Vector2d::Constant(options_.submap_half_size);
    config.size = Eigen::Vector2d::Constant(2.0 * options_.submap_half_size);
    config.resolution = options_.submap_resolution;
    UniformGrid map(config);
    InsertOptions insert;
    insert.no_return_free_length = -1.0;
    ScanInserter<> inserter(BeamModel(kDefaultHitProbability, kTrackingMissProbability), insert);
    forSubmapKeyframes(center, limit, [&](std::size_t k) {
      (void)inserter.insertScan(map, graph_.nodes()[k], keyframes_[k].scan);
    });
    return map;
  }

  // The same keyframes' returns at their solved poses, for the point refinement.
  [[nodiscard]] PointMap localPoints(std::size_t center, std::size_t limit) const {
    PointMap points(options_.match.points.voxel, options_.match.points.max_voxel_points);
    forSubmapKeyframes(center, limit, [&](std::size_t k) {
      const Keyframe& keyframe = keyframes_[k];
      points.add(graph_.nodes()[k], keyframe.points, PointMap::everywhere(), keyframe.scan.mounting.position());
    });
    return points;
  }

  static PoseGraph::Information information(double sigma_xy, double sigma_theta) {
    PoseGraph::Information omega = PoseGraph::Information::Zero();
    omega(0, 0) = omega(1, 1) = 1.0 / (sigma_xy * sigma_xy);
    omega(2, 2) = 1.0 / (sigma_theta * sigma_theta);
    return omega;
  }

  LoopClosureOptions options_;
  std::vector<Pose2D> tracked_;
  std::vector<std::uint32_t> keyframe_of_;  // Each scan's keyframe: the last at or before it.
  std::vector<Keyframe> keyframes_;
  PoseGraph graph_;
};

}  // namespace agm
