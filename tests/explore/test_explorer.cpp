// The exploration loop on the small room: it stops by itself, without collisions, with the
// reachable free space mapped; coverage is measured against the world's own geometry.
#include "agm/explore/explorer.hpp"

#include "agm/sim/world_file.hpp"

#include <gtest/gtest.h>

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

TEST(Explore, MapsTheSmallRoomByItselfWithoutCollisions) {
  const sim::World world = sim::loadWorld(AGM_SOURCE_DIR "/worlds/small_room.yaml");
  GridConfig config;
  config.origin = world.map.origin;
  config.size = world.map.size;
  config.resolution = 0.05;
  for (int n : {9, 4}) {
    ExploreOptions options;
    options.max_time = 600.0;
    ExploreResult result;
    if (n == 9) {
      AdaptiveGrid<9> map(config);
      result = explore(world, map, options);
    } else {
      AdaptiveGrid<4> map(config);
      result = explore(world, map, options);
    }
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
