// The bad-input corpus (tests/data/bad): every file a user or a sensor could hand agm, broken
// in one way, must make its reader throw agm::Error with exactly the message cases.txt gives,
// never another exception, a crash or a partial result. Then the limits that keep a malicious
// file or a far-away reading from making a map allocate without bound.
#include "bad_input_cases.hpp"

#include "agm/core/adaptive_grid.hpp"
#include "agm/core/error.hpp"
#include "agm/io/agm_file.hpp"
#include "agm/io/carmen_log.hpp"
#include "agm/io/ros_map.hpp"
#include "agm/sensor/scan_inserter.hpp"
#include "agm/sim/world_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace agm {
namespace {

namespace fs = std::filesystem;
using test::BadInputCase;

// What 'action' threw: the agm::Error message, or a description of anything else.
std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("(not an agm::Error: ") + typeid(e).name() + ": " + e.what() + ")";
  } catch (...) {
    return "(not an agm::Error: an unknown exception)";
  }
  return "(no error)";
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs each test with the corpus folder as the working directory, so files are opened by
// their bare names and the messages in the table name them so.
class BadInput : public ::testing::TestWithParam<BadInputCase> {
 protected:
  void SetUp() override {
    previous_ = fs::current_path();
    fs::current_path(test::badInputDir());
  }
  void TearDown() override { fs::current_path(previous_); }

 private:
  fs::path previous_;
};

TEST_P(BadInput, ThrowsItsExactError) {
  const BadInputCase& c = GetParam();
  SCOPED_TRACE("tests/data/bad/cases.txt:" + std::to_string(c.line) + ": " + c.file);
  ASSERT_TRUE(fs::is_regular_file(c.file)) << c.file << " is not in tests/data/bad";
  if (c.reader == "agm") {
    EXPECT_EQ(errorOf([&] { (void)io::loadMap(c.file); }), c.message);
    // The loader for one N says the same, unless the file holds another N.
    if (c.message.find("holds a tree with N") == std::string::npos) {
      EXPECT_EQ(errorOf([&] { (void)io::loadMapAs<9>(c.file); }), c.message);
    }
  } else if (c.reader == "world") {
    EXPECT_EQ(errorOf([&] { (void)sim::loadWorld(c.file); }), c.message);
    EXPECT_EQ(errorOf([&] { (void)sim::parseWorld(readText(c.file), c.file, "."); }), c.message);
  } else if (c.reader == "carmen") {
    EXPECT_EQ(errorOf([&] { (void)io::readCarmenLog(c.file); }), c.message);
    EXPECT_EQ(errorOf([&] { (void)io::parseCarmenLog(readText(c.file), c.file); }), c.message);
  } else if (c.reader == "rosmap") {
    EXPECT_EQ(errorOf([&] { (void)io::readRosMap(c.file); }), c.message);
  } else {
    FAIL() << "unknown reader '" << c.reader << "'";
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(test::loadBadInputCases()),
                         [](const auto& info) { return test::caseName(info.param); });

// Every file of the corpus is a case, or a file a case needs; none is forgotten by the table.
TEST(BadInputCorpus, EveryFileIsACase) {
  std::set<std::string> covered = {"cases.txt", "README.md", "make_agm_cases.py", "agm_ok.agm",
                                   "ros_map_ok.yaml", "ros_map_ok.pgm"};
  std::set<std::string> kinds;
  for (const BadInputCase& c : test::loadBadInputCases()) {
    EXPECT_TRUE(covered.insert(c.file).second) << c.file << " is listed twice";
    kinds.insert(c.reader);
    // A ROS map case names its image; that image is covered by the case.
    if (c.reader == "rosmap") {
      const std::string yaml = readText((test::badInputDir() / c.file).string());
      const auto at = yaml.find("image: ");
      if (at != std::string::npos) covered.insert(yaml.substr(at + 7, yaml.find('\n', at) - at - 7));
    }
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"agm", "carmen", "rosmap", "world"}));
  for (const auto& entry : fs::directory_iterator(test::badInputDir())) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(covered.count(name), 1u) << name << " is in tests/data/bad but not in cases.txt";
  }
}

// The good files the cases are made from do load, so each case fails for its own damage.
TEST(BadInputCorpus, TheGoodFilesLoad) {
  const fs::path dir = test::badInputDir();
  const io::RosMap ros = io::readRosMap((dir / "ros_map_ok.yaml").string());
  EXPECT_EQ(ros.width(), 16);
  EXPECT_EQ(ros.height(), 12);
  const AdaptiveGrid<9> tree = io::loadMapAs<9>((dir / "agm_ok.agm").string());
  EXPECT_GT(tree.leafCount(), 1u);
}

// ---- Limits ------------------------------------------------------------------------------

GridConfig smallMap() {
  GridConfig config;
  config.size = {10.0, 10.0};
  config.resolution = 0.05;
  return config;
}

