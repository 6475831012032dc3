#include "agm/sim/simulator.hpp"

#include "agm/core/error.hpp"
#include "agm/sim/world_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace agm::sim {
namespace {

std::vector<ScanRecord> runAll(const World& world, RunSummary* summary = nullptr) {
  Simulator simulator(world);
  std::vector<ScanRecord> records;
  const RunSummary s = simulator.run([&](const ScanRecord& r) { records.push_back(r); });
  if (summary) *summary = s;
  return records;
}

bool sameBits(const ScanRecord& a, const ScanRecord& b) {
  const auto poseBits = [](const Pose2D& p, const Pose2D& q) {
    return std::memcmp(&p, &q, sizeof(Pose2D)) == 0;
  };
  return std::memcmp(&a.time, &b.time, sizeof(double)) == 0 && poseBits(a.true_pose, b.true_pose) &&
         poseBits(a.odometry_pose, b.odometry_pose) && a.scan.ranges.size() == b.scan.ranges.size() &&
         std::memcmp(a.scan.ranges.data(), b.scan.ranges.data(), a.scan.ranges.size() * sizeof(float)) == 0;
}

World smallRoom() { return loadWorld(AGM_SOURCE_DIR "/worlds/small_room.yaml"); }

TEST(Simulator, SmallRoomTourEndsAtTheLastWaypoint) {
  const World world = smallRoom();
  RunSummary summary;
  const std::vector<ScanRecord> records = runAll(world, &summary);
  ASSERT_FALSE(records.empty());
  EXPECT_TRUE(summary.completed());
  ASSERT_EQ(summary.events.size(), world.trajectory.waypoints.size());
  for (std::size_t i = 0; i < summary.events.size(); ++i) {
    EXPECT_EQ(summary.events[i].index, i);
    EXPECT_EQ(summary.events[i].kind, WaypointEvent::Kind::Reached);
  }
  const Eigen::Vector2d last = world.trajectory.waypoints.back();
  EXPECT_LT((records.back().true_pose.position() - last).norm(), 0.1);
  EXPECT_EQ(summary.scans, records.size());
  // The tour is about 15 m. The path is no shorter than the straight legs, less the corners it
  // may cut within the tolerance of each waypoint.
  double legs = (world.trajectory.waypoints[0] - world.robot.start.position()).norm();
  for (std::size_t i = 1; i < world.trajectory.waypoints.size(); ++i) {
    legs += (world.trajectory.waypoints[i] - world.trajectory.waypoints[i - 1]).norm();
  }
  EXPECT_GT(summary.distance, legs - 2.0 * world.trajectory.tolerance * summary.events.size());
  EXPECT_LT(summary.distance, legs + 1.0);
}

TEST(Simulator, RecordsComeAtTheLidarRateFromTimeZero) {
  const World world = smallRoom();
  Simulator simulator(world);
  const std::optional<ScanRecord> first = simulator.next();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->time, 0.0);
  EXPECT_EQ(first->true_pose.x, static_cast<double>(static_cast<float>(world.robot.start.x)));
  EXPECT_EQ(first->odometry_pose.x, first->true_pose.x);
  EXPECT_EQ(first->scan.size(), 400u);
  EXPECT_DOUBLE_EQ(first->scan.range_max, 8.0);
  double previous = first->time;
  for (int i = 0; i < 50; ++i) {
    const std::optional<ScanRecord> r = simulator.next();
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->time - previous, 0.1, 1e-9);
    previous = r->time;
  }
}

TEST(Simulator, SameSeedGivesTheSameStreamBitForBit) {
  const std::vector<ScanRecord> a = runAll(smallRoom());
  const std::vector<ScanRecord> b = runAll(smallRoom());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_TRUE(sameBits(a[i], b[i])) << "record " << i;
}

