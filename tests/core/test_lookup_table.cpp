// AdaptiveGrid's point queries start from a lookup table of the nodes a few levels above the
// finest cells, kept up to date by every split and merge at that level. The reference is the
// accessor's descent from the root (it never reads the table) and a flat grid given the same
// values; the maps are deep enough for a table (729 and 1024 cells a side: the table's nodes
// at level 3, squares of 27 cells, and at level 4, squares of 64), and the edits split and merge
// nodes at the table's level and above.
#include "agm/core/adaptive_grid.hpp"
#include "agm/core/uniform_grid.hpp"
#include "agm/core/unsigned_divider.hpp"
#include "tree_checks.hpp"

#include <gtest/gtest.h>

#include <random>

namespace agm {
namespace {

template <int N>
GridConfig deepConfig(bool growth) {
  GridConfig config;
  config.origin = {-3.0, 1.0};
  const int cells = N == 9 ? 729 : 1024;
  config.size = {cells * 0.1, cells * 0.1};
  config.resolution = 0.1;
  config.allow_growth = growth;
  return config;
}

// Every finest cell of the root, through the table (logOdds) and through the accessor.
template <int N>
void expectTableAgreesWithDescent(const AdaptiveGrid<N>& grid, const char* stage) {
  auto accessor = grid.accessor();
  EXPECT_EQ(test::cellsDiffering(grid, [&](CellKey key) { return accessor.logOdds(key); }), 0u) << stage;
}

template <int N>
void expectTableAgreesWithFlat(const AdaptiveGrid<N>& grid, const UniformGrid& flat, const char* stage) {
  std::size_t differing = 0;
  flat.forEachCell([&](CellKey key, LogOdds value) { differing += grid.logOdds(key) != value; });
  EXPECT_EQ(differing, 0u) << stage;
}

// Aligned squares of 'side' cells set to one value (whole subtrees merge into a leaf at the
// table's level or above it), single cells inside them set apart (the leaf splits down
// again), and a cursor's run of updates.
template <int N>
void editAndCheck(unsigned seed) {
  AdaptiveGrid<N> grid(deepConfig<N>(false));
  UniformGrid flat(deepConfig<N>(false));
  const auto cells = static_cast<std::int32_t>(N == 9 ? 729 : 1024);
  ASSERT_EQ(grid.rootCells(), cells);
  std::mt19937 rng(seed);
  const OccupancyRules& rules = grid.rules();
  const LogOdds values[] = {rules.clampMin(), rules.clampMax(), LogOdds::fromSteps(123)};
  auto setBoth = [&](CellKey key, LogOdds value) {
    grid.set(key, value);
    flat.set(key, value);
  };
  const std::int32_t table_side = N == 9 ? 27 : 64;  // A table node's square.
  for (int round = 0; round < 6; ++round) {
    for (const std::int32_t side : {table_side, table_side * (N == 9 ? 3 : 2), table_side / (N == 9 ? 3 : 2)}) {
      std::uniform_int_distribution<std::int32_t> corner(0, cells / side - 1);
      for (int i = 0; i < 3; ++i) {
        const std::int32_t x0 = corner(rng) * side, y0 = corner(rng) * side;
        const LogOdds value = values[rng() % 3];
        for (std::int32_t y = y0; y < y0 + side; ++y) {
          for (std::int32_t x = x0; x < x0 + side; ++x) setBoth(CellKey{x, y}, value);
        }
        std::uniform_int_distribution<std::int32_t> inside(0, side - 1);
        setBoth(CellKey{x0 + inside(rng), y0 + inside(rng)}, LogOdds::fromSteps(-77));
      }
    }
    auto cursor = grid.cursor();
    std::uniform_int_distribution<std::int32_t> cell(0, cells - 1);
    CellKey key{cell(rng), cell(rng)};
    for (int i = 0; i < 2000; ++i) {
      key.x = std::clamp(key.x + static_cast<std::int32_t>(rng() % 3) - 1, 0, cells - 1);
      key.y = std::clamp(key.y + static_cast<std::int32_t>(rng() % 3) - 1, 0, cells - 1);
      const LogOddsDelta delta{static_cast<std::int16_t>(i % 2 == 0 ? 300 : -200)};
      cursor.update(key, delta);
      flat.update(key, delta);
    }
    expectTableAgreesWithFlat(grid, flat, "after edits");
  }
  expectTableAgreesWithDescent(grid, "after edits");
  EXPECT_GT(grid.mergeCount(), 0u);
  grid.compact();
  expectTableAgreesWithFlat(grid, flat, "after compact()");
  const AdaptiveGrid<N> copy = grid;
  expectTableAgreesWithFlat(copy, flat, "a copy");
  // Reloaded from its own pre-order stream.
  std::vector<std::pair<bool, LogOdds>> nodes;
  grid.visitPreorder([&](bool inner, LogOdds value) { nodes.emplace_back(inner, value); });
  std::size_t next = 0;
  const AdaptiveGrid<N> loaded = AdaptiveGrid<N>::fromPreorder(grid.config(), grid.depth(), grid.rootMinKey(),
                                                               [&] { return nodes.at(next++); });
  expectTableAgreesWithFlat(loaded, flat, "loaded");
  grid.clear();
  expectTableAgreesWithDescent(grid, "after clear()");
  EXPECT_TRUE(grid.logOdds(CellKey{5, 5}).isUnknown());
  grid.set(CellKey{700, 3}, rules.clampMax());
  EXPECT_EQ(grid.logOdds(CellKey{700, 3}), rules.clampMax());
  expectTableAgreesWithDescent(grid, "after clear() and a set");
}

TEST(LookupTable, QueriesAgreeWithTheDescentThroughSplitsMergesAndCompactionNineWay) { editAndCheck<9>(1); }
TEST(LookupTable, QueriesAgreeWithTheDescentThroughSplitsMergesAndCompactionQuadtree) { editAndCheck<4>(2); }

// Growth adds a level above the root: the table is rebuilt for the new depth, and the old
// cells answer at their new place.
TEST(LookupTable, GrowthRebuildsTheTable) {
  AdaptiveGrid<9> grid(deepConfig<9>(true));
  grid.set(CellKey{100, 200}, grid.rules().clampMax());
  grid.set(CellKey{400, 401}, grid.rules().clampMin());
  const int depth = grid.depth();
  grid.update(Eigen::Vector2d(-3.0 - 200.0, 1.0 - 5.0), LogOddsDelta{500});  // Far outside: grows.
  ASSERT_GT(grid.depth(), depth);
  EXPECT_EQ(grid.logOdds(CellKey{100, 200}), grid.rules().clampMax());
  EXPECT_EQ(grid.logOdds(CellKey{400, 401}), grid.rules().clampMin());
  EXPECT_EQ(grid.logOdds(Eigen::Vector2d(-3.0 - 200.0, 1.0 - 5.0)), LogOdds::fromSteps(500));
  EXPECT_TRUE(grid.logOdds(CellKey{101, 200}).isUnknown());
}

// The divider against the division instruction: every divisor a table may use (powers of 2
// and 3 up to 2^30) and others, at and beside multiples, up to the largest local key.
TEST(UnsignedDivider, EqualsDivisionBelowTwoToThe31) {
  std::vector<std::uint32_t> divisors = {1, 2, 3, 5, 7, 10, 641, 65537, 2147483647u};
  for (std::uint32_t p = 2; p <= (1u << 30); p *= 2) divisors.push_back(p);
  for (std::uint32_t p = 3; p <= (1u << 30); p *= 3) divisors.push_back(p);
  std::mt19937 rng(3);
  for (const std::uint32_t d : divisors) {
    const UnsignedDivider divider(d);
    std::vector<std::uint32_t> ns = {0, 1, d - 1, d, 2147483647u, 2147483646u};
    for (std::uint64_t m = d; m < (1ull << 31); m = m * 3 + d) {
      for (const std::uint64_t n : {m - 1, m, m + 1}) {
        if (n < (1ull << 31)) ns.push_back(static_cast<std::uint32_t>(n));
      }
    }
    for (int i = 0; i < 200; ++i) ns.push_back(static_cast<std::uint32_t>(rng() >> 1));
    for (const std::uint32_t n : ns) {
      if (n >= (1u << 31)) continue;
      ASSERT_EQ(divider.divide(n), n / d) << n << " / " << d;
    }
  }
}

}  // namespace
}  // namespace agm
