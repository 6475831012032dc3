#include "agm/io/agm_file.hpp"

#include "agm/io/ros_export.hpp"

#include "crc32.hpp"  // Private to agm_io: used to re-checksum deliberately damaged files.
#include "io_test_util.hpp"
#include "../core/tree_checks.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace agm::io {
namespace {

using test::errorOf;
using test::expectContains;
using test::TempDir;

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// 'bytes' without its last 4 bytes, with a fresh CRC-32 in their place: a damaged file whose
// checksum still matches, to reach the checks behind the CRC.
std::string recrc(std::string bytes) {
  bytes.resize(bytes.size() - 4);
  const std::uint32_t crc = crc32(bytes);
  for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<char>((crc >> (8 * i)) & 0xFF));
  return bytes;
}

void putU64(std::string& bytes, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) bytes[at + static_cast<std::size_t>(i)] = static_cast<char>((v >> (8 * i)) & 0xFF);
}

// Every leaf of a map, in order, for comparing two maps exactly.
struct LeafRecord {
  std::uint64_t code;
  int depth;
  CellKey min;
  std::int64_t cells;
  std::int16_t steps;
  bool operator==(const LeafRecord& o) const {
    return code == o.code && depth == o.depth && min == o.min && cells == o.cells && steps == o.steps;
  }
};
template <int N>
std::vector<LeafRecord> leavesOf(const AdaptiveGrid<N>& grid) {
  std::vector<LeafRecord> leaves;
  grid.forEachLeaf([&](const LeafInfo<N>& leaf) {
    leaves.push_back({leaf.code.value(), leaf.depth(), leaf.min_key, leaf.cells, leaf.value.steps()});
  });
  return leaves;
}

void expectSameConfig(const GridConfig& a, const GridConfig& b) {
  EXPECT_EQ(a.origin, b.origin);
  EXPECT_EQ(a.size, b.size);
  EXPECT_EQ(a.resolution, b.resolution);
  EXPECT_EQ(a.robot_size, b.robot_size);
  EXPECT_EQ(a.allow_growth, b.allow_growth);
  EXPECT_EQ(a.max_depth, b.max_depth);
  EXPECT_EQ(a.max_nodes, b.max_nodes);
  EXPECT_EQ(a.max_extent, b.max_extent);
  EXPECT_EQ(a.occupancy.clamp_min, b.occupancy.clamp_min);
  EXPECT_EQ(a.occupancy.clamp_max, b.occupancy.clamp_max);
  EXPECT_EQ(a.occupancy.free_threshold, b.occupancy.free_threshold);
  EXPECT_EQ(a.occupancy.occupied_threshold, b.occupancy.occupied_threshold);
}

// The tiny map of the hand-computed files: a quadtree of 2 x 2 cells of 1 m, depth 1, with
// thresholds that are exact binary fractions so their bytes can be written down.
AdaptiveGrid<4> tinyMap() {
  GridConfig c;
  c.size = {2.0, 2.0};
  c.resolution = 1.0;
  c.occupancy = {0.125, 0.875, 0.25, 0.75};
  AdaptiveGrid<4> grid(c);
  grid.set(CellKey{0, 0}, LogOdds::fromSteps(-2048));  // Child 0: free.
  grid.set(CellKey{1, 0}, LogOdds::fromSteps(2048));   // Child 1: occupied.
  // Child 2, key (0, 1), is never observed.
  grid.set(CellKey{1, 1}, LogOdds::fromSteps(0));      // Child 3: p = 0.5, observed, unknown class.
  return grid;
}

std::vector<std::uint8_t> tinyHeader(std::uint8_t mode, std::uint8_t values) {
  return {
      'A', 'G', 'M', 'T',                              // magic
      0x01, 0x00,                                      // version 1
      0x04,                                            // N = 4
      mode,                                            // mode
      0x01,                                            // depth 1
      0x00,                                            // max_depth 0
      0x01,                                            // flags: allow_growth
      0, 0, 0, 0, 0, 0, 0, 0,                          // root min key (0, 0)
      0, 0, 0, 0, 0, 0, 0xF0, 0x3F,                    // resolution 1.0
      0, 0, 0, 0, 0, 0, 0, 0,                          // origin x 0.0
      0, 0, 0, 0, 0, 0, 0, 0,                          // origin y 0.0
      0, 0, 0, 0, 0, 0, 0, 0x40,                       // size a 2.0
      0, 0, 0, 0, 0, 0, 0, 0x40,                       // size b 2.0
      0, 0, 0, 0, 0, 0, 0, 0,                          // robot_size 0.0
      0, 0, 0, 0, 0, 0, 0xC0, 0x3F,                    // clamp_min 0.125
      0, 0, 0, 0, 0, 0, 0xEC, 0x3F,                    // clamp_max 0.875
      0, 0, 0, 0, 0, 0, 0xD0, 0x3F,                    // free_threshold 0.25
      0, 0, 0, 0, 0, 0, 0xE8, 0x3F,                    // occupied_threshold 0.75
      0, 0, 0, 0x10, 0, 0, 0, 0,                       // max_nodes 2^28
      0, 0, 0, 0, 0, 0x88, 0xC3, 0x40,                 // max_extent 10000.0
      5, 0, 0, 0, 0, 0, 0, 0,                          // 5 nodes
      2, 0, 0, 0, 0, 0, 0, 0,                          // 2 unknown-class leaves
      values, 0, 0, 0, 0, 0, 0, 0,                     // value count
  };
}

