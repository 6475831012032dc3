#include "agm/sim/lidar.hpp"

#include "agm/sim/box2d_world.hpp"
#include "agm/sim/robot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace agm::sim {
namespace {

// A room whose inside is exactly [1, 11] x [1, 11]: walls 0.2 m thick on the square of side 10.2.
World tenMetreRoom() {
  World world;
  world.map = {{0, 0}, {12, 12}};
  world.obstacles.push_back(Wall{{{0.9, 0.9}, {11.1, 0.9}, {11.1, 11.1}, {0.9, 11.1}, {0.9, 0.9}}, 0.2});
  world.robot.start = {6, 6, 0};
  return world;
}

LidarConfig noiseless() {
  LidarConfig config;
  config.range_noise = 0.0;
  config.bearing_noise = 0.0;
  return config;
}

// Distance from the centre of a square of half-size 'h' to its side along bearing 'phi'.
double squareDistance(double h, double phi) {
  return h / std::max(std::abs(std::cos(phi)), std::abs(std::sin(phi)));
}

// Distance along bearing 'phi' from 'p' to the circle ('c', 'r'), if the ray meets it.
std::optional<double> circleDistance(const Eigen::Vector2d& p, double phi, const Eigen::Vector2d& c,
                                     double r) {
  const Eigen::Vector2d u(std::cos(phi), std::sin(phi));
  const double along = u.dot(c - p);
  const double disc = along * along - (c - p).squaredNorm() + r * r;
  if (disc < 0.0 || along < 0.0) return std::nullopt;
  return along - std::sqrt(disc);
}

TEST(Lidar, DefaultsAreTheRplidarA2OfThePaper) {
  const LidarConfig config;
  EXPECT_EQ(config.beams, 400);
  EXPECT_DOUBLE_EQ(config.range_min, 0.15);
  EXPECT_DOUBLE_EQ(config.range_max, 8.0);
  EXPECT_DOUBLE_EQ(config.rate, 10.0);
  EXPECT_DOUBLE_EQ(config.range_noise, 0.02);
  EXPECT_DOUBLE_EQ(config.bearing_noise, 0.2 * kPi / 360);
  EXPECT_DOUBLE_EQ(config.angleIncrement(), 2 * kPi / 400);
}

TEST(Lidar, CentreOfTenMetreBoxSeesTheWallsExactly) {
  const World world = tenMetreRoom();
  PhysicsWorld physics(world);
  DiffDriveRobot robot(physics.world(), world.robot);
  const Lidar lidar(noiseless());
  const LaserScan scan = lidar.scan(physics.world(), robot.pose(), robot.body(), nullptr);
  ASSERT_EQ(scan.size(), 400u);
  EXPECT_DOUBLE_EQ(scan.angle_min, -kPi);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    ASSERT_NEAR(scan.ranges[i], squareDistance(5.0, scan.angle(i)), 1e-4) << "beam " << i;
  }
  // Beam 0 looks along -x and beam 100 along -y.
  EXPECT_NEAR(scan.ranges[0], 5.0, 1e-4);
  EXPECT_NEAR(scan.ranges[50], 5.0 * std::sqrt(2.0), 1e-4);
}

TEST(Lidar, TurnedRobotSeesTheRoomTurned) {
  World world = tenMetreRoom();
  world.robot.start = {4, 6, 0.3};  // 2 m left of the centre.
  PhysicsWorld physics(world);
  DiffDriveRobot robot(physics.world(), world.robot);
  const LaserScan scan = Lidar(noiseless()).scan(physics.world(), robot.pose(), robot.body(), nullptr);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double phi = 0.3 + scan.angle(i);
    const double c = std::cos(phi), s = std::sin(phi);
    // Distance to the lines x = 1, x = 11, y = 1, y = 11 from (4, 6).
    const double dx = c > 0 ? 7.0 / c : c < 0 ? -3.0 / c : 1e9;
    const double dy = s > 0 ? 5.0 / s : s < 0 ? -5.0 / s : 1e9;
    const double expected = std::min({dx, dy, 8.0});
    ASSERT_NEAR(scan.ranges[i], expected, 1e-4) << "beam " << i;
  }
}

TEST(Lidar, CircleGivesTheAnalyticChordDistance) {
  World world = tenMetreRoom();
  const Eigen::Vector2d centre(9.0, 7.0);
  const double radius = 0.5;
  world.obstacles.push_back(Circle{centre, radius});
  PhysicsWorld physics(world);
  DiffDriveRobot robot(physics.world(), world.robot);
  const LaserScan scan = Lidar(noiseless()).scan(physics.world(), robot.pose(), robot.body(), nullptr);
  const Eigen::Vector2d p(6, 6);
  int on_circle = 0, grazing = 0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double phi = scan.angle(i);
    const std::optional<double> chord = circleDistance(p, phi, centre, radius);
    // Beams that pass within 1 mm of tangency could go either way in float arithmetic.
    const Eigen::Vector2d u(std::cos(phi), std::sin(phi));
    const double miss = std::abs(std::abs(u.x() * (centre - p).y() - u.y() * (centre - p).x()) - radius);
    if (miss < 1e-3) {
      ++grazing;
      continue;
    }
    if (chord) ++on_circle;
    ASSERT_NEAR(scan.ranges[i], chord ? *chord : squareDistance(5.0, phi), 1e-4) << "beam " << i;
  }
  // The circle subtends 2 asin(0.5 / sqrt(10)) = 18.2 degrees: about 20 beams of 0.9.
  EXPECT_GE(on_circle, 19);
  EXPECT_LE(grazing, 2);
  // The beam straight at the centre (bearing atan2(1, 3)) measures sqrt(10) - 0.5.
  const double bearing = std::atan2(1.0, 3.0);
  const std::optional<double> direct = Lidar(noiseless()).castRay(physics.world(), p, bearing, robot.body());
  ASSERT_TRUE(direct);
  EXPECT_NEAR(*direct, std::sqrt(10.0) - 0.5, 1e-5);
}

