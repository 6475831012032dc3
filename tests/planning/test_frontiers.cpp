// Frontiers on hand-built maps, and against a brute-force count over the flat grid's cell
// edges (every edge between an unknown and a free cell, joined through shared end points).
#include "agm/planning/frontiers.hpp"

#include "planning_maps.hpp"

#include <gtest/gtest.h>

#include <map>
#include <numeric>

namespace agm::planning {
namespace {

test::PlanningMaps unknownMap() {
  GridConfig config;
  config.size = {20.0, 20.0};
  config.resolution = 0.1;
  test::PlanningMaps maps(config);
  maps.fill(0, 0, maps.width - 1, maps.height - 1, Occupancy::Unknown);
  return maps;
}

// Unknown space with a free rectangle of [5, 9] x [6, 8] m.
test::PlanningMaps freeRectangleMap() {
  test::PlanningMaps maps = unknownMap();
  maps.fill(50, 60, 89, 79, Occupancy::Free);
  maps.commit();
  return maps;
}

TEST(Frontiers, AFreeRectangleInUnknownSpaceIsOneRegionAroundIt) {
  const test::PlanningMaps maps = freeRectangleMap();
  FrontierOptions options;
  options.radius = 0.25;
  const auto regions = findFrontiers(maps.tree9, options);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_NEAR(regions[0].length_m, 2 * (4.0 + 2.0), 1e-9);
  EXPECT_EQ(regions[0].cells, 120u);
  EXPECT_NEAR(regions[0].centroid.x(), 7.0, 1e-9);
  EXPECT_NEAR(regions[0].centroid.y(), 7.0, 1e-9);
  ASSERT_TRUE(regions[0].has_goal);
  EXPECT_EQ(maps.tree9.occupancy(regions[0].goal.position()), Occupancy::Free);
  EXPECT_FALSE(regions[0].reachable);  // Nothing asked to plan.
}

// A world's extent ends where the free rectangle's west, south and east sides do: the unknown
// space beyond them is not there to map, so only its north side is a frontier.
TEST(Frontiers, BordersWithUnknownSpaceBeyondTheBoundsAreNoFrontier) {
  const test::PlanningMaps maps = freeRectangleMap();
  FrontierOptions options;
  options.radius = 0.25;
  options.unknown_bounds = Eigen::AlignedBox2d(Eigen::Vector2d(5.0, 6.0), Eigen::Vector2d(9.0, 20.0));
  for (const auto& regions : {findFrontiers(maps.tree9, options), findFrontiers(maps.tree4, options)}) {
    ASSERT_EQ(regions.size(), 1u);
    EXPECT_NEAR(regions[0].length_m, 4.0, 1e-9);
    EXPECT_NEAR(regions[0].centroid.x(), 7.0, 1e-9);
    EXPECT_NEAR(regions[0].centroid.y(), 8.0, 1e-9);
  }
  // Bounds round the rectangle alone: no frontier at all.
  options.unknown_bounds = Eigen::AlignedBox2d(Eigen::Vector2d(5.0, 6.0), Eigen::Vector2d(9.0, 8.0));
  EXPECT_TRUE(findFrontiers(maps.tree9, options).empty());
  EXPECT_TRUE(findFrontiers(maps.tree4, options).empty());
}

TEST(Frontiers, AnOpenSideOfAWalledRoomIsTheFrontierAndItsGoalIsReachable) {
  test::PlanningMaps maps = unknownMap();
  maps.fill(20, 20, 80, 80, Occupancy::Occupied);  // Walls round [2.1, 8] x [2.1, 8] m ...
  maps.fill(21, 21, 79, 79, Occupancy::Free);
  maps.fill(80, 21, 80, 79, Occupancy::Free);      // ... open on the side x = 8.1 m.
  maps.commit();
  FrontierOptions options;
  options.radius = 0.25;
  options.from = Eigen::Vector2d(4.0, 5.0);
  const auto regions = findFrontiers(maps.tree9, options);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_NEAR(regions[0].length_m, 5.9, 1e-9);  // Cells 21..79 along x = 8.1 m.
  EXPECT_NEAR(regions[0].centroid.x(), 8.1, 1e-9);
  EXPECT_NEAR(regions[0].centroid.y(), 5.05, 1e-9);
  ASSERT_TRUE(regions[0].reachable);
  EXPECT_LT(regions[0].goal.x, 8.1);  // On the known side.
  EXPECT_GT(regions[0].path_length_m, 3.0);

  // Closing the side leaves no frontier at all.
  maps.fill(80, 21, 80, 79, Occupancy::Occupied);
  maps.commit();
  EXPECT_TRUE(findFrontiers(maps.tree9, options).empty());
  EXPECT_TRUE(findFrontiers(maps.tree4, options).empty());
}

TEST(Frontiers, TwoRoomsGiveTwoRegionsLongestFirstAndShortOnesAreDropped) {
  test::PlanningMaps maps = unknownMap();
  maps.fill(10, 10, 59, 29, Occupancy::Free);    // 5 x 2 m: border 14 m.
  maps.fill(120, 120, 129, 129, Occupancy::Free);  // 1 x 1 m: border 4 m.
  maps.commit();
  FrontierOptions options;
  options.radius = 0.2;
  auto regions = findFrontiers(maps.tree4, options);
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_NEAR(regions[0].length_m, 14.0, 1e-9);
  EXPECT_NEAR(regions[1].length_m, 4.0, 1e-9);
  options.min_length = 5.0;
  regions = findFrontiers(maps.tree4, options);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_NEAR(regions[0].length_m, 14.0, 1e-9);
}

// Brute force over the flat grid: each unit edge between an unknown cell and a free cell
// (outside the grid is unknown but the tree's extent is larger, so only inside edges count).
struct Brute {
  double length = 0.0;
  std::size_t regions = 0;
};
Brute bruteForce(test::PlanningMaps& maps) {
  std::vector<std::array<std::int64_t, 4>> edges;  // x0 y0 x1 y1 in lattice points.
  for (std::int32_t y = 0; y < maps.height; ++y) {
    for (std::int32_t x = 0; x < maps.width; ++x) {
      if (x + 1 < maps.width) {
        const Occupancy a = maps.at(x, y), b = maps.at(x + 1, y);
        if ((a == Occupancy::Unknown && b == Occupancy::Free) || (a == Occupancy::Free && b == Occupancy::Unknown)) {
          edges.push_back({x + 1, y, x + 1, y + 1});
        }
      }
      if (y + 1 < maps.height) {
        const Occupancy a = maps.at(x, y), b = maps.at(x, y + 1);
        if ((a == Occupancy::Unknown && b == Occupancy::Free) || (a == Occupancy::Free && b == Occupancy::Unknown)) {
          edges.push_back({x, y + 1, x + 1, y + 1});
        }
      }
    }
  }
  std::vector<std::size_t> parent(edges.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::map<std::pair<std::int64_t, std::int64_t>, std::size_t> at;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    for (int end = 0; end < 2; ++end) {
      const auto key = std::make_pair(edges[i][2 * end], edges[i][2 * end + 1]);
      const auto [it, inserted] = at.try_emplace(key, i);
      if (!inserted) parent[root(i)] = root(it->second);
    }
  }
  Brute brute;
  brute.length = static_cast<double>(edges.size()) * maps.config.resolution;
  for (std::size_t i = 0; i < edges.size(); ++i) brute.regions += root(i) == i;
  return brute;
}

TEST(Frontiers, MatchTheFlatGridsUnknownFreeEdges) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    test::PlanningMaps maps = test::generatedMap(seed);
    // Unknown patches inside the walled floor, some touching free space.
    std::mt19937 rng(seed);
    std::uniform_int_distribution<std::int32_t> at(5, 180), side(3, 30);
    for (int i = 0; i < 6; ++i) {
      const std::int32_t x = at(rng), y = at(rng);
      maps.fill(x, y, x + side(rng), y + side(rng), Occupancy::Unknown);
    }
    maps.commit();
    const Brute brute = bruteForce(maps);
    for (int n : {9, 4}) {
      FrontierStats stats;
      const auto regions = n == 9 ? findFrontiers(maps.tree9, FrontierOptions(), &stats)
                                  : findFrontiers(maps.tree4, FrontierOptions(), &stats);
      // The descent skips at least half the tree on these cluttered floors (the nodes are
      // mostly round the walls and boxes, beside the unknown patches).
      EXPECT_LT(stats.nodes_visited * 2, n == 9 ? maps.tree9.nodeCount() : maps.tree4.nodeCount())
          << stats.nodes_visited;
      double length = 0.0;
      for (const FrontierRegion& region : regions) length += region.length_m;
      EXPECT_NEAR(length, brute.length, 1e-6) << "seed " << seed << " N=" << n;
      EXPECT_EQ(regions.size(), brute.regions) << "seed " << seed << " N=" << n;
      for (const FrontierRegion& region : regions) {
        if (!region.has_goal) continue;
        EXPECT_EQ(maps.flat.occupancy(region.goal.position()), Occupancy::Free);
      }
    }
  }
}

}  // namespace
}  // namespace agm::planning
