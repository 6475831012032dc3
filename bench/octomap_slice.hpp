#pragma once
// The baseline a user would pick instead of agm: OctoMap's octree with every point at z = 0
// (a quadtree slice of a 3D map), fed the same scans the way OctoMap users do it.
// OctoMap's headers stay in the .cpp.

#include "agm/core/log_odds.hpp"
#include "agm/core/occupancy.hpp"
#include "agm/sensor/laser_scan.hpp"
#include "agm/sensor/scan_inserter.hpp"

#include <cstddef>
#include <memory>

namespace agm::bench {

class OctomapSlice {
 public:
  // OctoMap's sensor model and clamping set to agm's defaults, so the maps are comparable.
  explicit OctomapSlice(double resolution, OccupancyParams params = OccupancyParams());
  ~OctomapSlice();
  OctomapSlice(const OctomapSlice&) = delete;
  OctomapSlice& operator=(const OctomapSlice&) = delete;

  // One scan through OcTree::insertPointCloud with the sensor origin; no-return readings
  // become free space only (points past maxrange), or are skipped, as 'options' says.
  void insertScan(const Pose2D& pose, const LaserScan& scan, const InsertOptions& options);

  // The occupancy of the voxel holding (x, y, 0), classified by agm's thresholds.
  [[nodiscard]] Occupancy occupancy(double x, double y) const;

  [[nodiscard]] std::size_t memoryBytes() const;   // OcTree::memoryUsage()
  [[nodiscard]] std::size_t nodeCount() const;     // OcTree::size()
  [[nodiscard]] std::size_t leafCount() const;     // OcTree::getNumLeafNodes()
  [[nodiscard]] std::size_t binaryBytes() const;   // .bt: writeBinaryConst()
  [[nodiscard]] std::size_t fullBytes() const;     // .ot: write()

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  OccupancyParams params_;
};

}  // namespace agm::bench
