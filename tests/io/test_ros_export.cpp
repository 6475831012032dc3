#include "agm/io/ros_export.hpp"

#include "io_test_util.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace agm::io {
namespace {

using test::errorOf;
using test::expectContains;
using test::TempDir;

// Every map_server YAML in the shared datasets.
std::vector<std::string> datasetYamls() {
  std::vector<std::string> yamls;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(test::datasets())) {
    if (entry.path().extension() == ".yaml") yamls.push_back(entry.path().string());
  }
  std::sort(yamls.begin(), yamls.end());
  return yamls;
}

bool isTrinary(const cv::Mat& image) {
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) {
      const int v = image.at<std::uint8_t>(r, c);
      if (v != 0 && v != 205 && v != 254) return false;
    }
  }
  return true;
}

int differingClasses(const RosMap& a, const RosMap& b) {
  int differing = 0;
  for (int row = 0; row < a.height(); ++row) {
    for (int col = 0; col < a.width(); ++col) differing += a.classify(col, row) != b.classify(col, row);
  }
  return differing;
}

template <int N>
void expectDatasetRoundTrip(const std::string& yaml) {
  SCOPED_TRACE(yaml + ", N = " + std::to_string(N));
  const RosMap original = readRosMap(yaml);
  const auto start = std::chrono::steady_clock::now();
  const AdaptiveGrid<N> grid = fromRosMap<N>(original);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const StorageComparison storage = compareStorage(grid);
  std::printf("[ import ] %s N=%d: %dx%d px in %.3f s, %zu leaves, uniform %zu B / tree %zu B = %.1fx\n",
              std::filesystem::path(yaml).parent_path().filename().c_str(), N, original.width(),
              original.height(), seconds, grid.leafCount(), storage.uniform_bytes,
              storage.tree_bytes, storage.ratio());

  // The tree holds each pixel's class, brute force over every pixel.
  int wrong = 0;
  for (int row = 0; row < original.height(); ++row) {
    for (int col = 0; col < original.width(); ++col) {
      wrong += grid.occupancy(CellKey{col, row}) != original.classify(col, row);
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(storage.uniform_bytes,
            static_cast<std::size_t>(original.width()) * static_cast<std::size_t>(original.height()) * 4);

  TempDir dir;
  writeRosMap(toRosMap(grid), dir / "map");
  const RosMap back = readRosMap(dir / "map.yaml");
  ASSERT_EQ(back.width(), original.width());
  ASSERT_EQ(back.height(), original.height());
  EXPECT_EQ(back.resolution, original.resolution);
  EXPECT_EQ(back.origin_x, original.origin_x);
  EXPECT_EQ(back.origin_y, original.origin_y);
  EXPECT_EQ(differingClasses(back, original), 0);
  if (isTrinary(original.image)) {
    EXPECT_EQ(cv::countNonZero(back.image != original.image), 0) << "not the same PGM";
  }
}

TEST(RosExport, EveryDatasetMapSurvivesImportAndExport) {
  const std::vector<std::string> yamls = datasetYamls();
  ASSERT_GE(yamls.size(), 7u);
  for (const std::string& yaml : yamls) {
    expectDatasetRoundTrip<9>(yaml);
    expectDatasetRoundTrip<4>(yaml);
  }
}

TEST(RosExport, GreyLevelMapKeepsItsClassesUnderItsOwnThresholds) {
  // Willow Garage's map has every grey level and thresholds 0.5 / 0.5 (no unknown at all).
  const RosMap willow = readRosMap((test::datasets() / "willow_garage" / "willow-full-0.05.yaml").string());
  ASSERT_FALSE(isTrinary(willow.image));
  const RosMap back = toRosMap(fromRosMap<9>(willow));
  EXPECT_EQ(differingClasses(back, willow), 0);
  EXPECT_TRUE(isTrinary(back.image));
}

// A 3 x 2 picture of grey levels 0 .. 255, in memory.
RosMap greyMap(double occupied, double free, bool negate) {
  RosMap map;
  map.resolution = 0.5;
  map.origin_x = -1.25;
  map.origin_y = 3.0;
  map.occupied_thresh = occupied;
  map.free_thresh = free;
  map.negate = negate;
  map.image = (cv::Mat_<std::uint8_t>(2, 3) << 0, 60, 128, 180, 220, 255);
  return map;
}

TEST(RosExport, ThresholdsOtherThanTheDefaultsAndNegateRoundTrip) {
  for (const bool negate : {false, true}) {
    for (const auto& [occupied, free] : {std::pair{0.65, 0.196}, std::pair{0.5, 0.3}, std::pair{0.9, 0.05}}) {
      const RosMap map = greyMap(occupied, free, negate);
      const AdaptiveGrid<9> grid = fromRosMap<9>(map);
      EXPECT_DOUBLE_EQ(grid.config().size.x(), 1.5);
      EXPECT_DOUBLE_EQ(grid.config().size.y(), 1.0);
      EXPECT_EQ(grid.config().origin, Eigen::Vector2d(-1.25, 3.0));
      TempDir dir;
      writeRosMap(toRosMap(grid), dir / "m");
      const RosMap back = readRosMap(dir / "m.yaml");
      EXPECT_EQ(differingClasses(back, map), 0) << occupied << " / " << free << " negate " << negate;
    }
  }
}

// The map toRosMap makes must read its own pixels back as the tree's classes.
template <int N>
void expectExportReadsAsTree(const AdaptiveGrid<N>& grid) {
  const RosMap map = toRosMap(grid);
  int wrong = 0;
  for (int row = 0; row < map.height(); ++row) {
    for (int col = 0; col < map.width(); ++col) wrong += map.classify(col, row) != grid.occupancy(CellKey{col, row});
  }
  EXPECT_EQ(wrong, 0);
}

AdaptiveGrid<9> threeClassMap(const OccupancyParams& params) {
  GridConfig c;
  c.size = {3.0, 1.0};
  c.resolution = 1.0;
  c.occupancy = params;
  AdaptiveGrid<9> grid(c);
  grid.set(CellKey{0, 0}, grid.rules().clampMin());
  grid.set(CellKey{1, 0}, grid.rules().clampMax());
  return grid;  // Cell (2, 0) stays unknown.
}

TEST(RosExport, ExportedThresholdsAreTheGridsWhenTheyReadTheGreyLevelsBack) {
  // The defaults: free 0.25 would read 205 (p = 0.196) as free, so map_saver's 0.196 replaces it.
  const AdaptiveGrid<9> defaults = threeClassMap(OccupancyParams{});
  RosMap map = toRosMap(defaults);
  EXPECT_EQ(map.occupied_thresh, 0.65);
  EXPECT_EQ(map.free_thresh, 0.196);
  EXPECT_EQ(map.image.at<std::uint8_t>(0, 0), 254);
  EXPECT_EQ(map.image.at<std::uint8_t>(0, 1), 0);
  EXPECT_EQ(map.image.at<std::uint8_t>(0, 2), 205);
  expectExportReadsAsTree(defaults);

  // Thresholds that work are kept.
  const AdaptiveGrid<9> kept = threeClassMap({0.05, 0.95, 0.1, 0.6});
  map = toRosMap(kept);
  EXPECT_EQ(map.occupied_thresh, 0.6);
  EXPECT_EQ(map.free_thresh, 0.1);
  expectExportReadsAsTree(kept);

  // An occupied threshold below 0.196 would read 205 as occupied: replaced by 0.65.
  const AdaptiveGrid<9> low = threeClassMap({0.01, 0.99, 0.1, 0.15});
  map = toRosMap(low);
  EXPECT_EQ(map.occupied_thresh, 0.65);
  EXPECT_EQ(map.free_thresh, 0.1);
  expectExportReadsAsTree(low);
}

TEST(RosExport, ExportCropsToTheMapsExtent) {
  GridConfig c;
  c.origin = {2.0, -1.0};
  c.size = {1.1, 0.45};  // Not whole cells: 11 x 5 cells of 0.1 m (rounded up).
  c.resolution = 0.1;
  AdaptiveGrid<4> grid(c);
  grid.set(CellKey{10, 4}, grid.rules().clampMax());  // The top-right cell.
  grid.set(CellKey{0, 0}, grid.rules().clampMin());
  const RosMap map = toRosMap(grid);
  ASSERT_EQ(map.width(), 11);
  ASSERT_EQ(map.height(), 5);
  EXPECT_EQ(map.origin_x, 2.0);
  EXPECT_EQ(map.origin_y, -1.0);
  EXPECT_EQ(map.resolution, 0.1);
  EXPECT_EQ(map.image.at<std::uint8_t>(0, 10), 0);    // Top row, right column.
  EXPECT_EQ(map.image.at<std::uint8_t>(4, 0), 254);   // Bottom row, left column.
  EXPECT_EQ(map.image.at<std::uint8_t>(2, 5), 205);
  expectExportReadsAsTree(grid);
}

TEST(RosExport, BadMapsAreErrors) {
  RosMap map = greyMap(0.65, 0.196, false);
  map.origin_yaw = 0.5;
  expectContains(errorOf([&] { (void)fromRosMap<9>(map); }), {"yaw"});
  map = greyMap(0.65, 0.196, false);
  map.image = cv::Mat();
  expectContains(errorOf([&] { (void)fromRosMap<9>(map); }), {"image"});
  map = greyMap(0.65, 0.196, false);
  map.resolution = 0.0;
  expectContains(errorOf([&] { (void)fromRosMap<9>(map); }), {"resolution"});
  // A clamp range inside the thresholds would import cells of the wrong class.
  expectContains(errorOf([&] { (void)fromRosMap<9>(greyMap(0.65, 0.196, false), {0.3, 0.7, 0.25, 0.65}); }),
                 {"clamp range"});
}

// The import's progress: once a row, in order, ending at (rows, rows); the map is the same
// with or without it.
TEST(RosExport, ImportReportsEveryRowInOrder) {
  const RosMap ros = readRosMap(datasetYamls().front());
  std::vector<std::size_t> calls;
  const AdaptiveGrid<9> with = fromRosMap<9>(ros, {}, [&](std::size_t done, std::size_t rows) {
    EXPECT_EQ(rows, static_cast<std::size_t>(ros.height()));
    calls.push_back(done);
  });
  ASSERT_EQ(calls.size(), static_cast<std::size_t>(ros.height()));
  for (std::size_t i = 0; i < calls.size(); ++i) ASSERT_EQ(calls[i], i + 1);
  EXPECT_EQ(with.nodeCount(), fromRosMap<9>(ros).nodeCount());
}

}  // namespace
}  // namespace agm::io
