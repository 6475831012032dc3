#include "agm/core/adaptive_grid.hpp"
#include "tree_checks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>
#include <map>
#include <random>

namespace agm {
namespace {

const LogOddsDelta kHit = LogOddsDelta::fromProbability(0.7);
const LogOddsDelta kMiss = LogOddsDelta::fromProbability(0.4);

GridConfig config(double side, double resolution) {
  GridConfig c;
  c.size = {side, side};
  c.resolution = resolution;
  return c;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(AdaptiveGrid, PaperRuleGivesDepthFiveFor50MetresAndTurtlebot) {
  GridConfig c;
  c.size = {50.0, 50.0};
  c.robot_size = 0.42;
  const AdaptiveGrid<9> grid(c);
  EXPECT_EQ(grid.depth(), 5);
  EXPECT_NEAR(grid.resolution(), 50.0 / 243.0, 1e-12);  // 0.206 m <= 0.21 m.
  // The quadtree's own rule: 50 / 2^8 = 0.195 m.
  const AdaptiveGrid<4> quad(c);
  EXPECT_EQ(quad.depth(), 8);
  EXPECT_NEAR(quad.resolution(), 50.0 / 256.0, 1e-12);
}

TEST(AdaptiveGrid, RootIsSmallestSquareCoveringTheMap) {
  GridConfig c;
  c.size = {50.0, 20.0};
  c.resolution = 0.05;  // 1000 cells: 3^7 = 2187 >= 1000 > 3^6 = 729.
  const AdaptiveGrid<9> grid(c);
  EXPECT_EQ(grid.depth(), 7);
  EXPECT_EQ(grid.rootCells(), 2187);
  EXPECT_DOUBLE_EQ(grid.bounds().sizes().x(), 2187 * 0.05);
  const AdaptiveGrid<4> quad(c);
  EXPECT_EQ(quad.depth(), 10);  // 2^10 = 1024.
  // A fresh map is one unknown leaf.
  EXPECT_EQ(grid.nodeCount(), 1u);
  EXPECT_EQ(grid.occupancy(Eigen::Vector2d(1, 1)), Occupancy::Unknown);
}

TEST(AdaptiveGrid, OneUpdateSplitsDownOnePathAndMergesBack) {
  AdaptiveGrid<9> grid(config(2.7, 0.1));  // Depth 3.
  ASSERT_EQ(grid.depth(), 3);
  EXPECT_TRUE(grid.update(CellKey{4, 4}, kHit));
  EXPECT_EQ(grid.nodeCount(), 1u + 3u * 9u);  // One block per level.
  EXPECT_EQ(grid.leafCount(), 1u + 3u * 8u);
  EXPECT_EQ(grid.occupancy(CellKey{4, 4}), Occupancy::Occupied);
  EXPECT_EQ(grid.occupancy(CellKey{4, 5}), Occupancy::Unknown);
  const auto leaf = grid.leafAt(CellKey{4, 4});
  ASSERT_TRUE(leaf);
  // Key (4, 4): col 4 -> digits (0, 1, 1), row 4 -> (0, 1, 1): codes 0, 4, 4.
  EXPECT_EQ(leaf->code.toString(), "044");
  EXPECT_EQ(leaf->cells, 1);
  // Setting the cell back to unknown merges the whole tree back into the root.
  EXPECT_TRUE(grid.set(CellKey{4, 4}, LogOdds::unknown()));
  EXPECT_EQ(grid.nodeCount(), 1u);
  EXPECT_EQ(grid.freeBlocks(), 3u);  // Kept for reuse, not returned to the heap.
  EXPECT_TRUE(grid.update(CellKey{20, 20}, kMiss));
  EXPECT_EQ(grid.freeBlocks(), 0u);  // ... and reused.
}

TEST(AdaptiveGrid, NoOpUpdateOfClampedLeafDoesNotSplit) {
  AdaptiveGrid<9> grid(config(2.7, 0.1));
  // Clamp the whole map free.
  for (int i = 0; i < 10; ++i) {
    for (std::int32_t y = 0; y < 27; ++y) {
      for (std::int32_t x = 0; x < 27; ++x) grid.update(CellKey{x, y}, kMiss);
    }
  }
  EXPECT_EQ(grid.nodeCount(), 1u);  // All equal: merged into the root.
  EXPECT_EQ(grid.logOdds(CellKey{3, 3}), grid.rules().clampMin());
  EXPECT_FALSE(grid.update(CellKey{3, 3}, kMiss));
  EXPECT_EQ(grid.nodeCount(), 1u);
  EXPECT_TRUE(grid.update(CellKey{3, 3}, kHit));
  EXPECT_EQ(grid.nodeCount(), 28u);
}

TEST(AdaptiveGrid, LeavesCoverTheRootExactlyOnce) {
  AdaptiveGrid<9> grid(config(8.1, 0.1));  // 81 x 81 cells, depth 4.
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> cell(0, 80);
  for (int i = 0; i < 300; ++i) grid.update(CellKey{cell(rng), cell(rng)}, i % 3 ? kMiss : kHit);
  std::int64_t area = 0;
  std::size_t leaves = 0;
  std::map<int, int> per_depth;
  grid.forEachLeaf([&](const LeafInfo<9>& leaf) {
    area += leaf.cells * leaf.cells;
    ++leaves;
    ++per_depth[leaf.depth()];
    // Every finest cell inside the leaf reads the leaf's value.
    EXPECT_EQ(grid.logOdds(leaf.min_key), leaf.value);
    const CellKey last{static_cast<std::int32_t>(leaf.min_key.x + leaf.cells - 1),
                       static_cast<std::int32_t>(leaf.min_key.y + leaf.cells - 1)};
    EXPECT_EQ(grid.logOdds(last), leaf.value);
    EXPECT_EQ(leaf.cells, power(3, grid.depth() - leaf.depth()));
    // Root corner is key (0, 0) here, so min_key is also the local key.
    EXPECT_EQ(leaf.code, CellCode<9>::fromLocalKey(leaf.min_key, grid.depth(), leaf.depth()));
  });
  EXPECT_EQ(area, 81 * 81);
  EXPECT_EQ(leaves, grid.leafCount());
}

TEST(AdaptiveGrid, ForEachLeafInVisitsOnlyOverlappingLeaves) {
  AdaptiveGrid<9> grid(config(8.1, 0.1));
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> cell(0, 80);
  for (int i = 0; i < 300; ++i) grid.update(CellKey{cell(rng), cell(rng)}, kHit);
  const Eigen::AlignedBox2d box(Eigen::Vector2d(1.05, 2.0), Eigen::Vector2d(3.3, 2.6));
  std::size_t inside = 0, expected = 0;
  grid.forEachLeafIn(box, [&](const LeafInfo<9>& leaf) {
    EXPECT_TRUE(leaf.bounds.intersects(box));
    ++inside;
  });
  grid.forEachLeaf([&](const LeafInfo<9>& leaf) { expected += leaf.bounds.intersects(box); });
  EXPECT_EQ(inside, expected);
  EXPECT_GT(inside, 0u);
}

TEST(AdaptiveGrid, AnyInAgreesWithBruteForce) {
  AdaptiveGrid<9> grid(config(8.1, 0.1));
  std::mt19937 rng(8);
  std::uniform_int_distribution<int> cell(0, 80);
  for (int i = 0; i < 40; ++i) grid.update(CellKey{cell(rng), cell(rng)}, kHit);
  for (int i = 0; i < 2000; ++i) {
    grid.update(CellKey{cell(rng), cell(rng)}, kMiss);
  }
  std::uniform_real_distribution<double> coord(-0.5, 8.6);
  for (int q = 0; q < 300; ++q) {
    Eigen::Vector2d a(coord(rng), coord(rng)), b(coord(rng), coord(rng));
    const Eigen::AlignedBox2d box(a.cwiseMin(b), a.cwiseMax(b));
    for (Occupancy kind : {Occupancy::Occupied, Occupancy::Free, Occupancy::Unknown}) {
      bool brute = false;
      grid.forEachLeafIn(box, [&](const LeafInfo<9>& leaf) { brute = brute || leaf.occupancy == kind; });
      EXPECT_EQ(grid.anyIn(box, kind), brute) << toString(kind);
    }
  }
}

// The summaries settling writes (collapse) against the cells themselves, with values on every
// side of both thresholds: unknown, free, between the thresholds (unknown), occupied.
TEST(AdaptiveGrid, SummariesAgreeWithTheCellsOnEverySideOfTheThresholds) {
  AdaptiveGrid<9> grid(config(8.1, 0.1));
  const OccupancyRules& rules = grid.rules();
  const int free_at_most = rules.freeAtMostSteps(), occupied_at_least = rules.occupiedAtLeastSteps();
  ASSERT_LT(free_at_most + 1, occupied_at_least);  // The default rules leave a band between.
  const std::vector<LogOdds> values{LogOdds::unknown(), rules.clampMin(), LogOdds::fromSteps(free_at_most),
                                    LogOdds::fromSteps(free_at_most + 1), LogOdds::fromSteps(occupied_at_least - 1),
                                    LogOdds::fromSteps(occupied_at_least), rules.clampMax()};
  std::mt19937 rng(21);
  std::uniform_int_distribution<int> cell(0, 80), pick(0, static_cast<int>(values.size()) - 1);
  std::uniform_real_distribution<double> coord(-0.5, 8.6);
  for (int round = 0; round < 20; ++round) {
    // Patches of one value (so blocks merge and summaries come from merged leaves too) and
    // single cells of another.
    for (int i = 0; i < 30; ++i) {
      const int x0 = cell(rng), y0 = cell(rng);
      const LogOdds value = values[static_cast<std::size_t>(pick(rng))];
      for (int y = y0; y < std::min(81, y0 + 9); ++y) {
        for (int x = x0; x < std::min(81, x0 + 9); ++x) grid.set(CellKey{x, y}, value);
      }
      grid.set(CellKey{cell(rng), cell(rng)}, values[static_cast<std::size_t>(pick(rng))]);
    }
    for (int q = 0; q < 100; ++q) {
      const Eigen::Vector2d a(coord(rng), coord(rng)), b(coord(rng), coord(rng));
      const Eigen::AlignedBox2d box(a.cwiseMin(b), a.cwiseMax(b));
      for (Occupancy kind : {Occupancy::Occupied, Occupancy::Free, Occupancy::Unknown}) {
        bool brute = false;  // Cell by cell: any finest cell of that kind inside the box?
        for (std::int32_t y = 0; y < 81 && !brute; ++y) {
          for (std::int32_t x = 0; x < 81 && !brute; ++x) {
            const CellKey key{x, y};
            brute = grid.lattice().boxOf(key, 1).intersects(box) && rules.classify(grid.logOdds(key)) == kind;
          }
        }
        ASSERT_EQ(grid.anyIn(box, kind), brute) << toString(kind) << " round " << round << " query " << q;
      }
    }
  }
}

// The arena grows by a 32nd in whole blocks: at no size does it hold more spare capacity than
// that (a capacity between two blocks once let a vector's resize double it: a tree at 1.94x its
// compacted size while a scan was mapped). Its blocks keep their cells as it grows, and a copy
// holds the same cells.
TEST(BlockArena, GrowsByA32ndInWholeBlocks) {
  BlockArena<9, LogOdds> finest;
  BlockArena<9, Node> inner;
  BlockArena<1, FinestBlock<9>> packed;  // The 9-ary tree's finest arena: 16 bytes a block.
  // Block b holds b's steps in every cell (b mod 8191), so a block moved or lost shows.
  auto steps = [](std::size_t block) { return LogOdds::fromSteps(static_cast<int>(block % 8191)); };
  for (std::size_t blocks = 1; blocks <= 20000; ++blocks) {
    ASSERT_EQ(finest.allocate(steps(blocks - 1)), blocks - 1);
    (void)inner.allocate(Node());
    ASSERT_EQ(packed.allocate(FinestBlock<9>(steps(blocks - 1))), blocks - 1);
    const std::size_t bound = blocks + std::max<std::size_t>(blocks / 32, 16);
    ASSERT_LE(packed.heapBytes(), bound * 16) << blocks << " blocks";
    ASSERT_LE(finest.heapBytes(), bound * 9 * sizeof(LogOdds)) << blocks << " blocks";
    ASSERT_LE(inner.heapBytes(), bound * 9 * sizeof(Node)) << blocks << " blocks";
    ASSERT_EQ(finest.heapBytes() % (9 * sizeof(LogOdds)), 0u) << blocks << " blocks";
  }
  for (std::uint32_t block = 0; block < 20000; ++block) {
    for (int i = 0; i < 9; ++i) ASSERT_EQ(packed.at(block, 0).get(i), steps(block)) << "block " << block;
  }
  finest.release(7);
  const BlockArena<9, LogOdds> copy = finest;
  EXPECT_EQ(copy.blocksInUse(), 19999u);
  EXPECT_EQ(copy.heapBytes(), finest.heapBytes());
  for (std::uint32_t block = 0; block < 20000; ++block) {
    if (block == 7) continue;
    for (int i = 0; i < 9; ++i) ASSERT_EQ(copy.at(block, i), steps(block)) << "block " << block;
  }
  BlockArena<9, LogOdds> moved = std::move(finest);
  EXPECT_EQ(moved.allocate(LogOdds()), 7u);  // The freed block comes back first, in the copy too.
  BlockArena<9, LogOdds> again = copy;
  EXPECT_EQ(again.allocate(LogOdds()), 7u);
  EXPECT_EQ(again.allocate(LogOdds()), 20000u);
}

TEST(AdaptiveGrid, MemoryBytesMatchesAnIndependentCount) {
  AdaptiveGrid<9> grid(config(24.3, 0.1));
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> cell(0, 242);
  for (int i = 0; i < 5000; ++i) grid.update(CellKey{cell(rng), cell(rng)}, kHit);
  // Count the blocks from the pre-order stream: one block of 9 nodes per inner node.
  std::size_t inner = 0, leaves = 0;
  grid.visitPreorder([&](bool is_inner, LogOdds) { (is_inner ? inner : leaves)++; });
  EXPECT_EQ(grid.nodeCount(), inner + leaves);
  EXPECT_EQ(grid.leafCount(), leaves);
  EXPECT_EQ(leaves, 1 + 8 * inner);
  // Blocks of finest cells take 16 bytes (nine 14-bit values), blocks of upper levels nine
  // 4-byte nodes; count the finest blocks as the inner nodes one level above the finest (from
  // the leaves' depths).
  std::size_t finest_leaves = 0;
  grid.forEachLeaf([&](const LeafInfo<9>& leaf) { finest_leaves += leaf.depth() == grid.depth(); });
  ASSERT_EQ(finest_leaves % 9, 0u);
  const std::size_t finest_blocks = finest_leaves / 9;
  EXPECT_EQ(grid.finestBlocks(), finest_blocks);
  EXPECT_EQ(grid.upperBlocks(), inner - finest_blocks);
  // And the point queries' lookup table: at depth 5, the 9 x 9 nodes of level 2 (squares of 27
  // cells: a shallow tree's table goes one level below the first squares of 64 cells or more,
  // while it has at most 27 x 27 entries), 4 bytes each.
  const std::size_t tree_bytes = finest_blocks * 16 + (inner - finest_blocks) * 9 * 4 + 9 * 9 * 4;
  EXPECT_EQ(grid.depth(), 5);
  EXPECT_GE(grid.memoryBytes(), sizeof(grid) + tree_bytes);
  // After compaction there is neither spare capacity nor a free block.
  grid.compact();
  EXPECT_EQ(grid.memoryBytes(), sizeof(grid) + tree_bytes);
  EXPECT_EQ(grid.freeBlocks(), 0u);
  EXPECT_TRUE(test::isFullyMerged(grid));
}

TEST(AdaptiveGrid, CompactKeepsEveryValue) {
  AdaptiveGrid<4> grid(config(6.4, 0.1));
  std::mt19937 rng(10);
  std::uniform_int_distribution<int> cell(0, 63);
  for (int i = 0; i < 3000; ++i) grid.update(CellKey{cell(rng), cell(rng)}, i % 2 ? kHit : kMiss);
  for (int i = 0; i < 1000; ++i) grid.set(CellKey{cell(rng), cell(rng)}, LogOdds::unknown());
  std::vector<LogOdds> before;
  for (std::int32_t y = 0; y < 64; ++y)
    for (std::int32_t x = 0; x < 64; ++x) before.push_back(grid.logOdds(CellKey{x, y}));
  grid.compact();
  std::size_t i = 0;
  for (std::int32_t y = 0; y < 64; ++y)
    for (std::int32_t x = 0; x < 64; ++x) EXPECT_EQ(grid.logOdds(CellKey{x, y}), before[i++]);
}

TEST(AdaptiveGrid, PreorderRoundTripRebuildsTheSameTree) {
  AdaptiveGrid<9> grid(config(8.1, 0.1));
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> cell(0, 80);
  for (int i = 0; i < 800; ++i) grid.update(CellKey{cell(rng), cell(rng)}, i % 4 ? kMiss : kHit);
  grid.update(Eigen::Vector2d(-20.0, 30.0), kHit);  // Grown, so the root corner moved.
  const auto stream = test::preorderOf(grid);
  std::size_t at = 0;
  const auto copy = AdaptiveGrid<9>::fromPreorder(grid.config(), grid.depth(), grid.rootMinKey(), [&] {
    const auto node = stream.at(at++);
    return std::make_pair(node.inner, node.value);
  });
  EXPECT_EQ(at, stream.size());
  EXPECT_EQ(copy.nodeCount(), grid.nodeCount());
  grid.forEachLeaf([&](const LeafInfo<9>& leaf) {
    const auto other = copy.leafAt(leaf.min_key);
    ASSERT_TRUE(other);
    EXPECT_EQ(other->code, leaf.code);
    EXPECT_EQ(other->value, leaf.value);
  });
}

TEST(AdaptiveGrid, FromPreorderMergesAndRejectsTooDeepStreams) {
  GridConfig c = config(0.3, 0.1);  // Depth 1.
  // An inner root whose nine children are all equal leaves collapses to one leaf.
  int calls = 0;
  const auto merged = AdaptiveGrid<9>::fromPreorder(c, 1, CellKey{0, 0}, [&] {
    return std::make_pair(calls++ == 0, LogOdds::fromSteps(5));
  });
  EXPECT_EQ(merged.nodeCount(), 1u);
  EXPECT_EQ(merged.logOdds(CellKey{2, 2}), LogOdds::fromSteps(5));
  // Inner nodes all the way down pass the finest depth.
  const std::string message = errorOf([&] {
    (void)AdaptiveGrid<9>::fromPreorder(c, 1, CellKey{0, 0},
                                        [] { return std::make_pair(true, LogOdds()); });
  });
  EXPECT_NE(message.find("inner node at depth 1"), std::string::npos) << message;
}

TEST(AdaptiveGrid, GrowthPutsOldRootInTheCentre) {
  AdaptiveGrid<9> grid(config(2.7, 0.1));
  grid.update(CellKey{0, 0}, kHit);
  const auto before = grid.codeOf(CellKey{0, 0}).toString();
  grid.update(Eigen::Vector2d(-1.0, 1.0), kHit);  // Just outside: one growth step.
  EXPECT_EQ(grid.depth(), 4);
  EXPECT_EQ(grid.rootMinKey(), (CellKey{-27, -27}));
  EXPECT_EQ(grid.codeOf(CellKey{0, 0}).toString(), "4" + before);  // Digit 4 prepended.
  EXPECT_EQ(grid.occupancy(CellKey{0, 0}), Occupancy::Occupied);
  // The quadtree grows towards the point.
  AdaptiveGrid<4> quad(config(3.2, 0.1));  // 32 cells, depth 5.
  quad.update(CellKey{1, 1}, kHit);
  quad.update(Eigen::Vector2d(-0.5, 5.0), kHit);
  EXPECT_EQ(quad.depth(), 6);
  EXPECT_EQ(quad.rootMinKey(), (CellKey{-32, 0}));
  EXPECT_EQ(quad.occupancy(CellKey{1, 1}), Occupancy::Occupied);
}

TEST(AdaptiveGrid, BadInputGivesClearErrorsAndChangesNothing) {
  GridConfig c = config(2.7, 0.1);
  c.max_depth = 4;
  AdaptiveGrid<9> grid(c);
  grid.update(CellKey{5, 5}, kHit);
  const std::size_t nodes = grid.nodeCount();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::string m = errorOf([&] { grid.update(Eigen::Vector2d(nan, 1.0), kHit); });
  EXPECT_NE(m.find("not finite"), std::string::npos) << m;
  m = errorOf([&] { grid.update(Eigen::Vector2d(1e4, 1.0), kHit); });
  EXPECT_NE(m.find("depth limit 4"), std::string::npos) << m;
  EXPECT_NE(m.find("10000"), std::string::npos) << m;
  EXPECT_EQ(grid.nodeCount(), nodes);
  EXPECT_EQ(grid.depth(), 3);
  EXPECT_EQ(grid.occupancy(CellKey{5, 5}), Occupancy::Occupied);

  GridConfig no_growth = config(2.7, 0.1);
  no_growth.allow_growth = false;
  AdaptiveGrid<9> fixed(no_growth);
  m = errorOf([&] { fixed.update(Eigen::Vector2d(-0.5, 0.5), kHit); });
  EXPECT_NE(m.find("growth is off"), std::string::npos) << m;

  GridConfig bad = config(2.7, 0.1);
  bad.resolution = -0.1;
  m = errorOf([&] { AdaptiveGrid<9> g(bad); });
  EXPECT_NE(m.find("resolution"), std::string::npos) << m;
  EXPECT_NE(m.find("-0.1"), std::string::npos) << m;
  bad = config(0.0, 0.1);
  m = errorOf([&] { AdaptiveGrid<9> g(bad); });
  EXPECT_NE(m.find("size.x"), std::string::npos) << m;
  bad = config(1e9, 1e-3);  // 1e12 cells: past the key range.
  m = errorOf([&] { AdaptiveGrid<9> g(bad); });
  EXPECT_NE(m.find("past the limit"), std::string::npos) << m;
}

TEST(AdaptiveGrid, NodeBudgetStopsRunawayAllocation) {
  GridConfig c = config(24.3, 0.1);
  c.max_nodes = 100;
  AdaptiveGrid<9> grid(c);
  std::string m;
  for (std::int32_t i = 0; i < 243 && m.empty(); i += 7) {
    m = errorOf([&] { grid.update(CellKey{i, (i * 13) % 243}, kHit); });
    if (m == "(no error)") m.clear();
  }
  EXPECT_NE(m.find("node budget"), std::string::npos) << m;
  EXPECT_LE(grid.nodeCount(), 100u);
}

TEST(AdaptiveGridCursor, UpdatesLikeTheGridAndAccessorsStayValidAcrossUpdates) {
  GridConfig config;
  config.size = {9.0, 9.0};
  config.resolution = 0.1;
  AdaptiveGrid<9> by_cursor(config), by_grid(config);
  auto cursor = by_cursor.cursor();
  auto accessor = by_cursor.accessor();  // Made before any update.
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coordinate(0, 80), near(-2, 2), steps(-600, 600);
  CellKey key{40, 40};
  for (int i = 0; i < 20000; ++i) {
    // Mostly nearby keys, as a ray walk makes them, with jumps.
    key = i % 50 == 0 ? CellKey{coordinate(rng), coordinate(rng)}
                      : CellKey{std::clamp(key.x + near(rng), 0, 80), std::clamp(key.y + near(rng), 0, 80)};
    const LogOddsDelta delta{steps(rng)};
    ASSERT_EQ(cursor.update(key, delta), by_grid.update(key, delta)) << "update " << i;
    // A key next to the last one the accessor read, so its same-block shortcut is taken
    // between updates that split and merge that block.
    const CellKey next_to{std::clamp(key.x + near(rng), 0, 80), std::clamp(key.y + near(rng), 0, 80)};
    ASSERT_EQ(accessor.logOdds(next_to), by_grid.logOdds(next_to)) << "neighbour query " << i;
    if (i % 7 == 0) {
      const CellKey probe{coordinate(rng), coordinate(rng)};
      ASSERT_EQ(accessor.logOdds(probe), by_grid.logOdds(probe)) << "query " << i;
      ASSERT_EQ(cursor.logOdds(probe), by_grid.logOdds(probe)) << "query " << i;
    }
  }
  for (int x = 0; x < 81; ++x) {
    for (int y = 0; y < 81; ++y) ASSERT_EQ(by_cursor.logOdds(CellKey{x, y}), by_grid.logOdds(CellKey{x, y}));
  }
  EXPECT_EQ(by_cursor.nodeCount(), by_grid.nodeCount());
  EXPECT_TRUE(test::isFullyMerged(by_cursor));
}

// The accessor's shortcut reads the block of finest cells it read last; a merge releases that
// block and the next split reuses it for cells elsewhere, which the accessor must not read.
TEST(AdaptiveGridAccessor, ForgetsABlockMergedAndReusedElsewhere) {
  AdaptiveGrid<9> grid(config(8.1, 0.1));
  grid.update(CellKey{0, 0}, kHit);  // Splits down to the block of cells (0..2, 0..2).
  auto accessor = grid.accessor();
  ASSERT_EQ(accessor.logOdds(CellKey{0, 0}), grid.logOdds(CellKey{0, 0}));
  for (std::int32_t y = 0; y < 3; ++y) {
    for (std::int32_t x = 0; x < 3; ++x) {
      if (x != 0 || y != 0) grid.update(CellKey{x, y}, kHit);  // Nine equal cells: it merges.
    }
  }
  ASSERT_EQ(grid.finestBlocks(), 0u);
  grid.update(CellKey{40, 40}, kMiss);  // A split elsewhere takes the released block.
  ASSERT_EQ(grid.finestBlocks(), 1u);
  for (std::int32_t y = 0; y < 3; ++y) {
    for (std::int32_t x = 0; x < 3; ++x) {
      ASSERT_EQ(accessor.logOdds(CellKey{x, y}), grid.logOdds(CellKey{x, y})) << x << "," << y;
    }
  }
}

TEST(AdaptiveGridAccessor, MatchesDirectQueriesAlongAScan) {
  AdaptiveGrid<9> grid(config(8.1, 0.1));
  std::mt19937 rng(12);
  std::uniform_int_distribution<int> cell(0, 80);
  for (int i = 0; i < 2000; ++i) grid.update(CellKey{cell(rng), cell(rng)}, i % 5 ? kMiss : kHit);
  auto accessor = grid.accessor();
  for (std::int32_t y = -2; y < 83; ++y) {
    for (std::int32_t x = -2; x < 83; ++x) {
      const CellKey key{(y % 2) ? x : 80 - x, y};
      ASSERT_EQ(accessor.logOdds(key), grid.logOdds(key));
    }
  }
}

// A walk of short steps and jumps over a map of leaves of every size: each answer, and the leaf
// the accessor says it found, equal the direct query's and leafAt's, whichever of its
// shortcuts (the last block of finest cells, the square two levels up, the climb) it took.
template <int N>
void expectAccessorAgreesOnAWalk(unsigned seed) {
  const int cells = N == 9 ? 243 : 256;
  AdaptiveGrid<N> grid(config(cells * 0.1, 0.1));
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> cell(0, cells - 1);
  for (int i = 0; i < 4000; ++i) grid.update(CellKey{cell(rng), cell(rng)}, i % 5 ? kMiss : kHit);
  for (int i = 0; i < 40; ++i) {  // Squares of one value: leaves above the finest level.
    const int side = N == 9 ? 9 : 8, x0 = cell(rng) / side * side, y0 = cell(rng) / side * side;
    for (int y = y0; y < y0 + side; ++y) {
      for (int x = x0; x < x0 + side; ++x) grid.set(CellKey{x, y}, grid.rules().clampMin());
    }
  }
  auto accessor = grid.accessor();
  std::uniform_int_distribution<int> step(-4, 4);
  CellKey key{cells / 2, cells / 2};
  for (int i = 0; i < 20000; ++i) {
    if (i % 97 == 0) {
      key = CellKey{cell(rng), cell(rng)};
    } else {
      key.x = std::clamp(key.x + step(rng) / 2, -2, cells + 1);
      key.y = std::clamp(key.y + step(rng) / 3, -2, cells + 1);
    }
    ASSERT_EQ(accessor.logOdds(key), grid.logOdds(key)) << i;
    const auto leaf = grid.leafAt(key);
    if (!leaf) continue;
    ASSERT_EQ(accessor.leafDepth(), leaf->depth()) << i;
    ASSERT_EQ(accessor.leafMinKey(), leaf->min_key) << i;
    ASSERT_EQ(accessor.leafCells(), leaf->cells) << i;
  }
}

TEST(AdaptiveGridAccessor, AgreesWithDirectQueriesAndLeavesOnAWalkNineWay) { expectAccessorAgreesOnAWalk<9>(21); }
TEST(AdaptiveGridAccessor, AgreesWithDirectQueriesAndLeavesOnAWalkQuadtree) { expectAccessorAgreesOnAWalk<4>(22); }

}  // namespace
}  // namespace agm
