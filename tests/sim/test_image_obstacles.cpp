#include "agm/sim/image_obstacles.hpp"

#include "agm/sim/box2d_world.hpp"
#include "agm/sim/geometry.hpp"
#include "agm/sim/lidar.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace agm::sim {
namespace {

// A 'width' x 'height' image at 'resolution' with its lower-left corner at 'origin', all free.
ImageObstacles blank(int width, int height, double resolution, Eigen::Vector2d origin) {
  ImageObstacles image;
  image.width = width;
  image.height = height;
  image.resolution = resolution;
  image.origin = origin;
  image.occupied.assign(static_cast<std::size_t>(width * height), 0);
  return image;
}

void fill(ImageObstacles& image, int col0, int row0, int col1, int row1) {
  for (int row = row0; row <= row1; ++row) {
    for (int col = col0; col <= col1; ++col) {
      image.occupied[static_cast<std::size_t>(row * image.width + col)] = 1;
    }
  }
}

Bounds outlineBounds(const std::vector<Eigen::Vector2d>& outline) {
  Bounds b{outline.front(), outline.front()};
  for (const Eigen::Vector2d& p : outline) {
    b.min = b.min.cwiseMin(p);
    b.max = b.max.cwiseMax(p);
  }
  return b;
}

TEST(TraceOutlines, RectangleBecomesItsOuterEdges) {
  ImageObstacles image = blank(20, 10, 0.1, {-1, 2});
  fill(image, 5, 2, 14, 6);  // Columns 5 ... 14, rows 2 ... 6 from the bottom.
  traceOutlines(image);
  ASSERT_EQ(image.outlines.size(), 1u);
  ASSERT_EQ(image.outlines[0].size(), 4u);
  // The corner pixels' outer corners: x = -1 + 0.1 * (5, 15), y = 2 + 0.1 * (2, 7).
  const Bounds b = outlineBounds(image.outlines[0]);
  EXPECT_NEAR(b.min.x(), -0.5, 1e-12);
  EXPECT_NEAR(b.max.x(), 0.5, 1e-12);
  EXPECT_NEAR(b.min.y(), 2.2, 1e-12);
  EXPECT_NEAR(b.max.y(), 2.7, 1e-12);
}

TEST(TraceOutlines, RingHasAnOuterAndAnInnerOutline) {
  ImageObstacles image = blank(30, 30, 0.05, {0, 0});
  fill(image, 5, 5, 24, 24);
  for (int row = 8; row <= 21; ++row) {
    for (int col = 8; col <= 21; ++col) image.occupied[static_cast<std::size_t>(row * 30 + col)] = 0;
  }
  traceOutlines(image);
  ASSERT_EQ(image.outlines.size(), 2u);
  std::vector<double> widths;
  for (const auto& outline : image.outlines) {
    const Bounds b = outlineBounds(outline);
    widths.push_back(b.max.x() - b.min.x());
  }
  std::sort(widths.begin(), widths.end());
  // Inner: the hole, columns 8 ... 21; outer: the ring's columns 5 ... 24.
  EXPECT_NEAR(widths[0], 14 * 0.05, 1e-12);
  EXPECT_NEAR(widths[1], 20 * 0.05, 1e-12);

  // A robot inside the ring sees the inner surface.
  World world;
  world.map = image.extent();
  world.image = image;
  const PhysicsWorld physics(world);
  const Lidar lidar{LidarConfig{}};
  // East: the inner outline at the west edge of column 22, x = 1.1, all along the side (the
  // simplified hole keeps its sides upright rather than cutting its corners).
  for (const double y : {0.45, 0.75, 1.05}) {
    EXPECT_NEAR(*lidar.castRay(physics.world(), {0.75, y}, 0.0, nullptr), 1.1 - 0.75, 1e-5) << y;
  }
  // From outside, westwards from x = 1.45: the outer outline at column 24's east edge, x = 1.25.
  EXPECT_NEAR(*lidar.castRay(physics.world(), {1.45, 0.75}, kPi, nullptr), 1.45 - 1.25, 1e-5);
}

TEST(TraceOutlines, SinglePixelBecomesItsSquare) {
  ImageObstacles image = blank(10, 10, 0.1, {0, 0});
  fill(image, 3, 4, 3, 4);
  traceOutlines(image);
  ASSERT_EQ(image.outlines.size(), 1u);
  ASSERT_EQ(image.outlines[0].size(), 4u);
  const Bounds b = outlineBounds(image.outlines[0]);
  EXPECT_NEAR(b.min.x(), 0.3, 1e-12);
  EXPECT_NEAR(b.max.x(), 0.4, 1e-12);
  EXPECT_NEAR(b.min.y(), 0.4, 1e-12);
  EXPECT_NEAR(b.max.y(), 0.5, 1e-12);
}

TEST(TraceOutlines, LineOnePixelWideIsSeenEndOn) {
  // Two pixels stacked (a table leg in a real floor map), the lidar straight above and below
  // them: a beam along the line meets its end. Traced through the pixels' centres, the line was
  // a segment of no width along the beam, which Box2D's ray cast passes.
  ImageObstacles image = blank(20, 20, 0.05, {0, 0});
  fill(image, 10, 8, 10, 9);  // Column 10 (x 0.50 ... 0.55), rows 8 and 9 (y 0.40 ... 0.50).
  traceOutlines(image);
  ASSERT_EQ(image.outlines.size(), 1u);
  World world;
  world.map = image.extent();
  world.image = image;
  const PhysicsWorld physics(world);
  const Lidar lidar{LidarConfig{}};
  const std::optional<double> from_above = lidar.castRay(physics.world(), {0.525, 0.8}, -kPi / 2, nullptr);
  ASSERT_TRUE(from_above.has_value());
  EXPECT_NEAR(*from_above, 0.8 - 0.5, 1e-5);
  const std::optional<double> from_below = lidar.castRay(physics.world(), {0.525, 0.1}, kPi / 2, nullptr);
  ASSERT_TRUE(from_below.has_value());
  EXPECT_NEAR(*from_below, 0.4 - 0.1, 1e-5);
  // And from the side, its west edge.
  EXPECT_NEAR(*lidar.castRay(physics.world(), {0.2, 0.45}, 0.0, nullptr), 0.5 - 0.2, 1e-5);
}

TEST(TraceOutlines, OutlinesMatchTheContactsDistance) {
  // The distance the contacts are counted by (distanceTo, over whole pixels) and the one the
  // lidar measures agree on the pixels' faces: a beam towards each of a blob's faces returns
  // the contact distance from its origin.
  ImageObstacles image = blank(30, 30, 0.05, {-0.75, -0.75});
  fill(image, 12, 13, 16, 15);
  fill(image, 14, 16, 14, 18);  // A one-pixel spur north of it.
  traceOutlines(image);
  World world;
  world.map = image.extent();
  world.image = image;
  const PhysicsWorld physics(world);
  const Lidar lidar{LidarConfig{}};
  for (const auto& [origin, bearing] : {std::pair{Eigen::Vector2d(-0.6, 0.0), 0.0}, std::pair{Eigen::Vector2d(0.6, 0.0), kPi},
                                        std::pair{Eigen::Vector2d(0.0, -0.6), kPi / 2},
                                        std::pair{Eigen::Vector2d(-0.025, 0.6), -kPi / 2}}) {
    const std::optional<double> range = lidar.castRay(physics.world(), origin, bearing, nullptr);
    ASSERT_TRUE(range.has_value()) << origin.transpose();
    EXPECT_NEAR(*range, distanceTo(image, origin, 1.0), 1e-5) << origin.transpose();
  }
}

TEST(TraceOutlines, DiagonalStaircaseKeepsItsSteps) {
  // A one-pixel-wide diagonal of 40 pixels touching at their corners. Every corner of the
  // outline is a pixel corner, and a beam across row 20 meets pixel (20, 20)'s own faces, not a
  // line straightened through the staircase.
  ImageObstacles image = blank(50, 50, 0.05, {0, 0});
  for (int i = 5; i < 45; ++i) fill(image, i, i, i, i);
  traceOutlines(image);
  ASSERT_EQ(image.outlines.size(), 1u);
  for (const Eigen::Vector2d& p : image.outlines[0]) {
    EXPECT_NEAR(p.x() / 0.05, std::round(p.x() / 0.05), 1e-9) << p.transpose();
    EXPECT_NEAR(p.y() / 0.05, std::round(p.y() / 0.05), 1e-9) << p.transpose();
  }
  World world;
  world.map = image.extent();
  world.image = image;
  const PhysicsWorld physics(world);
  const Lidar lidar{LidarConfig{}};
  EXPECT_NEAR(*lidar.castRay(physics.world(), {2.0, 1.025}, kPi, nullptr), 2.0 - 1.05, 1e-5);
  EXPECT_NEAR(*lidar.castRay(physics.world(), {0.2, 1.025}, 0.0, nullptr), 1.0 - 0.2, 1e-5);

}

TEST(LoadImageObstacles, TurtleBot3HouseHasTheOccupiedCellsItsSourceLists) {
#ifndef AGM_TEST_HAVE_IO
  GTEST_SKIP() << "agm::io is not built";
#endif
  const ImageObstacles image = loadImageObstacles(AGM_SOURCE_DIR "/worlds/maps/turtlebot3_house.yaml");
  EXPECT_EQ(image.width, 384);
  EXPECT_EQ(image.height, 384);
  EXPECT_DOUBLE_EQ(image.resolution, 0.05);
  EXPECT_DOUBLE_EQ(image.origin.x(), -10.0);
  // ../shared/datasets/SOURCES.md counts 3,192 occupied cells under map_server's rules.
  EXPECT_EQ(std::count(image.occupied.begin(), image.occupied.end(), 1), 3192);
  // Simplified, the outlines have far fewer corners than the map has occupied pixels.
  std::size_t corners = 0;
  for (const auto& outline : image.outlines) corners += outline.size();
  EXPECT_LT(corners, 3192u / 4);
}

}  // namespace
}  // namespace agm::sim
