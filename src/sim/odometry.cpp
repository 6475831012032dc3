#include "agm/sim/odometry.hpp"

#include <cmath>

namespace agm::sim {

Odometry::Odometry(const OdometryNoise& noise, double wheel_base, const Pose2D& start,
                   std::uint64_t seed)
    : noise_(noise), wheel_base_(wheel_base), last_true_(start), pose_(start), rng_(seed) {}

double Odometry::wheelTravel(const Pose2D& delta, double wheel_base) {
  const double half_turn = 0.5 * wheel_base * delta.theta;
  // A differential drive has no sideways motion; any that contacts caused rolls no wheel.
  return 0.5 * (std::abs(delta.x - half_turn) + std::abs(delta.x + half_turn));
}

Pose2D Odometry::update(const Pose2D& true_pose) {
  const Pose2D delta = relativePose(last_true_, true_pose);
  last_true_ = true_pose;
  // Variance grows linearly with travel, so the drift does not depend on how often this runs.
  const double root_travel = std::sqrt(wheelTravel(delta, wheel_base_));
  const double k = noise_.scale * root_travel;
  // All three draws happen every time, keeping the stream aligned whatever the noise.
  const double nx = rng_.normal(k * noise_.sigma_along);
  const double ny = rng_.normal(k * noise_.sigma_across);
  const double nt = rng_.normal(k * noise_.sigma_theta);
  pose_ = pose_.compose({delta.x + nx, delta.y + ny, delta.theta + nt});
  return pose_;
}

}  // namespace agm::sim
