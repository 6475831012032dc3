#include "octomap_slice.hpp"

#include <octomap/OcTree.h>

#include <cmath>
#include <sstream>

namespace agm::bench {

struct OctomapSlice::Impl {
  explicit Impl(double resolution) : tree(resolution) {}
  octomap::OcTree tree;
  double resolution() const { return tree.getResolution(); }
};

OctomapSlice::OctomapSlice(double resolution, OccupancyParams params)
    : impl_(std::make_unique<Impl>(resolution)), params_(params) {
  auto& tree = impl_->tree;
  tree.setProbHit(kDefaultHitProbability);
  tree.setProbMiss(kDefaultMissProbability);
  tree.setClampingThresMin(params.clamp_min);
  tree.setClampingThresMax(params.clamp_max);
  tree.setOccupancyThres(0.5);
}

OctomapSlice::~OctomapSlice() = default;

void OctomapSlice::insertScan(const Pose2D& pose, const LaserScan& scan, const InsertOptions& options) {
  const Pose2D sensor = pose.compose(scan.mounting);
  const double free_length = options.no_return_free_length < 0.0
                                 ? -1.0
                                 : std::min(options.no_return_free_length, scan.range_max);
  octomap::Pointcloud cloud;
  cloud.reserve(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) {
    double range = scan.ranges[i];
    if (std::isnan(range) || range < scan.range_min) continue;
    if (range >= scan.range_max) {
      if (free_length < 0.0) continue;
      range = free_length;  // Past maxrange below: OctoMap clears it without a hit.
    }
    const double bearing = sensor.theta + scan.angle(i);
    cloud.push_back(static_cast<float>(sensor.x + range * std::cos(bearing)),
                    static_cast<float>(sensor.y + range * std::sin(bearing)), 0.0f);
  }
  // Hits are below range_max; only the no-return points lie at free_length, beyond maxrange.
  const double maxrange = free_length < 0.0 ? -1.0 : free_length - 1e-4;
  impl_->tree.insertPointCloud(cloud, octomap::point3d(static_cast<float>(sensor.x),
                                                       static_cast<float>(sensor.y), 0.0f),
                               maxrange, /*lazy_eval=*/false, /*discretize=*/false);
}

Occupancy OctomapSlice::occupancy(double x, double y) const {
  const auto* node = impl_->tree.search(x, y, impl_->resolution() / 2);
  if (node == nullptr) return Occupancy::Unknown;
  // The same quantised comparison agm uses, so equal beliefs classify alike.
  return OccupancyRules(params_).classify(LogOdds::fromValue(node->getLogOdds()));
}

std::size_t OctomapSlice::memoryBytes() const { return impl_->tree.memoryUsage(); }
std::size_t OctomapSlice::nodeCount() const { return impl_->tree.size(); }
std::size_t OctomapSlice::leafCount() const { return impl_->tree.getNumLeafNodes(); }

std::size_t OctomapSlice::binaryBytes() const {
  std::ostringstream out;
  impl_->tree.writeBinaryConst(out);
  return out.str().size();
}

std::size_t OctomapSlice::fullBytes() const {
  std::ostringstream out;
  impl_->tree.write(out);
  return out.str().size();
}

}  // namespace agm::bench