std::string asString(const std::vector<std::uint8_t>& bytes) {
  return std::string(bytes.begin(), bytes.end());
}

std::string tinyLosslessBytes() {
  std::vector<std::uint8_t> bytes = tinyHeader(0, 3);
  // Structure: 11 (root inner) 01 (free) 10 (occupied) 00 (unknown) | 00 (unknown).
  bytes.insert(bytes.end(), {0xD8, 0x00});
  // Observed bits of the two 00 leaves: child 2 never (0), child 3 yes (1).
  bytes.insert(bytes.end(), {0x40});
  // Values: -2048, 2048, 0 as int16 little-endian.
  bytes.insert(bytes.end(), {0x00, 0xF8, 0x00, 0x08, 0x00, 0x00});
  // CRC-32 of the above, computed independently (Python's zlib.crc32): 0x0216085D.
  bytes.insert(bytes.end(), {0x5D, 0x08, 0x16, 0x02});
  return asString(bytes);
}

std::string tinyMaxLikelihoodBytes() {
  std::vector<std::uint8_t> bytes = tinyHeader(1, 0);
  bytes.insert(bytes.end(), {0xD8, 0x00});
  bytes.insert(bytes.end(), {0x2F, 0xE6, 0x60, 0x52});  // zlib.crc32: 0x5260E62F.
  return asString(bytes);
}

TEST(AgmFile, TinyLosslessFileMatchesHandComputedBytes) {
  const AdaptiveGrid<4> grid = tinyMap();
  const std::string expected = tinyLosslessBytes();
  ASSERT_EQ(expected.size(), 152u);
  EXPECT_EQ(encodeMap(grid, SaveMode::Lossless), expected);
  EXPECT_EQ(serializedSize(grid, SaveMode::Lossless), 152u);
  TempDir dir;
  saveMap(grid, dir / "tiny.agm");
  EXPECT_EQ(readBytes(dir / "tiny.agm"), expected);
  EXPECT_FALSE(std::filesystem::exists(dir / "tiny.agm.tmp"));
}

TEST(AgmFile, TinyMaxLikelihoodFileMatchesHandComputedBytes) {
  const AdaptiveGrid<4> grid = tinyMap();
  EXPECT_EQ(encodeMap(grid, SaveMode::MaxLikelihood), tinyMaxLikelihoodBytes());
  EXPECT_EQ(serializedSize(grid, SaveMode::MaxLikelihood), 145u);
}

TEST(AgmFile, TinyFilesLoadAsTheirMaps) {
  TempDir dir;
  const std::string lossless = dir.write("l.agm", tinyLosslessBytes());
  const AdaptiveGrid<4> back = loadMapAs<4>(lossless);
  EXPECT_EQ(back.logOdds(CellKey{0, 0}), LogOdds::fromSteps(-2048));
  EXPECT_EQ(back.logOdds(CellKey{1, 0}), LogOdds::fromSteps(2048));
  EXPECT_TRUE(back.logOdds(CellKey{0, 1}).isUnknown());
  EXPECT_EQ(back.logOdds(CellKey{1, 1}), LogOdds::fromSteps(0));  // Observed, kept exactly.

  const std::string ml = dir.write("m.agm", tinyMaxLikelihoodBytes());
  const AdaptiveGrid<4> classes = loadMapAs<4>(ml);
  EXPECT_EQ(classes.logOdds(CellKey{0, 0}), classes.rules().clampMin());
  EXPECT_EQ(classes.logOdds(CellKey{1, 0}), classes.rules().clampMax());
  EXPECT_TRUE(classes.logOdds(CellKey{0, 1}).isUnknown());
  EXPECT_TRUE(classes.logOdds(CellKey{1, 1}).isUnknown());  // Its value is not stored.
}

