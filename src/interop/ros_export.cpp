#include "agm/io/ros_export.hpp"

#include "agm/core/error.hpp"
#include "agm/io/format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace agm::io {
namespace {

// Finest cells along one side of an a x b map, by UniformGrid's rule (a relative tolerance,
// so 99.2 m / 0.05 m is 1984 cells despite rounding).
std::int64_t cellsAlong(double metres, double resolution) {
  return static_cast<std::int64_t>(std::ceil(metres / resolution * (1.0 - 1e-12)));
}

// Whether thresholds 'occupied' and 'free' make RosMap::classify read map_saver's three grey
// levels back as the classes they stand for. Asked of classify itself, so the answer follows
// its exact comparisons (strict, on (255 - v) / 255).
bool readsTrinaryBack(double occupied, double free) {
  RosMap probe;
  probe.occupied_thresh = occupied;
  probe.free_thresh = free;
  probe.image = cv::Mat(1, 3, CV_8UC1);
  const Occupancy kinds[3] = {Occupancy::Occupied, Occupancy::Free, Occupancy::Unknown};
  for (int i = 0; i < 3; ++i) probe.image.at<std::uint8_t>(0, i) = mapSaverValue(kinds[i]);
  for (int i = 0; i < 3; ++i) {
    if (probe.classify(i, 0) != kinds[i]) return false;
  }
  return true;
}

}  // namespace

template <int N>
RosMap toRosMap(const AdaptiveGrid<N>& grid) {
  const GridConfig& config = grid.config();
  const double res = grid.resolution();
  const std::int64_t cols = cellsAlong(config.size.x(), res);
  const std::int64_t rows = cellsAlong(config.size.y(), res);
  // One pixel a finest cell: a 146-byte file can describe a 1,500 m all-free map at 5 cm,
  // 30000 x 30000 pixels, so the size is checked before the image is allocated.
  if (cols * rows > kMaxRosPixels) {
    throw Error("toRosMap: the map is " + std::to_string(cols) + " x " + std::to_string(rows) +
                " cells of " + shortestNumber(res) + " m, more than the 2^28 pixels (256 MiB) agm "
                "writes as one ROS map image; expected a smaller map or a coarser resolution");
  }
  RosMap map;
  map.resolution = res;
  map.origin_x = config.origin.x();
  map.origin_y = config.origin.y();
  map.origin_yaw = 0.0;
  map.negate = false;
  map.mode = "trinary";
  // Keep the grid's thresholds where they read the three grey levels back correctly; see the
  // header for why e.g. the default free threshold 0.25 cannot be kept.
  const OccupancyParams& p = config.occupancy;
  map.occupied_thresh = readsTrinaryBack(p.occupied_threshold, 0.196) ? p.occupied_threshold : 0.65;
  map.free_thresh = readsTrinaryBack(map.occupied_thresh, p.free_threshold) ? p.free_threshold : 0.196;

  const int width = static_cast<int>(cols), height = static_cast<int>(rows);
  map.image = cv::Mat(height, width, CV_8UC1, cv::Scalar(mapSaverValue(Occupancy::Unknown)));
  const Eigen::AlignedBox2d box(config.origin, config.origin + Eigen::Vector2d(res * width, res * height));
  // The picture starts unknown; only observed leaves are painted, clipped to the picture.
  grid.forEachLeafIn(box, [&](const LeafInfo<N>& leaf) {
    if (leaf.occupancy == Occupancy::Unknown) return;
    const std::int64_t x0 = std::max<std::int64_t>(leaf.min_key.x, 0);
    const std::int64_t y0 = std::max<std::int64_t>(leaf.min_key.y, 0);
    const std::int64_t x1 = std::min<std::int64_t>(leaf.min_key.x + leaf.cells, width);
    const std::int64_t y1 = std::min<std::int64_t>(leaf.min_key.y + leaf.cells, height);
    if (x0 >= x1 || y0 >= y1) return;
    // Row 0 of the picture is the top (maximum y).
    const cv::Rect rect(static_cast<int>(x0), static_cast<int>(height - y1),
                        static_cast<int>(x1 - x0), static_cast<int>(y1 - y0));
    map.image(rect).setTo(cv::Scalar(mapSaverValue(leaf.occupancy)));
  });
  return map;
}

template <int N>
AdaptiveGrid<N> fromRosMap(const RosMap& map, const OccupancyParams& occupancy,
                           const std::function<void(std::size_t, std::size_t)>& progress) {
  const std::string name = map.yaml_path.empty() ? std::string("the map") : "'" + map.yaml_path + "'";
  if (map.image.empty() || map.image.type() != CV_8UC1) {
    throw Error("fromRosMap(" + name + "): expected a non-empty 8-bit single-channel image");
  }
  if (!(map.resolution > 0.0) || !std::isfinite(map.resolution)) {
    throw Error("fromRosMap(" + name + "): expected a positive resolution, got " +
                shortestNumber(map.resolution));
  }
  if (std::abs(map.origin_yaw) > 1e-9) {
    throw Error("fromRosMap(" + name + "): expected a yaw of 0 (agm grids are axis-aligned), got " +
                shortestNumber(map.origin_yaw));
  }
  GridConfig config;
  config.origin = {map.origin_x, map.origin_y};
  config.size = {map.width() * map.resolution, map.height() * map.resolution};
  config.resolution = map.resolution;
  config.occupancy = occupancy;
  AdaptiveGrid<N> grid(config);
  const OccupancyRules& rules = grid.rules();
  const LogOdds occupied = rules.clampMax(), free = rules.clampMin();
  if (rules.classify(occupied) != Occupancy::Occupied || rules.classify(free) != Occupancy::Free) {
    throw Error("fromRosMap(" + name + "): the clamp range [" + shortestNumber(occupancy.clamp_min) +
                ", " + shortestNumber(occupancy.clamp_max) +
                "] must reach the free and occupied thresholds, or imported cells would change class");
  }
  // One set() per observed pixel: the tree starts as one unknown leaf, so unknown pixels cost
  // nothing, and a set() that leaves a value unchanged returns at once.
  for (int row = 0; row < map.height(); ++row) {
    for (int col = 0; col < map.width(); ++col) {
      const Occupancy kind = map.classify(col, row);
      if (kind == Occupancy::Unknown) continue;
      grid.set(CellKey{col, row}, kind == Occupancy::Occupied ? occupied : free);
    }
    if (progress) progress(static_cast<std::size_t>(row) + 1, static_cast<std::size_t>(map.height()));
  }
  grid.compact();
  return grid;
}

template <int N>
StorageComparison compareStorage(const AdaptiveGrid<N>& grid) {
  const GridConfig& config = grid.config();
  StorageComparison result;
  result.uniform_bytes = static_cast<std::size_t>(cellsAlong(config.size.x(), grid.resolution()) *
                                                  cellsAlong(config.size.y(), grid.resolution())) *
                         sizeof(float);
  result.tree_bytes = grid.memoryBytes();
  return result;
}

#define AGM_INSTANTIATE(N)                                                             \
  template RosMap toRosMap<N>(const AdaptiveGrid<N>&);                                 \
  template AdaptiveGrid<N> fromRosMap<N>(const RosMap&, const OccupancyParams&,       \
                                         const std::function<void(std::size_t, std::size_t)>&); \
  template StorageComparison compareStorage<N>(const AdaptiveGrid<N>&);
AGM_INSTANTIATE(4)
AGM_INSTANTIATE(9)
AGM_INSTANTIATE(16)
#undef AGM_INSTANTIATE

}  // namespace agm::io
