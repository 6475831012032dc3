#pragma once
// Walking a segment through a map, cell by cell, in order from its start to its end.
//
// - forEachCellOnRay(lattice, from, to, visit): every finest cell, unbounded (Amanatides-Woo).
// - walkRay(UniformGrid, ...): the finest cells inside the grid.
// - walkRay(AdaptiveGrid<N>, ...): the tree's leaves at their own size, so a ray through a
//   free leaf of 9 x 9 cells costs one step, not nine. It walks the tree top down with a
//   descent stack: inside a node it steps from child to child with the Amanatides-Woo rule at
//   the children's size, descends into an inner child at the grandchild the ray enters, and
//   climbs when the ray leaves a node, carrying the step to the parent. No step searches the
//   tree from the root, and every crossing time comes from ray_param.hpp's one formula. With
//   an 'enter' test on inner nodes' summaries it passes a subtree it need not look into (for
//   castRay: one holding no occupied cell) as one step too.
// - walkFinestInside(...): the finest cells of one leaf along the ray, the same cells the flat
//   walk would visit there.
// Visitors return true to go on and false to stop. Rays starting or ending outside a map are
// clipped to it; zero-length rays visit the one cell that holds them.

#include "agm/core/adaptive_grid.hpp"
#include "agm/core/always_inline.hpp"
#include "agm/core/uniform_grid.hpp"
#include "agm/sensor/ray_param.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

namespace agm {

// One step of a map walk: a leaf (a single finest cell in a flat grid), or a subtree the walk
// did not enter (see 'summary'), and when the ray is in it.
struct RaySpan {
  CellKey min_key;          // The square's minimum finest cell.
  std::int64_t cells = 1;   // Its side in finest cells.
  LogOdds value;            // A leaf's value.
  double t_enter = 0.0;     // Segment parameter where the ray enters (or starts in) the leaf ...
  double t_exit = 0.0;      // ... and leaves it (or ends in it), in [0, 1].
  bool ends_inside = false; // True for the last span of a walk that reached the segment's end.
  // Non-zero when the span is a whole subtree the walk did not enter (walkRay's 'enter' said
  // no): the kinds of space it holds (Summary bits); 'value' is then unknown, not its cells'.
  std::uint8_t summary = 0;

  [[nodiscard]] bool containsKey(CellKey key) const {
    return key.x >= min_key.x && key.y >= min_key.y && key.x - min_key.x < cells &&
           key.y - min_key.y < cells;
  }
};

namespace detail {

// The one-cell step of every walk: leaves the cell 'key' at the first line the ray crosses.
AGM_ALWAYS_INLINE double leaveCell(const RayParam& ray, CellKey& key) {
  const double tx = ray.exitTime(0, key.x, 1);
  const double ty = ray.exitTime(1, key.y, 1);
  const double t = std::min(tx, ty);
  // The axis that does not exit has its next line later than t, so it stays (what indexAt()
  // would answer, without asking it): the Amanatides-Woo step.
  if (tx <= t) key.x += ray.step(0);
  if (ty <= t) key.y += ray.step(1);
  return t;
}

// The one-cell walk's state: the cell, the next line the ray crosses on each axis (as a
// double, see RayParam::timeAtLine) and when it crosses it. step() is leaveCell() without
// converting an index a step, and works out an axis's next crossing only when it moves along
// that axis, a comparison deciding each step: computing both times and their minimum at
// every step, UniformGrid's insertion took 1.10x to 1.15x its time now, and its castRay 1.15x
// to 1.24x (side by side, bench/README.md). The times are the same formula's, so every walk
// still visits the same cells to the bit.
class CellStepper {
 public:
  CellStepper(const RayParam& ray, CellKey key)
      : ray_(&ray), key_(key),
        line_x_(static_cast<double>(ray.nextLine(0, key.x))),
        line_y_(static_cast<double>(ray.nextLine(1, key.y))),
        step_x_(ray.step(0)), step_y_(ray.step(1)), line_step_x_(step_x_), line_step_y_(step_y_),
        time_x_(ray.timeAtLine(0, line_x_)), time_y_(ray.timeAtLine(1, line_y_)) {}