TEST(Simulator, SeedOnlyChangesTheNoise) {
  World other = smallRoom();
  other.seed += 1;
  const std::vector<ScanRecord> a = runAll(smallRoom());
  const std::vector<ScanRecord> b = runAll(other);
  ASSERT_EQ(a.size(), b.size());
  // The robot steers by its true pose, so the same physics gives the same path...
  EXPECT_EQ(a.back().true_pose.x, b.back().true_pose.x);
  // ...but the scans and the odometry differ.
  EXPECT_NE(a.back().odometry_pose.x, b.back().odometry_pose.x);
  EXPECT_NE(std::memcmp(a[5].scan.ranges.data(), b[5].scan.ranges.data(), 400 * sizeof(float)), 0);
}

TEST(Simulator, NoiseOffGivesExactOdometryAndScans) {
  World world = smallRoom();
  world.odometry = OdometryNoise::none();
  world.lidar.range_noise = 0.0;
  world.lidar.bearing_noise = 0.0;
  const std::vector<ScanRecord> records = runAll(world);
  for (const ScanRecord& r : records) {
    ASSERT_NEAR(r.odometry_pose.x, r.true_pose.x, 1e-9);
    ASSERT_NEAR(r.odometry_pose.y, r.true_pose.y, 1e-9);
    ASSERT_NEAR(std::abs(Pose2D::normalizeAngle(r.odometry_pose.theta - r.true_pose.theta)), 0.0, 1e-9);
  }
  // At the start (1.2, 1.2) facing east, the beam straight back (bearing -pi) meets the west
  // wall's inside face x = 0.2 after 1 m, and the one at -pi / 2 the south wall after 1 m.
  EXPECT_NEAR(records[0].scan.ranges[0], 1.0, 1e-4);
  EXPECT_NEAR(records[0].scan.ranges[100], 1.0, 1e-4);
}

TEST(Simulator, OdometryDriftsWithTheDefaultNoise) {
  const std::vector<ScanRecord> records = runAll(smallRoom());
  const double error = (records.back().odometry_pose.position() - records.back().true_pose.position()).norm();
  // The default sigma over ~15 m is 0.1 * 0.01 * sqrt(15) = 4 mm in each direction: there is
  // drift, and it is small.
  EXPECT_GT(error, 1e-5);
  EXPECT_LT(error, 0.03);
}

// A 10 x 10 room with a closed 2 x 2 closet in the middle: waypoint 1 is inside the closet.
World roomWithCloset(OnBlocked on_blocked) {
  World world;
  world.name = "closet";
  world.map = {{0, 0}, {10, 10}};
  world.obstacles.push_back(Wall{{{0.1, 0.1}, {9.9, 0.1}, {9.9, 9.9}, {0.1, 9.9}, {0.1, 0.1}}, 0.2});
  world.obstacles.push_back(Wall{{{4, 4}, {6, 4}, {6, 6}, {4, 6}, {4, 4}}, 0.1});
  world.robot.start = {2, 5, 0};
  world.trajectory.waypoints = {{2, 2}, {5, 5}, {8, 8}};
  world.trajectory.blocked_timeout = 3.0;
  world.trajectory.on_blocked = on_blocked;
  world.lidar.beams = 36;
  return world;
}

TEST(Simulator, BlockedWaypointIsReportedWithItsIndexAndSkipped) {
  RunSummary summary;
  const std::vector<ScanRecord> records = runAll(roomWithCloset(OnBlocked::Skip), &summary);
  ASSERT_EQ(summary.events.size(), 3u);
  EXPECT_EQ(summary.events[0].kind, WaypointEvent::Kind::Reached);
  EXPECT_EQ(summary.events[1].index, 1u);
  EXPECT_EQ(summary.events[1].kind, WaypointEvent::Kind::Blocked);
  // It gave up against the closet's wall (x or y = 4 - 0.05), a radius away from it.
  const Pose2D at = summary.events[1].pose;
  EXPECT_LT(std::min(std::abs(at.x - 3.74), std::abs(at.y - 3.74)), 0.03);
  EXPECT_EQ(summary.events[2].index, 2u);
  EXPECT_EQ(summary.events[2].kind, WaypointEvent::Kind::Reached);
  EXPECT_FALSE(summary.completed());
  EXPECT_LT((records.back().true_pose.position() - Eigen::Vector2d(8, 8)).norm(), 0.1);
}