TEST(AgmFile, ReadMapHeaderGivesTheFields) {
  TempDir dir;
  const MapFileHeader h = readMapHeader(dir.write("t.agm", tinyLosslessBytes()));
  EXPECT_EQ(h.version, 1);
  EXPECT_EQ(h.branching, 4);
  EXPECT_EQ(h.mode, SaveMode::Lossless);
  EXPECT_EQ(h.depth, 1);
  EXPECT_EQ(h.node_count, 5u);
  EXPECT_EQ(h.unknown_leaf_count, 2u);
  EXPECT_EQ(h.value_count, 3u);
  EXPECT_EQ(h.resolution, 1.0);
  EXPECT_EQ(h.size_x, 2.0);
  EXPECT_EQ(h.occupancy.free_threshold, 0.25);
  expectSameConfig(h.config(), tinyMap().config());
}

// A map with every kind of leaf: clamped hits and misses, in-between values, exact values set
// by hand, large uniform blocks and a grown root whose corner is not (0, 0).
template <int N>
AdaptiveGrid<N> randomMap(unsigned seed) {
  GridConfig c;
  c.origin = {-3.0, 1.5};
  c.size = {20.0, 12.0};
  c.resolution = 0.25;
  c.max_extent = 500.0;  // Not the default, to see it stored.
  AdaptiveGrid<N> grid(c);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> x(0, 79), y(0, 47), kind(0, 9), steps(-5000, 5000);
  const LogOddsDelta hit = LogOddsDelta::fromProbability(0.7), miss = LogOddsDelta::fromProbability(0.4);
  for (int i = 0; i < 40; ++i) {  // Blocks of one value, so the tree has big leaves.
    const int x0 = x(rng), y0 = y(rng), side = 1 + kind(rng);
    const LogOdds value = kind(rng) < 5 ? grid.rules().clampMin() : LogOdds::fromSteps(steps(rng));
    for (int yy = y0; yy < std::min(48, y0 + side); ++yy) {
      for (int xx = x0; xx < std::min(80, x0 + side); ++xx) grid.set(CellKey{xx, yy}, value);
    }
  }
  for (int i = 0; i < 3000; ++i) {
    const CellKey key{x(rng), y(rng)};
    const int k = kind(rng);
    if (k < 4) grid.update(key, hit);
    else if (k < 8) grid.update(key, miss);
    else if (k == 8) grid.set(key, LogOdds::fromSteps(steps(rng)));
    else grid.set(key, LogOdds::unknown());
  }
  grid.update(Eigen::Vector2d(-9.0, -7.0), hit);  // Outside: the root grows.
  return grid;
}

template <int N>
void expectLosslessRoundTrip(unsigned seed) {
  const AdaptiveGrid<N> grid = randomMap<N>(seed);
  ASSERT_NE(grid.rootMinKey(), (CellKey{0, 0}));
  TempDir dir;
  const std::string path = dir / "map.agm";
  saveMap(grid, path);
  EXPECT_EQ(std::filesystem::file_size(path), serializedSize(grid));
  const AdaptiveGrid<N> back = loadMapAs<N>(path);
  expectSameConfig(back.config(), grid.config());
  EXPECT_EQ(back.depth(), grid.depth());
  EXPECT_EQ(back.rootMinKey(), grid.rootMinKey());
  EXPECT_EQ(back.nodeCount(), grid.nodeCount());
  EXPECT_TRUE(leavesOf(back) == leavesOf(grid)) << "N = " << N << ", seed " << seed;
  // Every finest cell, read through the public query, as an independent check.
  EXPECT_EQ(agm::test::cellsDiffering(back, [&](CellKey key) { return grid.logOdds(key); }), 0u);
  // Saving the loaded map gives the same bytes.
  EXPECT_EQ(encodeMap(back), encodeMap(grid));
}

// Issue 14, item 8: a file cut to below an eighth of its size was called "corrupted"; its
// counts now say how many bytes it needs, and the message names both possible causes.
TEST(AgmFile, FileCutShortBelowAnEighthSaysTruncatedOrCorrupted) {
  const AdaptiveGrid<9> grid = randomMap<9>(3);
  TempDir dir;
  const std::string path = dir / "map.agm";
  saveMap(grid, path);
  const std::string bytes = encodeMap(grid);
  ASSERT_GT(bytes.size(), 8u * 200u);
  const std::string cut = dir / "cut.agm";
  std::ofstream(cut, std::ios::binary).write(bytes.data(), 200);
  EXPECT_EQ(errorOf([&] { (void)loadMap(cut); }),
            cut + ": truncated or corrupted: the header's counts need " + std::to_string(bytes.size()) +
                " bytes, the file has 200, and its CRC-32 does not match");
}

