// updateAlongRay edits the tree while it walks; the references are the flat walk (which cells,
// in which order) and the same updates made one by one through AdaptiveGrid::update(), which
// keeps the tree fully merged after every cell (the same values, the same structure).
#include "agm/sensor/ray_update.hpp"

#include "agm/core/uniform_grid.hpp"

#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

namespace agm {
namespace {

using Keys = std::vector<CellKey>;
using Preorder = std::vector<std::pair<bool, LogOdds::Steps>>;

template <int N>
Preorder preorderOf(const AdaptiveGrid<N>& tree) {
  Preorder nodes;
  tree.visitPreorder([&](bool inner, LogOdds value) { nodes.emplace_back(inner, value.steps()); });
  return nodes;
}

Keys flatWalk(const UniformGrid& grid, const RayParam& ray) {
  Keys keys;
  walkRay(grid, ray, [&](const RaySpan& span) {
    keys.push_back(span.min_key);
    return true;
  });
  return keys;
}

// A square map whose root the flat grid covers exactly (81 = 3^4, 64 = 2^6 cells of 0.1 m):
// large free leaves a few misses above the clamp, with scattered occupied cells, so rays cross
// leaves of every size and misses clamp them as the test goes.
template <int N>
struct Scene {
  static constexpr int kCells = N == 9 ? 81 : 64;
  GridConfig config;
  AdaptiveGrid<N> tree;
  UniformGrid flat;
  std::mt19937 rng;

