#include "agm/sim/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace agm::sim {
namespace {

TEST(Geometry, WallSegmentsExtendHalfTheThicknessPastEachEnd) {
  const Wall wall{{{0, 0}, {4, 0}, {4, 3}}, 0.2};
  const std::vector<OrientedBox> boxes = wallSegments(wall);
  ASSERT_EQ(boxes.size(), 2u);
  EXPECT_DOUBLE_EQ(boxes[0].centre.x(), 2.0);
  EXPECT_DOUBLE_EQ(boxes[0].half_extents.x(), 2.1);
  EXPECT_DOUBLE_EQ(boxes[0].half_extents.y(), 0.1);
  EXPECT_DOUBLE_EQ(boxes[1].angle, kPi / 2);
  EXPECT_DOUBLE_EQ(boxes[1].half_extents.x(), 1.6);
  // The outer corner at (4.1, -0.1) is covered, so the joint is closed.
  EXPECT_DOUBLE_EQ(distanceTo(Obstacle(wall), {4.1, -0.1}), 0.0);
  const Bounds b = bounds(Obstacle(wall));
  EXPECT_NEAR(b.min.x(), -0.1, 1e-12);
  EXPECT_NEAR(b.max.x(), 4.1, 1e-12);
  EXPECT_NEAR(b.min.y(), -0.1, 1e-12);
  EXPECT_NEAR(b.max.y(), 3.1, 1e-12);
}

TEST(Geometry, DistanceToRotatedBox) {
  // A 2 x 1 box turned 90 degrees covers [-0.5, 0.5] x [-1, 1].
  const Obstacle box = Box{{0, 0}, {2, 1}, kPi / 2};
  EXPECT_NEAR(distanceTo(box, {1.5, 0}), 1.0, 1e-12);
  EXPECT_NEAR(distanceTo(box, {0, 3}), 2.0, 1e-12);
  EXPECT_NEAR(distanceTo(box, {3.5, 5}), 5.0, 1e-12);  // From the corner (0.5, 1): 3-4-5.
  EXPECT_EQ(distanceTo(box, {0.4, 0.9}), 0.0);
  const Bounds b = bounds(box);
  EXPECT_NEAR(b.max.x(), 0.5, 1e-12);
  EXPECT_NEAR(b.max.y(), 1.0, 1e-12);
  // Turned 45 degrees, a unit square reaches sqrt(2) / 2 along the axes.
  const Bounds diamond = bounds(Obstacle(Box{{0, 0}, {1, 1}, kPi / 4}));
  EXPECT_NEAR(diamond.max.x(), std::sqrt(0.5), 1e-12);
}

TEST(Geometry, DistanceToCircle) {
  const Obstacle circle = Circle{{1, 1}, 0.5};
  EXPECT_NEAR(distanceTo(circle, {4, 5}), 4.5, 1e-12);
  EXPECT_EQ(distanceTo(circle, {1.2, 1.1}), 0.0);
}

TEST(Geometry, DistanceToConcavePolygon) {
  // A U shape: the notch [1, 2] x [1, 3] is outside it.
  const Obstacle u = Polygon{{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}};
  EXPECT_EQ(distanceTo(u, {0.5, 2.0}), 0.0);
  EXPECT_NEAR(distanceTo(u, {1.5, 2.0}), 0.5, 1e-12);
  EXPECT_NEAR(distanceTo(u, {1.5, 1.5}), 0.5, 1e-12);
  EXPECT_NEAR(distanceTo(u, {5, 4}), std::sqrt(5.0), 1e-12);
}

TEST(Geometry, PolygonDefects) {
  EXPECT_FALSE(polygonDefect({{0, 0}, {1, 0}, {0, 1}}));
  EXPECT_FALSE(polygonDefect({{0, 0}, {0, 1}, {1, 0}}));  // Clockwise is fine.
  EXPECT_EQ(*polygonDefect({{0, 0}, {1, 0}}), "fewer than 3 points");
  EXPECT_NE(polygonDefect({{0, 0}, {1, 0}, {1, 0.001}, {0, 1}})->find("points 1 and 2"),
            std::string::npos);
  EXPECT_NE(polygonDefect({{0, 0}, {1, 1}, {2, 2}})->find("area is zero"), std::string::npos);
  // A bow tie: edge 0 (0,0)-(2,2) crosses edge 2 (2,0)-(0,1) at (2/3, 2/3).
  EXPECT_NE(polygonDefect({{0, 0}, {2, 2}, {2, 0}, {0, 1}})->find("edges 0 and 2 cross"),
            std::string::npos);
  // A spike that goes out and comes back along itself.
  EXPECT_TRUE(polygonDefect({{0, 0}, {2, 0}, {2, 2}, {2, 1}, {0, 2}}));
}

TEST(Geometry, SignedArea) {
  EXPECT_DOUBLE_EQ(signedDoubleArea({{0, 0}, {2, 0}, {2, 3}, {0, 3}}), 12.0);
  EXPECT_DOUBLE_EQ(signedDoubleArea({{0, 0}, {0, 3}, {2, 3}, {2, 0}}), -12.0);
}

TEST(Geometry, DistanceToImagePixels) {
  ImageObstacles image;
  image.resolution = 0.1;
  image.origin = {-1, -1};
  image.width = 20;
  image.height = 20;
  image.occupied.assign(400, 0);
  image.occupied[5 * 20 + 12] = 1;  // Pixel (12, 5) covers [0.2, 0.3] x [-0.5, -0.4].
  EXPECT_NEAR(distanceTo(image, {0.25, 0.0}, 1.0), 0.4, 1e-12);
  EXPECT_NEAR(distanceTo(image, {0.6, -0.9}, 1.0), 0.5, 1e-12);  // From corner (0.3, -0.5).
  EXPECT_EQ(distanceTo(image, {0.25, -0.45}, 1.0), 0.0);
  EXPECT_EQ(distanceTo(image, {-0.8, 0.8}, 0.3), 0.3);  // Nothing within the search radius.
}

}  // namespace
}  // namespace agm::sim