TEST(Simulator, BlockedWaypointStopsTheRunWhenConfigured) {
  RunSummary summary;
  const std::vector<ScanRecord> records = runAll(roomWithCloset(OnBlocked::Stop), &summary);
  ASSERT_EQ(summary.events.size(), 2u);
  EXPECT_EQ(summary.events[1].index, 1u);
  EXPECT_EQ(summary.events[1].kind, WaypointEvent::Kind::Blocked);
  // The run ends one scan after giving up.
  EXPECT_LE(records.back().time - summary.events[1].time, 0.1 + 1e-9);
}

TEST(Simulator, PhysicsRateMustBeAMultipleOfTheLidarRate) {
  World world = smallRoom();
  world.physics_rate = 95.0;
  EXPECT_THROW(Simulator{world}, Error);
  world.physics_rate = 5.0;
  EXPECT_THROW(Simulator{world}, Error);
  world.physics_rate = 200.0;
  Simulator fast(world);
  (void)fast.next();
  EXPECT_NEAR(fast.next()->time, 0.1, 1e-12);
}

TEST(Simulator, KeepsRunningAndTakesNewWaypointsWhenAskedTo) {
  Simulator simulator(smallRoom());
  simulator.keepRunning(true);
  simulator.setWaypoints({});  // Stand: the tour is over at once, but the run goes on.
  for (int i = 0; i < 30; ++i) ASSERT_TRUE(simulator.next().has_value());
  EXPECT_FALSE(simulator.driving());
  EXPECT_NEAR(simulator.truePose().x, 1.2, 1e-3);
  simulator.setWaypoints({Eigen::Vector2d(2.0, 1.2)});
  EXPECT_TRUE(simulator.driving());
  for (int i = 0; i < 200 && simulator.driving(); ++i) ASSERT_TRUE(simulator.next().has_value());
  EXPECT_FALSE(simulator.driving());
  EXPECT_NEAR(simulator.truePose().x, 2.0, 0.06);
  ASSERT_EQ(simulator.tourEvents().size(), 1u);
  EXPECT_EQ(simulator.tourEvents()[0].kind, WaypointEvent::Kind::Reached);
  EXPECT_EQ(simulator.allEvents().size(), 1u);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(simulator.next().has_value());  // Still running.
}

TEST(Simulator, EmptyTourGivesTwoScans) {
  World world = smallRoom();
  world.trajectory.waypoints.clear();
  RunSummary summary;
  const std::vector<ScanRecord> records = runAll(world, &summary);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[1].true_pose.x, records[0].true_pose.x);
  EXPECT_TRUE(summary.completed());
}

// Issue 14, item 1: every value the world reader accepts must be one Box2D accepts. A world at
// the edge of each limit (limits.hpp) runs without a Box2D assertion, and its scans stay
// within range.
TEST(Simulator, WorldAtEveryLimitRunsThroughBox2D) {
  const std::string text = R"(name: limits
map:
  size: [4, 3]
obstacles:
  - {type: box, centre: [3, 1.5], size: [0.01, 0.01]}
  - {type: circle, centre: [3.5, 2.5], radius: 0.01}
  - {type: wall, thickness: 0.01, points: [[0.5, 2.9], [3.5, 2.9]]}
robot:
  diameter: 0.01
  start: [1, 1, 0]
  max_speed: 200
  max_turn_rate: 150
lidar:
  beams: 10000
  range_min: 0
  range_max: 0.01
  rate: 100
  mounting: [10, 0, 0]
  angle_min: 6.283185307179586
trajectory:
  waypoints: [[2, 1]]
  blocked_timeout: 0.05
physics_rate: 100
)";
  const World world = parseWorld(text, "limits.yaml", ".");
  Simulator simulator(world);
  for (int i = 0; i < 20; ++i) {
    const std::optional<ScanRecord> r = simulator.next();
    if (!r) break;
    ASSERT_EQ(r->scan.ranges.size(), 10000u);
    for (const float range : r->scan.ranges) {
      ASSERT_TRUE(std::isfinite(range));
      ASSERT_LE(range, 0.01f);
    }
    EXPECT_TRUE(r->true_pose.isFinite());
  }
}

