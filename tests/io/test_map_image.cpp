#include "agm/io/map_image.hpp"

#include "io_test_util.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <array>
#include <filesystem>
#include <random>
#include <regex>

namespace agm::io {
namespace {

using test::errorOf;
using test::expectContains;
using test::TempDir;

const cv::Vec3b kWhite(255, 255, 255), kBlack(0, 0, 0), kGrey(205, 205, 205);

cv::Vec3b expectedColour(Occupancy occupancy) {
  return occupancy == Occupancy::Free ? kWhite : occupancy == Occupancy::Occupied ? kBlack : kGrey;
}

// A 20 m x 10 m map at 0.25 m (80 x 40 cells; the N = 9 root is 81 x 81) with random hits
// and misses, fed identically to a tree and a uniform grid.
template <class Map>
void feedRandom(Map& map, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> x(0, 79), y(0, 39), kind(0, 2);
  const LogOddsDelta hit = LogOddsDelta::fromProbability(0.7), miss = LogOddsDelta::fromProbability(0.4);
  for (int i = 0; i < 4000; ++i) {
    const CellKey key{x(rng), y(rng)};
    map.update(key, kind(rng) == 0 ? hit : miss);
  }
}

GridConfig wideConfig() {
  GridConfig c;
  c.origin = {-5.0, 2.0};
  c.size = {20.0, 10.0};
  c.resolution = 0.25;
  return c;
}

TEST(MapImage, OnePixelPerCellShowsEveryFinestCellCroppedToTheMap) {
  AdaptiveGrid<9> grid(wideConfig());
  feedRandom(grid, 1);
  const cv::Mat image = renderMap(grid);
  ASSERT_EQ(image.type(), CV_8UC3);
  ASSERT_EQ(image.cols, 80);  // The a x b, not the 81 x 81 root.
  ASSERT_EQ(image.rows, 40);
  int wrong = 0;
  for (int row = 0; row < image.rows; ++row) {
    for (int col = 0; col < image.cols; ++col) {
      // Row 0 is the top of the picture, the map's maximum y.
      const Occupancy occupancy = grid.occupancy(CellKey{col, image.rows - 1 - row});
      wrong += image.at<cv::Vec3b>(row, col) != expectedColour(occupancy);
    }
  }
  EXPECT_EQ(wrong, 0);
}

TEST(MapImage, UniformGridAndTreeFedTheSameDrawTheSamePicture) {
  AdaptiveGrid<9> tree(wideConfig());
  UniformGrid uniform(wideConfig());
  feedRandom(tree, 2);
  feedRandom(uniform, 2);
  RenderOptions options;
  options.pixels_per_metre = 8.0;  // 2 pixels per cell.
  const cv::Mat a = renderUniform(uniform, options);
  const cv::Mat b = renderMap(tree, options);
  ASSERT_EQ(a.size(), cv::Size(160, 80));
  ASSERT_EQ(b.size(), a.size());
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0);
  // Cell (3, 5) covers pixel columns 6..7 and rows 80 - 12 .. 80 - 11.
  EXPECT_EQ(b.at<cv::Vec3b>(80 - 11, 7), expectedColour(tree.occupancy(CellKey{3, 5})));
}

// A 4 m quadtree at 1 m, 10 pixels per cell: all free but cell (0, 0), which is occupied. Its
// leaves: the 2 x 2 m children 1, 2, 3 (20 pixels) and the four 1 m cells of child 0.
AdaptiveGrid<4> outlinedMap() {
  GridConfig c;
  c.size = {4.0, 4.0};
  c.resolution = 1.0;
  AdaptiveGrid<4> grid(c);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) grid.set(CellKey{x, y}, grid.rules().clampMin());
  }
  grid.set(CellKey{0, 0}, grid.rules().clampMax());
  return grid;
}