  static GridConfig makeConfig(std::size_t max_nodes) {
    GridConfig config;
    config.origin = {-1.0, -2.0};
    config.size = {kCells * 0.1, kCells * 0.1};
    config.resolution = 0.1;
    config.allow_growth = false;
    if (max_nodes > 0) config.max_nodes = max_nodes;
    return config;
  }
  explicit Scene(unsigned seed, std::size_t max_nodes = 0)
      : config(makeConfig(max_nodes)), tree(config), flat(makeConfig(0)), rng(seed) {
    for (std::int32_t y = 0; y < kCells; ++y) {
      for (std::int32_t x = 0; x < kCells; ++x) {
        set(CellKey{x, y}, LogOdds::fromSteps(tree.rules().clampMin().steps() + 1000));
      }
    }
    std::uniform_int_distribution<int> cell(0, kCells - 1);
    for (int i = 0; i < 60; ++i) set(CellKey{cell(rng), cell(rng)}, tree.rules().clampMax());
  }
  void set(CellKey key, LogOdds value) {
    tree.set(key, value);
    flat.set(key, value);
  }
  RayParam randomRay() {
    std::uniform_real_distribution<double> coord(-3.0, kCells * 0.1 + 1.0);
    return RayParam(tree.lattice(), Eigen::Vector2d(coord(rng), coord(rng)), Eigen::Vector2d(coord(rng), coord(rng)));
  }
};

// Every cell along the ray, the walk's update applied to the flat grid and, one cell at a time
// through update(), to a copy of the tree: the reference the edited tree must equal.
template <int N>
void expectWalkEqualsCellByCellUpdates(unsigned seed, LogOddsDelta delta, bool skip_unchanged) {
  Scene<N> scene(seed);
  AdaptiveGrid<N> reference = scene.tree;
  const OccupancyRules& rules = scene.tree.rules();
  std::size_t skipped_steps = 0, cells = 0;
  for (int i = 0; i < 1500; ++i) {
    const RayParam ray = scene.randomRay();
    Keys expected;
    for (const CellKey key : flatWalk(scene.flat, ray)) {
      const LogOdds old = scene.flat.logOdds(key);
      if (skip_unchanged && rules.apply(old, delta) == old) continue;
      expected.push_back(key);
      scene.flat.set(key, rules.apply(old, delta));
      reference.update(key, delta);
    }
    Keys written;
    auto affects = [&](LogOdds value) { return !skip_unchanged || rules.apply(value, delta) != value; };
    const std::size_t steps = updateAlongRay(scene.tree, ray, affects, [&](CellKey key, LogOdds old) {
      written.push_back(key);
      EXPECT_EQ(old, scene.tree.logOdds(key));
      return rules.apply(old, delta);
    });
    ASSERT_EQ(written, expected) << "ray " << i;
    ASSERT_EQ(preorderOf(scene.tree), preorderOf(reference)) << "ray " << i;
    cells += expected.size();
    skipped_steps += steps - written.size();
  }
  for (const bool occupied : {false, true}) {
    const Occupancy kind = occupied ? Occupancy::Occupied : Occupancy::Free;
    std::uniform_real_distribution<double> coord(-1.5, Scene<N>::kCells * 0.1 - 1.0);
    for (int i = 0; i < 300; ++i) {  // The summaries, against the cells themselves.
      const Eigen::Vector2d corner(coord(scene.rng), coord(scene.rng));
      const Eigen::AlignedBox2d box(corner, corner + Eigen::Vector2d(0.35, 0.55));
      bool any = false;
      scene.flat.forEachCell([&](CellKey key, LogOdds value) {
        any = any || (rules.classify(value) == kind && scene.flat.lattice().boxOf(key, 1).intersects(box));
      });
      ASSERT_EQ(scene.tree.anyIn(box, kind), any) << "box " << i;
    }
  }
  EXPECT_GT(cells, 10000u);
  if (skip_unchanged) {
    EXPECT_GT(skipped_steps, 0u);  // Clamped leaves passed whole.
  }
}

TEST(UpdateAlongRay, MissesEqualCellByCellUpdatesNineWay) { expectWalkEqualsCellByCellUpdates<9>(1, LogOddsDelta{-400}, true); }
TEST(UpdateAlongRay, MissesEqualCellByCellUpdatesQuadtree) { expectWalkEqualsCellByCellUpdates<4>(2, LogOddsDelta{-400}, true); }
// Raising every cell splits the free leaves and merges blocks as they reach the maximum.
TEST(UpdateAlongRay, RaisesEqualCellByCellUpdatesNineWay) { expectWalkEqualsCellByCellUpdates<9>(3, LogOddsDelta{700}, false); }
TEST(UpdateAlongRay, RaisesEqualCellByCellUpdatesQuadtree) { expectWalkEqualsCellByCellUpdates<4>(4, LogOddsDelta{700}, false); }

// On a map deep enough for AdaptiveGrid's lookup table (729 and 1024 cells a side), the walk's
// splits and merges of the table's nodes keep point queries (which start from the table) equal
// to the flat grid given the same updates, cell for cell: after random rays (splits), after
// sweeps of misses along every row until all is free at the clamp (the table's squares merge,
// and at last the root: the table is dropped), and after random rays again (the root splits:
// the table is made anew).
template <int N>
void expectQueriesAfterWalksEqualTheFlatGrid(unsigned seed) {
  GridConfig config;
  const int cells = N == 9 ? 729 : 1024;
  const double side = cells * 0.1;
  config.size = {side, side};
  config.resolution = 0.1;
  config.allow_growth = false;
  AdaptiveGrid<N> tree(config);
  UniformGrid flat(config);
  const OccupancyRules& rules = tree.rules();
  auto walk = [&](const Eigen::Vector2d& from, const Eigen::Vector2d& to, LogOddsDelta delta) {
    const RayParam ray(tree.lattice(), from, to);
    for (const CellKey key : flatWalk(flat, ray)) flat.set(key, rules.apply(flat.logOdds(key), delta));
    updateAlongRay(tree, ray, [&](LogOdds value) { return rules.apply(value, delta) != value; },
                   [&](CellKey, LogOdds old) { return rules.apply(old, delta); });
  };
  auto expectEqual = [&](const char* stage) {
    std::size_t differing = 0;
    flat.forEachCell([&](CellKey key, LogOdds value) { differing += tree.logOdds(key) != value; });
    EXPECT_EQ(differing, 0u) << stage;
  };
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(-2.0, side + 2.0);
  std::uniform_real_distribution<double> near(-6.0, 6.0);
  auto randomRays = [&](int count) {
    for (int i = 0; i < count; ++i) {
      const Eigen::Vector2d from(coord(rng), coord(rng));
      const Eigen::Vector2d to = i % 4 == 0 ? Eigen::Vector2d(coord(rng), coord(rng)) : from + Eigen::Vector2d(near(rng), near(rng));
      walk(from, to, LogOddsDelta{static_cast<std::int16_t>(i % 5 == 0 ? 900 : -400)});
    }
  };
  randomRays(1000);
  expectEqual("after random rays");
  const std::size_t merges = tree.mergeCount();
  for (int pass = 0; pass < 40 && tree.leafCount() > 1; ++pass) {
    for (int row = 0; row < cells; ++row) {
      const double y = (row + 0.5) * 0.1;
      walk(Eigen::Vector2d(-1.0, y), Eigen::Vector2d(side + 1.0, y), LogOddsDelta{-400});
    }
    expectEqual("after a sweep");
  }
  ASSERT_EQ(tree.leafCount(), 1u);  // Everything free at the clamp: the root is one leaf.
  EXPECT_GT(tree.mergeCount(), merges);
  expectEqual("all free");
  randomRays(300);
  expectEqual("after random rays on the merged map");
}

TEST(UpdateAlongRay, PointQueriesAfterWalksEqualTheFlatGridNineWay) { expectQueriesAfterWalksEqualTheFlatGrid<9>(11); }
TEST(UpdateAlongRay, PointQueriesAfterWalksEqualTheFlatGridQuadtree) { expectQueriesAfterWalksEqualTheFlatGrid<4>(12); }

TEST(UpdateAlongRay, ANodeBudgetSpentMidRayLeavesTheTreeMergedAndTrue) {
  Scene<9> scene(5, 3000);
  const OccupancyRules& rules = scene.tree.rules();
  bool threw = false;
  for (int i = 0; i < 200 && !threw; ++i) {
    const RayParam ray = scene.randomRay();
    std::int16_t next = 0;
    try {
      // A different value per cell, so nothing merges and every cell needs a block.
      updateAlongRay(scene.tree, ray, [](LogOdds) { return true; },
                     [&](CellKey, LogOdds) { return LogOdds::fromSteps(++next % 2000 + 1); });
    } catch (const Error&) {
      threw = true;
    }
  }
  ASSERT_TRUE(threw);
  // Fully merged: a tree rebuilt from its own pre-order (which merges any equal block) is no
  // smaller; summaries true: every free and occupied cell is found through them.
  Preorder nodes = preorderOf(scene.tree);
  std::size_t next = 0;
  const AdaptiveGrid<9> rebuilt = AdaptiveGrid<9>::fromPreorder(
      scene.config, scene.tree.depth(), scene.tree.rootMinKey(), [&] {
        const auto [inner, steps] = nodes.at(next++);
        return std::make_pair(inner, LogOdds::fromStepsUnchecked(steps));
      });
  EXPECT_EQ(rebuilt.nodeCount(), scene.tree.nodeCount());
  for (std::int32_t y = 0; y < Scene<9>::kCells; ++y) {
    for (std::int32_t x = 0; x < Scene<9>::kCells; ++x) {
      const CellKey key{x, y};
      const Occupancy kind = rules.classify(scene.tree.logOdds(key));
      if (kind == Occupancy::Unknown) continue;
      const Eigen::AlignedBox2d centre(scene.tree.lattice().centreOf(key));
      ASSERT_TRUE(scene.tree.anyIn(centre, kind)) << x << ", " << y;
    }
  }
}

}  // namespace
}  // namespace agm