TEST(AgmFile, LosslessRoundTripIsExactForRandomQuadtrees) {
  for (unsigned seed = 1; seed <= 5; ++seed) expectLosslessRoundTrip<4>(seed);
}

TEST(AgmFile, LosslessRoundTripIsExactForRandomNineWayTrees) {
  for (unsigned seed = 1; seed <= 5; ++seed) expectLosslessRoundTrip<9>(seed);
}

TEST(AgmFile, LosslessRoundTripIsExactForN16) { expectLosslessRoundTrip<16>(7); }

TEST(AgmFile, MaxLikelihoodKeepsEveryCellsClass) {
  const AdaptiveGrid<9> grid = randomMap<9>(3);
  TempDir dir;
  const std::string path = dir / "ml.agm";
  saveMap(grid, path, SaveMode::MaxLikelihood);
  EXPECT_EQ(std::filesystem::file_size(path), serializedSize(grid, SaveMode::MaxLikelihood));
  EXPECT_LT(serializedSize(grid, SaveMode::MaxLikelihood), serializedSize(grid, SaveMode::Lossless));
  const AdaptiveGrid<9> back = loadMapAs<9>(path);
  EXPECT_LE(back.nodeCount(), grid.nodeCount());  // Same-class neighbours merge.
  const CellKey min = grid.rootMinKey();
  std::size_t wrong_class = 0, wrong_value = 0;
  for (std::int64_t y = 0; y < grid.rootCells(); ++y) {
    for (std::int64_t x = 0; x < grid.rootCells(); ++x) {
      const CellKey key{static_cast<std::int32_t>(min.x + x), static_cast<std::int32_t>(min.y + y)};
      const Occupancy occupancy = grid.occupancy(key);
      wrong_class += back.occupancy(key) != occupancy;
      const LogOdds expected = occupancy == Occupancy::Free       ? grid.rules().clampMin()
                               : occupancy == Occupancy::Occupied ? grid.rules().clampMax()
                                                                  : LogOdds::unknown();
      wrong_value += back.logOdds(key) != expected;
    }
  }
  EXPECT_EQ(wrong_class, 0u);
  EXPECT_EQ(wrong_value, 0u);
}

TEST(AgmFile, MaxLikelihoodStoresTheClassTreeMerged) {
  // Nine free cells with nine different values: the online tree keeps a block of nine leaves,
  // the max-likelihood file one free leaf (the paper's white cell).
  GridConfig config;
  config.size = {0.3, 0.3};
  config.resolution = 0.1;
  AdaptiveGrid<9> grid(config);
  for (std::int32_t i = 0; i < 9; ++i) grid.set(CellKey{i % 3, i / 3}, LogOdds::fromSteps(-1200 - 10 * i));
  ASSERT_EQ(grid.nodeCount(), 10u);
  const std::string ml = encodeMap(grid, SaveMode::MaxLikelihood);
  // Header, one byte of structure for the single node, CRC.
  EXPECT_EQ(ml.size(), MapFileHeader::kBytes + 1 + 4);
  EXPECT_EQ(serializedSize(grid, SaveMode::MaxLikelihood), ml.size());
  const TempDir dir;
  const std::string path = dir / "ml.agm";
  saveMap(grid, path, SaveMode::MaxLikelihood);
  const auto loaded = loadMapAs<9>(path);
  EXPECT_EQ(loaded.nodeCount(), 1u);
  EXPECT_EQ(loaded.occupancy(CellKey{1, 1}), Occupancy::Free);
}

TEST(AgmFile, LoadMapDispatchesOnTheStoredBranchingFactor) {
  TempDir dir;
  saveMap(randomMap<4>(1), dir / "q.agm");
  saveMap(randomMap<9>(1), dir / "n.agm");
  saveMap(randomMap<16>(1), dir / "h.agm");
  EXPECT_TRUE(std::holds_alternative<AdaptiveGrid<4>>(loadMap(dir / "q.agm")));
  EXPECT_TRUE(std::holds_alternative<AdaptiveGrid<9>>(loadMap(dir / "n.agm")));
  EXPECT_TRUE(std::holds_alternative<AdaptiveGrid<16>>(loadMap(dir / "h.agm")));
  EXPECT_EQ(readMapHeader(dir / "n.agm").branching, 9);
}

