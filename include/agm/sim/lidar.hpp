#pragma once
// A 2D lidar that measures a Box2D world: one b2World::RayCast a beam, keeping the closest
// hit, with Gaussian range and bearing noise (the paper's R).

#include "agm/sensor/laser_scan.hpp"
#include "agm/sensor/pose2d.hpp"
#include "agm/sim/random.hpp"
#include "agm/sim/world.hpp"

#include <box2d/box2d.h>

#include <Eigen/Core>

#include <optional>

namespace agm::sim {

class Lidar {
 public:
  explicit Lidar(const LidarConfig& config) : config_(config) {}

  [[nodiscard]] const LidarConfig& config() const { return config_; }

  // Distance from 'origin' along the map-frame 'direction' (radians) to the first fixture that
  // does not belong to 'ignore' (may be null), or nothing when none lies within range_max.
  [[nodiscard]] std::optional<double> castRay(const b2World& world, const Eigen::Vector2d& origin,
                                              double direction, const b2Body* ignore) const;

  // One sweep taken by a robot at 'robot_pose' (the sensor sits at config().mounting on it),
  // never hitting the robot's own 'body'. With 'rng' null the scan is exact; otherwise each
  // beam is cast at its bearing plus bearing noise and its range gets range noise, and the
  // scan reports the nominal bearings, as a real lidar does. Beams without a hit, and noisy
  // ranges at or beyond range_max, read range_max.
  [[nodiscard]] LaserScan scan(const b2World& world, const Pose2D& robot_pose,
                               const b2Body* body, Rng* rng) const;

 private:
  LidarConfig config_;
};

}  // namespace agm::sim
