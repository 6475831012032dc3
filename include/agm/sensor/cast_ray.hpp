#pragma once
// castRay: the first occupied cell along a ray, the query of localisation and of simulated
// range sensors. On a tree, leaves and whole subtrees holding no cell the ray stops at (their
// summaries say so) are passed in one step.

#include "agm/core/node.hpp"
#include "agm/core/occupancy.hpp"
#include "agm/sensor/ray_traversal.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <optional>
#include <type_traits>

namespace agm {

struct RayHit {
  CellKey key;             // The first occupied finest cell.
  double distance = 0.0;   // From the ray's origin to where it enters that cell, metres.
  Eigen::Vector2d point;   // That entry point.
};

struct CastOptions {
  bool unknown_is_occupied = false;  // Stop at unknown cells too (a conservative planner's choice).
};

// The first occupied cell within 'max_range' of 'origin' along 'direction' (need not be unit
// length, must not be zero), or nullopt. A ray starting in an occupied cell hits at 0.
template <class Map>
[[nodiscard]] std::optional<RayHit> castRay(const Map& map, const Eigen::Vector2d& origin,
                                            const Eigen::Vector2d& direction, double max_range,
                                            CastOptions options = CastOptions()) {
  const double norm = direction.norm();
  if (!(norm > 0.0) || !std::isfinite(norm) || !(max_range >= 0.0) || !std::isfinite(max_range)) {
    return std::nullopt;
  }
  const Eigen::Vector2d end = origin + direction * (max_range / norm);
  const RayParam ray(map.lattice(), origin, end);
  std::optional<RayHit> hit;
  auto stopsAt = [&](Occupancy kind) {
    return kind == Occupancy::Occupied || (options.unknown_is_occupied && kind == Occupancy::Unknown);
  };
  auto hitAt = [&](CellKey key, double t_enter) {
    hit = RayHit{key, t_enter * max_range, ray.from() + t_enter * ray.delta()};
    return false;  // The walk stops here.
  };
  if constexpr (std::is_same_v<Map, UniformGrid>) {
    // The flat grid's cells classified as stored (UniformGrid::cellOccupancy) in the walk's own
    // loop, with no span made and no value decoded a cell: 1.03x to 1.16x faster, side by side
    // (bench/README.md). Its walk (walkGridCellsUntil) times each line crossing with the
    // formula every map's walk shares, where the textbook adds a step to the last crossing.
    const float* cells = map.cells().data();
    walkGridCellsUntil(map, ray, [&](CellKey key, double t_enter) {
      return !stopsAt(map.cellOccupancy(cells[map.cellIndex(key)])) || hitAt(key, t_enter);
    });
  } else {
    // A subtree that holds no cell the ray stops at is passed in one step, by its summary.
    const std::uint8_t stops = Summary::kOccupied | (options.unknown_is_occupied ? Summary::kUnknown : 0);
    walkRay(
        map, ray,
        [&](const RaySpan& span) {
          if (span.summary != 0) return true;  // A subtree not entered: nothing here stops the ray.
          return !stopsAt(map.rules().classify(span.value)) || hitAt(entryKey(ray, span), span.t_enter);
        },
        [&](std::uint8_t summary) { return (summary & stops) != 0; });
  }
  return hit;
}

}  // namespace agm