TEST(AgmFile, MaxLikelihoodRefusesAClampRangeInsideTheThresholds) {
  GridConfig c;
  c.size = {2.0, 2.0};
  c.resolution = 1.0;
  c.occupancy = {0.3, 0.7, 0.25, 0.75};  // clamp_min 0.3 is above free_threshold 0.25.
  AdaptiveGrid<4> grid(c);
  expectContains(errorOf([&] { (void)encodeMap(grid, SaveMode::MaxLikelihood); }),
                 {"max-likelihood", "clamp_min"});
  EXPECT_NO_THROW((void)encodeMap(grid, SaveMode::Lossless));
}

TEST(AgmFile, DatasetMapsRoundTripAndAreSmallerThanTheirPgm) {
  for (const char* yaml : {"linorobot_house/house.yaml", "willow_garage/willow-full-0.05.yaml",
                           "aws_small_house/map.yaml"}) {
    SCOPED_TRACE(yaml);
    const RosMap map = readRosMap((test::datasets() / yaml).string());
    const AdaptiveGrid<9> grid = fromRosMap<9>(map);
    TempDir dir;
    saveMap(grid, dir / "l.agm", SaveMode::Lossless);
    saveMap(grid, dir / "m.agm", SaveMode::MaxLikelihood);
    const auto lossless = std::filesystem::file_size(dir / "l.agm");
    const auto ml = std::filesystem::file_size(dir / "m.agm");
    const auto pgm = std::filesystem::file_size(map.image_path);
    std::printf("[ sizes  ] %s: PGM %ju B, .agm lossless %ju B, max-likelihood %ju B\n", yaml,
                static_cast<std::uintmax_t>(pgm), static_cast<std::uintmax_t>(lossless),
                static_cast<std::uintmax_t>(ml));
    EXPECT_LT(lossless, pgm);
    EXPECT_LT(ml, lossless);
    // Imported cells hold the clamp values, so the two modes load as the same map.
    EXPECT_TRUE(leavesOf(loadMapAs<9>(dir / "l.agm")) == leavesOf(grid));
    EXPECT_TRUE(leavesOf(loadMapAs<9>(dir / "m.agm")) == leavesOf(grid));
  }
}

// ---- Damaged files -------------------------------------------------------------------------

TEST(AgmFile, MissingFileIsNamed) {
  TempDir dir;
  expectContains(errorOf([&] { (void)loadMap(dir / "none.agm"); }), {"none.agm", "does not exist"});
  expectContains(errorOf([&] { (void)readMapHeader(dir / "none.agm"); }), {"none.agm", "does not exist"});
}

TEST(AgmFile, TruncatedFilesAreReportedAtEveryLength) {
  TempDir dir;
  const std::string whole = encodeMap(randomMap<9>(2));
  for (std::size_t length : {std::size_t{0}, std::size_t{3}, std::size_t{5}, std::size_t{100},
                             std::size_t{139}, std::size_t{142}, whole.size() / 2, whole.size() - 1}) {
    const std::string path = dir.write("cut.agm", whole.substr(0, length));
    const std::string message = errorOf([&] { (void)loadMapAs<9>(path); });
    expectContains(message, {"cut.agm", "truncated"});
  }
}

TEST(AgmFile, FlippedBitIsACrcMismatch) {
  TempDir dir;
  std::string bytes = encodeMap(randomMap<9>(2));
  for (std::size_t at : {std::size_t{20}, std::size_t{150}, bytes.size() - 10, bytes.size() - 1}) {
    std::string damaged = bytes;
    damaged[at] = static_cast<char>(damaged[at] ^ 0x10);
    const std::string path = dir.write("bad.agm", damaged);
    expectContains(errorOf([&] { (void)loadMap(path); }), {"bad.agm", "corrupted", "CRC-32"});
  }
}

TEST(AgmFile, WrongMagicIsNotAMap) {
  TempDir dir;
  const std::string path = dir.write("x.agm", "P5\n2 2\n255\n" + std::string(200, '\0'));
  expectContains(errorOf([&] { (void)loadMap(path); }), {"x.agm", "not an .agm map", "'P5\\x0A2'", "'AGMT'"});
}

TEST(AgmFile, UniformGridFileIsNamedForWhatItIs) {
  TempDir dir;
  GridConfig c;
  c.size = {1.0, 1.0};
  c.resolution = 0.5;
  saveUniformGrid(UniformGrid(c), dir / "u.agm");
  expectContains(errorOf([&] { (void)loadMap(dir / "u.agm"); }), {"u.agm", "uniform grid", "loadUniformGrid"});
  saveMap(tinyMap(), dir / "t.agm");
  expectContains(errorOf([&] { (void)loadUniformGrid(dir / "t.agm"); }), {"t.agm", "adaptive tree"});
}

