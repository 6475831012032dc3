#include "agm/sensor/ray_traversal.hpp"
#include "agm/sensor/scan_inserter.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace agm {
namespace {

using Keys = std::vector<CellKey>;

Keys cellsOnRay(const Lattice& lattice, Eigen::Vector2d from, Eigen::Vector2d to) {
  Keys keys;
  forEachCellOnRay(lattice, from, to, [&](CellKey key, double, double) {
    keys.push_back(key);
    return true;
  });
  return keys;
}

// Brute force: every cell whose closed square the segment crosses for a positive length
// (Liang-Barsky per cell over the segment's bounding box).
std::set<std::uint64_t> bruteForce(const Lattice& lattice, Eigen::Vector2d from, Eigen::Vector2d to) {
  std::set<std::uint64_t> keys;
  const double r = lattice.resolution();
  const Eigen::Vector2d lo = from.cwiseMin(to), hi = from.cwiseMax(to);
  const CellKey a = lattice.keyAt(lo), b = lattice.keyAt(hi);
  for (std::int32_t y = a.y - 1; y <= b.y + 1; ++y) {
    for (std::int32_t x = a.x - 1; x <= b.x + 1; ++x) {
      const Eigen::Vector2d cmin = lattice.origin() + r * Eigen::Vector2d(x, y);
      const Eigen::Vector2d cmax = cmin + Eigen::Vector2d(r, r);
      double t0 = 0.0, t1 = 1.0;
      bool outside = false;
      for (int axis = 0; axis < 2; ++axis) {
        const double d = to[axis] - from[axis];
        if (d == 0.0) {
          if (from[axis] < cmin[axis] || from[axis] >= cmax[axis]) outside = true;
          continue;
        }
        double u = (cmin[axis] - from[axis]) / d, v = (cmax[axis] - from[axis]) / d;
        if (u > v) std::swap(u, v);
        t0 = std::max(t0, u);
        t1 = std::min(t1, v);
      }
      if (!outside && t1 > t0) keys.insert(CellKey{x, y}.packed());
    }
  }
  return keys;
}

const Lattice kUnit(Eigen::Vector2d(0.0, 0.0), 1.0);

TEST(ForEachCellOnRay, SingleCell) {
  EXPECT_EQ(cellsOnRay(kUnit, {0.5, 0.5}, {0.7, 0.8}), (Keys{{0, 0}}));
}

TEST(ForEachCellOnRay, ZeroLength) {
  EXPECT_EQ(cellsOnRay(kUnit, {1.5, 1.5}, {1.5, 1.5}), (Keys{{1, 1}}));
}

TEST(ForEachCellOnRay, AxisAligned) {
  EXPECT_EQ(cellsOnRay(kUnit, {0.5, 0.5}, {3.5, 0.5}), (Keys{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  EXPECT_EQ(cellsOnRay(kUnit, {0.5, 2.5}, {0.5, -0.5}), (Keys{{0, 2}, {0, 1}, {0, 0}, {0, -1}}));
}

TEST(ForEachCellOnRay, DiagonalThroughCornersStepsDiagonally) {
  EXPECT_EQ(cellsOnRay(kUnit, {0.5, 0.5}, {2.5, 2.5}), (Keys{{0, 0}, {1, 1}, {2, 2}}));
  // A shallow ray that crosses y = 1 exactly at the corner x = 2.
  EXPECT_EQ(cellsOnRay(kUnit, {0.5, 0.5}, {3.5, 1.5}), (Keys{{0, 0}, {1, 0}, {2, 1}, {3, 1}}));
}

TEST(ForEachCellOnRay, ReversedDirection) {
  EXPECT_EQ(cellsOnRay(kUnit, {2.5, 2.5}, {0.5, 0.5}), (Keys{{2, 2}, {1, 1}, {0, 0}}));
  EXPECT_EQ(cellsOnRay(kUnit, {3.5, 0.2}, {0.5, 0.4}), (Keys{{3, 0}, {2, 0}, {1, 0}, {0, 0}}));
}

TEST(ForEachCellOnRay, AlongACellBoundary) {
  // y = 1 belongs to row 1 (cells are half-open).
  EXPECT_EQ(cellsOnRay(kUnit, {0.5, 1.0}, {3.5, 1.0}), (Keys{{0, 1}, {1, 1}, {2, 1}, {3, 1}}));
  // Ending exactly on a line enters the next cell at the end.
  EXPECT_EQ(cellsOnRay(kUnit, {0.5, 0.5}, {2.0, 0.5}), (Keys{{0, 0}, {1, 0}, {2, 0}}));
}

TEST(ForEachCellOnRay, StopsWhenTheVisitorSaysSo) {
  int visited = 0;
  forEachCellOnRay(kUnit, {0.5, 0.5}, {9.5, 0.5}, [&](CellKey, double, double) { return ++visited < 3; });
  EXPECT_EQ(visited, 3);
}

TEST(ForEachCellOnRay, NonFiniteEndsVisitNothing) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(cellsOnRay(kUnit, {nan, 0.5}, {1.0, 1.0}).empty());
  EXPECT_TRUE(cellsOnRay(kUnit, {0.5, 0.5}, {std::numeric_limits<double>::infinity(), 1.0}).empty());
}

TEST(ForEachCellOnRay, MatchesBruteForceOnRandomSegments) {
  const Lattice lattice(Eigen::Vector2d(-3.1, 2.7), 0.07);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> coord(-4.0, 4.0);
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector2d from(coord(rng), coord(rng)), to(coord(rng), coord(rng));
    const Keys keys = cellsOnRay(lattice, from, to);
    std::set<std::uint64_t> walked;
    double previous_exit = 0.0;
    for (std::size_t k = 0; k < keys.size(); ++k) {
      walked.insert(keys[k].packed());
      if (k > 0) {  // Each step moves to a neighbour (4- or 8-connected).
        EXPECT_LE(std::abs(keys[k].x - keys[k - 1].x), 1);
        EXPECT_LE(std::abs(keys[k].y - keys[k - 1].y), 1);
      }
    }
    EXPECT_EQ(walked.size(), keys.size()) << "a cell was visited twice";
    EXPECT_EQ(walked, bruteForce(lattice, from, to)) << "segment " << i;
    EXPECT_EQ(keys.front(), lattice.keyAt(from));
    (void)previous_exit;
  }
}

// Every finest cell the tree walk reaches, expanding each leaf with walkFinestInside.
template <int N>
Keys finestCellsOfTreeWalk(const AdaptiveGrid<N>& grid, Eigen::Vector2d from, Eigen::Vector2d to,
                           std::size_t* spans = nullptr) {
  Keys keys;
  const RayParam ray(grid.lattice(), from, to);
  walkRay(grid, ray, [&](const RaySpan& span) {
    if (spans) ++*spans;
    EXPECT_TRUE(span.containsKey(entryKey(ray, span)));
    EXPECT_EQ(grid.logOdds(entryKey(ray, span)), span.value);
    walkFinestInside(ray, span, 1.0, [&](CellKey key, double, double, bool) {
      keys.push_back(key);
      return true;
    });
    return true;
  });
  return keys;
}

Keys uniformWalk(const UniformGrid& grid, Eigen::Vector2d from, Eigen::Vector2d to) {
  Keys keys;
  walkRay(grid, from, to, [&](const RaySpan& span) {
    keys.push_back(span.min_key);
    return true;
  });
  return keys;
}

template <int N>
void expectTreeWalkMatchesFlatWalk(unsigned seed) {
  GridConfig config;
  config.origin = {-1.0, -2.0};
  // The tree's root and the flat grid cover the same square (81 = 3^4, 64 = 2^6 cells).
  const int side = N == 9 ? 81 : 64;
  config.size = {side * 0.1, side * 0.1};
  config.resolution = 0.1;
  config.allow_growth = false;
  AdaptiveGrid<N> tree(config);
  UniformGrid flat(config);
  std::mt19937 rng(seed);
  // Big clamped free leaves with scattered obstacles, so rays cross leaves of every size.
  for (int pass = 0; pass < 8; ++pass) {
    for (std::int32_t y = 0; y < flat.height(); ++y)
      for (std::int32_t x = 0; x < flat.width(); ++x) tree.update(CellKey{x, y}, LogOddsDelta{-500});
  }
  ASSERT_EQ(tree.rootCells(), side);
  std::uniform_int_distribution<int> cell(0, side - 1);
  for (int i = 0; i < 60; ++i) tree.update(CellKey{cell(rng), cell(rng)}, LogOddsDelta{900});
  ASSERT_LT(tree.leafCount(), 1500u);
  std::uniform_real_distribution<double> coord(-3.0, side * 0.1 + 1.0);
  std::size_t spans = 0, cells = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d from(coord(rng), coord(rng)), to(coord(rng), coord(rng));
    const Keys expected = uniformWalk(flat, from, to);
    const Keys walked = finestCellsOfTreeWalk(tree, from, to, &spans);
    cells += walked.size();
    ASSERT_EQ(walked, expected) << "segment " << i << " (" << from.transpose() << ") -> ("
                                << to.transpose() << ")";
  }
  // Leaves at their own size: far fewer steps than finest cells.
  EXPECT_LT(spans * 2, cells);
}

TEST(WalkRay, TreeWalkVisitsTheFlatWalksCellsNineWay) { expectTreeWalkMatchesFlatWalk<9>(2); }
TEST(WalkRay, TreeWalkVisitsTheFlatWalksCellsQuadtree) { expectTreeWalkMatchesFlatWalk<4>(3); }

// fuzz_insert_scan found a beam whose y displacement is 3.5e-323 m (a denormal) across the
// lattice line y = 0: 1 / dy overflows, infinite crossing times gave NaN, and the tree walk
// visited a leaf two rows away. Such an axis is parallel now: every walker stays in the row the
// segment starts in, and the inserter never leaves its window.
TEST(WalkRay, ADisplacementTooSmallToDivideByCrossesNoLine) {
  const Eigen::Vector2d from(5.4669908696632206, -2.9643938750474793e-323);
  const Eigen::Vector2d to(12.879404943607312, 4.9406564584124654e-324);
  const Lattice lattice(Eigen::Vector2d(0.0, 0.0), 0.1);
  const RayParam ray(lattice, from, to);
  EXPECT_EQ(ray.step(0), 1);
  EXPECT_EQ(ray.step(1), 0);
  const Keys cells = cellsOnRay(lattice, from, to);
  ASSERT_EQ(cells.size(), 75u);  // x from 54 to 128, all in row -1, where 'from' is.
  EXPECT_EQ(cells.front(), (CellKey{54, -1}));
  EXPECT_EQ(cells.back(), (CellKey{128, -1}));
  for (const CellKey key : cells) EXPECT_EQ(key.y, -1);

  // The fuzzer's map: the tree grows down to hold row -1, and the beam inserts without error.
  GridConfig config;
  config.size = {8.1, 8.1};
  config.resolution = 0.1;
  config.max_extent = 30.0;
  AdaptiveGrid<9> tree(config);
  const InsertStats stats = insertPointCloud(tree, from, {to});
  EXPECT_EQ(stats.beams_used, 1u);
  EXPECT_EQ(tree.occupancy(CellKey{128, 0}), Occupancy::Occupied);  // The hit, in to's cell.
  EXPECT_LT(tree.logOdds(CellKey{100, -1}).value(), 0.0);  // A miss along row -1 ...
  EXPECT_TRUE(tree.logOdds(CellKey{100, 0}).isUnknown());   // ... and none in row 0.
}

TEST(WalkRay, AFreeLeafOfNineCellsCostsOneStep) {
  GridConfig config;
  config.size = {0.9, 0.9};
  config.resolution = 0.1;  // Depth 2: the root's children are 3 x 3 cells each.
  AdaptiveGrid<9> tree(config);
  for (std::int32_t y = 0; y < 9; ++y)
    for (std::int32_t x = 0; x < 9; ++x) tree.set(CellKey{x, y}, LogOdds::fromSteps(-2000));
  tree.set(CellKey{8, 8}, LogOdds::fromSteps(100));  // Keeps the root split.
  std::vector<std::int64_t> sizes;
  walkRay(tree, Eigen::Vector2d(0.05, 0.15), Eigen::Vector2d(0.85, 0.15), [&](const RaySpan& span) {
    sizes.push_back(span.cells);
    return true;
  });
  EXPECT_EQ(sizes, (std::vector<std::int64_t>{3, 3, 3}));  // Nine finest cells, three steps.
}

// A grid of 24 x 20 cells of 0.25 m whose origin is off the lattice's zero.
GridConfig walkTestConfig() {
  GridConfig config;
  config.origin = {-1.0, -2.0};
  config.size = {6.0, 5.0};
  config.resolution = 0.25;
  return config;
}

// 2,000 random segments over (and beyond) 'config''s grid, every third between lattice corners
// so that some steps cross a corner exactly.
std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> randomSegments(const GridConfig& config, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(-3.0, 7.0);
  std::uniform_int_distribution<int> corner(-8, 24);
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments;
  for (int i = 0; i < 2000; ++i) {
    Eigen::Vector2d from(coord(rng), coord(rng)), to(coord(rng), coord(rng));
    if (i % 3 == 0) {
      from = Eigen::Vector2d(corner(rng), corner(rng)) * config.resolution + config.origin;
      to = Eigen::Vector2d(corner(rng), corner(rng)) * config.resolution + config.origin;
    }
    segments.emplace_back(from, to);
  }
  return segments;
}

// walkGridCells works out how many cells it visited from its first and last cells and its
// diagonal steps, not by counting: the count must still be the visits, wherever the ray starts,
// ends or is stopped.
TEST(WalkGridCells, ReturnsHowManyCellsItVisited) {
  const GridConfig config = walkTestConfig();
  const UniformGrid grid(config);
  auto expectCount = [&](Eigen::Vector2d from, Eigen::Vector2d to, std::size_t stop_after) {
    std::size_t visits = 0;
    const std::size_t count = walkGridCells(grid, RayParam(grid.lattice(), from, to), [&](CellKey, double, double, bool) {
      return ++visits < stop_after;
    });
    EXPECT_EQ(count, visits) << Lattice::toString(from) << " -> " << Lattice::toString(to) << ", stopped after "
                             << stop_after;
    return visits;
  };
  const std::size_t all = std::numeric_limits<std::size_t>::max();
  // Through lattice corners (every step diagonal), along a line, of no length, from outside.
  EXPECT_EQ(expectCount({0.0, 0.0}, {2.0, 2.0}, all), 9u);
  EXPECT_EQ(expectCount({0.0, 0.0}, {2.0, -1.0}, all), 9u);
  EXPECT_EQ(expectCount({0.1, 0.5}, {3.1, 0.5}, all), 13u);
  EXPECT_EQ(expectCount({0.3, 0.3}, {0.3, 0.3}, all), 1u);
  EXPECT_EQ(expectCount({-3.0, -1.9}, {7.0, -1.9}, all), 24u);
  EXPECT_EQ(expectCount({-3.0, 9.0}, {-2.0, 9.0}, all), 0u);
  for (const auto& [from, to] : randomSegments(config, 7)) {
    const std::size_t visits = expectCount(from, to, all);
    if (visits > 1) expectCount(from, to, visits / 2);
  }
}

// castRay's lean walk on the flat grid must be walkGridCells's walk: the same cells in the same
// order, entered at the same times to the bit, and stopped where the visitor says, on rays
// from outside the grid, of no length and through lattice corners.
TEST(WalkGridCellsUntil, VisitsWhatWalkGridCellsVisitsAtTheSameTimes) {
  const GridConfig config = walkTestConfig();
  const UniformGrid grid(config);
  using Visits = std::vector<std::pair<CellKey, double>>;
  auto expectSame = [&](Eigen::Vector2d from, Eigen::Vector2d to, std::size_t stop_after) {
    const RayParam ray(grid.lattice(), from, to);
    Visits full, lean;
    (void)walkGridCells(grid, ray, [&](CellKey key, double t_enter, double, bool) {
      full.emplace_back(key, t_enter);
      return full.size() < stop_after;
    });
    walkGridCellsUntil(grid, ray, [&](CellKey key, double t_enter) {
      lean.emplace_back(key, t_enter);
      return lean.size() < stop_after;
    });
    EXPECT_EQ(lean, full) << Lattice::toString(from) << " -> " << Lattice::toString(to) << ", stopped after "
                          << stop_after;
    return full.size();
  };
  const std::size_t all = std::numeric_limits<std::size_t>::max();
  EXPECT_EQ(expectSame({0.0, 0.0}, {2.0, 2.0}, all), 9u);  // Every step through a corner.
  EXPECT_EQ(expectSame({0.3, 0.3}, {0.3, 0.3}, all), 1u);
  EXPECT_EQ(expectSame({-3.0, -1.9}, {7.0, -1.9}, all), 24u);
  EXPECT_EQ(expectSame({-3.0, 9.0}, {-2.0, 9.0}, all), 0u);
  for (const auto& [from, to] : randomSegments(config, 11)) {
    const std::size_t visits = expectSame(from, to, all);
    if (visits > 1) expectSame(from, to, visits / 2);
  }
}

TEST(WalkRay, ClipsRaysStartingAndEndingOutsideTheMap) {
  GridConfig config;
  config.size = {4.0, 4.0};
  config.resolution = 1.0;
  const UniformGrid flat(config);
  EXPECT_EQ(uniformWalk(flat, {-2.0, 0.5}, {2.5, 0.5}), (Keys{{0, 0}, {1, 0}, {2, 0}}));
  EXPECT_EQ(uniformWalk(flat, {1.5, 1.5}, {9.5, 1.5}), (Keys{{1, 1}, {2, 1}, {3, 1}}));
  EXPECT_TRUE(uniformWalk(flat, {-2.0, 5.5}, {9.0, 5.5}).empty());
  AdaptiveGrid<4> tree(config);
  EXPECT_EQ(finestCellsOfTreeWalk(tree, {-2.0, 0.5}, {2.5, 0.5}), (Keys{{0, 0}, {1, 0}, {2, 0}}));
}

}  // namespace
}  // namespace agm