TEST(MapImage, DrawCellsOutlinesEachLeafOnceLikeFigure5b) {
  const AdaptiveGrid<4> grid = outlinedMap();
  ASSERT_EQ(grid.leafCount(), 7u);
  RenderOptions options;
  options.pixels_per_metre = 10.0;
  options.draw_cells = true;
  const cv::Mat image = renderMap(grid, options);
  ASSERT_EQ(image.size(), cv::Size(40, 40));
  // Picture rows: y = 4 m is row 0; cell (0, 0) is columns 0..9, rows 30..39.
  // Vertical lines: column 0, 20 and 39 everywhere, column 10 only beside child 0 (rows 20..39).
  // Horizontal lines: rows 0, 20 and 39 everywhere, row 30 only across child 0 (columns 0..20).
  for (int r : {0, 5, 19, 20, 25, 39}) {
    EXPECT_EQ(image.at<cv::Vec3b>(r, 0), kCellLineBgr) << r;
    EXPECT_EQ(image.at<cv::Vec3b>(r, 20), kCellLineBgr) << r;
    EXPECT_EQ(image.at<cv::Vec3b>(r, 39), kCellLineBgr) << r;
  }
  for (int c : {1, 10, 21, 38}) {
    EXPECT_EQ(image.at<cv::Vec3b>(0, c), kCellLineBgr) << c;
    EXPECT_EQ(image.at<cv::Vec3b>(20, c), kCellLineBgr) << c;
    EXPECT_EQ(image.at<cv::Vec3b>(39, c), kCellLineBgr) << c;
  }
  EXPECT_EQ(image.at<cv::Vec3b>(25, 10), kCellLineBgr);
  EXPECT_EQ(image.at<cv::Vec3b>(35, 10), kCellLineBgr);
  EXPECT_EQ(image.at<cv::Vec3b>(30, 5), kCellLineBgr);
  EXPECT_EQ(image.at<cv::Vec3b>(30, 15), kCellLineBgr);
  // No line inside the big leaves: column 10 and row 30 stop at their edges.
  EXPECT_EQ(image.at<cv::Vec3b>(5, 10), kWhite);   // Inside child 2.
  EXPECT_EQ(image.at<cv::Vec3b>(30, 30), kWhite);  // Inside child 1.
  EXPECT_EQ(image.at<cv::Vec3b>(10, 30), kWhite);  // Inside child 3.
  // The cells' insides keep their colour; lines are 1 pixel wide.
  EXPECT_EQ(image.at<cv::Vec3b>(35, 5), kBlack);
  EXPECT_EQ(image.at<cv::Vec3b>(31, 1), kBlack);
  EXPECT_EQ(image.at<cv::Vec3b>(25, 15), kWhite);
  EXPECT_EQ(image.at<cv::Vec3b>(21, 21), kWhite);
  // Without draw_cells there are no lines at all.
  options.draw_cells = false;
  const cv::Mat plain = renderMap(grid, options);
  EXPECT_EQ(plain.at<cv::Vec3b>(0, 0), kWhite);
  EXPECT_EQ(plain.at<cv::Vec3b>(35, 5), kBlack);
}

TEST(MapImage, CellsTooSmallToOutlineAreLeftPlain) {
  const AdaptiveGrid<4> grid = outlinedMap();
  RenderOptions options;
  options.pixels_per_metre = 2.0;  // 1 m cells are 2 pixels: not outlined; 2 m leaves are 4.
  options.draw_cells = true;
  const cv::Mat image = renderMap(grid, options);
  ASSERT_EQ(image.size(), cv::Size(8, 8));
  EXPECT_EQ(image.at<cv::Vec3b>(7, 1), kBlack);  // Cell (0, 0) would be all line.
}

TEST(MapImage, RegionCropsAndScales) {
  const AdaptiveGrid<4> grid = outlinedMap();
  RenderOptions options;
  options.pixels_per_metre = 10.0;
  options.region = Eigen::AlignedBox2d(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(2.0, 1.0));
  const cv::Mat image = renderMap(grid, options);
  ASSERT_EQ(image.size(), cv::Size(20, 10));
  EXPECT_EQ(image.at<cv::Vec3b>(5, 5), kBlack);
  EXPECT_EQ(image.at<cv::Vec3b>(5, 15), kWhite);
  // Area outside the map is unknown.
  options.region = Eigen::AlignedBox2d(Eigen::Vector2d(-1.0, 0.0), Eigen::Vector2d(1.0, 1.0));
  const cv::Mat outside = renderMap(grid, options);
  EXPECT_EQ(outside.at<cv::Vec3b>(5, 5), kGrey);
  EXPECT_EQ(outside.at<cv::Vec3b>(5, 15), kBlack);
}

TEST(MapImage, SideBySideHoldsBothPicturesAndCaptions) {
  AdaptiveGrid<9> tree(wideConfig());
  UniformGrid uniform(wideConfig());
  feedRandom(tree, 3);
  feedRandom(uniform, 3);
  const cv::Mat left = renderUniform(uniform);
  const cv::Mat right = renderMap(tree);
  const cv::Mat both = renderSideBySide(uniform, tree);
  ASSERT_GE(both.cols, left.cols + right.cols + 30);
  ASSERT_GT(both.rows, left.rows + 20);  // Room for the captions.
  cv::Mat diff;
  cv::absdiff(both(cv::Rect(10, 10, left.cols, left.rows)), left, diff);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0);
  // The captions are wider than these small pictures, so the right one starts after the
  // left caption's column; find it by its top-left pixel row matching.
  bool found = false;
  for (int x = 10 + left.cols; x + right.cols <= both.cols && !found; ++x) {
    cv::absdiff(both(cv::Rect(x, 10, right.cols, right.rows)), right, diff);
    found = cv::countNonZero(diff.reshape(1)) == 0;
  }
  EXPECT_TRUE(found);
  // Caption text (dark pixels) below the pictures.
  cv::Mat grey;
  cv::cvtColor(both(cv::Rect(0, 10 + left.rows, both.cols, both.rows - 10 - left.rows)), grey,
               cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(grey < 128), 20);
}