TEST(AgmFile, NewerVersionAsksForANewerAgm) {
  TempDir dir;
  std::string bytes = tinyLosslessBytes();
  bytes[4] = 2;
  const std::string path = dir.write("v2.agm", recrc(bytes));
  expectContains(errorOf([&] { (void)loadMap(path); }), {"v2.agm", "version 2", "newer"});
  expectContains(errorOf([&] { (void)readMapHeader(path); }), {"v2.agm", "version 2"});
}

TEST(AgmFile, WrongBranchingFactorIsNamed) {
  TempDir dir;
  saveMap(tinyMap(), dir / "q.agm");
  expectContains(errorOf([&] { (void)loadMapAs<9>(dir / "q.agm"); }),
                 {"q.agm", "N = 4", "expected N = 9"});
  std::string bytes = tinyLosslessBytes();
  bytes[6] = 5;
  const std::string path = dir.write("n5.agm", recrc(bytes));
  expectContains(errorOf([&] { (void)loadMap(path); }), {"n5.agm", "N = 5"});
}

// Issue 14, item 8: an N = 16 file whose max depth (header byte 9) is past the limit, beside a
// good depth, blamed "depth 2"; the message names the max depth.
TEST(AgmFile, BadMaxDepthIsNamedNotTheDepth) {
  TempDir dir;
  GridConfig config;
  config.size = {4.0, 4.0};
  config.resolution = 0.25;  // 16 cells a side: depth 2 for N = 16 (side 4).
  AdaptiveGrid<16> grid(config);
  grid.update(CellKey{1, 1}, LogOddsDelta{900});
  std::string bytes = encodeMap(grid);
  ASSERT_EQ(static_cast<int>(bytes[8]), 2);  // The depth.
  bytes[9] = static_cast<char>(40);          // The max depth.
  const std::string path = dir.write("n16.agm", recrc(bytes));
  EXPECT_EQ(errorOf([&] { (void)loadMap(path); }),
            path + ": inconsistent header: max depth 40 (depth 2) is past the limit " +
                std::to_string(AdaptiveGrid<16>::kMaxDepth) + " for N = 16");
}

TEST(AgmFile, InnerNodeAtTheFinestDepthIsInconsistent) {
  TempDir dir;
  std::string bytes = tinyLosslessBytes();
  // Structure 11 11 10 00 | 00: the first child of the root (depth 1 = finest) claims children.
  bytes[139] = static_cast<char>(0xF8);
  const std::string path = dir.write("deep.agm", recrc(bytes));
  expectContains(errorOf([&] { (void)loadMap(path); }), {"deep.agm", "inconsistent", "inner node at depth 1"});
}

TEST(AgmFile, StructureTooShortOrTooLongIsInconsistent) {
  TempDir dir;
  // Too long: 00 01 10 00 | 00, five nodes stored, but the first (00, a root leaf never
  // observed) completes the tree.
  std::string bytes = tinyLosslessBytes();
  bytes[139] = 0x18;
  const std::string long_path = dir.write("long.agm", recrc(bytes));
  expectContains(errorOf([&] { (void)loadMap(long_path); }),
                 {"long.agm", "inconsistent structure", "complete after 1 nodes", "holds 5"});

  // Too short: the header says 1 node, but that node is inner (11) and needs 4 children.
  std::string short_bytes = asString(tinyHeader(1, 0));
  putU64(short_bytes, 115, 1);
  putU64(short_bytes, 123, 0);
  short_bytes += static_cast<char>(0xC0);
  short_bytes += std::string(4, '\0');
  const std::string short_path = dir.write("short.agm", recrc(short_bytes));
  expectContains(errorOf([&] { (void)loadMap(short_path); }),
                 {"short.agm", "inconsistent structure", "ends before the tree is complete"});
}

TEST(AgmFile, AbsurdCountsAreRejectedBeforeAllocating) {
  TempDir dir;
  for (std::uint64_t nodes : {std::uint64_t{1} << 60 | 1, std::uint64_t{4001}, ~std::uint64_t{0}}) {
    std::string bytes = tinyLosslessBytes();
    putU64(bytes, 115, nodes);
    const std::string path = dir.write("huge.agm", recrc(bytes));
    const std::string message = errorOf([&] { (void)loadMap(path); });
    expectContains(message, {"huge.agm", "inconsistent"});
  }
  std::string bytes = tinyLosslessBytes();
  putU64(bytes, 131, std::uint64_t{1} << 62);  // Values.
  expectContains(errorOf([&] { (void)loadMap(dir.write("v.agm", recrc(bytes))); }), {"v.agm", "inconsistent"});
}

