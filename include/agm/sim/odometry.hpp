#pragma once
// Simulated wheel odometry: the true motion between two readings plus drift drawn from the
// OdometryNoise model (world.hpp), integrated into a dead-reckoned pose.

#include "agm/sensor/pose2d.hpp"
#include "agm/sim/random.hpp"
#include "agm/sim/world.hpp"

#include <cstdint>

namespace agm::sim {

class Odometry {
 public:
  // Starts at 'start' (odometry and truth agree there). 'wheel_base' converts turning into
  // wheel travel; 'seed' feeds this odometry's own generator.
  Odometry(const OdometryNoise& noise, double wheel_base, const Pose2D& start,
           std::uint64_t seed);

  // Takes the robot's true pose now, adds the noisy increment since the previous call (or
  // since 'start') to the odometry pose and returns it.
  Pose2D update(const Pose2D& true_pose);

  [[nodiscard]] const Pose2D& pose() const { return pose_; }

  // The mean distance the two wheels roll for the increment 'delta' (robot frame):
  // (|s_left| + |s_right|) / 2 with s = forward -/+ wheel_base / 2 * turn.
  [[nodiscard]] static double wheelTravel(const Pose2D& delta, double wheel_base);

 private:
  OdometryNoise noise_;
  double wheel_base_;
  Pose2D last_true_;
  Pose2D pose_;
  Rng rng_;
};

}  // namespace agm::sim
