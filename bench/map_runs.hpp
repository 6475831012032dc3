#pragma once
// Building each kind of map from a Dataset, and what the benchmarks and Table 1 report of it.

#include "agm/core/adaptive_grid.hpp"
#include "agm/core/map_agreement.hpp"
#include "agm/core/uniform_grid.hpp"
#include "agm/mapping/insert_run.hpp"
#include "datasets.hpp"
#include "octomap_slice.hpp"
#include "textbook_grid.hpp"

#include <cstddef>
#include <memory>
#include <string>

namespace agm::bench {

// Inserts every record of 'data' (true poses) into 'map' with the beam model.
template <class Map>
InsertStats insertAll(Map& map, const Dataset& data) {
  return mapping::insertAll(map, data.records, BeamModel(), data.insert);
}
void insertAll(OctomapSlice& map, const Dataset& data);
void insertAll(TextbookGrid& map, const Dataset& data);
// The cells of UniformGrid(data.config(resolution)), for a textbook grid over the same ones.
// Worked out once, outside the timed loop: making the UniformGrid to read them allocates and
// fills a whole grid, which the baseline's own time must not include.
[[nodiscard]] TextbookShape textbookShape(const Dataset& data, double resolution);

// Maps of 'data' at 'resolution' (0: the paper's rule with k = 3), built once and cached, for
// the query benchmarks and the agreement figures.
const UniformGrid& builtUniform(const std::string& name, double resolution);
const TextbookGrid& builtTextbook(const std::string& name, double resolution);
template <int N>
const AdaptiveGrid<N>& builtTree(const std::string& name, double resolution);  // N = 4, 9
const OctomapSlice& builtOctomap(const std::string& name, double resolution);

// File sizes of a map stored the ways agm::io stores it.
struct FileSizes {
  std::size_t lossless = 0;          // .agm with every leaf's log-odds.
  std::size_t max_likelihood = 0;    // .agm with only the tree's shape and classes.
};
template <int N>
FileSizes agmFileSizes(const AdaptiveGrid<N>& map);
std::size_t uniformRawBytes(const UniformGrid& grid);  // Header plus a float per cell.
std::size_t uniformPgmBytes(const UniformGrid& grid);  // As a ROS map_server PGM.

}  // namespace agm::bench
