#pragma once
// Walking a segment through a map, cell by cell, in order from its start to its end.
//
// - forEachCellOnRay(lattice, from, to, visit): every finest cell, unbounded (Amanatides-Woo).
// - walkRay(UniformGrid, ...): the finest cells inside the grid.
// - walkRay(AdaptiveGrid<N>, ...): the tree's leaves at their own size, so a ray through a
//   free leaf of 9 x 9 cells costs one step, not nine. It is a parametric walk: each step finds
//   the leaf of the current cell, leaves it through the first of its sides the ray crosses,
//   and computes the next cell from ray_param.hpp's crossing times, never by a lookup per cell.
// - walkFinestInside(...): the finest cells of one leaf along the ray, the same cells the flat
//   walk would visit there.
// Visitors return true to go on and false to stop. Rays starting or ending outside a map are
// clipped to it; zero-length rays visit the one cell that holds them.

#include "agm/core/adaptive_grid.hpp"
#include "agm/core/uniform_grid.hpp"
#include "agm/sensor/ray_param.hpp"

#include <algorithm>
#include <cstdint>

namespace agm {

// One step of a map walk: a leaf (a single finest cell in a flat grid) and when the ray is in it.
struct RaySpan {
  CellKey min_key;          // The leaf's minimum finest cell.
  std::int64_t cells = 1;   // Its side in finest cells.
  LogOdds value;            // Its value.
  double t_enter = 0.0;     // Segment parameter where the ray enters (or starts in) the leaf ...
  double t_exit = 0.0;      // ... and leaves it (or ends in it), in [0, 1].
  CellKey entry_key;        // The finest cell the ray is in at t_enter.
  bool ends_inside = false; // True for the last span of a walk that reached the segment's end.

  [[nodiscard]] bool containsKey(CellKey key) const {
    return key.x >= min_key.x && key.y >= min_key.y && key.x - min_key.x < cells &&
           key.y - min_key.y < cells;
  }
};

namespace detail {

// Leaves the square [min, min + cells)^2 at the first line the ray crosses, moving 'key' to the
// cell the ray enters next. Returns the time of that crossing.
inline double leaveSquare(const RayParam& ray, CellKey min, std::int64_t cells, CellKey& key) {
  const double tx = ray.exitTime(0, min.x, cells);
  const double ty = ray.exitTime(1, min.y, cells);
  const double t = std::min(tx, ty);
  if (t == RayParam::kNever) return t;
  if (cells == 1) {
    // One cell: the axis that does not exit has its next line later than t, so it stays
    // (what indexAt() would answer, without asking it): the Amanatides-Woo step.
    if (tx <= t) key.x += ray.step(0);
    if (ty <= t) key.y += ray.step(1);
    return t;
  }
  const std::int64_t x = tx <= t ? (ray.step(0) > 0 ? min.x + cells : std::int64_t{min.x} - 1)
                                 : ray.indexAt(0, t, key.x);
  const std::int64_t y = ty <= t ? (ray.step(1) > 0 ? min.y + cells : std::int64_t{min.y} - 1)
                                 : ray.indexAt(1, t, key.y);
  key = CellKey{static_cast<std::int32_t>(x), static_cast<std::int32_t>(y)};
  return t;
}

}  // namespace detail

// Calls visit(CellKey, t_enter, t_exit) for every finest cell of 'lattice' that the segment
// from -> to touches, in order. Nothing is visited when an end is not finite.
template <class Visit>
void forEachCellOnRay(const Lattice& lattice, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                      Visit&& visit) {
  const RayParam ray(lattice, from, to);
  if (!ray.valid() || !lattice.tryKeyAt(to)) return;
  CellKey key = ray.startKey();
  for (double t = 0.0;;) {
    CellKey next = key;
    const double t_exit = detail::leaveSquare(ray, key, 1, next);
    if (!visit(key, t, std::min(t_exit, 1.0)) || t_exit > 1.0) return;
    key = next;
    t = t_exit;
  }
}

// Calls visit(CellKey, t_enter, t_exit, bool last) for the finest cells of 'span' along the ray,
// from its entry cell until the ray leaves the leaf or passes 't_end' ('last' is true for the
// cell that holds the point at 't_end'). Returns false if visit stopped.
template <class Visit>
bool walkFinestInside(const RayParam& ray, const RaySpan& span, double t_end, Visit&& visit) {
  CellKey key = span.entry_key;
  for (double t = span.t_enter; span.containsKey(key);) {
    CellKey next = key;
    const double t_exit = detail::leaveSquare(ray, key, 1, next);
    const bool last = t_exit > t_end;
    if (!visit(key, t, std::min(t_exit, t_end), last)) return false;
    if (last) return true;
    key = next;
    t = t_exit;
  }
  return true;
}

// Calls visit(const RaySpan&) for each cell of 'grid' the segment touches, in order.
template <class Visit>
void walkRay(const UniformGrid& grid, const RayParam& ray, Visit&& visit) {
  if (!ray.valid()) return;
  const auto clipped = ray.clip(grid.bounds());
  if (!clipped) return;
  const auto [t0, t1] = *clipped;
  CellKey key = ray.keyAt(t0, ray.startKey());
  bool entered = false;
  for (double t = t0;;) {
    CellKey next = key;
    const double t_exit = detail::leaveSquare(ray, key, 1, next);
    if (grid.contains(key)) {
      entered = true;
      RaySpan span{key, 1, grid.logOdds(key), t, std::min(t_exit, t1), key, t_exit > t1 && t1 >= 1.0};
      if (!visit(span)) return;
    } else if (entered) {
      return;  // Rounding took the walk out of the grid at its border.
    }
    if (t_exit > t1) return;
    key = next;
    t = t_exit;
  }
}

// Calls visit(const RaySpan&) for each leaf of 'grid' the segment touches, in order.
template <int N, class Visit>
void walkRay(const AdaptiveGrid<N>& grid, const RayParam& ray, Visit&& visit) {
  if (!ray.valid()) return;
  const auto clipped = ray.clip(grid.bounds());
  if (!clipped) return;
  const auto [t0, t1] = *clipped;
  auto accessor = grid.accessor();
  CellKey key = ray.keyAt(t0, ray.startKey());
  bool entered = false;
  for (double t = t0;;) {
    if (!grid.contains(key)) {
      if (entered) return;
      // Rounding put the clipped start just outside: step to the next cell.
      CellKey next = key;
      const double t_exit = detail::leaveSquare(ray, key, 1, next);
      if (t_exit > t1) return;
      key = next;
      t = t_exit;
      continue;
    }
    entered = true;
    const LogOdds value = accessor.logOdds(key);
    const CellKey min = accessor.leafMinKey();
    const std::int64_t cells = accessor.leafCells();
    CellKey next = key;
    const double t_exit = detail::leaveSquare(ray, min, cells, next);
    RaySpan span{min, cells, value, t, std::min(t_exit, t1), key, t_exit > t1 && t1 >= 1.0};
    if (!visit(span) || t_exit > t1) return;
    key = next;
    t = t_exit;
  }
}

template <class Map, class Visit>
void walkRay(const Map& map, const Eigen::Vector2d& from, const Eigen::Vector2d& to, Visit&& visit) {
  walkRay(map, RayParam(map.lattice(), from, to), visit);
}

}  // namespace agm
