#include "agm/io/octomap_export.hpp"

#include "io_test_util.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <filesystem>
#include <random>

namespace agm::io {
namespace {

using test::errorOf;
using test::expectContains;
using test::TempDir;

struct CellCounts {
  std::size_t occupied = 0;
  std::size_t free = 0;
};

// The grid's finest cells by class, expanding every leaf.
template <int N>
CellCounts cellCounts(const AdaptiveGrid<N>& grid) {
  CellCounts counts;
  grid.forEachLeaf([&](const LeafInfo<N>& leaf) {
    const auto cells = static_cast<std::size_t>(leaf.cells * leaf.cells);
    if (leaf.occupancy == Occupancy::Occupied) counts.occupied += cells;
    if (leaf.occupancy == Occupancy::Free) counts.free += cells;
  });
  return counts;
}

template <int N>
AdaptiveGrid<N> randomMap(Eigen::Vector2d origin, double resolution, unsigned seed) {
  GridConfig c;
  c.origin = origin;
  c.size = {60 * resolution, 40 * resolution};
  c.resolution = resolution;
  AdaptiveGrid<N> grid(c);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> x(0, 59), y(0, 39), kind(0, 2);
  for (int i = 0; i < 30; ++i) {  // Free blocks, so leaves of many sizes are expanded.
    const int x0 = x(rng), y0 = y(rng);
    for (int yy = y0; yy < std::min(40, y0 + 9); ++yy) {
      for (int xx = x0; xx < std::min(60, x0 + 9); ++xx) grid.set(CellKey{xx, yy}, grid.rules().clampMin());
    }
  }
  const LogOddsDelta hit = LogOddsDelta::fromProbability(0.7), miss = LogOddsDelta::fromProbability(0.4);
  for (int i = 0; i < 1500; ++i) grid.update(CellKey{x(rng), y(rng)}, kind(rng) == 0 ? hit : miss);
  return grid;
}

// Reads 'path' back with OctoMap and checks it holds exactly the grid's free and occupied
// cells, one voxel each, at z = 0.
template <int N>
void expectOctomapMatches(const AdaptiveGrid<N>& grid, const std::string& path) {
  octomap::OcTree tree(0.1);
  ASSERT_TRUE(tree.readBinary(path));
  EXPECT_DOUBLE_EQ(tree.getResolution(), grid.resolution());
  CellCounts voxels;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    EXPECT_EQ(it.getDepth(), 16u);  // Finest voxels only: one layer never prunes.
    EXPECT_NEAR(it.getZ(), grid.resolution() / 2, 1e-9);
    (tree.isNodeOccupied(*it) ? voxels.occupied : voxels.free) += 1;
  }
  const CellCounts cells = cellCounts(grid);
  EXPECT_GT(cells.occupied, 0u);
  EXPECT_GT(cells.free, 0u);
  EXPECT_EQ(voxels.occupied, cells.occupied);
  EXPECT_EQ(voxels.free, cells.free);
  // Each cell's voxel is where the cell is (within the documented half-cell shift).
  const double res = grid.resolution();
  std::size_t misplaced = 0;
  for (std::int32_t y = 0; y < 40; ++y) {
    for (std::int32_t x = 0; x < 60; ++x) {
      const Occupancy occupancy = grid.occupancy(CellKey{x, y});
      const Eigen::Vector2d centre = grid.lattice().centreOf(CellKey{x, y});
      const Eigen::Vector2d shift(std::round(grid.config().origin.x() / res) * res - grid.config().origin.x(),
                                  std::round(grid.config().origin.y() / res) * res - grid.config().origin.y());
      const octomap::OcTreeNode* node = tree.search(centre.x() + shift.x(), centre.y() + shift.y(), res / 2);
      if (occupancy == Occupancy::Unknown) {
        misplaced += node != nullptr;
      } else {
        misplaced += node == nullptr || tree.isNodeOccupied(node) != (occupancy == Occupancy::Occupied);
      }
    }
  }
  EXPECT_EQ(misplaced, 0u);
}

TEST(OctomapExport, VoxelCountsEqualTheGridsFinestCells) {
  const AdaptiveGrid<9> grid = randomMap<9>({-2.0, 1.0}, 0.1, 1);
  TempDir dir;
  writeOctomap(grid, dir / "map.bt");
  EXPECT_FALSE(std::filesystem::exists(dir / "map.bt.tmp"));
  expectOctomapMatches(grid, dir / "map.bt");
}

TEST(OctomapExport, QuadtreeToo) {
  const AdaptiveGrid<4> grid = randomMap<4>({0.0, 0.0}, 0.25, 2);
  TempDir dir;
  writeOctomap(grid, dir / "q.bt");
  expectOctomapMatches(grid, dir / "q.bt");
}

TEST(OctomapExport, OriginOffByHalfACellStillGivesOneVoxelPerCell) {
  // Willow Garage's origin: -15.025 m at 0.05 m puts cell centres on OctoMap's voxel edges.
  const AdaptiveGrid<9> grid = randomMap<9>({-15.025, -28.625}, 0.05, 3);
  TempDir dir;
  writeOctomap(grid, dir / "w.bt");
  expectOctomapMatches(grid, dir / "w.bt");
}

TEST(OctomapExport, CellsPastOctomapsKeysAreAnError) {
  GridConfig c;
  c.size = {10.0, 10.0};
  c.resolution = 1.0;
  c.max_extent = 0.0;  // No limit, so the root may grow past OctoMap's keys.
  AdaptiveGrid<9> grid(c);
  grid.set(CellKey{40000, 0}, grid.rules().clampMax());  // Grows the root, then is too far.
  TempDir dir;
  expectContains(errorOf([&] { writeOctomap(grid, dir / "far.bt"); }), {"far.bt", "16-bit key range"});
  EXPECT_FALSE(std::filesystem::exists(dir / "far.bt"));
  EXPECT_FALSE(std::filesystem::exists(dir / "far.bt.tmp"));
}

}  // namespace
}  // namespace agm::io