  [[nodiscard]] CellKey key() const { return key_; }
  // Moves to the next cell; returns the time the ray leaves the current one.
  AGM_MEMBER_INLINE double step() {
    if (time_x_ < time_y_) return stepAlong<0>();
    if (time_y_ < time_x_) return stepAlong<1>();
    ++diagonals_;  // Rare: a corner crossed exactly (or no line ahead on either axis).
    const double t = time_x_;
    (void)stepAlong<0>();
    (void)stepAlong<1>();
    return t;
  }
  // The steps so far that moved along both axes at once.
  [[nodiscard]] std::size_t diagonals() const { return diagonals_; }

 private:
  // One cell on along 'kAxis'; returns when the ray left the cell.
  template <int kAxis>
  AGM_MEMBER_INLINE double stepAlong() {
    double& time = kAxis == 0 ? time_x_ : time_y_;
    double& line = kAxis == 0 ? line_x_ : line_y_;
    const double t = time;
    (kAxis == 0 ? key_.x : key_.y) += kAxis == 0 ? step_x_ : step_y_;
    line += kAxis == 0 ? line_step_x_ : line_step_y_;
    time = ray_->timeAtLine(kAxis, line);
    return t;
  }

  const RayParam* ray_;
  CellKey key_;
  double line_x_, line_y_;
  int step_x_, step_y_;
  double line_step_x_, line_step_y_;
  double time_x_, time_y_;  // When the ray crosses line_x_ and line_y_: the next step's times.
  std::size_t diagonals_ = 0;
};

// Leaves the square [min, min + cells)^2 at the first line the ray crosses, moving 'key' (on
// entry: a cell the walk has reached in the square) to the cell the ray enters next. Returns
// the time of that crossing.
AGM_ALWAYS_INLINE double leaveSquare(const RayParam& ray, CellKey min, std::int64_t cells, CellKey& key) {
  const double tx = ray.exitTime(0, min.x, cells);
  const double ty = ray.exitTime(1, min.y, cells);
  const double t = std::min(tx, ty);
  if (t == RayParam::kNever) return t;
  if (cells == 1) {
    key = min;
    return leaveCell(ray, key);
  }
  const std::int64_t x = tx <= t ? (ray.step(0) > 0 ? min.x + cells : std::int64_t{min.x} - 1)
                                 : ray.indexAt(0, t, key.x);
  const std::int64_t y = ty <= t ? (ray.step(1) > 0 ? min.y + cells : std::int64_t{min.y} - 1)
                                 : ray.indexAt(1, t, key.y);
  key = CellKey{static_cast<std::int32_t>(x), static_cast<std::int32_t>(y)};
  return t;
}

}  // namespace detail

namespace detail {
// A cell of 'span' the walk has reached by t_enter, as RayParam::indexAt() wants its hint: the
// corner the ray enters from (on an axis the ray does not move along, the start's index).
inline CellKey nearCorner(const RayParam& ray, const RaySpan& span) {
  auto axis = [&](int a, std::int32_t min, std::int32_t start) {
    const int step = ray.step(a);
    return step == 0 ? start : step > 0 ? min : static_cast<std::int32_t>(min + span.cells - 1);
  };
  return {axis(0, span.min_key.x, ray.startKey().x), axis(1, span.min_key.y, ray.startKey().y)};
}
}  // namespace detail

// The finest cell of 'span' the ray is in at span.t_enter (computed, not stored: a walk through
// free space never needs it).
inline CellKey entryKey(const RayParam& ray, const RaySpan& span) {
  if (span.cells == 1) return span.min_key;
  return ray.keyAt(span.t_enter, detail::nearCorner(ray, span));
}

// Calls visit(CellKey, t_enter, t_exit) for every finest cell of 'lattice' that the segment
// from -> to touches, in order. Nothing is visited when an end is not finite.
template <class Visit>
void forEachCellOnRay(const Lattice& lattice, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                      Visit&& visit) {
  const RayParam ray(lattice, from, to);
  if (!ray.valid() || !lattice.tryKeyAt(to)) return;
  detail::CellStepper stepper(ray, ray.startKey());
  for (double t = 0.0;;) {
    const CellKey key = stepper.key();
    const double t_exit = stepper.step();
    if (!visit(key, t, std::min(t_exit, 1.0)) || t_exit > 1.0) return;
    t = t_exit;
  }
}

// Calls visit(CellKey, t_enter, t_exit, bool last) for the finest cells of 'span' along the ray,
// from its entry cell until the ray leaves the leaf or passes 't_end' ('last' is true for the
// cell that holds the point at 't_end'). Returns false if visit stopped.
template <class Visit>
bool walkFinestInside(const RayParam& ray, const RaySpan& span, double t_end, Visit&& visit) {
  detail::CellStepper stepper(ray, entryKey(ray, span));
  for (double t = span.t_enter; span.containsKey(stepper.key());) {
    const CellKey key = stepper.key();
    const double t_exit = stepper.step();
    const bool last = t_exit > t_end;
    if (!visit(key, t, std::min(t_exit, t_end), last)) return false;
    if (last) return true;
    t = t_exit;
  }
  return true;
}

// Calls visit(CellKey, t_enter, t_exit, bool last) for each cell of 'grid' the segment touches,
// in order ('last': the walk reached the segment's end there), without reading the cells.
// Returns how many cells it visited.
//
// Always inlined: as a call of its own (as g++ 12 compiled the scan inserter's), the visitor's
// captures were loaded through the closure at every cell, and UniformGrid's insertion took
// 1.05x to 1.14x its time (side by side, bench/README.md). The count is worked out from the
// first and last cells and the diagonal steps, not counted a cell at a time: a counter the
// compiler keeps on the stack (as it did in agm_table1) is a store and a load in every step's
// chain of dependencies.
template <class Visit>
AGM_ALWAYS_INLINE std::size_t walkGridCells(const UniformGrid& grid, const RayParam& ray, Visit&& visit) {
  if (!ray.valid()) return 0;
  const auto clipped = ray.clip(grid.bounds());
  if (!clipped) return 0;
  const auto [t0, t1] = *clipped;
  detail::CellStepper stepper(ray, ray.keyAt(t0, ray.startKey()));
  double t = t0;
  CellKey key = stepper.key();
  // Rounding may start the clipped walk just outside the grid.
  while (!grid.contains(key)) {
    const double t_exit = stepper.step();
    if (t_exit > t1) return 0;
    t = t_exit;
    key = stepper.key();
  }
  const CellKey first = key;
  const std::size_t first_diagonals = stepper.diagonals();
  // The cells from 'first' to 'last', both included, when 'diagonals' steps had been diagonal
  // by 'last': the walk moves monotonically, one cell along one axis a step or along both on a
  // diagonal step.
  auto cellsTo = [&](CellKey last, std::size_t diagonals) {
    return static_cast<std::size_t>(std::abs(std::int64_t{last.x} - first.x) + std::abs(std::int64_t{last.y} - first.y)) +
           1 - (diagonals - first_diagonals);
  };
  for (;;) {
    const std::size_t diagonals = stepper.diagonals();
    const double t_exit = stepper.step();
    if (!visit(key, t, std::min(t_exit, t1), t_exit > t1 && t1 >= 1.0) || t_exit > t1) return cellsTo(key, diagonals);
    t = t_exit;
    const CellKey next = stepper.key();
    if (!grid.contains(next)) return cellsTo(key, diagonals);  // Rounding took the walk out at the border.
    key = next;
  }
}

// walkGridCells for a visit that needs only each cell and the time the ray enters it, until it
// returns false (castRay): the same cells, without each cell's exit time, the last flag or the
// count, which castRay's loop on the flat grid paid for at every step. Its start repeats
// walkGridCells's on purpose: shared through a helper returning the stepper, the benchmark
// binary's code moved and the textbook grid's own insertion loop, which calls neither, ran
// 1.09x to 1.22x slower side by side (a baseline slowed by the layout would flatter agm).
template <class Visit>
AGM_ALWAYS_INLINE void walkGridCellsUntil(const UniformGrid& grid, const RayParam& ray, Visit&& visit) {
  if (!ray.valid()) return;
  const auto clipped = ray.clip(grid.bounds());
  if (!clipped) return;
  const auto [t0, t1] = *clipped;
  detail::CellStepper stepper(ray, ray.keyAt(t0, ray.startKey()));
  double t = t0;
  while (!grid.contains(stepper.key())) {  // Rounding may start the clipped walk just outside.
    t = stepper.step();
    if (t > t1) return;
  }
  for (;;) {
    if (!visit(stepper.key(), t)) return;
    t = stepper.step();
    if (t > t1 || !grid.contains(stepper.key())) return;
  }
}

// Calls visit(const RaySpan&) for each cell of 'grid' the segment touches, in order.
template <class Visit>
void walkRay(const UniformGrid& grid, const RayParam& ray, Visit&& visit) {
  walkGridCells(grid, ray, [&](CellKey key, double t_enter, double t_exit, bool last) {
    return visit(RaySpan{key, 1, grid.logOddsContained(key), t_enter, t_exit, last});
  });
}

namespace detail {
// Moves the child (cx, cy) of a k x k node by (dx, dy) children. True when it stays inside the
// node; else (dx, dy) becomes the step the parent takes (each -1, 0 or 1). It takes the walk's
// frame, not references to its two fields: that form made the writing walk 6-14% slower.
template <int kSide, class Frame>
AGM_ALWAYS_INLINE bool stepChild(Frame& frame, int& dx, int& dy) {
  frame.cx += dx;
  frame.cy += dy;
  dx = frame.cx < 0 ? -1 : (frame.cx >= kSide ? 1 : 0);
  dy = frame.cy < 0 ? -1 : (frame.cy >= kSide ? 1 : 0);
  return dx == 0 && dy == 0;
}

// The child (0..k-1) of a square of k children of side 'child_cells' starting at line 'min'
// that the ray is in at time 't' along 'axis', when it entered the square at 't' or before:
// the count of the square's inner lines crossed by then (RayParam::indexAt's rule, at the
// children's size).
template <int kSide>
AGM_ALWAYS_INLINE int childAt(const RayParam& ray, int axis, double t, std::int64_t min, std::int64_t child_cells) {
  const int step = ray.step(axis);
  if (step == 0) {
    const std::int64_t offset = (axis == 0 ? ray.startKey().x : ray.startKey().y) - min;
    return static_cast<int>(std::clamp<std::int64_t>(offset / child_cells, 0, kSide - 1));
  }
  int crossed = 0;
  for (int j = 1; j < kSide; ++j) crossed += ray.timeAt(axis, min + j * child_cells) <= t;
  return step > 0 ? crossed : kSide - 1 - crossed;
}
}  // namespace detail

// Calls visit(const RaySpan&) for each leaf of 'grid' the segment touches (and each subtree
// 'enter' declines), in order.
//
// The visitor may update the grid (through a cursor, in the leaf it is given): a leaf it splits
// is walked on as the square it was; when an update merges blocks (the grid's structure epoch
// moves), the walk finds its place again from the root. (The scan inserter's misses no longer
// go this way but through TreeRayUpdater, which edits the tree as it walks.)
//
// enter(std::uint8_t summary) says whether to walk into an inner node whose subtree holds the
// kinds of space 'summary' (Summary bits); one it says no to is visited as one span carrying
// that summary (a query that stops only at occupied cells passes a subtree of free and unknown
// cells in one step). The visitor must not update the grid when 'enter' can say no.
template <int N, class Visit, class Enter>
void walkRay(const AdaptiveGrid<N>& grid, const RayParam& ray, Visit&& visit, Enter&& enter) {
  constexpr int k = AdaptiveGrid<N>::kSide;
  if (!ray.valid()) return;
  const auto clipped = ray.clip(grid.bounds());
  if (!clipped) return;
  // Not a structured binding: the lambdas below use t1, which C++17 does not let them capture.
  const double t0 = clipped->first, t1 = clipped->second;
  CellKey key = ray.keyAt(t0, ray.startKey());
  double t = t0;
  // Rounding may put the clipped start just outside: step to the next cell.
  while (!grid.contains(key)) {
    const double t_exit = detail::leaveCell(ray, key);
    if (t_exit > t1) return;
    t = t_exit;
  }

  struct Frame {
    Node node;    // An inner node on the way down ...
    CellKey min;  // ... its square's minimum cell ...
    int cx, cy;   // ... and the child the ray is in.
  };
  std::array<Frame, AdaptiveGrid<N>::kMaxDepth + 1> stack;
  int level = 0;
  // Fills the stack from the root down to the leaf (or subtree not entered) holding 'at'.
  // False when the root is a leaf or not entered.
  auto descendFromRoot = [&](CellKey at) {
    Node node = grid.rootNode();
    CellKey min = grid.rootMinKey();
    if (node.isInner() && !enter(node.summary())) return false;
    for (level = 0; node.isInner(); ++level) {
      const std::int64_t c = grid.levelCells(level + 1);
      const int cx = AdaptiveGrid<N>::childIndex(std::int64_t{at.x} - min.x, c);
      const int cy = AdaptiveGrid<N>::childIndex(std::int64_t{at.y} - min.y, c);
      stack[static_cast<std::size_t>(level)] = Frame{node, min, cx, cy};
      const Node child = grid.childOf(node, level, cy * k + cx);
      if (child.isLeaf() || !enter(child.summary())) return true;
      min = CellKey{static_cast<std::int32_t>(min.x + cx * c), static_cast<std::int32_t>(min.y + cy * c)};
      node = child;
    }
    return false;
  };
  // The whole map is one leaf (or a root not entered): one span.
  auto visitRoot = [&] {
    const CellKey min = grid.rootMinKey();
    const std::int64_t c = grid.rootCells();
    CellKey next = key;
    const double t_exit = detail::leaveSquare(ray, min, c, next);
    const Node root = grid.rootNode();
    visit(RaySpan{min, c, root.isLeaf() ? root.value() : LogOdds::unknown(), t, std::min(t_exit, t1),
                  t_exit > t1 && t1 >= 1.0, root.isLeaf() ? std::uint8_t{0} : root.summary()});
  };
  if (!descendFromRoot(key)) return visitRoot();

  const int sx = ray.step(0), sy = ray.step(1);
  for (;;) {
    const Frame& frame = stack[static_cast<std::size_t>(level)];
    const std::int64_t c = grid.levelCells(level + 1);
    const CellKey min{static_cast<std::int32_t>(frame.min.x + frame.cx * c),
                      static_cast<std::int32_t>(frame.min.y + frame.cy * c)};
    const Node child = grid.childOf(frame.node, level, frame.cy * k + frame.cx);
    if (child.isInner() && enter(child.summary())) {
      const std::int64_t g = c / k;
      stack[static_cast<std::size_t>(level + 1)] =
          Frame{child, min, detail::childAt<k>(ray, 0, t, min.x, g), detail::childAt<k>(ray, 1, t, min.y, g)};
      ++level;
      continue;
    }
    const double tx = ray.exitTime(0, min.x, c);
    const double ty = ray.exitTime(1, min.y, c);
    const double t_exit = std::min(tx, ty);
    const std::uint64_t epoch = grid.structureEpoch();
    const RaySpan span{min, c, child.isLeaf() ? child.value() : LogOdds::unknown(), t, std::min(t_exit, t1),
                       t_exit > t1 && t1 >= 1.0, child.isLeaf() ? std::uint8_t{0} : child.summary()};
    if (!visit(span) || t_exit > t1) return;
    if (grid.structureEpoch() != epoch) {
      // A merge may have released blocks on the stack: find the next leaf from the root.
      key = detail::nearCorner(ray, span);
      t = detail::leaveSquare(ray, min, c, key);
      if (!grid.contains(key)) return;
      if (!descendFromRoot(key)) return visitRoot();
      continue;
    }
    t = t_exit;
    // Step to the next child; a step out of a node's square is the parent's step.
    int dx = tx <= t_exit ? sx : 0;
    int dy = ty <= t_exit ? sy : 0;
    for (;;) {
      Frame& f = stack[static_cast<std::size_t>(level)];
      if (detail::stepChild<k>(f, dx, dy)) break;
      if (--level < 0) return;  // The ray left the root.
    }
  }
}

// Every inner node entered: every leaf visited.
template <int N, class Visit>
void walkRay(const AdaptiveGrid<N>& grid, const RayParam& ray, Visit&& visit) {
  walkRay(grid, ray, visit, [](std::uint8_t) { return true; });
}
// A flat grid has no subtrees: 'enter' is never asked.
template <class Visit, class Enter>
void walkRay(const UniformGrid& grid, const RayParam& ray, Visit&& visit, Enter&&) {
  walkRay(grid, ray, visit);
}

template <class Map, class Visit>
void walkRay(const Map& map, const Eigen::Vector2d& from, const Eigen::Vector2d& to, Visit&& visit) {
  walkRay(map, RayParam(map.lattice(), from, to), visit);
}

}  // namespace agm