TEST(AgmFile, AbsurdDepthIsRejected) {
  TempDir dir;
  std::string bytes = tinyLosslessBytes();
  bytes[8] = static_cast<char>(200);
  expectContains(errorOf([&] { (void)loadMap(dir.write("d.agm", recrc(bytes))); }),
                 {"d.agm", "inconsistent header", "depth 200"});
  bytes[8] = 0;  // Too shallow for a 2 m map at 1 m.
  expectContains(errorOf([&] { (void)loadMap(dir.write("d0.agm", recrc(bytes))); }),
                 {"d0.agm", "inconsistent", "depth 0"});
}

TEST(AgmFile, ValueContradictingItsCodeIsInconsistent) {
  TempDir dir;
  std::string bytes = tinyLosslessBytes();
  bytes[142] = 0x00;  // The free leaf's value -2048 becomes +2048 (0x0800), i.e. occupied.
  bytes[143] = 0x08;
  expectContains(errorOf([&] { (void)loadMap(dir.write("c.agm", recrc(bytes))); }),
                 {"c.agm", "inconsistent", "coded free", "occupied"});
  bytes = tinyLosslessBytes();
  bytes[146] = 0x00;  // The observed unknown leaf's 0 becomes INT16_MIN (0x8000).
  bytes[147] = static_cast<char>(0x80);
  expectContains(errorOf([&] { (void)loadMap(dir.write("u.agm", recrc(bytes))); }),
                 {"u.agm", "inconsistent", "never-observed"});
}

// Files written before 2026-12-24 could hold values past +-8191 steps (a clamp past p = 0.99966):
// they load, saturated there as an update would, and the unknown code stays unknown.
TEST(AgmFile, ValuesPastTheRangeLoadSaturated) {
  TempDir dir;
  std::string bytes = tinyLosslessBytes();
  bytes[142] = static_cast<char>(0xE0);  // The free leaf's -2048 becomes -20000 (0xB1E0).
  bytes[143] = static_cast<char>(0xB1);
  bytes[144] = static_cast<char>(0x20);  // The occupied leaf's 2048 becomes 20000 (0x4E20).
  bytes[145] = static_cast<char>(0x4E);
  const auto grid = std::get<AdaptiveGrid<4>>(loadMap(dir.write("wide.agm", recrc(bytes))));
  const AdaptiveGrid<4> expected = tinyMap();
  int free = 0, occupied = 0;
  grid.forEachLeaf([&](const LeafInfo<4>& leaf) {
    if (leaf.occupancy == Occupancy::Free) {
      ++free;
      EXPECT_EQ(leaf.value.steps(), -LogOdds::kMaxSteps);
    } else if (leaf.occupancy == Occupancy::Occupied) {
      ++occupied;
      EXPECT_EQ(leaf.value.steps(), LogOdds::kMaxSteps);
    }
  });
  EXPECT_EQ(free, 1);
  EXPECT_EQ(occupied, 1);
  EXPECT_EQ(grid.leafCount(), expected.leafCount());
}

TEST(AgmFile, TrailingDataIsNamed) {
  TempDir dir;
  const std::string path = dir.write("t.agm", tinyLosslessBytes() + "extra");
  expectContains(errorOf([&] { (void)loadMap(path); }), {"t.agm", "5 bytes of trailing data"});
}

TEST(AgmFile, BadModeAndPaddingAreInconsistent) {
  TempDir dir;
  std::string bytes = tinyLosslessBytes();
  bytes[7] = 7;
  expectContains(errorOf([&] { (void)loadMap(dir.write("m.agm", recrc(bytes))); }), {"m.agm", "mode 7"});
  bytes = tinyLosslessBytes();
  bytes[140] = 0x01;  // A stray bit after the fifth node.
  expectContains(errorOf([&] { (void)loadMap(dir.write("p.agm", recrc(bytes))); }), {"p.agm", "unused bits"});
}

