// The exploration loop on the small room: it stops by itself, without collisions, with the
// reachable free space mapped; coverage is measured against the world's own geometry.
#include "agm/explore/explorer.hpp"

#include "agm/sim/world_file.hpp"

#include <gtest/gtest.h>

#include <string>

namespace agm::explore {
namespace {

TEST(ReachableSpace, IsTheRoomInsideTheWallsLessTheFurniture) {
  const sim::World world = sim::loadWorld(AGM_SOURCE_DIR "/worlds/small_room.yaml");
  const ReachableSpace space(world, 0.05, 0.21);
  // The inside is 7.6 x 5.6 m; the disc's centre keeps 0.21 m from the walls: 7.18 x 5.18 m,
  // less the table, pillar and cabinet grown by the radius (roughly 4 m^2).
  const double area = static_cast<double>(space.centres().size()) * 0.05 * 0.05;
  EXPECT_GT(area, 7.18 * 5.18 - 6.0);
  EXPECT_LT(area, 7.18 * 5.18 - 2.0);
}

// The world's map extent at 5 cm.
GridConfig mapConfigOf(const sim::World& world) {
  GridConfig config;
  config.origin = world.map.origin;
  config.size = world.map.size;
  config.resolution = 0.05;
  return config;
}

TEST(Explore, AFollowLookaheadOutsideItsRangeIsRefusedByName) {
  const sim::World world = sim::loadWorld(AGM_SOURCE_DIR "/worlds/small_room.yaml");
  const GridConfig config = mapConfigOf(world);
  AdaptiveGrid<9> map(config);
  for (double lookahead : {-0.1, 1e30}) {
    ExploreOptions options;
    options.follow_lookahead = lookahead;
    try {
      (void)explore(world, map, options);
      ADD_FAILURE() << lookahead << " was taken";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("ExploreOptions::follow_lookahead: expected a distance in [0, 10000] m, got ", 0), 0u)
          << e.what();
    }
  }
  EXPECT_EQ(map.leafCount(), 1u) << "nothing was mapped";
}

TEST(Explore, MapsTheSmallRoomByItselfWithoutCollisions) {
  const sim::World world = sim::loadWorld(AGM_SOURCE_DIR "/worlds/small_room.yaml");
  const GridConfig config = mapConfigOf(world);
  for (int n : {9, 4}) {
    ExploreOptions options;
    options.max_time = 600.0;
    ExploreResult result;
    std::size_t calls = 0;
    double last_time = -1.0;
    auto progress = [&](const ExploreProgress& p) {
      ++calls;
      EXPECT_GT(p.sim_time, last_time);
      last_time = p.sim_time;
      ASSERT_NE(p.trail, nullptr);
      ASSERT_FALSE(p.trail->empty());
      EXPECT_LE((p.trail->back() - p.pose.position()).norm(), 0.1 + 1e-9) << "the trail reaches the robot";
    };
    if (n == 9) {
      AdaptiveGrid<9> map(config);
      result = explore(world, map, options, progress);
    } else {
      AdaptiveGrid<4> map(config);
      result = explore(world, map, options, progress);
    }
    EXPECT_EQ(calls + 1, result.coverage_over_time.size()) << "a call at every coverage sample but the last";
    // The trail: from the start, a point every 0.1 m or more, as long as the path driven (a
    // polyline through points of the path is at most as long, and misses at most the pieces
    // between samples).
    ASSERT_GE(result.trail.size(), 2u);
    EXPECT_NEAR(result.trail.front().x(), world.robot.start.x, 1e-6);
    EXPECT_NEAR(result.trail.front().y(), world.robot.start.y, 1e-6);
    double trail_length = 0.0;
    for (std::size_t i = 1; i < result.trail.size(); ++i) {
      const double step = (result.trail[i] - result.trail[i - 1]).norm();
      if (i + 1 < result.trail.size()) {
        EXPECT_GE(step, 0.1);
      }
      trail_length += step;
    }
    EXPECT_LE(trail_length, result.path_length_m + 1e-6);
    EXPECT_GE(trail_length, 0.95 * result.path_length_m);
    EXPECT_GT(result.plans, 0u);
    EXPECT_GT(result.expanded, 0u);
    std::cout << "N=" << n << ": coverage " << result.coverage << ", collisions " << result.collisions
              << ", path " << result.path_length_m << " m, " << result.sim_time_s << " s simulated, "
              << result.goals << " goals, " << result.replans << " replans, " << result.wall_time_s
              << " s wall\n";
    EXPECT_TRUE(result.finished) << "N=" << n;
    EXPECT_EQ(result.collisions, 0u);
    EXPECT_GE(result.coverage, 0.99);
    EXPECT_GT(result.goals, 0u);
    ASSERT_GE(result.coverage_over_time.size(), 2u);
    EXPECT_LE(result.coverage_over_time.front().second, result.coverage_over_time.back().second);
  }
}

}  // namespace
}  // namespace agm::explore
