#pragma once
// Updating a tree's finest cells along a ray while walking it (the scan inserter's misses).
//
// walkRay(AdaptiveGrid) only reads, so a miss found by it went through a cursor that looked
// the cell up again from its ancestors and settled the tree after every cell. updateAlongRay()
// walks the same leaves in the same order with the same crossing times (ray_param.hpp), so the
// same cells get the same updates, but it edits the tree as it goes (AdaptiveGrid's
// "structure edits"): a leaf the update would change is split where the ray enters it and
// walked into; the finest cells of a block are stepped through and written in place in one
// tight loop with no tree code between cells; and each node the walk changed
// is settled (merged, or its summary refreshed) once, when the walk leaves it. A leaf the
// update cannot change (for misses: a free leaf clamped at the minimum) is passed in one step.
//
// A scan's rays all start in the robot's cell, so a TreeRayUpdater remembers the descent from
// the root to it and starts the next ray there, not at the root, until a merge (the grid's
// structure epoch) may have released a block on it. Use one updater per scan and grid.

#include "agm/core/adaptive_grid.hpp"
#include "agm/sensor/ray_param.hpp"
#include "agm/sensor/ray_traversal.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

namespace agm {


template <int N>
class TreeRayUpdater {
 public:
  explicit TreeRayUpdater(AdaptiveGrid<N>& grid) : grid_(&grid) {}

  // Walks 'ray' through the grid (clipped to it), leaf by leaf. affects(LogOdds) says whether
  // the update may change a cell holding that value: a leaf where it is false is passed whole;
  // a larger leaf where it is true is split and walked into; a finest cell where it is true is
  // given update(CellKey, LogOdds old) -> LogOdds new. Returns the leaves and finest cells
  // stepped through. If a split throws (the node budget), the tree is settled before the error
  // goes on, so it stays fully merged with true summaries.
  template <class Affects, class Update>
  std::size_t update(const RayParam& ray, Affects&& affects, Update&& update);

 private:
  struct Frame {
    Node node;     // An inner node on the way down ...
    CellKey min;   // ... its square's minimum cell ...
    int cx, cy;    // ... the child the ray is in ...
    bool edited;   // ... and whether anything below it changed since the walk entered it.
  };
  using Stack = std::array<Frame, AdaptiveGrid<N>::kMaxDepth + 1>;

  // Fills stack_ from the root (an inner node) towards the finest cell 'key', as deep as the
  // tree's inner nodes go, from the remembered descent when it is still good; returns the
  // deepest level filled.
  int descendTo(CellKey key);

