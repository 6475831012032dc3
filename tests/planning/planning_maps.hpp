#pragma once
// Generated maps for the planning tests: walls with doorways and boxes on a free floor, the
// same cells set in a tree and in a flat grid.

#include "agm/core/adaptive_grid.hpp"
#include "agm/core/uniform_grid.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <random>
#include <vector>

namespace agm::test {

struct PlanningMaps {
  GridConfig config;
  std::vector<Occupancy> cells;  // Row-major over the flat grid.
  std::int32_t width = 0, height = 0;
  AdaptiveGrid<9> tree9;
  AdaptiveGrid<4> tree4;
  UniformGrid flat;

  explicit PlanningMaps(const GridConfig& c) : config(c), tree9(c), tree4(c), flat(c) {
    width = flat.width();
    height = flat.height();
    cells.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), Occupancy::Free);
  }
  Occupancy& at(std::int32_t x, std::int32_t y) {
    return cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
  }
  void fill(std::int32_t x0, std::int32_t y0, std::int32_t x1, std::int32_t y1, Occupancy kind) {
    for (std::int32_t y = std::max(0, y0); y <= std::min(height - 1, y1); ++y) {
      for (std::int32_t x = std::max(0, x0); x <= std::min(width - 1, x1); ++x) at(x, y) = kind;
    }
  }
  // Writes the cells into the three maps.
  void commit() {
    const LogOdds free = LogOdds::fromProbability(0.12), occupied = LogOdds::fromProbability(0.97);
    for (std::int32_t y = 0; y < height; ++y) {
      for (std::int32_t x = 0; x < width; ++x) {
        const Occupancy kind = at(x, y);
        const LogOdds value = kind == Occupancy::Free ? free : kind == Occupancy::Occupied ? occupied : LogOdds::unknown();
        tree9.set(CellKey{x, y}, value);
        tree4.set(CellKey{x, y}, value);
        flat.set(CellKey{x, y}, value);
      }
    }
  }
};

// A 'size' m square floor at 'resolution' with an outer wall, a few inner walls with doorways,
// random boxes and an unknown patch, drawn from 'seed'.
inline PlanningMaps generatedMap(unsigned seed, double size = 20.0, double resolution = 0.1) {
  GridConfig config;
  config.size = {size, size};
  config.resolution = resolution;
  PlanningMaps maps(config);
  std::mt19937 rng(seed);
  const std::int32_t w = maps.width, h = maps.height;
  auto uniform = [&](std::int32_t lo, std::int32_t hi) { return std::uniform_int_distribution<std::int32_t>(lo, hi)(rng); };
  const std::int32_t wall = std::max<std::int32_t>(1, static_cast<std::int32_t>(0.1 / resolution + 0.5));
  maps.fill(0, 0, w - 1, wall - 1, Occupancy::Occupied);
  maps.fill(0, h - wall, w - 1, h - 1, Occupancy::Occupied);
  maps.fill(0, 0, wall - 1, h - 1, Occupancy::Occupied);
  maps.fill(w - wall, 0, w - 1, h - 1, Occupancy::Occupied);
  const std::int32_t door = static_cast<std::int32_t>(1.0 / resolution);
  for (int i = 0; i < 3; ++i) {  // Walls across the floor, each with two doorways.
    const bool vertical = (i + static_cast<int>(seed)) % 2 == 0;
    const std::int32_t at = uniform(w / 5, 4 * w / 5);
    const std::int32_t d1 = uniform(wall, w / 2 - door), d2 = uniform(w / 2, w - door - wall);
    for (std::int32_t s = 0; s < w; ++s) {
      if ((s >= d1 && s < d1 + door) || (s >= d2 && s < d2 + door)) continue;
      for (std::int32_t t = 0; t < wall; ++t) {
        if (vertical) maps.at(at + t, std::min(s, h - 1)) = Occupancy::Occupied;
        else maps.at(std::min(s, w - 1), at + t) = Occupancy::Occupied;
      }
    }
  }
  for (int i = 0; i < 12; ++i) {  // Boxes up to 1.5 m.
    const std::int32_t x = uniform(0, w - 1), y = uniform(0, h - 1);
    const std::int32_t bw = uniform(1, static_cast<std::int32_t>(1.5 / resolution));
    const std::int32_t bh = uniform(1, static_cast<std::int32_t>(1.5 / resolution));
    maps.fill(x, y, x + bw, y + bh, Occupancy::Occupied);
  }
  const std::int32_t ux = uniform(0, w - 20), uy = uniform(0, h - 20);
  maps.fill(ux, uy, ux + 15, uy + 15, Occupancy::Unknown);
  maps.commit();
  return maps;
}

}  // namespace agm::test
