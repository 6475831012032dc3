#pragma once
// An AdaptiveGrid to and from a ROS map_server map (RosMap, see ros_map.hpp).
//
// Export draws the finest cells over the map's a x b as map_saver does: 0 occupied, 254
// free, 205 unknown. Import gives each pixel's finest cell the clamp maximum (occupied), the
// clamp minimum (free) or nothing (unknown), classified by the map's own YAML thresholds.
// Export after import therefore gives back a trinary map pixel for pixel, and any map the
// same classification under its own thresholds.

#include "agm/core/adaptive_grid.hpp"
#include "agm/core/log_odds.hpp"
#include "agm/io/ros_map.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>

namespace agm::io {

// The most pixels toRosMap() makes (one a finest cell): a 16384 x 16384 image, 256 MiB.
inline constexpr std::int64_t kMaxRosPixels = std::int64_t{1} << 28;

// The map_server picture of 'grid': one pixel per finest cell over config().origin ..
// origin + size (ceil(a / resolution) x ceil(b / resolution) pixels), origin and resolution
// from the grid, negate 0, mode trinary.
//
// The thresholds are the grid's OccupancyParams (occupied_thresh = occupied_threshold,
// free_thresh = free_threshold) when those classify the pixel values 0, 254 and 205 as the
// classes they were written for; otherwise map_saver's 0.65 (occupied) or 0.196 (free)
// replaces the one that does not. The pixels already hold the grid's classes, so the YAML's
// thresholds only have to read the three grey levels back, and e.g. the grid's default free
// threshold 0.25 would read unknown's 205 (p = 50/255 = 0.196) as free. writeRosMap writes
// map_saver's thresholds to the YAML in any case; both classify 0/254/205 the same way.
template <int N>
[[nodiscard]] RosMap toRosMap(const AdaptiveGrid<N>& grid);

// A tree of the map's extent: origin (origin_x, origin_y), size (width x height pixels) *
// resolution, finest cells of the map's resolution, and 'occupancy' as its OccupancyParams.
// Each pixel's cell is set by map.classify(): occupied to the clamp maximum, free to the clamp
// minimum, unknown stays unknown. The tree is compacted, so memoryBytes() is its true size.
// Throws agm::Error for an empty or non-8-bit image, a non-positive resolution, a non-zero
// yaw, or 'occupancy' whose clamp range does not classify as free and occupied.
// 'progress', when given, is called with (rows read, rows) as the image goes into the tree.
template <int N>
[[nodiscard]] AdaptiveGrid<N> fromRosMap(const RosMap& map, const OccupancyParams& occupancy = {},
                                         const std::function<void(std::size_t, std::size_t)>& progress = {});

// A tree's storage beside the uniform float grid of the same a x b and resolution.
struct StorageComparison {
  std::size_t uniform_bytes = 0;  // ceil(a / res) * ceil(b / res) cells * sizeof(float).
  std::size_t tree_bytes = 0;     // AdaptiveGrid::memoryBytes().
  [[nodiscard]] double ratio() const {
    return tree_bytes == 0 ? 0.0 : static_cast<double>(uniform_bytes) / static_cast<double>(tree_bytes);
  }
};

// How much smaller 'grid' is than the uniform grid of its config (call compact() first for
// the tree's true size; fromRosMap does).
template <int N>
[[nodiscard]] StorageComparison compareStorage(const AdaptiveGrid<N>& grid);

}  // namespace agm::io
