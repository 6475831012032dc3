#pragma once
// Clearance: whether a disc of the robot's radius, at a point or swept along a segment, keeps
// clear of a tree's occupied (and, as an option, unknown) cells. The planner's only collision
// test, and the one the tests check every planned path with.
//
// A test first asks the tree's summaries (AdaptiveGrid::anyIn) whether the box around the disc
// or the swept segment holds a blocking cell at all; only when it does are the blocking leaves
// in that box visited and their squares' exact distances to the point or segment compared with
// the radius. A cell blocks when its square comes strictly closer than 'radius'.

#include "agm/core/adaptive_grid.hpp"
#include "agm/core/occupancy.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace agm::planning {

// The distance from 'p' to the square (closed box) 'box'; 0 inside it.
[[nodiscard]] inline double pointBoxDistance(const Eigen::Vector2d& p, const Eigen::AlignedBox2d& box) {
  const double dx = std::max({box.min().x() - p.x(), 0.0, p.x() - box.max().x()});
  const double dy = std::max({box.min().y() - p.y(), 0.0, p.y() - box.max().y()});
  return std::hypot(dx, dy);
}

// The point of the segment 'a'-'b' nearest to the point 'p' ('a' when the segment is a point).
[[nodiscard]] inline Eigen::Vector2d nearestOnSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                                      const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(d) / length2, 0.0, 1.0) : 0.0;
  return a + t * d;
}

// The distance from the point 'p' to the segment 'a'-'b'.
[[nodiscard]] inline double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                                 const Eigen::Vector2d& b) {
  return (nearestOnSegment(p, a, b) - p).norm();
}

// Whether the segment 'a'-'b' meets the closed box (Liang-Barsky clipping).
[[nodiscard]] inline bool segmentMeetsBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                          const Eigen::AlignedBox2d& box) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (a[axis] < box.min()[axis] || a[axis] > box.max()[axis]) return false;
      continue;
    }
    double ta = (box.min()[axis] - a[axis]) / d[axis];
    double tb = (box.max()[axis] - a[axis]) / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// The distance between the segment 'a'-'b' and the box: 0 when they meet, else the least of
// the end points' distances to the box and the box corners' distances to the segment (exact
// for two disjoint convex sets in the plane, one of them a segment).
[[nodiscard]] inline double segmentBoxDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                               const Eigen::AlignedBox2d& box) {
  if (segmentMeetsBox(a, b, box)) return 0.0;
  double best = std::min(pointBoxDistance(a, box), pointBoxDistance(b, box));
  for (const auto corner : {Eigen::AlignedBox2d::BottomLeft, Eigen::AlignedBox2d::BottomRight,
                            Eigen::AlignedBox2d::TopLeft, Eigen::AlignedBox2d::TopRight}) {
    best = std::min(best, pointSegmentDistance(box.corner(corner), a, b));
  }
  return best;
}

struct ClearanceOptions {
  double radius = 0.2;            // The robot's radius, metres (>= 0).
  bool unknown_blocks = false;    // Unknown cells (and the outside of the map) block too.
};

template <int N>
class Clearance {
 public:
  // 'map' must outlive this object and not change while it is used.
  Clearance(const AdaptiveGrid<N>& map, ClearanceOptions options) : map_(&map), options_(options) {
    chunk_ = std::max({4.0 * options_.radius, 8.0 * map.resolution(), 0.5});
  }

  [[nodiscard]] const ClearanceOptions& options() const { return options_; }
  [[nodiscard]] const AdaptiveGrid<N>& map() const { return *map_; }

  // Whether 'occupancy' keeps the robot out.
  [[nodiscard]] bool blocks(Occupancy occupancy) const {
    return occupancy == Occupancy::Occupied || (options_.unknown_blocks && occupancy == Occupancy::Unknown);
  }

  // Whether any blocking cell lies in 'box' (the summaries' answer, conservative).
  [[nodiscard]] bool anyBlockingIn(const Eigen::AlignedBox2d& box) const {
    if (map_->anyIn(box, Occupancy::Occupied)) return true;
    if (!options_.unknown_blocks) return false;
    return map_->anyIn(box, Occupancy::Unknown) || !map_->bounds().contains(box);
  }

  // Whether the robot's disc at 'p' is clear.
  [[nodiscard]] bool pointClear(const Eigen::Vector2d& p) const { return segmentClear(p, p); }

  // Whether every point of the square 'box' (a map square, metres) is a clear position: no
  // blocking cell within the box grown by the radius. Conservative (the grown box's corners
  // reach past the radius), so a square may be refused whose points are all clear.
  [[nodiscard]] bool squareClear(const Eigen::AlignedBox2d& box) const {
    const Eigen::Vector2d grow = Eigen::Vector2d::Constant(options_.radius);
    return !anyBlockingIn(Eigen::AlignedBox2d(box.min() - grow, box.max() + grow));
  }

  // Whether the disc swept from 'a' to 'b' is clear. Long segments are tested in chunks, so
  // the boxes asked of the tree stay small around the segment.
  [[nodiscard]] bool segmentClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    const double length = (b - a).norm();
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / chunk_)));
    Eigen::Vector2d from = a;
    for (int i = 1; i <= pieces; ++i) {
      const Eigen::Vector2d to = i == pieces ? b : Eigen::Vector2d(a + (b - a) * (double(i) / pieces));
      if (!pieceClear(from, to)) return false;
      from = to;
    }
    return true;
  }

 private:
  [[nodiscard]] bool pieceClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    const Eigen::Vector2d grow = Eigen::Vector2d::Constant(options_.radius);
    Eigen::AlignedBox2d box(a.cwiseMin(b) - grow, a.cwiseMax(b) + grow);
    if (!anyBlockingIn(box)) return true;
    if (options_.unknown_blocks && !map_->bounds().contains(box)) {
      // Outside the map counts as unknown: blocked when the disc reaches past the map's edge.
      const Eigen::AlignedBox2d inner(map_->bounds().min() + grow, map_->bounds().max() - grow);
      if (inner.isEmpty() || !inner.contains(a) || !inner.contains(b)) return false;
    }
    bool clear = true;
    map_->forEachLeafIn(box, [&](const LeafInfo<N>& leaf) {
      if (clear && blocks(leaf.occupancy) && segmentBoxDistance(a, b, leaf.bounds) < options_.radius) {
        clear = false;
      }
    });
    return clear;
  }

  const AdaptiveGrid<N>* map_;
  ClearanceOptions options_;
  double chunk_ = 1.0;
};

}  // namespace agm::planning