// The captions use the terminal's SI units: a 50 m x 50 m grid at 0.05 m is 1000 x 1000 cells of
// 4 B, 4,000,000 B plus the object itself, which is "4.00 MB" (it read "3906.4 KB" when the
// captions divided by 1024 and the terminal by 1000).
TEST(MapImage, SideBySideCaptionsUseSiBytes) {
  GridConfig config;
  config.size = {50.0, 50.0};
  config.resolution = 0.05;
  const UniformGrid uniform(config);
  const AdaptiveGrid<9> tree(config);
  const std::array<std::string, 2> captions = sideBySideCaptions(uniform, tree);
  EXPECT_EQ(captions[0], "uniform grid: 1000000 cells, 4.00 MB");
  // An empty tree is its root leaf, well under 1000 B.
  EXPECT_TRUE(std::regex_match(captions[1], std::regex("adaptive tree: 1 leaves, [0-9]{1,3} B"))) << captions[1];
}

TEST(MapImage, WritePngIsReadBackExactlyAndAtomically) {
  AdaptiveGrid<9> grid(wideConfig());
  feedRandom(grid, 4);
  RenderOptions options;
  options.draw_cells = true;
  options.pixels_per_metre = 12.0;
  const cv::Mat image = renderMap(grid, options);
  TempDir dir;
  writePng(image, dir / "map.png");
  EXPECT_FALSE(std::filesystem::exists(dir / "map.png.tmp"));
  const cv::Mat back = cv::imread(dir / "map.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.size(), image.size());
  ASSERT_EQ(back.type(), image.type());
  cv::Mat diff;
  cv::absdiff(back, image, diff);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0);
}

TEST(MapImage, BadArgumentsAreErrors) {
  const AdaptiveGrid<4> grid = outlinedMap();
  RenderOptions options;
  options.pixels_per_metre = -1.0;
  expectContains(errorOf([&] { (void)renderMap(grid, options); }), {"renderMap", "pixels_per_metre"});
  options.pixels_per_metre = 1e6;
  expectContains(errorOf([&] { (void)renderMap(grid, options); }), {"renderMap", "2^28 pixels"});
  options.pixels_per_metre = 1.0;
  options.region = Eigen::AlignedBox2d(Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(1.0, 3.0));
  expectContains(errorOf([&] { (void)renderMap(grid, options); }), {"renderMap", "region"});
  TempDir dir;
  expectContains(errorOf([&] { writePng(cv::Mat(), dir / "e.png"); }), {"e.png", "empty"});
  const std::string missing = (dir.path() / "no" / "x.png").string();
  expectContains(errorOf([&] { writePng(renderMap(grid), missing); }), {"x.png"});
  EXPECT_FALSE(std::filesystem::exists(missing));
}

// Drawing reports its progress, never past its total, and draws the same picture with it.
TEST(MapImage, DrawingReportsProgressUpToItsTotal) {
  GridConfig config = wideConfig();
  config.resolution = 0.1;  // 200 x 100 cells.
  AdaptiveGrid<9> tree(config);
  UniformGrid flat(config);
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> x(0, 199), y(0, 99);
  for (int i = 0; i < 6000; ++i) {
    const CellKey key{x(rng), y(rng)};
    const LogOddsDelta delta{i % 3 == 0 ? 900 : -400};
    tree.update(key, delta);
    flat.update(key, delta);
  }
  ASSERT_GT(tree.leafCount(), 4096u);  // Reported every 4096 leaves.
  RenderOptions options;
  options.draw_cells = true;
  for (const bool uniform : {false, true}) {
    std::size_t calls = 0, last = 0, total = 0;
    options.progress = [&](std::size_t done, std::size_t work) {
      EXPECT_GT(done, last);
      EXPECT_LE(done, work);
      last = done;
      total = work;
      ++calls;
    };
    const cv::Mat with = uniform ? renderUniform(flat, options) : renderMap(tree, options);
    options.progress = nullptr;
    const cv::Mat without = uniform ? renderUniform(flat, options) : renderMap(tree, options);
    EXPECT_GT(calls, 0u);
    EXPECT_EQ(total, uniform ? 2u * 100u : 2u * tree.leafCount());
    if (uniform) {
      EXPECT_EQ(last, total);  // Once a row and pass.
    }
    EXPECT_EQ(cv::norm(with, without, cv::NORM_INF), 0.0);
  }
}

}  // namespace
}  // namespace agm::io
