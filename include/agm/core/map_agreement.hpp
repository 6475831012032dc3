#pragma once
// How closely a map matches a flat grid fed the same data: the figure every comparison of
// map types (tests, CLI, benchmarks) reports.

#include "agm/core/uniform_grid.hpp"

#include <Eigen/Core>

#include <cstddef>

namespace agm {

// The fraction of 'reference's known (free or occupied) cells where 'occupancy(key, centre)'
// gives the same class; 1 when 'reference' knows no cell.
template <class OccupancyAt>
[[nodiscard]] double agreementWith(const UniformGrid& reference, OccupancyAt&& occupancy) {
  std::size_t known = 0, same = 0;
  reference.forEachCell([&](CellKey key, LogOdds value) {
    const Occupancy expected = reference.rules().classify(value);
    if (expected == Occupancy::Unknown) return;
    ++known;
    same += occupancy(key, reference.lattice().centreOf(key)) == expected;
  });
  return known == 0 ? 1.0 : static_cast<double>(same) / static_cast<double>(known);
}

// The same for any agm map with occupancy(CellKey) on the reference's lattice.
template <class Map>
[[nodiscard]] double agreementWithMap(const UniformGrid& reference, const Map& map) {
  return agreementWith(reference, [&](CellKey key, const Eigen::Vector2d&) { return map.occupancy(key); });
}

}  // namespace agm
