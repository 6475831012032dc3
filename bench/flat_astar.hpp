#pragma once
// The flat-grid reference planner: A* over the finest cells of a UniformGrid, 8-connected, with
// the same clearance rule as agm::planning (a disc of the robot's radius keeps strictly more
// than the radius from every occupied, and optionally unknown, cell's square) and the same
// line-of-sight smoothing (agm::planning::smoothPath). Written independently of the tree
// planner's geometry: the clearance of a centre is precomputed per cell by stamping every
// blocking cell's neighbourhood, and segments are tested by sampling along them and measuring
// exact segment-to-square distances (four edge distances) near blocking cells.

#include "agm/core/uniform_grid.hpp"
#include "agm/planning/smooth_path.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace agm::bench {

struct FlatPlanResult {
  bool found = false;
  std::vector<Eigen::Vector2d> waypoints;  // Smoothed, start to goal.
  std::vector<Eigen::Vector2d> raw;        // Cell centres.
  double length = 0.0;
  std::size_t expanded = 0;
};

class FlatPlanner {
 public:
  // Precomputes which cells' centres are clear positions. 'grid' must outlive the planner.
  FlatPlanner(const UniformGrid& grid, double radius, bool unknown_blocks = false)
      : grid_(grid), radius_(radius), unknown_blocks_(unknown_blocks),
        width_(grid.width()), height_(grid.height()) {
    const double res = grid.resolution();
    sample_ = 0.5 * res;
    reach_ = static_cast<int>(std::ceil((radius_ + sample_) / res)) + 1;
    const auto n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    blocking_.assign(n, 0);
    near_.assign(n, 0);
    clear_.assign(n, 0);
    for (std::int32_t y = 0; y < height_; ++y) {
      for (std::int32_t x = 0; x < width_; ++x) {
        const Occupancy kind = grid.occupancy(CellKey{x, y});
        blocking_[index(x, y)] = kind == Occupancy::Occupied || (unknown_blocks_ && kind == Occupancy::Unknown);
        clear_[index(x, y)] = kind == Occupancy::Free;
      }
    }
    for (std::int32_t y = 0; y < height_; ++y) {
      for (std::int32_t x = 0; x < width_; ++x) {
        if (!blocking_[index(x, y)]) continue;
        for (std::int32_t cy = std::max(0, y - reach_); cy <= std::min(height_ - 1, y + reach_); ++cy) {
          for (std::int32_t cx = std::max(0, x - reach_); cx <= std::min(width_ - 1, x + reach_); ++cx) {
            near_[index(cx, cy)] = 1;
            if (clear_[index(cx, cy)] && squareDistance(centre(cx, cy), centre(cx, cy), x, y) < radius_) {
              clear_[index(cx, cy)] = 0;
            }
          }
        }
      }
    }
    if (unknown_blocks_) {  // Outside the grid is unknown: keep the radius from its border.
      for (std::int32_t y = 0; y < height_; ++y) {
        for (std::int32_t x = 0; x < width_; ++x) {
          if (x < reach_ || y < reach_ || x >= width_ - reach_ || y >= height_ - reach_) near_[index(x, y)] = 1;
          if (!insideBorder(centre(x, y))) clear_[index(x, y)] = 0;
        }
      }
    }
  }

  // Whether the disc at 'p' is clear.
  [[nodiscard]] bool pointClear(const Eigen::Vector2d& p) const { return segmentClear(p, p); }

