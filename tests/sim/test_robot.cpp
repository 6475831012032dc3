#include "agm/sim/robot.hpp"

#include "agm/sim/box2d_world.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace agm::sim {
namespace {

constexpr double kDt = 0.01;

void run(PhysicsWorld& physics, DiffDriveRobot& robot, const VelocityCommand& command, int steps) {
  for (int i = 0; i < steps; ++i) {
    robot.drive(command, kDt);
    physics.world().Step(static_cast<float>(kDt), 8, 3);
  }
}

World openFloor() {
  World world;
  world.map = {{0, 0}, {20, 20}};
  world.robot.start = {5, 5, 0};
  return world;
}

TEST(DiffDriveRobot, AcceleratesToItsTopSpeedAndDrivesStraight) {
  World world = openFloor();
  world.robot.start.theta = kPi / 2;
  PhysicsWorld physics(world);
  DiffDriveRobot robot(physics.world(), world.robot);
  // Asked for 2 m/s it gets 0.5, reached at 1 m/s^2 in 50 steps of 0.01 m/s: over 2 s it covers
  // 0.01 * 0.01 * (1 + ... + 50) + 150 * 0.5 * 0.01 = 0.1275 + 0.75 m.
  run(physics, robot, {2.0, 0.0}, 200);
  EXPECT_NEAR(robot.pose().y, 5.0 + 0.8775, 1e-4);
  EXPECT_NEAR(robot.pose().x, 5.0, 1e-5);
  EXPECT_NEAR(robot.pose().theta, kPi / 2, 1e-5);
  EXPECT_DOUBLE_EQ(robot.velocity().linear, 0.5);
}

TEST(DiffDriveRobot, TurnsOnTheSpotWithinItsLimits) {
  const World world = openFloor();
  PhysicsWorld physics(world);
  DiffDriveRobot robot(physics.world(), world.robot);
  // 1 rad/s reached at 4 rad/s^2 in 25 steps: 0.0001 * 4 * (1 + ... + 25) + 75 * 0.01 rad.
  run(physics, robot, {0.0, 1.0}, 100);
  EXPECT_NEAR(robot.pose().theta, 0.13 + 0.75, 1e-4);
  EXPECT_NEAR(robot.pose().x, 5.0, 1e-5);
  EXPECT_NEAR(robot.pose().y, 5.0, 1e-5);
}

TEST(DiffDriveRobot, StopsAtAWall) {
  World world = openFloor();
  world.obstacles.push_back(Box{{8, 5}, {0.2, 4}, 0});  // Its west face is at x = 7.9.
  PhysicsWorld physics(world);
  DiffDriveRobot robot(physics.world(), world.robot);
  run(physics, robot, {0.5, 0.0}, 1500);  // Enough for 7 m.
  // The centre stops a radius (0.21) from the face, less Box2D's contact skin of about 1 cm.
  EXPECT_LT(robot.pose().x, 7.9 - 0.21 + 1e-3);
  EXPECT_GT(robot.pose().x, 7.9 - 0.21 - 0.02);
  EXPECT_NEAR(robot.pose().y, 5.0, 1e-3);
}

TEST(DiffDriveRobot, SlidesAlongAWallItMeetsAtAnAngle) {
  World world = openFloor();
  world.obstacles.push_back(Box{{10, 8}, {10, 0.2}, 0});  // South face at y = 7.9.
  world.robot.start = {5, 7, kPi / 4};
  PhysicsWorld physics(world);
  DiffDriveRobot robot(physics.world(), world.robot);
  run(physics, robot, {0.5, 0.0}, 400);
  EXPECT_LT(robot.pose().y, 7.9 - 0.21 + 1e-3);
  // It keeps the along-wall part of its velocity rather than sticking where it hit. Of the
  // 1.8775 m it is driven (see above), 0.69 * sqrt(2) take it to the wall and the rest slide:
  // x = 5 + 0.69 + (1.8775 - 0.69 * sqrt(2)) / sqrt(2), less the contact skin.
  EXPECT_NEAR(robot.pose().x, 5.0 + 1.8775 / std::sqrt(2.0), 0.015);
}

}  // namespace
}  // namespace agm::sim