  AdaptiveGrid<N>* grid_;
  Stack stack_;
  // The remembered descent: stack_'s first start_levels_ frames as they were, for start_key_,
  // in epoch start_epoch_.
  Stack start_;
  int start_levels_ = 0;
  CellKey start_key_{0, 0};
  std::uint64_t start_epoch_ = 0;
};

template <int N>
int TreeRayUpdater<N>::descendTo(CellKey key) {
  constexpr int k = AdaptiveGrid<N>::kSide;
  AdaptiveGrid<N>& grid = *grid_;
  if (start_levels_ > 0 && start_key_ == key && start_epoch_ == grid.structureEpoch()) {
    std::copy_n(start_.begin(), start_levels_, stack_.begin());
    return start_levels_ - 1;
  }
  Node node = grid.rootNode();
  CellKey min = grid.rootMinKey();
  int level = 0;
  for (;; ++level) {
    const std::int64_t c = grid.levelCells(level + 1);
    const int cx = AdaptiveGrid<N>::childIndex(std::int64_t{key.x} - min.x, c);
    const int cy = AdaptiveGrid<N>::childIndex(std::int64_t{key.y} - min.y, c);
    stack_[static_cast<std::size_t>(level)] = Frame{node, min, cx, cy, false};
    if (level + 1 == grid.depth()) break;
    const Node child = grid.childOf(node, level, cy * k + cx);
    if (child.isLeaf()) break;
    min = CellKey{static_cast<std::int32_t>(min.x + cx * c), static_cast<std::int32_t>(min.y + cy * c)};
    node = child;
  }
  start_levels_ = level + 1;
  std::copy_n(stack_.begin(), start_levels_, start_.begin());
  start_key_ = key;
  start_epoch_ = grid.structureEpoch();
  return level;
}

template <int N>
template <class Affects, class Update>
std::size_t TreeRayUpdater<N>::update(const RayParam& ray, Affects&& affects, Update&& update) {
  constexpr int k = AdaptiveGrid<N>::kSide;
  AdaptiveGrid<N>& grid = *grid_;
  Stack& stack = stack_;
  if (!ray.valid()) return 0;
  const auto clipped = ray.clip(grid.bounds());
  if (!clipped) return 0;
  const double t1 = clipped->second;
  double t = clipped->first;
  CellKey key = ray.keyAt(t, ray.startKey());
  // Rounding may put the clipped start just outside: step to the next cell (as walkRay does).
  while (!grid.contains(key)) {
    const double t_exit = detail::leaveCell(ray, key);
    if (t_exit > t1) return 0;
    t = t_exit;
  }
  const int depth = grid.depth();
  if (depth == 0) {  // The map is one finest cell.
    const LogOdds old = grid.rootNode().value();
    if (affects(old)) grid.set(key, update(key, old));
    return 1;
  }
  const bool root_split = grid.rootNode().isLeaf();
  if (root_split) {
    if (!affects(grid.rootNode().value())) return 1;
    grid.splitRoot();
  }
  int level = descendTo(key);
  stack[0].edited = root_split;
  std::size_t steps = 0;
  const int sx = ray.step(0), sy = ray.step(1);
  // Until the first step, the walk descends towards 'key' (as walkRay's first descent does);
  // after it, towards where the ray enters each node.
  bool first_descent = true;
  // Settles the node of stack[at], which the walk is leaving, into its parent's slot.
  auto settle = [&](int at) AGM_LAMBDA_INLINE {
    Frame& frame = stack[static_cast<std::size_t>(at)];
    if (!frame.edited) return;
    frame.edited = false;
    if (at == 0) {
      grid.settleRoot();
      return;
    }
    Frame& parent = stack[static_cast<std::size_t>(at - 1)];
    if (grid.settleChild(parent.node, at - 1, parent.cy * k + parent.cx, frame.min)) parent.edited = true;
  };
  auto settleAll = [&] {
    for (; level >= 0; --level) settle(level);
  };
  // Moves to the next child after a step of (dx, dy) children; a step out of a node's square
  // is the parent's step. False when the ray left the root.
  auto stepOn = [&](int dx, int dy) AGM_LAMBDA_INLINE {
    first_descent = false;
    for (;;) {
      Frame& frame = stack[static_cast<std::size_t>(level)];
      if (detail::stepChild<k>(frame, dx, dy)) return true;
      settle(level);
      if (--level < 0) return false;
    }
  };

  try {
    for (;;) {
      Frame& frame = stack[static_cast<std::size_t>(level)];
      if (level + 1 == depth) {
        // The finest cells of one block, stepped through with their next lines as doubles
        // (CellStepper's arithmetic, so the times are bit-identical to every other walk).
        FinestBlock<N>& cells = grid.finestCells(frame.node);
        double line_x = static_cast<double>(ray.nextLine(0, std::int64_t{frame.min.x} + frame.cx));
        double line_y = static_cast<double>(ray.nextLine(1, std::int64_t{frame.min.y} + frame.cy));
        int dx, dy;
        for (;;) {
          ++steps;
          const int i = frame.cy * k + frame.cx;
          const LogOdds cell = cells.get(i);
          if (affects(cell)) {
            const LogOdds next = update(CellKey{frame.min.x + frame.cx, frame.min.y + frame.cy}, cell);
            if (next != cell) {
              cells.set(i, next);
              frame.edited = true;
            }
          }
          const double tx = ray.timeAtLine(0, line_x);
          const double ty = ray.timeAtLine(1, line_y);
          const double t_exit = std::min(tx, ty);
          if (t_exit > t1) {
            settleAll();
            return steps;
          }
          t = t_exit;
          dx = tx <= t_exit ? sx : 0;
          dy = ty <= t_exit ? sy : 0;
          const int nx = frame.cx + dx, ny = frame.cy + dy;
          if (nx < 0 || nx >= k || ny < 0 || ny >= k) break;
          frame.cx = nx;
          frame.cy = ny;
          line_x += dx;
          line_y += dy;
        }
        if (!stepOn(dx, dy)) return steps;
        continue;
      }
      const std::int64_t c = grid.levelCells(level + 1);
      const CellKey min{static_cast<std::int32_t>(frame.min.x + frame.cx * c),
                        static_cast<std::int32_t>(frame.min.y + frame.cy * c)};
      const int i = frame.cy * k + frame.cx;
      Node child = grid.childOf(frame.node, level, i);
      bool split = false;
      if (child.isLeaf()) {
        if (!affects(child.value())) {
          ++steps;
          const double tx = ray.exitTime(0, min.x, c);
          const double ty = ray.exitTime(1, min.y, c);
          const double t_exit = std::min(tx, ty);
          if (t_exit > t1) {
            settleAll();
            return steps;
          }
          t = t_exit;
          if (!stepOn(tx <= t_exit ? sx : 0, ty <= t_exit ? sy : 0)) return steps;
          continue;
        }
        // Split and walked into; settled when the walk leaves it, merging it back if nothing
        // in it changed after all (the ray's cells there were updated earlier in the scan).
        child = grid.splitChild(frame.node, level, i, min);
        split = true;
      }
      const std::int64_t g = c / k;
      const int cx = first_descent ? AdaptiveGrid<N>::childIndex(std::int64_t{key.x} - min.x, g)
                                   : detail::childAt<k>(ray, 0, t, min.x, g);
      const int cy = first_descent ? AdaptiveGrid<N>::childIndex(std::int64_t{key.y} - min.y, g)
                                   : detail::childAt<k>(ray, 1, t, min.y, g);
      stack[static_cast<std::size_t>(level + 1)] = Frame{child, min, cx, cy, split};
      ++level;
    }
  } catch (...) {
    settleAll();
    throw;
  }
}

// One ray: TreeRayUpdater<N>(grid).update(ray, affects, update).
template <int N, class Affects, class Update>
std::size_t updateAlongRay(AdaptiveGrid<N>& grid, const RayParam& ray, Affects&& affects, Update&& update) {
  return TreeRayUpdater<N>(grid).update(ray, affects, update);
}

}  // namespace agm
