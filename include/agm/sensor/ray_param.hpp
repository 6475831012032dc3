#pragma once
// The arithmetic of walking a segment through a lattice of square cells.
//
// The segment is p(t) = from + t (to - from), t in [0, 1]. Along each axis the lattice lines
// are x = origin + b * resolution for integer b, and the time the segment crosses line b is
// computed by one formula, timeAt(). The cell the walk is in at time t is, per axis, the
// start cell moved once for every line crossed at a time <= t (a tie on both axes moves
// diagonally, as dense sampling of the segment would). Because every walker (the flat
// Amanatides-Woo walk, the tree's leaf-by-leaf walk, and the finest walk inside one leaf)
// asks these same questions, they agree cell for cell however they jump.

#include "agm/core/cell_key.hpp"
#include "agm/core/lattice.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>

namespace agm {

class RayParam {
 public:
  static constexpr double kNever = std::numeric_limits<double>::infinity();

  RayParam(const Lattice& lattice, const Eigen::Vector2d& from, const Eigen::Vector2d& to)
      : RayParam(lattice, from, to, lattice.tryKeyAt(from)) {}
  // The same, for a caller that already holds the start's key (a scan's rays all start in one
  // cell): 'start' must be lattice.tryKeyAt(from).
  RayParam(const Lattice& lattice, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
           std::optional<CellKey> start)
      : origin_(lattice.origin()),
        resolution_(lattice.resolution()),
        inverse_resolution_(1.0 / lattice.resolution()),
        from_(from),
        delta_(to - from) {
    start_ = start ? *start : CellKey{};
    valid_ = start.has_value() && std::isfinite(to.x()) && std::isfinite(to.y());
    for (int axis = 0; axis < 2; ++axis) {
      step_[axis] = delta_[axis] > 0.0 ? 1 : (delta_[axis] < 0.0 ? -1 : 0);
      inverse_[axis] = step_[axis] != 0 ? 1.0 / delta_[axis] : 0.0;
      time_base_[axis] = step_[axis] != 0 ? (origin_[axis] - from_[axis]) * inverse_[axis] : kNever;
      time_scale_[axis] = step_[axis] != 0 ? resolution_ * inverse_[axis] : 0.0;
      // A displacement so small that dividing by it overflows (a denormal 1e-323 m) would give
      // infinite times, and inf - inf is NaN: such an axis is taken as parallel, crossing no
      // line, the same for every walker.
      if (step_[axis] != 0 && !(std::isfinite(inverse_[axis]) && std::isfinite(time_base_[axis]) &&
                                std::isfinite(time_scale_[axis]))) {
        step_[axis] = 0;
        inverse_[axis] = 0.0;
        time_base_[axis] = kNever;
        time_scale_[axis] = 0.0;
      }
      // timeAt() without a branch: a parallel axis never crosses a line.
      exit_offset_[axis] = step_[axis] > 0 ? 1 : 0;
    }
  }

  // False when an end is not finite or too far for a 32-bit key: walk nothing then.
  [[nodiscard]] bool valid() const { return valid_; }
  [[nodiscard]] const Eigen::Vector2d& from() const { return from_; }
  [[nodiscard]] const Eigen::Vector2d& delta() const { return delta_; }
  [[nodiscard]] double length() const { return delta_.norm(); }
  [[nodiscard]] int step(int axis) const { return step_[axis]; }
  [[nodiscard]] CellKey startKey() const { return start_; }

  // The time the segment crosses lattice line 'line' of 'axis' (kNever if parallel to it).
  [[nodiscard]] double timeAt(int axis, std::int64_t line) const {
    return timeAtLine(axis, static_cast<double>(line));
  }
  // The same, for a line index held as a double (exact below 2^53): the cell walks keep their
  // next lines that way, saving a conversion a step, and get bit-identical times.
  [[nodiscard]] double timeAtLine(int axis, double line) const {
    return time_base_[axis] + line * time_scale_[axis];
  }

  // The line a walk in cell 'index' crosses next along 'axis'.
  [[nodiscard]] std::int64_t nextLine(int axis, std::int64_t index) const {
    return step_[axis] > 0 ? index + 1 : index;
  }
  // The time a walk leaves the square of 'cells' cells whose minimum cell index is 'min', along
  // 'axis'.
  [[nodiscard]] double exitTime(int axis, std::int64_t min, std::int64_t cells) const {
    return timeAt(axis, min + cells * exit_offset_[axis]);
  }

  // The cell index along 'axis' at time 't': the start index moved once per line crossed at a
  // time <= t. 'hint' is an index the walk has already reached by time t (the start index
  // always qualifies); the search starts from an estimate (the start index at t = 0, else a
  // floor()) and corrects it.
  [[nodiscard]] std::int64_t indexAt(int axis, double t, std::int64_t hint) const {
    const int s = step_[axis];
    if (s == 0) return hint;
    // At t = 0 the position is 'from' (a -0 may come back +0, which floors the same), whose
    // floor() the start key already holds (Lattice::tryKeyAt's formula): a walk starting
    // inside the map begins there without one.
    std::int64_t index = axis == 0 ? start_.x : start_.y;
    if (t != 0.0) {
      const double position = from_[axis] + t * delta_[axis];
      index = static_cast<std::int64_t>(std::floor((position - origin_[axis]) * inverse_resolution_));
    }
    // Never behind the hint.
    if ((index - hint) * s < 0) index = hint;
    // Forward while the next line is crossed by time t; back while this cell's entry line is not.
    while (timeAt(axis, nextLine(axis, index)) <= t) index += s;
    while (index != hint && timeAt(axis, nextLine(axis, index - s)) > t) index -= s;
    return index;
  }
  [[nodiscard]] CellKey keyAt(double t, CellKey hint) const {
    return {static_cast<std::int32_t>(indexAt(0, t, hint.x)),
            static_cast<std::int32_t>(indexAt(1, t, hint.y))};
  }

  // The times [t0, t1] within [0, 1] the segment spends inside 'box', or nullopt (slab test).
  [[nodiscard]] std::optional<std::pair<double, double>> clip(const Eigen::AlignedBox2d& box) const {
    double t0 = 0.0, t1 = 1.0;
    for (int axis = 0; axis < 2; ++axis) {
      if (step_[axis] == 0) {
        if (from_[axis] < box.min()[axis] || from_[axis] > box.max()[axis]) return std::nullopt;
        continue;
      }
      double a = (box.min()[axis] - from_[axis]) * inverse_[axis];
      double b = (box.max()[axis] - from_[axis]) * inverse_[axis];
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    if (t0 > t1) return std::nullopt;
    return std::make_pair(t0, t1);
  }

 private:
  Eigen::Vector2d origin_;
  double resolution_;
  double inverse_resolution_;
  Eigen::Vector2d from_;
  Eigen::Vector2d delta_;
  CellKey start_;
  bool valid_ = false;
  int step_[2] = {0, 0};
  double inverse_[2] = {0.0, 0.0};
  double time_base_[2] = {kNever, kNever};
  double time_scale_[2] = {0.0, 0.0};
  std::int64_t exit_offset_[2] = {0, 0};
};

}  // namespace agm
