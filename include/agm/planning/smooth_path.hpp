#pragma once
// Path smoothing by line of sight: the planner's and the flat reference's common last step.

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace agm::planning {

// Drops every waypoint the robot can skip: from each kept waypoint, the path goes straight to
// the farthest later waypoint it can reach along a run of visible ones, 'clear(a, b)' saying
// whether the segment a-b is free for the robot. Precondition: every segment between
// consecutive input waypoints is clear. Keeps the first and last waypoint.
template <class SegmentClear>
[[nodiscard]] std::vector<Eigen::Vector2d> skipVisible(const std::vector<Eigen::Vector2d>& path,
                                                       SegmentClear& clear) {
  if (path.size() <= 2) return path;
  std::vector<Eigen::Vector2d> out{path.front()};
  std::size_t anchor = 0;
  std::size_t last_visible = 1;
  for (std::size_t j = 2; j < path.size(); ++j) {
    if (clear(path[anchor], path[j])) {
      last_visible = j;
      continue;
    }
    anchor = last_visible;
    out.push_back(path[anchor]);
    last_visible = j;  // Consecutive waypoints are clear by the precondition.
  }
  out.push_back(path.back());
  return out;
}

// Cuts each interior corner: waypoint i is replaced by a point on each of its two segments,
// as far back from it (up to half of each segment, found by bisection) as the segment between
// them stays clear. Every cut shortens the path (triangle inequality) and keeps it clear.
// Same precondition as skipVisible.
template <class SegmentClear>
[[nodiscard]] std::vector<Eigen::Vector2d> cutCorners(const std::vector<Eigen::Vector2d>& path,
                                                      SegmentClear& clear, int bisections = 10) {
  if (path.size() <= 2) return path;
  std::vector<Eigen::Vector2d> out{path.front()};
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d& corner = path[i];
    const Eigen::Vector2d back = path[i - 1] - corner, ahead = path[i + 1] - corner;
    double lo = 0.0, hi = 0.5;
    for (int k = 0; k < bisections; ++k) {
      const double t = 0.5 * (lo + hi);
      (clear(Eigen::Vector2d(corner + t * back), Eigen::Vector2d(corner + t * ahead)) ? lo : hi) = t;
    }
    if (lo > 0.0) {
      out.push_back(corner + lo * back);
      out.push_back(corner + lo * ahead);
    } else {
      out.push_back(corner);
    }
  }
  out.push_back(path.back());
  return out;
}

// The smoothing both planners share: skipVisible, then 'rounds' of cutCorners each followed by
// skipVisible again, so corners settle close to the obstacles' clearance boundary.
template <class SegmentClear>
[[nodiscard]] std::vector<Eigen::Vector2d> smoothPath(const std::vector<Eigen::Vector2d>& path,
                                                      SegmentClear&& clear, int rounds = 4) {
  std::vector<Eigen::Vector2d> out = skipVisible(path, clear);
  for (int round = 0; round < rounds; ++round) out = skipVisible(cutCorners(out, clear), clear);
  return out;
}

// The length of a polyline, metres.
[[nodiscard]] inline double pathLength(const std::vector<Eigen::Vector2d>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

}  // namespace agm::planning