TEST(Lidar, NoHitReadsRangeMax) {
  World world;
  world.map = {{0, 0}, {30, 30}};
  world.obstacles.push_back(Box{{15, 12}, {1, 1}, 0});  // 3 m south, the only thing within 8 m.
  world.robot.start = {15, 15, 0};
  PhysicsWorld physics(world);
  DiffDriveRobot robot(physics.world(), world.robot);
  const LaserScan scan = Lidar(noiseless()).scan(physics.world(), robot.pose(), robot.body(), nullptr);
  EXPECT_NEAR(scan.ranges[100], 2.5, 1e-4);  // Bearing -pi / 2.
  EXPECT_EQ(scan.ranges[300], 8.0f);
  // The box's near corners (14.5, 12.5) and (15.5, 12.5) lie atan(0.5 / 2.5) = 11.3 degrees
  // either side of south: beams 100 - 12 ... 100 + 12 (0.9 degrees apart) hit it.
  EXPECT_LT(scan.ranges[88], 8.0f);
  EXPECT_EQ(scan.ranges[87], 8.0f);
  EXPECT_EQ(std::count(scan.ranges.begin(), scan.ranges.end(), 8.0f), 400 - 25);
}

TEST(Lidar, FarWallsBeyondRangeMaxReadRangeMax) {
  World world = tenMetreRoom();
  world.robot.start = {1.5, 6, 0};  // 9.5 m from the east wall.
  PhysicsWorld physics(world);
  DiffDriveRobot robot(physics.world(), world.robot);
  const LaserScan scan = Lidar(noiseless()).scan(physics.world(), robot.pose(), robot.body(), nullptr);
  EXPECT_EQ(scan.ranges[200], 8.0f);  // Bearing 0, east.
  EXPECT_NEAR(scan.ranges[0], 0.5, 1e-4);
}

TEST(Lidar, NeverHitsItsOwnRobot) {
  // Mounted 0.3 m ahead of the centre, outside the 0.21 m body: beams backwards cross the
  // robot's circle before they reach the west wall.
  World world = tenMetreRoom();
  PhysicsWorld physics(world);
  DiffDriveRobot robot(physics.world(), world.robot);
  LidarConfig config = noiseless();
  config.mounting = {0.3, 0.0, 0.0};
  const LaserScan scan = Lidar(config).scan(physics.world(), robot.pose(), robot.body(), nullptr);
  EXPECT_NEAR(scan.ranges[0], 5.3, 1e-4);
  EXPECT_NEAR(scan.ranges[200], 4.7, 1e-4);
  EXPECT_DOUBLE_EQ(scan.mounting.x, 0.3);
  // Without the exclusion the same ray stops at the robot's far side, 0.09 m away.
  const std::optional<double> hit = Lidar(config).castRay(physics.world(), {6.3, 6.0}, kPi, nullptr);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(*hit, 0.09, 1e-4);
}

TEST(Lidar, RangeNoiseHasTheConfiguredSigma) {
  const World world = tenMetreRoom();
  PhysicsWorld physics(world);
  DiffDriveRobot robot(physics.world(), world.robot);
  LidarConfig config;
  config.bearing_noise = 0.0;
  const Lidar lidar(config);
  Rng rng(11);
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int k = 0; k < 50; ++k) {
    const LaserScan scan = lidar.scan(physics.world(), robot.pose(), robot.body(), &rng);
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const double e = scan.ranges[i] - squareDistance(5.0, scan.angle(i));
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 5 * 0.02 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 0.02, 0.02 * 0.03);
}

TEST(Lidar, BearingNoiseMovesTheRangeAsTheGeometrySays) {
  // On the wall x = 11 seen from (6, 6) at bearing phi, d = 5 / cos(phi), so a bearing error
  // of sigma moves the range by 5 sin(phi) / cos(phi)^2 sigma: 3.333 sigma at 30 degrees.
  const World world = tenMetreRoom();
  PhysicsWorld physics(world);
  DiffDriveRobot robot(physics.world(), world.robot);
  LidarConfig config;
  config.range_noise = 0.0;
  config.bearing_noise = 0.01;
  config.beams = 1;
  config.fov = 0.1;  // One beam, at angle_min.
  config.angle_min = kPi / 6;
  const Lidar lidar(config);
  Rng rng(12);
  double sum = 0.0, sum2 = 0.0;
  constexpr int kN = 20000;
  for (int k = 0; k < kN; ++k) {
    const double e = lidar.scan(physics.world(), robot.pose(), robot.body(), &rng).ranges[0] -
                     5.0 / std::cos(kPi / 6);
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / kN;
  EXPECT_NEAR(std::sqrt(sum2 / kN - mean * mean), 0.03333, 0.03333 * 0.03);
}

TEST(Lidar, PartialFieldOfViewMeasuresBothEnds) {
  LidarConfig config;
  config.beams = 181;
  config.fov = kPi;
  config.angle_min = -kPi / 2;
  EXPECT_DOUBLE_EQ(config.angleIncrement(), kPi / 180);
  World world = tenMetreRoom();
  PhysicsWorld physics(world);
  DiffDriveRobot robot(physics.world(), world.robot);
  const LaserScan scan = Lidar(config).scan(physics.world(), robot.pose(), robot.body(), nullptr);
  EXPECT_NEAR(scan.angle(180), kPi / 2, 1e-12);
}

}  // namespace
}  // namespace agm::sim