TEST(AgmFile, RandomDamageWithAValidCrcNeverCrashes) {
  // Every damaged file either loads as some consistent map or throws agm::Error naming the
  // file; nothing else (run under the sanitizers to see that nothing reads out of bounds).
  TempDir dir;
  const std::string original = encodeMap(randomMap<4>(9));
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::size_t> at(0, original.size() - 5);
  std::uniform_int_distribution<int> byte(0, 255), count(1, 4);
  int loaded = 0, rejected = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::string bytes = original;
    for (int i = count(rng); i > 0; --i) bytes[at(rng)] = static_cast<char>(byte(rng));
    const std::string path = dir.write("fuzz.agm", recrc(bytes));
    try {
      (void)loadMap(path);
      ++loaded;
    } catch (const Error& e) {
      ++rejected;
      EXPECT_NE(std::string(e.what()).find("fuzz.agm"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(loaded + rejected, 400);
  EXPECT_GT(rejected, 0);
}

TEST(AgmFile, FailedSaveLeavesNothingBehind) {
  TempDir dir;
  const std::string path = (dir.path() / "no_such_folder" / "m.agm").string();
  expectContains(errorOf([&] { saveMap(tinyMap(), path); }), {"m.agm"});
  EXPECT_FALSE(std::filesystem::exists(path));
  // Overwriting replaces the old file whole.
  saveMap(randomMap<9>(1), dir / "m.agm");
  saveMap(tinyMap(), dir / "m.agm");
  EXPECT_EQ(readBytes(dir / "m.agm"), tinyLosslessBytes());
}

// ---- Uniform grid --------------------------------------------------------------------------

TEST(UniformGridFile, RoundTripsEveryCellAndHasTheDocumentedSize) {
  GridConfig c;
  c.origin = {1.0, -2.0};
  c.size = {3.0, 2.0};
  c.resolution = 0.5;  // 6 x 4 cells.
  UniformGrid grid(c);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> x(0, 5), y(0, 3), steps(-3000, 3000);
  for (int i = 0; i < 15; ++i) grid.set(CellKey{x(rng), y(rng)}, LogOdds::fromSteps(steps(rng)));
  TempDir dir;
  saveUniformGrid(grid, dir / "u.agmu");
  const std::string bytes = readBytes(dir / "u.agmu");
  EXPECT_EQ(bytes.size(), 86u + 4u * 24u + 4u);
  EXPECT_EQ(serializedSize(grid), bytes.size());
  EXPECT_EQ(bytes.substr(0, 6), std::string("AGMU\x01\x00", 6));
  EXPECT_EQ(bytes.substr(6, 8), std::string("\x06\0\0\0\x04\0\0\0", 8));  // 6 x 4.
  const UniformGrid back = loadUniformGrid(dir / "u.agmu");
  ASSERT_EQ(back.width(), 6);
  ASSERT_EQ(back.height(), 4);
  grid.forEachCell([&](CellKey key, LogOdds value) { EXPECT_EQ(back.logOdds(key), value); });
  EXPECT_EQ(back.config().origin, c.origin);
}

// The file of an empty 2 x 2 m grid at 0.5 m: 86 header bytes, 16 cells of 4, a CRC.
std::string emptyUniformFileBytes(TempDir& dir) {
  GridConfig c;
  c.size = {2.0, 2.0};
  c.resolution = 0.5;
  saveUniformGrid(UniformGrid(c), dir / "u.agmu");
  return readBytes(dir / "u.agmu");
}

TEST(UniformGridFile, DamageIsReported) {
  TempDir dir;
  const std::string bytes = emptyUniformFileBytes(dir);
  expectContains(errorOf([&] { (void)loadUniformGrid(dir.write("cut", bytes.substr(0, bytes.size() - 9))); }),
                 {"cut", "truncated"});
  std::string flipped = bytes;
  flipped[90] ^= 1;
  expectContains(errorOf([&] { (void)loadUniformGrid(dir.write("flip", flipped)); }), {"flip", "corrupted"});
  std::string cell = bytes;
  const char kJustAboveOne[4] = {0x01, 0x00, static_cast<char>(0x80), 0x3F};  // 1 + 2^-23.
  cell.replace(86, 4, kJustAboveOne, 4);  // Not a whole number of log-odds steps.
  expectContains(errorOf([&] { (void)loadUniformGrid(dir.write("cell", recrc(cell))); }),
                 {"cell", "inconsistent", "cell (0, 0)"});
}

// Whole steps past +-8191 (files before 2026-12-24 could hold them) load saturated; past the
// int16 range they are damage.
TEST(UniformGridFile, WideValuesLoadSaturated) {
  TempDir dir;
  std::string wide = emptyUniformFileBytes(dir);
  const float kWide = 20000.0f / 1024.0f, kPastInt16 = 40000.0f / 1024.0f;
  wide.replace(86, 4, reinterpret_cast<const char*>(&kWide), 4);
  const UniformGrid back = loadUniformGrid(dir.write("wide", recrc(wide)));
  EXPECT_EQ(back.logOdds(CellKey{0, 0}).steps(), LogOdds::kMaxSteps);
  wide.replace(86, 4, reinterpret_cast<const char*>(&kPastInt16), 4);
  expectContains(errorOf([&] { (void)loadUniformGrid(dir.write("past", recrc(wide))); }),
                 {"past", "inconsistent", "cell (0, 0)"});
}

}  // namespace
}  // namespace agm::io
