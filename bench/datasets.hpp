#pragma once
// The scans every benchmark maps: recorded once (from the simulator or a real log) and kept in
// memory, so the benchmarks measure mapping, not simulation or parsing.

#include "agm/core/grid_config.hpp"
#include "agm/mapping/mapping_run.hpp"

#include <string>
#include <vector>

namespace agm::bench {

// A run held in memory, with its name and reading count for the benchmarks' labels.
struct Dataset : mapping::MappingRun {
  std::string name;
  std::size_t beams = 0;  // Readings in all records.

  // The config of a map of this dataset at 'resolution' (0: the paper's rule for side k), its
  // origin on a multiple of the cell, so that cells line up with OctoMap's (whose keys count
  // from 0) and every map compared shares one lattice.
  [[nodiscard]] GridConfig config(double resolution, int k = 3) const {
    return MappingRun::config(resolution, k, /*snap_origin=*/true);
  }
};

// Simulates the world file at 'path' once (true poses; no-returns cleared to range_max).
[[nodiscard]] Dataset simulatedDataset(const std::string& path);
// Reads a CARMEN log once (no-returns skipped, as agm's CLI does by default); the extent is the
// box of its poses and returns plus half a metre, so no map of it grows.
[[nodiscard]] Dataset carmenDataset(const std::string& name, const std::string& path);

// Cached by name: a world of worlds/ ("office50", "small_room", ...) or a shared log:
// "intel", "freiburg079", "aces" (ACES building, long range) or "campus" (Freiburg campus).
[[nodiscard]] const Dataset& dataset(const std::string& name);

}  // namespace agm::bench