  // Whether the disc swept from 'a' to 'b' is clear.
  [[nodiscard]] bool segmentClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    if (unknown_blocks_ && (!insideBorder(a) || !insideBorder(b))) return false;
    const double length = (b - a).norm();
    const int samples = std::max(1, static_cast<int>(std::ceil(length / sample_)));
    std::int64_t last = -1;
    for (int i = 0; i <= samples; ++i) {
      const Eigen::Vector2d s = a + (b - a) * (static_cast<double>(i) / samples);
      const auto key = grid_.lattice().tryKeyAt(s);
      if (!key || !grid_.contains(*key)) return false;
      const auto at = static_cast<std::int64_t>(index(key->x, key->y));
      if (at == last || !near_[static_cast<std::size_t>(at)]) continue;
      last = at;
      for (std::int32_t y = std::max(0, key->y - reach_); y <= std::min(height_ - 1, key->y + reach_); ++y) {
        for (std::int32_t x = std::max(0, key->x - reach_); x <= std::min(width_ - 1, key->x + reach_); ++x) {
          if (blocking_[index(x, y)] && squareDistance(a, b, x, y) < radius_) return false;
        }
      }
    }
    return true;
  }

  // A* from 'start' to 'goal', then smoothing. Not found when either is not a clear free
  // position or no path exists.
  [[nodiscard]] FlatPlanResult plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal) const {
    FlatPlanResult result;
    if (!grid_.contains(start) || !grid_.contains(goal) || !pointClear(start) || !pointClear(goal) ||
        grid_.occupancy(start) != Occupancy::Free || grid_.occupancy(goal) != Occupancy::Free) {
      return result;
    }
    const CellKey s = grid_.lattice().keyAt(start), t = grid_.lattice().keyAt(goal);
    const std::size_t si = index(s.x, s.y), ti = index(t.x, t.y);
    auto position = [&](std::size_t i) -> Eigen::Vector2d {
      if (i == si) return start;
      if (i == ti) return goal;
      return centre(static_cast<std::int32_t>(i % static_cast<std::size_t>(width_)),
                    static_cast<std::int32_t>(i / static_cast<std::size_t>(width_)));
    };
    if (si == ti) {
      if (!segmentClear(start, goal)) return result;
      result.found = true;
      result.raw = result.waypoints = {start, goal};
      result.length = (goal - start).norm();
      return result;
    }
    const std::size_t n = clear_.size();
    std::vector<double> g(n, std::numeric_limits<double>::infinity());
    std::vector<std::int32_t> parent(n, -1);
    std::vector<std::uint8_t> closed(n, 0);
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    g[si] = 0.0;
    open.emplace((goal - start).norm(), si);
    while (!open.empty()) {
      const std::size_t i = open.top().second;
      open.pop();
      if (closed[i]) continue;
      closed[i] = 1;
      ++result.expanded;
      if (i == ti) break;
      const auto x = static_cast<std::int32_t>(i % static_cast<std::size_t>(width_));
      const auto y = static_cast<std::int32_t>(i / static_cast<std::size_t>(width_));
      const Eigen::Vector2d p = position(i);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0) continue;
          const std::int32_t nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
          const std::size_t j = index(nx, ny);
          if (closed[j] || !(clear_[j] || j == ti)) continue;
          const Eigen::Vector2d q = position(j);
          const double cost = g[i] + (q - p).norm();
          if (!(cost < g[j])) continue;
          if ((near_[i] || near_[j] || i == si || j == ti) && !segmentClear(p, q)) continue;
          g[j] = cost;
          parent[j] = static_cast<std::int32_t>(i);
          open.emplace(cost + (goal - q).norm(), j);
        }
      }
    }
    if (!closed[ti]) return result;
    for (std::int64_t i = static_cast<std::int64_t>(ti); i >= 0; i = parent[static_cast<std::size_t>(i)]) {
      result.raw.push_back(position(static_cast<std::size_t>(i)));
    }
    std::reverse(result.raw.begin(), result.raw.end());
    result.waypoints = planning::smoothPath(
        result.raw, [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return segmentClear(a, b); });
    result.length = planning::pathLength(result.waypoints);
    result.found = true;
    return result;
  }

 private:
  [[nodiscard]] std::size_t index(std::int32_t x, std::int32_t y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
  }
  [[nodiscard]] Eigen::Vector2d centre(std::int32_t x, std::int32_t y) const {
    return grid_.lattice().centreOf(CellKey{x, y});
  }
  [[nodiscard]] bool insideBorder(const Eigen::Vector2d& p) const {
    const Eigen::AlignedBox2d box = grid_.bounds();
    return p.x() - box.min().x() >= radius_ && box.max().x() - p.x() >= radius_ &&
           p.y() - box.min().y() >= radius_ && box.max().y() - p.y() >= radius_;
  }

  static double pointToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d d = b - a;
    const double l2 = d.squaredNorm();
    if (l2 == 0.0) return (p - a).norm();
    const double t = std::max(0.0, std::min(1.0, (p - a).dot(d) / l2));
    return (a + t * d - p).norm();
  }
  static double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }
  static bool segmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                            const Eigen::Vector2d& d) {
    const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
    const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
    return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
  }
  // The distance between the segment a-b and the closed square of cell (x, y): 0 when an end
  // lies inside, else the least distance between a-b and the square's four edges.
  [[nodiscard]] double squareDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, std::int32_t x,
                                      std::int32_t y) const {
    const Eigen::Vector2d lo = grid_.lattice().cornerOf(CellKey{x, y});
    const Eigen::Vector2d hi = grid_.lattice().cornerOf(CellKey{x + 1, y + 1});
    auto inside = [&](const Eigen::Vector2d& p) {
      return p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y();
    };
    if (inside(a) || inside(b)) return 0.0;
    const Eigen::Vector2d c[4] = {lo, Eigen::Vector2d(hi.x(), lo.y()), hi, Eigen::Vector2d(lo.x(), hi.y())};
    double best = std::numeric_limits<double>::infinity();
    for (int e = 0; e < 4; ++e) {
      const Eigen::Vector2d& p = c[e];
      const Eigen::Vector2d& q = c[(e + 1) % 4];
      if (segmentsCross(a, b, p, q)) return 0.0;
      best = std::min({best, pointToSegment(a, p, q), pointToSegment(b, p, q), pointToSegment(p, a, b),
                       pointToSegment(q, a, b)});
    }
    return best;
  }

  const UniformGrid& grid_;
  double radius_;
  bool unknown_blocks_;
  std::int32_t width_, height_;
  double sample_ = 0.0;
  int reach_ = 1;
  std::vector<std::uint8_t> blocking_, near_, clear_;
};

}  // namespace agm::bench
