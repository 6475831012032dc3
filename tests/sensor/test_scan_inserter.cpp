#include "agm/sensor/scan_inserter.hpp"
#include "agm/sensor/paper_model.hpp"
#include "synthetic_room.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>

namespace agm {
namespace {

using test::officeRoom;

GridConfig roomConfig(double resolution) {
  GridConfig config;
  config.origin = {0.0, 0.0};
  config.size = {12.0, 8.7};
  config.resolution = resolution;
  return config;
}

std::vector<Pose2D> tour() {
  std::vector<Pose2D> poses;
  for (int i = 0; i < 40; ++i) {
    const double s = i / 39.0;
    poses.push_back({1.5 + 9.0 * s, 1.6 + 5.0 * std::sin(s * 3.0) * s, 0.3 * i});
  }
  return poses;
}

template <class Map, class Model = BeamModel>
InsertStats mapRoom(Map& map, const test::Room& room, Model model = Model(), int beams = 400) {
  ScanInserter<Model> inserter(model, InsertOptions{8.0});
  InsertStats total;
  for (const Pose2D& pose : tour()) total += inserter.insertScan(map, pose, room.scan(pose, beams, 8.0));
  return total;
}

// BeamModel with its updates taken as not uniform: the inserter then gathers every update in a
// hash set and applies the larger one per cell, the reference the marked path must match.
struct GatheredBeamModel : BeamModel {
  static constexpr bool kUniformDeltas = false;
};

template <class Map>
void expectSameCells(const Map& a, const Map& b, const UniformGrid& domain) {
  std::size_t differ = 0;
  domain.forEachCell([&](CellKey key, LogOdds) { differ += a.logOdds(key) != b.logOdds(key); });
  EXPECT_EQ(differ, 0u);
}

TEST(ScanInserter, MarkedInsertionEqualsGatheredInsertionOnEveryMap) {
  const test::Room room = officeRoom();
  const GridConfig config = roomConfig(0.05);
  const UniformGrid domain(config);
  UniformGrid flat(config), flat_ref(config);
  AdaptiveGrid<9> tree(config), tree_ref(config);
  AdaptiveGrid<4> quad(config), quad_ref(config);
  const InsertStats marked = mapRoom(flat, room);
  const InsertStats gathered = mapRoom(flat_ref, room, GatheredBeamModel());
  EXPECT_EQ(marked.cell_updates, gathered.cell_updates);
  EXPECT_EQ(marked.cells_updated, gathered.cells_updated);
  expectSameCells(flat, flat_ref, domain);
  mapRoom(tree, room);
  mapRoom(tree_ref, room, GatheredBeamModel());
  expectSameCells(tree, tree_ref, domain);
  EXPECT_EQ(tree.nodeCount(), tree_ref.nodeCount());
  mapRoom(quad, room);
  mapRoom(quad_ref, room, GatheredBeamModel());
  expectSameCells(quad, quad_ref, domain);
}

// One inserter for two flat grids of one size, in turns, for 320 scans: its marks (a stamp a
// cell, cell_stamps.hpp) are shared between the grids, and neither grid's scans may leave a
// cell marked for the other's. Each grid must come out as the gathered reference, whose updates
// go through a hash set instead. The run passes the stamps' wrap at 255 scans, but marks too
// densely to see a stale stamp there: test_cell_stamps.cpp's sparse marks do.
TEST(ScanInserter, OneInserterForTwoFlatGridsInTurnsMatchesTheReference) {
  const test::Room room = officeRoom();
  const GridConfig config = roomConfig(0.1);
  UniformGrid a(config), b(config), a_ref(config), b_ref(config);
  ScanInserter<> inserter(BeamModel(), InsertOptions{8.0});
  ScanInserter<GatheredBeamModel> reference(GatheredBeamModel(), InsertOptions{8.0});
  const std::vector<Pose2D> poses = tour();
  for (int scan = 0; scan < 320; ++scan) {
    const Pose2D& pose = poses[static_cast<std::size_t>(scan * 7) % poses.size()];
    const LaserScan reading = room.scan(pose, 90, 8.0);
    UniformGrid& map = scan % 2 == 0 ? a : b;
    UniformGrid& ref = scan % 2 == 0 ? a_ref : b_ref;
    const InsertStats marked = inserter.insertScan(map, pose, reading);
    const InsertStats gathered = reference.insertScan(ref, pose, reading);
    ASSERT_EQ(marked.cell_updates, gathered.cell_updates) << "scan " << scan;
  }
  const UniformGrid domain(config);
  expectSameCells(a, a_ref, domain);
  expectSameCells(b, b_ref, domain);
}

TEST(ScanInserter, TreeMemoryAsBuiltStaysNearItsCompactedSize) {
  const test::Room room = officeRoom();
  AdaptiveGrid<9> tree(roomConfig(0.05));
  ScanInserter<BeamModel> inserter(BeamModel(), InsertOptions{8.0});
  double worst = 1.0;
  for (const Pose2D& pose : tour()) {
    inserter.insertScan(tree, pose, room.scan(pose, 400, 8.0));
    AdaptiveGrid<9> copy = tree;
    copy.compact();
    worst = std::max(worst, static_cast<double>(tree.memoryBytes()) / static_cast<double>(copy.memoryBytes()));
  }
  EXPECT_LE(worst, 1.25);
}

TEST(ScanInserter, TreeAgreesWithFlatGridOnAClosedRoom) {
  const test::Room room = officeRoom();
  for (double resolution : {0.05, 0.1}) {
    const GridConfig config = roomConfig(resolution);
    UniformGrid flat(config);
    AdaptiveGrid<9> tree(config);
    AdaptiveGrid<4> quad(config);
    const InsertStats flat_stats = mapRoom(flat, room);
    const InsertStats tree_stats = mapRoom(tree, room);
    mapRoom(quad, room);
    std::size_t known = 0, agree9 = 0, agree4 = 0, occupied = 0, off_wall = 0;
    flat.forEachCell([&](CellKey key, LogOdds) {
      const Occupancy expected = flat.occupancy(key);
      known += expected != Occupancy::Unknown;
      agree9 += tree.occupancy(key) == expected;
      agree4 += quad.occupancy(key) == expected;
      if (expected == Occupancy::Occupied) {
        ++occupied;
        // Within one cell of a wall: the cell's centre is at most 1.5 cells from a surface.
        if (room.distanceToSurface(flat.lattice().centreOf(key)) > 1.5 * resolution) ++off_wall;
      }
    });
    const double fraction9 = static_cast<double>(agree9) / static_cast<double>(flat.cellCount());
    const double fraction4 = static_cast<double>(agree4) / static_cast<double>(flat.cellCount());
    std::printf("resolution %.2f: N=9 agrees on %.4f%%, N=4 on %.4f%% of %zu cells (%zu known, %zu occupied)\n",
                resolution, 100 * fraction9, 100 * fraction4, flat.cellCount(), known, occupied);
    ::testing::Test::RecordProperty("agreement_n9_" + std::to_string(resolution), std::to_string(fraction9));
    EXPECT_GE(fraction9, 0.995);
    EXPECT_GE(fraction4, 0.995);
    EXPECT_GT(occupied, 0.8 * (2 * (11.4 + 7.9) + 2 * (1.2 + 0.7) + 2 * (0.6 + 2.4)) / resolution);
    EXPECT_EQ(off_wall, 0u);
    EXPECT_GT(known, flat.cellCount() / 2);
    EXPECT_EQ(tree_stats.beams_used, flat_stats.beams_used);
    // Both skip no-op misses, so they apply the same updates (the tree also takes the few
    // cells past the flat grid's edge); the tree walks leaves whole.
    EXPECT_NEAR(static_cast<double>(tree_stats.cell_updates), static_cast<double>(flat_stats.cell_updates),
                1e-3 * static_cast<double>(flat_stats.cell_updates));
    EXPECT_LT(tree_stats.ray_steps * 2, flat_stats.ray_steps);
  }
}

TEST(ScanInserter, OpenSpaceLeavesBigMergedFreeLeaves) {
  // A 24.3 m square with no obstacles in range: beams are no-returns cleared to 8 m.
  GridConfig config;
  config.origin = {-12.15, -12.15};
  config.size = {24.3, 24.3};
  config.resolution = 0.1;
  AdaptiveGrid<9> tree(config);
  LaserScan scan;
  scan.angle_min = -3.14159265358979323846;
  scan.angle_increment = 2 * 3.14159265358979323846 / 1440;
  scan.range_min = 0.15;
  scan.range_max = 8.0;
  scan.ranges.assign(1440, 8.0f);
  ScanInserter<BeamModel> inserter(BeamModel(), InsertOptions{8.0});
  InsertStats stats;
  for (int i = 0; i < 8; ++i) stats = inserter.insertScan(tree, Pose2D{0.0, 0.0, 0.01 * i}, scan);
  std::size_t free_cells = 0;
  tree.forEachLeaf([&](const LeafInfo<9>& leaf) {
    if (leaf.occupancy == Occupancy::Free) free_cells += static_cast<std::size_t>(leaf.cells * leaf.cells);
  });
  // The disc of radius 8 m holds about pi * 80^2 = 20,100 finest cells; its interior is one
  // clamped value, so it merges into leaves of 3 x 3, 9 x 9 and 27 x 27 cells.
  EXPECT_GT(free_cells, 18000u);
  EXPECT_LT(tree.leafCount(), free_cells / 4);
  EXPECT_EQ(stats.skipped_no_return, 0u);
  EXPECT_EQ(stats.no_return_cleared, 1440u);
  // The last scan changed nothing inside the disc: the clamped interior was skipped whole.
  EXPECT_LT(stats.cell_updates, 1440u * 80u / 4u);
}

TEST(ScanInserter, EachCellChangesOncePerScanAndHitsBeatMisses) {
  GridConfig config = roomConfig(0.1);
  UniformGrid flat(config);
  LaserScan scan;
  scan.angle_min = 0.0;
  scan.angle_increment = 0.0;  // Three beams along the same line.
  scan.range_min = 0.0;
  scan.range_max = 8.0;
  scan.ranges = {2.0f, 3.0f, 2.0f};
  const InsertStats stats = insertScan(flat, Pose2D{1.05, 1.05, 0.0}, scan);
  EXPECT_EQ(stats.beams_used, 3u);
  // The cell at 2 m is a miss for the 3 m beam and a hit for the others: the hit wins, once.
  EXPECT_EQ(flat.logOdds(Eigen::Vector2d(3.05, 1.05)), LogOdds::fromSteps(868));
  EXPECT_EQ(flat.logOdds(Eigen::Vector2d(4.05, 1.05)), LogOdds::fromSteps(868));
  EXPECT_EQ(flat.logOdds(Eigen::Vector2d(2.05, 1.05)), LogOdds::fromSteps(-415));  // One miss.
}

TEST(ScanInserter, CountsBadReadingsAndRejectsBadScans) {
  GridConfig config = roomConfig(0.1);
  AdaptiveGrid<9> tree(config);
  LaserScan scan;
  scan.angle_min = 0.0;
  scan.angle_increment = 0.1;
  scan.range_min = 0.2;
  scan.range_max = 5.0;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  scan.ranges = {nan, -1.0f, 0.1f, 5.0f, inf, -inf, 1e30f, 2.0f};
  InsertStats stats = insertScan(tree, Pose2D{5.0, 4.0, 0.0}, scan);
  EXPECT_EQ(stats.beams, 8u);
  EXPECT_EQ(stats.skipped_invalid, 3u);    // NaN, -1, -inf
  EXPECT_EQ(stats.skipped_below_min, 1u);  // 0.1
  EXPECT_EQ(stats.skipped_no_return, 3u);  // 5.0, +inf, 1e30
  EXPECT_EQ(stats.beams_used, 1u);
  // An empty scan is a counted nothing.
  EXPECT_EQ(insertScan(tree, Pose2D{5.0, 4.0, 0.0}, LaserScan{0, 0, 0, 1, {}, {}, {}}).beams, 0u);
  const std::size_t nodes = tree.nodeCount();
  auto message = [&](const Pose2D& pose, const LaserScan& s) {
    try {
      insertScan(tree, pose, s);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(message(Pose2D{std::nan(""), 0, 0}, scan).find("not finite"), std::string::npos);
  LaserScan mismatched = scan;
  mismatched.angles = {0.0f, 0.1f};
  EXPECT_NE(message(Pose2D{1, 1, 0}, mismatched).find("8 ranges but 2 angles"), std::string::npos);
  LaserScan bad_max = scan;
  bad_max.range_max = std::nan("");
  EXPECT_NE(message(Pose2D{1, 1, 0}, bad_max).find("range_max"), std::string::npos);
  EXPECT_EQ(tree.nodeCount(), nodes);  // Nothing changed by the rejected scans.
}

TEST(ScanInserter, AHitOnACellBoundaryLandsInTheCellKeyAtNames) {
  GridConfig config = roomConfig(0.1);
  UniformGrid flat(config);
  AdaptiveGrid<9> tree(config);
  for (const Eigen::Vector2d& end : {Eigen::Vector2d(7.0, 2.0), Eigen::Vector2d(5.0, 5.0)}) {
    insertRay(flat, Eigen::Vector2d(3.0, 3.0), end, true);
    insertRay(tree, Eigen::Vector2d(3.0, 3.0), end, true);
    EXPECT_EQ(flat.occupancy(end), Occupancy::Occupied);
    EXPECT_EQ(tree.occupancy(end), Occupancy::Occupied);
  }
}

TEST(ScanInserter, GrowsTheTreeAndSkipsWhatAFlatGridCannotHold) {
  GridConfig config;
  config.size = {2.7, 2.7};
  config.resolution = 0.1;
  AdaptiveGrid<9> tree(config);
  const InsertStats stats = insertRay(tree, Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(6.0, 1.0), true);
  EXPECT_EQ(stats.beams_used, 1u);
  EXPECT_EQ(tree.occupancy(Eigen::Vector2d(6.0, 1.0)), Occupancy::Occupied);
  EXPECT_EQ(tree.occupancy(Eigen::Vector2d(4.0, 1.0)), Occupancy::Unknown);  // One miss: p = 0.4.
  EXPECT_GT(tree.depth(), 3);
  UniformGrid flat(config);
  insertRay(flat, Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(6.0, 1.0), true);
  EXPECT_LT(flat.logOdds(Eigen::Vector2d(2.65, 1.0)).steps(), 0);  // Free up to the edge, no hit.
}

TEST(ScanInserter, PointCloudMatchesRays) {
  GridConfig config = roomConfig(0.1);
  UniformGrid a(config), b(config);
  const std::vector<Eigen::Vector2d> points = {{5.02, 5.01}, {7.03, 2.04}, {2.01, 7.52}};
  insertPointCloud(a, Eigen::Vector2d(3.03, 3.04), points);
  for (const auto& p : points) insertRay(b, Eigen::Vector2d(3.03, 3.04), p, true);
  // The cloud updates a cell that several rays cross once; separate rays update it each time.
  std::map<std::uint64_t, int> crossings;
  for (const auto& p : points) {
    forEachCellOnRay(a.lattice(), Eigen::Vector2d(3.03, 3.04), p, [&](CellKey key, double, double) {
      ++crossings[key.packed()];
      return true;
    });
  }
  std::size_t shared = 0;
  for (const auto& [key, count] : crossings) shared += count > 1;
  std::size_t differing = 0;
  a.forEachCell([&](CellKey key, LogOdds value) { differing += b.logOdds(key) != value; });
  EXPECT_GE(shared, 1u);  // At least the origin cell.
  EXPECT_EQ(differing, shared);
  EXPECT_EQ(a.occupancy(Eigen::Vector2d(7.03, 2.04)), Occupancy::Occupied);
  EXPECT_EQ(b.logOdds(Eigen::Vector2d(3.03, 3.04)).steps(), -3 * 415);
  EXPECT_EQ(a.logOdds(Eigen::Vector2d(3.03, 3.04)).steps(), -415);
}

TEST(ScanInserter, PaperModelMapsTheRoomOnBothMapsAlike) {
  const test::Room room = officeRoom();
  const GridConfig config = roomConfig(0.1);
  UniformGrid flat(config);
  AdaptiveGrid<9> tree(config);
  mapRoom(flat, room, PaperModel(), 200);
  mapRoom(tree, room, PaperModel(), 200);
  std::size_t agree = 0;
  flat.forEachCell([&](CellKey key, LogOdds value) { agree += tree.logOdds(key) == value; });
  EXPECT_EQ(agree, flat.cellCount());  // Same cells, same per-cell updates, same values.
}

}  // namespace
}  // namespace agm