LaserScan oneBeam(float range, double range_max = 1e300) {
  LaserScan scan;
  scan.range_max = range_max;
  scan.angle_increment = 0.01;
  scan.ranges = {range};
  return scan;
}

// A reading a million metres away used to grow the root to 1.4e6 m and walk 2.5e7 cells
// (1 GB); 1e12 m has no 32-bit key at all. Both must be skipped at no cost.
TEST(Limits, AFarAwayReadingCannotGrowTheTree) {
  for (const float range : {2.0e4f, 1.0e6f, 1.0e7f, 1.0e12f, 3.0e38f}) {
    SCOPED_TRACE(range);
    AdaptiveGrid<9> map(smallMap());
    const InsertStats stats = insertScan(map, Pose2D{5.0, 5.0, 0.3}, oneBeam(range));
    EXPECT_EQ(stats.skipped_outside, 1u);
    EXPECT_EQ(stats.cell_updates, 0u);
    EXPECT_EQ(map.nodeCount(), 1u);
    EXPECT_LE(map.bounds().sizes().x(), map.config().max_extent);
  }
  // Within the limit the tree still grows to take a long reading.
  AdaptiveGrid<9> map(smallMap());
  const InsertStats stats = insertScan(map, Pose2D{5.0, 5.0, 0.0}, oneBeam(3000.0f));
  EXPECT_EQ(stats.beams_used, 1u);
  EXPECT_GT(map.bounds().sizes().x(), 3000.0);
  EXPECT_LE(map.bounds().sizes().x(), map.config().max_extent);
  EXPECT_LT(map.memoryBytes(), std::size_t{4} << 20);
}

TEST(Limits, AFarAwayPoseCannotGrowTheTree) {
  const double inf = std::numeric_limits<double>::infinity();
  for (const double x : {1.0e5, 1.0e7, 1.0e12, 1.0e30, std::numeric_limits<double>::max()}) {
    SCOPED_TRACE(x);
    AdaptiveGrid<9> map(smallMap());
    const InsertStats stats = insertScan(map, Pose2D{x, -x, 0.0}, oneBeam(2.0f, 8.0));
    EXPECT_EQ(stats.skipped_outside, 1u);
    EXPECT_EQ(map.nodeCount(), 1u);
  }
  AdaptiveGrid<9> map(smallMap());
  const std::string m = errorOf([&] { (void)insertScan(map, Pose2D{inf, 0.0, 0.0}, oneBeam(2.0f)); });
  EXPECT_NE(m.find("is not finite"), std::string::npos) << m;
  // Rays and point clouds are held to the same limit.
  EXPECT_EQ(insertRay(map, Eigen::Vector2d(5, 5), Eigen::Vector2d(5, 1e6), true).skipped_outside, 1u);
  EXPECT_EQ(insertPointCloud(map, Eigen::Vector2d(5, 5), {Eigen::Vector2d(1e7, 5)}).skipped_outside, 1u);
  EXPECT_EQ(map.nodeCount(), 1u);
}

TEST(Limits, ExtentLimitIsConfigurableAndNamedInErrors) {
  GridConfig config = smallMap();
  config.max_extent = 50.0;
  AdaptiveGrid<9> map(config);
  // The 12.15 m root grows once, round its centre, to 36.45 m; the next step, 109 m, may not.
  map.update(Eigen::Vector2d(20.0, 5.0), LogOddsDelta{100});
  EXPECT_EQ(map.depth(), 6);
  const std::string m = errorOf([&] { map.update(Eigen::Vector2d(60.0, 5.0), LogOddsDelta{100}); });
  EXPECT_NE(m.find("extent limit 50"), std::string::npos) << m;
  EXPECT_NE(m.find("GridConfig::max_extent"), std::string::npos) << m;
  // 0 lifts it: only the depth limit stays.
  config.max_extent = 0.0;
  AdaptiveGrid<9> unlimited(config);
  unlimited.update(Eigen::Vector2d(3.0e5, 5.0), LogOddsDelta{100});
  EXPECT_GT(unlimited.bounds().sizes().x(), 3.0e5);
  // A map configured larger than the limit keeps its size but does not grow.
  config.max_extent = 5.0;
  AdaptiveGrid<9> large(config);
  EXPECT_EQ(large.depth(), 5);
  EXPECT_NE(errorOf([&] { large.update(Eigen::Vector2d(20.0, 5.0), LogOddsDelta{100}); }).find("extent limit 5"),
            std::string::npos);
  large.update(Eigen::Vector2d(9.0, 9.0), LogOddsDelta{100});
  for (const double bad : {-1.0, std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity()}) {
    config.max_extent = bad;
    const std::string e = errorOf([&] { AdaptiveGrid<9> g(config); });
    EXPECT_NE(e.find("GridConfig.max_extent"), std::string::npos) << e;
  }
}

