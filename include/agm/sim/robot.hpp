#pragma once
// The robot: a dynamic Box2D circle driven as a differential drive. Each physics step it
// takes a velocity command, limited by the robot's top speeds and accelerations, and Box2D
// moves it and stops it at whatever it runs into.

#include "agm/sensor/pose2d.hpp"
#include "agm/sim/waypoint_follower.hpp"
#include "agm/sim/world.hpp"

#include <box2d/box2d.h>

namespace agm::sim {

class DiffDriveRobot {
 public:
  // Adds the robot at 'config.start' to 'world', which must outlive it.
  DiffDriveRobot(b2World& world, const RobotConfig& config);

  DiffDriveRobot(const DiffDriveRobot&) = delete;
  DiffDriveRobot& operator=(const DiffDriveRobot&) = delete;

  // Sets the body's velocity for the next step of 'dt' seconds: 'command' clipped to the top
  // speeds, reached no faster than the accelerations allow. The velocity is set along the
  // heading every step, so the robot never slides sideways of its own accord; contacts can
  // still push it.
  void drive(const VelocityCommand& command, double dt);

  [[nodiscard]] Pose2D pose() const;
  // The velocity last set by drive(), after limits (what the wheels do, not what contacts allow).
  [[nodiscard]] const VelocityCommand& velocity() const { return velocity_; }
  [[nodiscard]] const b2Body* body() const { return body_; }

 private:
  RobotConfig config_;
  b2Body* body_;  // Owned by the b2World.
  VelocityCommand velocity_;
};

}  // namespace agm::sim
