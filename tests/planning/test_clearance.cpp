// Clearance on the tree against the flat reference's independent clearance test.
#include "agm/planning/clearance.hpp"

#include "flat_astar.hpp"
#include "planning_maps.hpp"

#include <gtest/gtest.h>

#include <random>

namespace agm::planning {
namespace {

TEST(Clearance, SegmentBoxDistanceMatchesHandValues) {
  const Eigen::AlignedBox2d box(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1));
  EXPECT_DOUBLE_EQ(segmentBoxDistance({2, 0.5}, {3, 0.5}, box), 1.0);       // Beside an edge.
  EXPECT_DOUBLE_EQ(segmentBoxDistance({-1, 0.5}, {2, 0.5}, box), 0.0);      // Through it.
  EXPECT_NEAR(segmentBoxDistance({3, 0}, {0, 3}, box), std::sqrt(0.5), 1e-12);  // Past the corner (1, 1).
  EXPECT_DOUBLE_EQ(segmentBoxDistance({2, 0}, {0, 2}, box), 0.0);               // Touching it.
  EXPECT_NEAR(segmentBoxDistance({2, 2}, {3, 3}, box), std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(pointBoxDistance({0.5, 0.5}, box), 0.0);
}

TEST(Clearance, AgreesWithTheFlatReferenceOnRandomSegments) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const test::PlanningMaps maps = test::generatedMap(seed);
    for (bool unknown_blocks : {false, true}) {
      const Clearance<9> tree(maps.tree9, ClearanceOptions{0.27, unknown_blocks});
      const Clearance<4> quad(maps.tree4, ClearanceOptions{0.27, unknown_blocks});
      const bench::FlatPlanner flat(maps.flat, 0.27, unknown_blocks);
      std::mt19937 rng(seed);
      std::uniform_real_distribution<double> u(0.3, 19.7), step(-3.0, 3.0);
      int clear = 0, blocked = 0;
      for (int i = 0; i < 2000; ++i) {
        const Eigen::Vector2d a(u(rng), u(rng));
        const Eigen::Vector2d b = i % 4 == 0 ? a : Eigen::Vector2d(a + Eigen::Vector2d(step(rng), step(rng)));
        if (!maps.flat.contains(b)) continue;
        const bool expected = flat.segmentClear(a, b);
        ASSERT_EQ(tree.segmentClear(a, b), expected) << "seed " << seed << " from " << a.transpose() << " to " << b.transpose();
        ASSERT_EQ(quad.segmentClear(a, b), expected);
        (expected ? clear : blocked) += 1;
      }
      EXPECT_GT(clear, 100);
      EXPECT_GT(blocked, 100);
    }
  }
}

TEST(Clearance, ClearSquaresHoldOnlyClearPoints) {
  const test::PlanningMaps maps = test::generatedMap(4);
  const Clearance<9> tree(maps.tree9, ClearanceOptions{0.27, false});
  const bench::FlatPlanner flat(maps.flat, 0.27);
  int squares = 0;
  maps.tree9.forEachLeaf([&](const LeafInfo<9>& leaf) {
    if (leaf.occupancy != Occupancy::Free || !tree.squareClear(leaf.bounds)) return;
    ++squares;
    for (const auto corner : {Eigen::AlignedBox2d::BottomLeft, Eigen::AlignedBox2d::TopRight,
                              Eigen::AlignedBox2d::BottomRight, Eigen::AlignedBox2d::TopLeft}) {
      EXPECT_TRUE(flat.pointClear(leaf.bounds.corner(corner))) << leaf.code.toString();
    }
  });
  EXPECT_GT(squares, 10);
}

}  // namespace
}  // namespace agm::planning
