#include "agm/sim/box2d_world.hpp"

#include "agm/sim/lidar.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace agm::sim {
namespace {

TEST(PhysicsWorld, OneFixtureASegmentCircleOrEdge) {
  World world;
  world.map = {{0, 0}, {20, 20}};
  world.obstacles.push_back(Wall{{{1, 1}, {5, 1}, {5, 5}}, 0.1});                // 2 rectangles.
  world.obstacles.push_back(Box{{10, 10}, {1, 2}, 0.3});                         // 1.
  world.obstacles.push_back(Circle{{15, 15}, 1});                                // 1.
  world.obstacles.push_back(Polygon{{{2, 10}, {4, 10}, {4, 12}, {3, 11}, {2, 12}}});  // 5 edges.
  const PhysicsWorld physics(world);
  EXPECT_EQ(physics.fixtureCount(), 9u);
  EXPECT_EQ(physics.world().GetBodyCount(), 1);
  EXPECT_EQ(physics.staticBody().GetType(), b2_staticBody);
  EXPECT_FLOAT_EQ(physics.world().GetGravity().Length(), 0.0f);
}

TEST(PhysicsWorld, ConcavePolygonIsHitInsideItsNotch) {
  // A U open to the north: the notch is [1, 2] x [1, 3].
  World world;
  world.map = {{0, 0}, {10, 10}};
  world.obstacles.push_back(Polygon{{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}});
  const PhysicsWorld physics(world);
  LidarConfig config;
  const Lidar lidar(config);
  // Straight down into the notch from (1.5, 6): the notch floor at y = 1.
  EXPECT_NEAR(*lidar.castRay(physics.world(), {1.5, 6}, -kPi / 2, nullptr), 5.0, 1e-5);
  // Down beside it, onto the top of the right arm at y = 3.
  EXPECT_NEAR(*lidar.castRay(physics.world(), {2.5, 6}, -kPi / 2, nullptr), 3.0, 1e-5);
  // From the east, at the notch's height: the right arm's outer face x = 3.
  EXPECT_NEAR(*lidar.castRay(physics.world(), {7, 2}, kPi, nullptr), 4.0, 1e-5);
  // A point inside the notch looking east meets the notch's right side x = 2.
  EXPECT_NEAR(*lidar.castRay(physics.world(), {1.5, 2}, 0.0, nullptr), 0.5, 1e-5);
}

TEST(PhysicsWorld, ImageOutlinesBecomeEdges) {
  World world;
  world.map = {{0, 0}, {10, 10}};
  ImageObstacles image;
  image.width = 10;
  image.height = 10;
  image.resolution = 1.0;
  image.outlines.push_back({{2, 2}, {4, 2}, {4, 4}, {2, 4}});
  image.outlines.push_back({{6, 6}, {8, 6}});  // A two-point outline is one edge.
  image.outlines.push_back({{5, 5}});          // One point makes nothing.
  world.image = image;
  const PhysicsWorld physics(world);
  EXPECT_EQ(physics.fixtureCount(), 5u);
  const Lidar lidar{LidarConfig{}};
  EXPECT_NEAR(*lidar.castRay(physics.world(), {7, 9}, -kPi / 2, nullptr), 3.0, 1e-5);
}

}  // namespace
}  // namespace agm::sim
