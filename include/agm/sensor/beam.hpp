#pragma once
// One laser beam as an inverse sensor model sees it, and the concept every model meets.
//
// An inverse sensor model is any class with
//   static constexpr bool kFreeCellsOnlyLower;  // freeCell() never raises a cell's value
//   static constexpr bool kUniformDeltas;       // optional: the same two deltas everywhere
//   LogOddsDelta freeCell(const Beam&, const Eigen::Vector2d& cell_centre) const;
//   LogOddsDelta hitCell(const Beam&, const Eigen::Vector2d& cell_centre) const;
// freeCell() is asked for each cell the beam crosses before its end, hitCell() for the cell
// of its end when the beam has a return. The inserter is a template over the model, so there
// is no virtual call on the hot path; when kFreeCellsOnlyLower holds, a leaf already clamped
// at the minimum is skipped whole instead of being walked cell by cell.

#include <Eigen/Core>

namespace agm {

struct Beam {
  Eigen::Vector2d origin;      // The sensor's position, map frame.
  Eigen::Vector2d end;         // The reading's end point (or the end of free space).
  double range = 0.0;          // The reading, metres (the free length for a no-return beam).
  double bearing = 0.0;        // The beam's direction in the map frame, radians.
  double angular_width = 0.0;  // The angle between neighbouring beams, radians.
  double range_min = 0.0;      // The sensor's minimum range, metres.
  bool has_return = true;      // False for a no-return beam cleared as free space.
};

}  // namespace agm