// Worlds built in code get the same limits, as an agm::Error naming the field (no abort).
TEST(Simulator, WorldsBuiltInCodeAreCheckedBeforeBox2DSeesThem) {
  const auto errorOf = [](const World& world) -> std::string {
    try {
      Simulator simulator(world);
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  };
  World tiny = smallRoom();
  tiny.robot.diameter = 1e-30;
  EXPECT_NE(errorOf(tiny).find("robot.diameter 1e-30"), std::string::npos) << errorOf(tiny);
  World short_range = smallRoom();
  short_range.lidar.range_max = 1e-30;
  EXPECT_NE(errorOf(short_range).find("lidar.range_max 1e-30"), std::string::npos);
  World far = smallRoom();
  far.lidar.mounting = Pose2D{1e30, 0.0, 0.0};
  EXPECT_NE(errorOf(far).find("lidar.mounting.x 1e+30"), std::string::npos) << errorOf(far);
  World beams = smallRoom();
  beams.lidar.beams = 2147483647;
  EXPECT_NE(errorOf(beams).find("lidar.beams 2147483647"), std::string::npos) << errorOf(beams);
  World fast = smallRoom();
  fast.physics_rate = 1e9;
  EXPECT_NE(errorOf(fast).find("physics_rate 1000000000"), std::string::npos) << errorOf(fast);
  World piled = smallRoom();
  piled.obstacles.assign(2000, Circle{{2.0, 2.0}, 0.5});  // 1,999,000 overlapping pairs.
  EXPECT_NE(errorOf(piled).find("more than 1000000 pairs of obstacle shapes overlap"),
            std::string::npos)
      << errorOf(piled);
}

// Found by fuzz_simulation: a box turned by 1e300 rad became an infinite float angle in Box2D
// and NaN corners, and the lidar's ray cast asserted. The angle is reduced first; the box then
// stands where a box turned by 1e300 mod 2 pi does.
TEST(Simulator, HugeBoxAnglesAreReducedBeforeBox2D) {
  World world = smallRoom();
  world.obstacles.push_back(Box{{2.0, 2.0}, {0.4, 0.4}, 1e300});
  Simulator simulator(world);
  for (int i = 0; i < 3; ++i) {
    const std::optional<ScanRecord> r = simulator.next();
    ASSERT_TRUE(r);
    for (const float range : r->scan.ranges) ASSERT_TRUE(std::isfinite(range));
  }
}

// The pair count is exact below the limit: n shapes on one point make n (n - 1) / 2 pairs, and
// shapes far apart (beyond their fattened boxes, 0.1 m each side) make none.
TEST(Simulator, CountsOverlappingPairsLikeTheBroadPhase) {
  World world;
  world.obstacles.assign(100, Circle{{2.0, 2.0}, 0.5});
  EXPECT_EQ(countOverlappingPairs(world, 1000000), 4950u);
  EXPECT_EQ(countOverlappingPairs(world, 100), 101u);  // Stops past the limit.
  world.obstacles.clear();
  for (int i = 0; i < 100; ++i) world.obstacles.push_back(Circle{{2.0 * i, 0.0}, 0.5});
  EXPECT_EQ(countOverlappingPairs(world, 1000000), 0u);
}

}  // namespace
}  // namespace agm::sim
