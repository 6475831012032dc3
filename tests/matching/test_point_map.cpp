// The point map and the point-to-line refinement, on walls sampled by hand: the refined pose
// against the pose the scan was made at, and the prior where the walls constrain nothing.
#include "agm/matching/point_map.hpp"

#include "agm/core/adaptive_grid.hpp"
#include "agm/core/error.hpp"
#include "agm/matching/pose_tracker.hpp"
#include "agm/sensor/scan_inserter.hpp"
#include "../sensor/synthetic_room.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace agm {
namespace {

// Points every 'spacing' metres along the segment a -> b, with Gaussian noise of 'sigma' across.
void sampleWall(std::vector<Eigen::Vector2d>& out, Eigen::Vector2d a, Eigen::Vector2d b, double spacing, double sigma,
                std::mt19937& random) {
  std::normal_distribution<double> noise(0.0, sigma > 0.0 ? sigma : 1.0);
  const Eigen::Vector2d along = (b - a).normalized();
  const Eigen::Vector2d across(-along.y(), along.x());
  const int n = static_cast<int>((b - a).norm() / spacing);
  for (int i = 0; i <= n; ++i) out.push_back(a + along * (i * spacing) + across * (sigma > 0.0 ? noise(random) : 0.0));
}

// The walls of a 6 x 4 m room with its corner at the origin, sampled every 'spacing'.
std::vector<Eigen::Vector2d> roomWalls(double spacing, double sigma, std::mt19937& random) {
  std::vector<Eigen::Vector2d> walls;
  const Eigen::Vector2d c[4] = {{0.0, 0.0}, {6.0, 0.0}, {6.0, 4.0}, {0.0, 4.0}};
  for (int i = 0; i < 4; ++i) sampleWall(walls, c[i], c[(i + 1) % 4], spacing, sigma, random);
  return walls;
}

// World points seen from 'pose', in its frame.
std::vector<Eigen::Vector2d> inFrame(const Pose2D& pose, const std::vector<Eigen::Vector2d>& world) {
  std::vector<Eigen::Vector2d> local;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  for (const Eigen::Vector2d& w : world) {
    const Eigen::Vector2d d = w - pose.position();
    local.emplace_back(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  }
  return local;
}

TEST(PointMap, TheLineNearAWallPointIsTheWall) {
  std::mt19937 random(3);
  std::vector<Eigen::Vector2d> wall;
  sampleWall(wall, {0.0, 1.0}, {4.0, 1.0}, 0.01, 0.0, random);
  PointMap map(0.05);
  map.add(Pose2D{}, wall);
  Eigen::Vector2d mean, normal;
  ASSERT_TRUE(map.lineNear({2.0, 1.03}, 1, mean, normal));
  EXPECT_NEAR(mean.y(), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(normal.y()), 1.0, 1e-12);
  EXPECT_NEAR(normal.x(), 0.0, 1e-12);
  EXPECT_FALSE(map.lineNear({2.0, 1.3}, 1, mean, normal)) << "no voxel within a voxel of it";
  // Two walls crossing, seen together: no line.
  std::vector<Eigen::Vector2d> cross;
  sampleWall(cross, {3.82, 1.02}, {4.22, 1.02}, 0.01, 0.0, random);  // Through voxel centres.
  sampleWall(cross, {4.02, 0.82}, {4.02, 1.22}, 0.01, 0.0, random);
  PointMap crossing(0.05);
  crossing.add(Pose2D{}, cross);
  EXPECT_FALSE(crossing.lineNear({4.02, 1.02}, 2, mean, normal));
  EXPECT_TRUE(crossing.lineNear({3.87, 1.02}, 1, mean, normal)) << "one arm, away from the crossing";
  // Points outside the bounds given are not kept (nor points that are not finite).
  PointMap bounded(0.05);
  bounded.add(Pose2D{}, {{0.5, 0.5}, {5.0, 0.5}, {std::nan(""), 0.5}},
              Eigen::AlignedBox2d(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.0, 1.0)));
  EXPECT_EQ(bounded.voxels(), 1u);
  // A map made from a pose: the points are placed where that pose sees them.
  PointMap placed(0.05);
  placed.add(Pose2D{1.0, 2.0, kPi / 2}, std::vector<Eigen::Vector2d>(40, Eigen::Vector2d(0.5, 0.0)));
  EXPECT_EQ(placed.voxels(), 1u);
  ASSERT_FALSE(placed.lineNear({1.0, 2.5}, 1, mean, normal)) << "one voxel is no line";
}

// A wall 4 cm thick, its faces in neighbouring voxel rows (y = 0.99 and 1.03), each seen from
// its own side: a point near it has both within reach, and their line is the wall's middle
// unless only the voxels seen from the point's side of it count.
TEST(PointMap, ALineIsMadeOfTheVoxelsSeenFromThePointsSide) {
  std::mt19937 random(4);
  std::vector<Eigen::Vector2d> below, above;
  sampleWall(below, {0.0, 0.99}, {4.0, 0.99}, 0.01, 0.0, random);
  sampleWall(above, {0.0, 1.03}, {4.0, 1.03}, 0.01, 0.0, random);
  PointMap map(0.05);
  map.add(Pose2D{2.0, 0.0, 0.0}, inFrame(Pose2D{2.0, 0.0, 0.0}, below));
  map.add(Pose2D{2.0, 3.0, 0.0}, inFrame(Pose2D{2.0, 3.0, 0.0}, above));
  Eigen::Vector2d mean, normal;
  ASSERT_TRUE(map.lineNear({2.02, 1.02}, 1, mean, normal));
  EXPECT_NEAR(mean.y(), (0.99 + 1.03) / 2, 1e-9) << "no view: both faces";
  ASSERT_TRUE(map.lineNear({2.02, 1.02}, 1, mean, normal, {0.0, -1.0}));
  EXPECT_NEAR(mean.y(), 0.99, 1e-9) << "seen from below";
  ASSERT_TRUE(map.lineNear({2.02, 1.02}, 1, mean, normal, {0.3, 1.0}));
  EXPECT_NEAR(mean.y(), 1.03, 1e-9) << "seen from above";
  // Faces two voxel rows apart (y = 0.99 and 1.06): all six voxels are no line, but those seen
  // from the point's side are.
  std::vector<Eigen::Vector2d> far_above;
  sampleWall(far_above, {0.0, 1.06}, {4.0, 1.06}, 0.01, 0.0, random);
  PointMap thick(0.05);
  thick.add(Pose2D{2.0, 0.0, 0.0}, inFrame(Pose2D{2.0, 0.0, 0.0}, below));
  thick.add(Pose2D{2.0, 3.0, 0.0}, inFrame(Pose2D{2.0, 3.0, 0.0}, far_above));
  EXPECT_FALSE(thick.lineNear({2.02, 1.02}, 1, mean, normal)) << "no view: a blob of both faces";
  ASSERT_TRUE(thick.lineNear({2.02, 1.02}, 1, mean, normal, {0.0, -1.0}));
  EXPECT_NEAR(mean.y(), 0.99, 1e-9);
  ASSERT_TRUE(thick.lineNear({2.02, 1.02}, 1, mean, normal, {0.0, 1.0}));
  EXPECT_NEAR(mean.y(), 1.06, 1e-9);
  // A sensor off the robot's centre: the view is from where the sensor stood.
  PointMap mounted(0.05);
  const Eigen::Vector2d sensor(0.0, 2.0);  // Above the wall while the robot is below it.
  mounted.add(Pose2D{2.0, 0.5, 0.0}, inFrame(Pose2D{2.0, 0.5, 0.0}, above), PointMap::everywhere(), sensor);
  mounted.add(Pose2D{2.0, 0.5, 0.0}, inFrame(Pose2D{2.0, 0.5, 0.0}, below));
  ASSERT_TRUE(mounted.lineNear({2.02, 1.02}, 1, mean, normal, {0.0, 1.0}));
  EXPECT_NEAR(mean.y(), 1.03, 1e-9);
}

// With a cap, a voxel's mean is that of its first returns: a wall seen again from a pose that
// has drifted 3 cm does not move it. The sides it is seen from keep counting past the cap.
TEST(PointMap, AVoxelsMeanIsFixedAtItsCapWhileItsSidesKeepCounting) {
  std::mt19937 random(5);
  std::vector<Eigen::Vector2d> wall, drifted;  // One point a voxel, in the voxel row [0.95, 1.0).
  sampleWall(wall, {0.025, 0.99}, {3.975, 0.99}, 0.05, 0.0, random);
  sampleWall(drifted, {0.025, 0.96}, {3.975, 0.96}, 0.05, 0.0, random);
  const Pose2D below{2.0, 0.0, 0.0}, above{2.0, 3.0, 0.0};
  PointMap capped(0.05, 2), every(0.05);
  for (PointMap* map : {&capped, &every}) {
    for (int i = 0; i < 2; ++i) map->add(below, inFrame(below, wall));
    for (int i = 0; i < 3; ++i) map->add(below, inFrame(below, drifted));
  }
  Eigen::Vector2d mean, normal;
  ASSERT_TRUE(capped.lineNear({2.025, 0.97}, 1, mean, normal, {0.0, -1.0}));
  EXPECT_NEAR(mean.y(), 0.99, 1e-9) << "the first two returns of each voxel";
  ASSERT_TRUE(every.lineNear({2.025, 0.97}, 1, mean, normal, {0.0, -1.0}));
  EXPECT_NEAR(mean.y(), (2 * 0.99 + 3 * 0.96) / 5, 1e-9) << "every return";
  EXPECT_FALSE(capped.lineNear({2.025, 1.02}, 1, mean, normal, {0.0, 1.0})) << "seen from below only";
  for (int i = 0; i < 10; ++i) capped.add(above, inFrame(above, wall));
  ASSERT_TRUE(capped.lineNear({2.025, 1.02}, 1, mean, normal, {0.0, 1.0})) << "now seen from above most";
  EXPECT_NEAR(mean.y(), 0.99, 1e-9) << "the mean as it was";
}

// The robot sees the near face of that wall (and an end wall for x); the map holds both faces.
// Fitted to the middle, its y would come out about 2 cm off.
TEST(RefineOnPoints, FitsAThinWallsNearFaceNotItsMiddle) {
  std::mt19937 random(8);
  std::vector<Eigen::Vector2d> below, above, end;
  sampleWall(below, {0.0, 0.99}, {6.0, 0.99}, 0.01, 0.002, random);
  sampleWall(above, {0.0, 1.03}, {6.0, 1.03}, 0.01, 0.002, random);
  sampleWall(end, {6.0, -1.0}, {6.0, 0.99}, 0.01, 0.002, random);
  PointMap map(0.05);
  const Pose2D under{3.0, 0.3, 0.0}, over{3.0, 2.0, 0.0};
  std::vector<Eigen::Vector2d> seen_under = below;
  seen_under.insert(seen_under.end(), end.begin(), end.end());
  map.add(under, inFrame(under, seen_under));
  map.add(over, inFrame(over, above));
  std::vector<Eigen::Vector2d> scan_world;
  sampleWall(scan_world, {0.5, 0.99}, {5.5, 0.99}, 0.03, 0.01, random);
  sampleWall(scan_world, {6.0, -0.8}, {6.0, 0.9}, 0.03, 0.01, random);
  const Pose2D truth{3.0, 0.3, 0.0};
  const Pose2D start{3.01, 0.32, radians(0.3)};
  const PointRefineResult result = refineOnPoints(map, inFrame(truth, scan_world), start);
  ASSERT_TRUE(result.refined);
  EXPECT_NEAR(result.pose.y, truth.y, 0.004);
  EXPECT_NEAR(result.pose.x, truth.x, 0.004);
}

TEST(RefineOnPoints, FindsThePoseTheScanWasTakenFromInARoom) {
  std::mt19937 random(11);
  PointMap map(0.05);
  const Pose2D centre{3.0, 2.0, 0.0};  // The map's scan, seen from inside the room.
  map.add(centre, inFrame(centre, roomWalls(0.01, 0.005, random)));
  const Pose2D truth{2.3, 1.7, 0.4};
  const std::vector<Eigen::Vector2d> scan = inFrame(truth, roomWalls(0.03, 0.02, random));
  const Pose2D start{truth.x + 0.03, truth.y - 0.02, truth.theta + radians(1.0)};
  const PointRefineResult result = refineOnPoints(map, scan, start);
  ASSERT_TRUE(result.refined);
  EXPECT_GT(result.points, 500u);
  // The prior holds the pose to the start a little (its 7.5 mm against hundreds of points).
  EXPECT_LT(std::hypot(result.pose.x - truth.x, result.pose.y - truth.y), 0.004);
  EXPECT_LT(std::abs(Pose2D::normalizeAngle(result.pose.theta - truth.theta)), radians(0.05));
}

// Two parallel walls 2 m apart and 100 m long: the points fix y and the heading, nothing along
// x, where the pose stays at the start (the prior).
TEST(RefineOnPoints, KeepsTheStartAlongACorridor) {
  std::mt19937 random(5);
  std::vector<Eigen::Vector2d> walls;
  sampleWall(walls, {-50.0, 0.0}, {50.0, 0.0}, 0.01, 0.005, random);
  sampleWall(walls, {-50.0, 2.0}, {50.0, 2.0}, 0.01, 0.005, random);
  PointMap map(0.05);
  map.add(Pose2D{0.0, 1.0, 0.0}, inFrame(Pose2D{0.0, 1.0, 0.0}, walls));  // From the corridor's middle.
  std::vector<Eigen::Vector2d> seen;
  sampleWall(seen, {-6.0, 0.0}, {6.0, 0.0}, 0.03, 0.02, random);
  sampleWall(seen, {-6.0, 2.0}, {6.0, 2.0}, 0.03, 0.02, random);
  const Pose2D truth{0.0, 0.9, 0.0};
  const Pose2D start{0.05, 0.93, radians(-0.5)};
  const PointRefineResult result = refineOnPoints(map, inFrame(truth, seen), start);
  ASSERT_TRUE(result.refined);
  EXPECT_NEAR(result.pose.x, start.x, 0.005);  // Of its 5 cm offset from the truth.
  EXPECT_NEAR(result.pose.y, truth.y, 0.003);
  EXPECT_NEAR(result.pose.theta, truth.theta, radians(0.05));
}

TEST(RefineOnPoints, TooFewPointsOnLinesKeepTheStart) {
  PointMap map(0.05);
  std::mt19937 random(2);
  std::vector<Eigen::Vector2d> wall;
  sampleWall(wall, {0.0, 1.0}, {4.0, 1.0}, 0.01, 0.0, random);
  map.add(Pose2D{}, wall);
  const Pose2D start{2.0, 0.0, 0.0};
  const std::vector<Eigen::Vector2d> few(10, Eigen::Vector2d(0.0, 1.0));  // Ten points: under min_points.
  const PointRefineResult result = refineOnPoints(map, few, start);
  EXPECT_FALSE(result.refined);
  EXPECT_EQ(result.pose.x, start.x);
  EXPECT_EQ(result.pose.y, start.y);
  EXPECT_EQ(result.pose.theta, start.theta);
  EXPECT_FALSE(refineOnPoints(PointMap(), wall, start).refined) << "an empty map";
}

// The tracker with the refinement off is the grid match alone, scan after scan; with it on,
// its poses leave the grid match's on most scans.
TEST(PoseTracker, WithoutThePointRefinementItsPoseIsTheGridMatch) {
  const test::Room room = test::officeRoom();
  GridConfig config;
  config.size = {12.0, 8.7};
  config.resolution = 0.05;
  for (const bool refine : {false, true}) {
    AdaptiveGrid<9> map(config);
    ScanInserter<BeamModel> inserter(BeamModel(kDefaultHitProbability, kTrackingMissProbability), InsertOptions{8.0});
    MatchOptions options;
    options.points.enabled = refine;
    PoseTracker tracker(options);
    std::mt19937 random(4);
    std::normal_distribution<double> noise(0.0, 0.01);
    int differs = 0;
    for (int i = 0; i < 30; ++i) {
      const Pose2D truth{2.0 + 0.1 * i, 4.0 + 0.02 * i, 0.03 * i};
      const Pose2D odometry{truth.x + noise(random), truth.y + noise(random), truth.theta + noise(random)};
      const Pose2D pose = tracker.track(map, room.scan(truth, 360, 8.0), odometry);
      (void)inserter.insertScan(map, pose, room.scan(truth, 360, 8.0));
      if (!tracker.lastMatch().found) continue;
      const Pose2D grid = tracker.lastMatch().pose;
      const bool same = pose.x == grid.x && pose.y == grid.y && pose.theta == grid.theta;
      if (!refine) {
        EXPECT_TRUE(same) << i;
      }
      differs += !same;
    }
    if (refine) {
      EXPECT_GT(differs, 20);
    }
  }
}

TEST(PointRefineOptions, OutOfRangeOptionsAreNamed) {
  EXPECT_EQ(pointRefineProblem(PointRefineOptions()), "");
  PointRefineOptions options;
  options.voxel = 0.0;
  EXPECT_EQ(pointRefineProblem(options), "voxel: expected a finite size >= 0.001 m, got 0");
  options.voxel = 1e-300;  // Every return a voxel of its own, and 1 / voxel infinite.
  EXPECT_EQ(pointRefineProblem(options), "voxel: expected a finite size >= 0.001 m, got 1e-300");
  options = PointRefineOptions();
  options.prior_sigma_theta = std::nan("");
  EXPECT_EQ(pointRefineProblem(options), "prior_sigma_theta: expected a finite number > 0, got nan");
  options = PointRefineOptions();
  options.reach = 6;
  EXPECT_EQ(pointRefineProblem(options), "reach: expected 0 to 5 voxels, got 6");
  options = PointRefineOptions();
  options.max_iterations = -1;
  EXPECT_EQ(pointRefineProblem(options), "max_iterations: expected 0 to 100, got -1");
  MatchOptions match;
  match.points.huber = -1.0;
  try {
    PoseTracker tracker(match);
    FAIL() << "a tracker with a negative huber";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "PoseTracker: MatchOptions::points.huber: expected a finite number > 0, got -1");
  }
}

}  // namespace
}  // namespace agm
