#pragma once
// The scans every benchmark maps: recorded once (from the simulator or a real log) and kept in
// memory, so the benchmarks measure mapping, not simulation or parsing.

#include "agm/core/grid_config.hpp"
#include "agm/sensor/laser_scan.hpp"
#include "agm/sensor/scan_inserter.hpp"

#include <string>
#include <vector>

namespace agm::bench {

struct Dataset {
  std::string name;
  std::vector<ScanRecord> records;
  Eigen::Vector2d origin{0.0, 0.0};  // The map's a x b, from the world or the log's poses.
  Eigen::Vector2d size{0.0, 0.0};
  double robot_size = 0.42;
  InsertOptions options;             // How no-return readings are treated.
  std::size_t beams = 0;             // Readings in all records.
  double simulated_seconds = 0.0;

  // The config of a map of this dataset at 'resolution' (0: the paper's rule for side k).
  [[nodiscard]] GridConfig config(double resolution, int k = 3) const;
};

// Simulates the world file at 'path' once (true poses; no-returns cleared to range_max).
[[nodiscard]] Dataset simulatedDataset(const std::string& path);
// Reads a CARMEN log once (no-returns skipped, as agm's CLI does by default).
[[nodiscard]] Dataset carmenDataset(const std::string& name, const std::string& path);

// Cached by name: a world of worlds/ ("office50", "small_room", ...) or a shared log:
// "intel", "freiburg079", "aces" (ACES building, long range) or "campus" (Freiburg campus).
[[nodiscard]] const Dataset& dataset(const std::string& name);

}  // namespace agm::bench