TEST(Limits, DepthAndNodeLimitsHoldForScans) {
  GridConfig config = smallMap();
  config.max_depth = 6;  // 0.05 x 3^6 = 36.45 m.
  AdaptiveGrid<9> shallow(config);
  EXPECT_EQ(insertScan(shallow, Pose2D{5.0, 5.0, 0.0}, oneBeam(100.0f)).skipped_outside, 1u);
  EXPECT_EQ(shallow.depth(), 5);  // Growth that cannot reach the end changes nothing.
  config = smallMap();
  config.max_nodes = 1000;
  AdaptiveGrid<9> small(config);
  LaserScan scan = oneBeam(4.0f, 8.0);
  scan.angle_increment = 0.005;
  scan.ranges.assign(1200, 4.0f);
  const std::string m = errorOf([&] { (void)insertScan(small, Pose2D{5.0, 5.0, 0.0}, scan); });
  EXPECT_NE(m.find("node budget exhausted"), std::string::npos) << m;
  EXPECT_NE(m.find("GridConfig::max_nodes"), std::string::npos) << m;
  EXPECT_LE(small.nodeCount(), 1000u);
}

// ---- Special files (issue 14, item 5) ------------------------------------------------------
// Every reader refuses what is not a regular file before reading a byte: /dev/zero would be
// read until memory runs out, a FIFO with no writer would block for ever, a folder is no file.

class SpecialFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("agm_special_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "folder.agm");
    fifo_ = (dir_ / "pipe").string();
    ASSERT_EQ(::mkfifo(fifo_.c_str(), 0600), 0);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  fs::path dir_;
  std::string fifo_;
};

TEST_F(SpecialFiles, EveryReaderRefusesFifosDevicesAndFolders) {
  const std::string folder = (dir_ / "folder.agm").string();
  const std::string fifo = fifo_;
  const std::string zero = "/dev/zero";
  struct Reader {
    const char* what;
    std::function<void(const std::string&)> read;
  };
  const std::vector<Reader> readers = {
      {"map file", [](const std::string& p) { (void)io::loadMap(p); }},
      {"map file", [](const std::string& p) { (void)io::loadMapAs<9>(p); }},
      {"map file", [](const std::string& p) { (void)io::readMapHeader(p); }},
      {"world file", [](const std::string& p) { (void)sim::loadWorld(p); }},
      {"CARMEN log", [](const std::string& p) { (void)io::readCarmenLog(p); }},
      {"map YAML", [](const std::string& p) { (void)io::readRosMap(p); }},
  };
  for (const Reader& r : readers) {
    SCOPED_TRACE(r.what);
    EXPECT_EQ(errorOf([&] { r.read(fifo); }),
              std::string(r.what) + " '" + fifo + "' is a FIFO (named pipe); expected a regular file");
    EXPECT_EQ(errorOf([&] { r.read(zero); }),
              std::string(r.what) + " '/dev/zero' is a character device; expected a regular file");
    EXPECT_EQ(errorOf([&] { r.read(folder); }),
              std::string(r.what) + " '" + folder + "' is a folder; expected a file");
  }
}

TEST_F(SpecialFiles, ImagesNamedByAMapYamlAreCheckedToo) {
  for (const std::string& image : {fifo_, std::string("/dev/zero")}) {
    const std::string yaml = (dir_ / "map.yaml").string();
    std::ofstream(yaml) << "image: " << image
                        << "\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\n"
                           "free_thresh: 0.196\nnegate: 0\n";
    const std::string m = errorOf([&] { (void)io::readRosMap(yaml); });
    EXPECT_NE(m.find("image '" + image + "' is a "), std::string::npos) << m;
    EXPECT_NE(m.find("; expected a regular file"), std::string::npos) << m;
  }
}

TEST_F(SpecialFiles, FilesOverTheSizeLimitAreRefusedBeforeReading) {
  // A sparse file one byte over 1 GiB costs no disk and would cost 1 GiB of memory to read.
  const std::string big = (dir_ / "big.log").string();
  std::ofstream(big).close();
  fs::resize_file(big, (std::uintmax_t{1} << 30) + 1);
  EXPECT_EQ(errorOf([&] { (void)io::readCarmenLog(big); }),
            "CARMEN log '" + big + "' is 1073741825 bytes, more than the 1073741824 agm reads");
  EXPECT_EQ(errorOf([&] { (void)io::loadMap(big); }),
            "map file '" + big + "' is 1073741825 bytes, more than the 1073741824 agm reads");
  // Text inputs have a lower limit: 64 MiB.
  const std::string yaml = (dir_ / "big.yaml").string();
  std::ofstream(yaml).close();
  fs::resize_file(yaml, (std::uintmax_t{64} << 20) + 1);
  EXPECT_EQ(errorOf([&] { (void)sim::loadWorld(yaml); }),
            "world file '" + yaml + "' is 67108865 bytes, more than the 67108864 agm reads");
}

}  // namespace
}  // namespace agm
