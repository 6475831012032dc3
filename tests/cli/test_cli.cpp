// The `agm` command as a user runs it, on small_room.yaml, the Intel Research Lab log and the
// TurtleBot3 world map. Every figure the command prints or writes is checked against the
// library fed the same input in this test (the command must be the library, nothing else),
// or against a value worked out by hand. Bad input of every kind must give exit 1 (a file
// the command could not use) or 2 (bad flags), exactly one line "agm: error: ..." on stderr,
// nothing on stdout, and no output file, partial file or temporary left behind.
#include "agm/core/adaptive_grid.hpp"
#include "agm/core/uniform_grid.hpp"
#include "agm/io/agm_file.hpp"
#include "agm/io/carmen_log.hpp"
#include "agm/io/format.hpp"
#include "agm/io/ros_export.hpp"
#include "agm/io/ros_map.hpp"
#include "agm/mapping/insert_run.hpp"
#include "agm/mapping/runs.hpp"
#include "agm/sensor/beam_model.hpp"
#include "agm/sensor/paper_model.hpp"
#include "agm/sensor/scan_inserter.hpp"
#include "agm/sim/world_file.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "cli_files.hpp"
#include "cli_run.hpp"
#include "json_reader.hpp"

namespace agm {
namespace {

namespace fs = std::filesystem;

const std::string kSourceDir = AGM_SOURCE_DIR;
const std::string kSharedDir = AGM_SHARED_DIR;
const std::string kSmallRoom = kSourceDir + "/worlds/small_room.yaml";
const std::string kIntelLog = kSharedDir + "/datasets/intel_research_lab/intel.gfs.log";
const std::string kTurtlebotMap = kSharedDir + "/datasets/turtlebot3_world/map.yaml";
const std::string kTurtlebotPgm = kSharedDir + "/datasets/turtlebot3_world/map.pgm";

// ---- Running the command ------------------------------------------------------------------

using test::quoted;
using test::readText;
using test::writeText;

// A fresh folder for one test: 'out' for what the commands write, 'in' for inputs the test
// makes, and 'capture' (beside them, never inspected for outputs) for stdout and stderr.
class Scratch {
 public:
  Scratch() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name) {
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    root_ = fs::temp_directory_path() / ("agm_test_cli_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(out());
    fs::create_directories(in());
    fs::create_directories(root_ / "capture");
  }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  [[nodiscard]] fs::path root() const { return root_; }
  [[nodiscard]] fs::path out() const { return root_ / "out"; }
  [[nodiscard]] fs::path in() const { return root_ / "in"; }
  [[nodiscard]] fs::path capture() const { return root_ / "capture"; }

 private:
  fs::path root_;
};

using test::CliRun;

// Runs `agm args...` in this process from the source folder (so "worlds/small_room.yaml"
// works as in the README). 'scratch' is where the test's outputs go.
CliRun runAgm(const Scratch& /*scratch*/, const std::vector<std::string>& args) {
  return test::runAgmInProcess(kSourceDir, args);
}

// The same, as the binary this build made: for the smoke tests of the process itself.
CliRun runAgmBinary(const Scratch& scratch, const std::vector<std::string>& args) {
  return test::runAgmBinary(AGM_CLI_PATH, kSourceDir, args, scratch.capture());
}

std::string describe(const CliRun& run) {
  return "exit " + std::to_string(run.exit_code) + "\n--- stdout\n" + run.out + "--- stderr\n" + run.err;
}

// Every file and folder under 'dir', relative, sorted.
std::set<std::string> filesUnder(const fs::path& dir) {
  std::set<std::string> files;
  if (!fs::exists(dir)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    files.insert(fs::relative(entry.path(), dir).string());
  }
  return files;
}

std::vector<std::string> temporariesUnder(const fs::path& dir) {
  std::vector<std::string> found;
  for (const std::string& file : filesUnder(dir)) {
    // The old fixed name, and AtomicFile's mkstemp names ("map.agm.Xa3b9Q").
    static const std::regex kTemporary(R"(.*(\.tmp|\.(agm|png|json|pgm|yaml|bt)\.[A-Za-z0-9]{6}))");
    if (std::regex_match(file, kTemporary)) found.push_back(file);
  }
  return found;
}

// The number right after the first 'label' in 'text', e.g. numberAfter("nodes 12, ...", "nodes ").
std::optional<double> numberAfter(const std::string& text, const std::string& label) {
  const std::size_t at = text.find(label);
  if (at == std::string::npos) return std::nullopt;
  const char* start = text.c_str() + at + label.size();
  char* end = nullptr;
  const double value = std::strtod(start, &end);
  if (end == start) return std::nullopt;
  return value;
}

// ---- summary.json ------------------------------------------------------------------------

using test::Json;
using test::JsonParser;

Json readSummary(const fs::path& path) { return JsonParser(readText(path)).parse(); }

// ---- The library, fed the same input -----------------------------------------------------

struct SimulatedRun {
  sim::World world;
  std::vector<ScanRecord> records;
};

// small_room, simulated once for the binary: its cases share it when they run in one process
// (AGM_TEST_EACH_CASE=OFF, as scripts/test.sh runs them).
const SimulatedRun& smallRoom() {
  static const SimulatedRun run = [] {
    SimulatedRun made{sim::loadWorld(kSmallRoom), {}};
    made.records = mapping::heldRun(mapping::simulatedRun(made.world, kSmallRoom)).records;
    return made;
  }();
  return run;
}

// Clearing no-returns to 'length' metres, as `agm map` does to the lidar's range_max (a
// negative length skips them, as `agm log` does).
InsertOptions noReturnsTo(double length) {
  InsertOptions options;
  options.no_return_free_length = length;
  return options;
}

// The config `agm map` documents: the world's a x b, its robot, the given cell size.
GridConfig worldConfig(const sim::World& world, double resolution) {
  GridConfig config;
  config.origin = world.map.origin;
  config.size = world.map.size;
  config.robot_size = world.robot.diameter;
  config.resolution = resolution;
  return config;
}

// One leaf, comparable: its square and its exact value.
struct Leaf {
  std::int32_t x, y;
  std::int64_t cells;
  int steps;
  bool operator==(const Leaf& o) const { return x == o.x && y == o.y && cells == o.cells && steps == o.steps; }
};

template <int N>
std::vector<Leaf> leavesOf(const AdaptiveGrid<N>& grid) {
  std::vector<Leaf> leaves;
  grid.forEachLeaf([&](const LeafInfo<N>& leaf) {
    leaves.push_back({leaf.min_key.x, leaf.min_key.y, leaf.cells, static_cast<int>(leaf.value.steps())});
  });
  return leaves;
}

// The same tree: same root, same node count, the same leaves with the same values.
template <int N>
void expectSameTree(const AdaptiveGrid<N>& cli, const AdaptiveGrid<N>& library) {
  EXPECT_EQ(cli.nodeCount(), library.nodeCount());
  EXPECT_EQ(cli.leafCount(), library.leafCount());
  EXPECT_EQ(cli.depth(), library.depth());
  EXPECT_EQ(cli.rootMinKey(), library.rootMinKey());
  EXPECT_DOUBLE_EQ(cli.resolution(), library.resolution());
  const std::vector<Leaf> a = leavesOf(cli), b = leavesOf(library);
  ASSERT_EQ(a.size(), b.size());
  std::size_t differing = 0, first = a.size();
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(a[i] == b[i])) {
      ++differing;
      first = std::min(first, i);
    }
  }
  EXPECT_EQ(differing, 0u) << "first differing leaf #" << first << ": the CLI's at (" << a[first].x << ", "
                           << a[first].y << ") x" << a[first].cells << " = " << a[first].steps
                           << " steps, the library's at (" << b[first].x << ", " << b[first].y << ") x"
                           << b[first].cells << " = " << b[first].steps;
}

// The finest cells of class 'occupancy', expanded from the leaves; only those with
// 0 <= x < width and 0 <= y < height when width > 0.
template <int N>
std::unordered_set<CellKey, CellKeyHash> cellsOf(const AdaptiveGrid<N>& grid, Occupancy occupancy,
                                                 std::int64_t width = 0, std::int64_t height = 0) {
  std::unordered_set<CellKey, CellKeyHash> cells;
  grid.forEachLeaf([&](const LeafInfo<N>& leaf) {
    if (leaf.occupancy != occupancy) return;
    for (std::int64_t dy = 0; dy < leaf.cells; ++dy) {
      for (std::int64_t dx = 0; dx < leaf.cells; ++dx) {
        const std::int64_t x = leaf.min_key.x + dx, y = leaf.min_key.y + dy;
        if (width > 0 && (x < 0 || y < 0 || x >= width || y >= height)) continue;
        cells.insert(CellKey{static_cast<std::int32_t>(x), static_cast<std::int32_t>(y)});
      }
    }
  });
  return cells;
}

// The share of 'cells' with at least one of their 8 neighbours in 'cells'.
double shareWithNeighbour(const std::unordered_set<CellKey, CellKeyHash>& cells) {
  std::size_t connected = 0;
  for (const CellKey& key : cells) {
    bool found = false;
    for (int dy = -1; dy <= 1 && !found; ++dy) {
      for (int dx = -1; dx <= 1 && !found; ++dx) {
        found = (dx != 0 || dy != 0) && cells.count(CellKey{key.x + dx, key.y + dy}) > 0;
      }
    }
    connected += found;
  }
  return cells.empty() ? 0.0 : static_cast<double>(connected) / static_cast<double>(cells.size());
}

cv::Mat readImage(const fs::path& path) { return cv::imread(path.string(), cv::IMREAD_UNCHANGED); }

// The small room at the default 0.05 m, made by the CLI into scratch.out() / "room".
fs::path mapSmallRoom(const Scratch& scratch, std::vector<std::string> extra = {}, const std::string& name = "room") {
  const fs::path dir = scratch.out() / name;
  std::vector<std::string> args = {"map", "worlds/small_room.yaml", "-o", dir.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const CliRun run = runAgm(scratch, args);
  EXPECT_EQ(run.exit_code, 0) << describe(run);
  return dir;
}

// ---- agm map ------------------------------------------------------------------------------

// The 8 m x 6 m room at 0.05 m: 160 x 120 finest cells, worked out by hand.
constexpr int kRoomCols = 160;
constexpr int kRoomRows = 120;

TEST(CliMap, SmallRoomCompareIsTheLibrarysMap) {
  const Scratch scratch;
  const fs::path dir = scratch.out() / "room";
  const CliRun run = runAgm(scratch, {"map", "worlds/small_room.yaml", "-o", dir.string(), "--compare"});
  ASSERT_EQ(run.exit_code, 0) << describe(run);
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(filesUnder(dir), (std::set<std::string>{"map.agm", "map.png", "map_cells.png", "side_by_side.png",
                                                     "summary.json", "poses.csv", "table1.txt"}));
  EXPECT_NE(run.out.find("Table 1"), std::string::npos) << run.out;
  // table1.txt is the table exactly as printed, the last lines of stdout.
  const std::string table = readText(dir / "table1.txt");
  ASSERT_GT(table.size(), 100u);
  EXPECT_EQ(run.out.substr(run.out.size() - table.size()), table);

  // The CLI's map, and the library's from the same simulation and the same config.
  const AdaptiveGrid<9> cli = io::loadMapAs<9>((dir / "map.agm").string());
  const SimulatedRun& sim = smallRoom();
  ASSERT_FALSE(sim.records.empty());
  const GridConfig config = worldConfig(sim.world, 0.05);
  AdaptiveGrid<9> library(config);
  const InsertStats stats = mapping::insertAll(library, sim.records, BeamModel(), noReturnsTo(sim.world.lidar.range_max));
  library.compact();
  expectSameTree(cli, library);
  AdaptiveGrid<4> quadtree(config);
  (void)mapping::insertAll(quadtree, sim.records, BeamModel(), noReturnsTo(sim.world.lidar.range_max));
  quadtree.compact();
  UniformGrid uniform(config);
  (void)mapping::insertAll(uniform, sim.records, BeamModel(), noReturnsTo(sim.world.lidar.range_max));

  // The printed summary line and summary.json hold the map's own counts.
  EXPECT_EQ(numberAfter(run.out, "nodes "), static_cast<double>(cli.nodeCount())) << run.out;
  EXPECT_EQ(numberAfter(run.out, "leaves "), static_cast<double>(cli.leafCount())) << run.out;
  EXPECT_NE(run.out.find("scans " + std::to_string(sim.records.size()) + ","), std::string::npos) << run.out;
  const Json summary = readSummary(dir / "summary.json");
  EXPECT_EQ(summary["tree"].text, "9");
  EXPECT_EQ(summary["model"].text, "beam");
  EXPECT_EQ(summary["pose"].text, "truth");
  EXPECT_DOUBLE_EQ(summary["resolution_m"].number, 0.05);
  EXPECT_EQ(summary["scans"].count(), sim.records.size());
  std::size_t beams = 0;
  for (const ScanRecord& record : sim.records) beams += record.scan.size();
  EXPECT_EQ(summary["beams"].count(), beams);
  EXPECT_EQ(summary["insert"]["beams_used"].count(), stats.beams_used);
  EXPECT_EQ(summary["insert"]["no_return_cleared"].count(), stats.no_return_cleared);
  EXPECT_EQ(summary["insert"]["cells_updated"].count(), stats.cells_updated);
  EXPECT_EQ(summary["insert"]["cell_updates"].count(), stats.cell_updates);
  EXPECT_EQ(summary["insert"]["leaves_split"].count(), stats.leaves_split);
  EXPECT_EQ(summary["insert"]["leaves_merged"].count(), stats.leaves_merged);
  const Json& maps = summary["maps"];
  ASSERT_TRUE(maps.has("adaptive N=9") && maps.has("quadtree N=4") && maps.has("uniform grid"));
  const Json& tree9 = maps["adaptive N=9"];
  EXPECT_EQ(tree9["nodes"].count(), cli.nodeCount());
  EXPECT_EQ(tree9["leaves"].count(), cli.leafCount());
  EXPECT_EQ(static_cast<int>(tree9["depth"].number), cli.depth());
  EXPECT_EQ(tree9["memory_bytes"].count(), library.memoryBytes());
  EXPECT_EQ(tree9["file_bytes"].count(), fs::file_size(dir / "map.agm"));
  EXPECT_EQ(tree9["ml_file_bytes"].count(), io::serializedSize(library, io::SaveMode::MaxLikelihood));
  EXPECT_DOUBLE_EQ(tree9["agreement"].number, 1.0);
  const Json& tree4 = maps["quadtree N=4"];
  EXPECT_EQ(tree4["nodes"].count(), quadtree.nodeCount());
  EXPECT_EQ(tree4["leaves"].count(), quadtree.leafCount());
  EXPECT_EQ(tree4["memory_bytes"].count(), quadtree.memoryBytes());
  EXPECT_EQ(maps["uniform grid"]["memory_bytes"].count(), uniform.memoryBytes());
  EXPECT_EQ(maps["uniform grid"]["file_bytes"].count(), io::serializedSize(uniform));
  EXPECT_FALSE(maps["uniform grid"].has("nodes"));

  // The pictures: one pixel per 0.05 m cell; the outlined one an enlargement of it; the
  // side-by-side holds two such pictures.
  const cv::Mat plain = readImage(dir / "map.png"), cells = readImage(dir / "map_cells.png"),
                both = readImage(dir / "side_by_side.png");
  ASSERT_FALSE(plain.empty() || cells.empty() || both.empty());
  EXPECT_EQ(plain.cols, kRoomCols);
  EXPECT_EQ(plain.rows, kRoomRows);
  EXPECT_GE(cells.cols, plain.cols);
  EXPECT_EQ(cells.cols % kRoomCols, 0);
  EXPECT_EQ(cells.rows * kRoomCols, cells.cols * kRoomRows) << "the outlined picture keeps the aspect ratio";
  EXPECT_GT(both.cols, 2 * cells.cols);
  EXPECT_GE(both.rows, cells.rows);
  // Occupied cells are black in map.png, one pixel per cell, north up.
  std::size_t black = 0;
  for (int row = 0; row < plain.rows; ++row) {
    for (int col = 0; col < plain.cols; ++col) black += plain.at<cv::Vec3b>(row, col) == cv::Vec3b(0, 0, 0);
  }
  EXPECT_EQ(black, cellsOf(cli, Occupancy::Occupied, kRoomCols, kRoomRows).size());
}

// --pose matched with the paper's full odometry noise: poses.csv has a row per scan with the
// truth beside it, and its RMS error is the one summary.json reports; --pose truth scores 0.
TEST(CliMap, MatchedPosesAreWrittenAndScoredAgainstTheTruth) {
  const Scratch scratch;
  const fs::path dir = scratch.out() / "matched";
  const CliRun run = runAgm(scratch, {"map", "worlds/small_room.yaml", "-o", dir.string(), "--pose", "matched",
                                      "--odometry", "paper"});
  ASSERT_EQ(run.exit_code, 0) << describe(run);
  EXPECT_NE(run.out.find("pose error (RMS against the truth)"), std::string::npos) << run.out;
  std::istringstream csv(readText(dir / "poses.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "index,time,x,y,theta,true_x,true_y,true_theta");
  std::size_t rows = 0;
  double sum_sq = 0.0;
  while (std::getline(csv, line)) {
    std::vector<double> v;
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) v.push_back(std::stod(field));
    ASSERT_EQ(v.size(), 8u) << line;
    EXPECT_EQ(v[0], static_cast<double>(rows));
    sum_sq += (v[2] - v[5]) * (v[2] - v[5]) + (v[3] - v[6]) * (v[3] - v[6]);
    ++rows;
  }
  const Json summary = readSummary(dir / "summary.json");
  EXPECT_EQ(rows, summary["scans"].count());
  const double rms = summary["pose_error"]["rms_position_m"].number;
  EXPECT_NEAR(rms, std::sqrt(sum_sq / static_cast<double>(rows)), 1e-9);
  EXPECT_LT(rms, 0.05);
  EXPECT_GT(summary["pose_error"]["truth_map_agreement"].number, 0.95);

  const fs::path truth = scratch.out() / "truth";
  const CliRun truth_run = runAgm(scratch, {"map", "worlds/small_room.yaml", "-o", truth.string()});
  ASSERT_EQ(truth_run.exit_code, 0) << describe(truth_run);
  EXPECT_EQ(readSummary(truth / "summary.json")["pose_error"]["rms_position_m"].number, 0.0);
}

TEST(CliMap, QuadtreeIsTheLibrarysQuadtree) {
  const Scratch scratch;
  const fs::path dir = mapSmallRoom(scratch, {"--tree", "4"});
  const AdaptiveGrid<4> cli = io::loadMapAs<4>((dir / "map.agm").string());
  EXPECT_THROW((void)io::loadMapAs<9>((dir / "map.agm").string()), Error);
  const SimulatedRun& sim = smallRoom();
  AdaptiveGrid<4> library(worldConfig(sim.world, 0.05));
  (void)mapping::insertAll(library, sim.records, BeamModel(), noReturnsTo(sim.world.lidar.range_max));
  expectSameTree(cli, library);
  const Json summary = readSummary(dir / "summary.json");
  EXPECT_EQ(summary["tree"].text, "4");
  EXPECT_EQ(summary["maps"].members.size(), 1u) << "without --compare only the chosen map is built";
  EXPECT_EQ(summary["maps"]["quadtree N=4"]["nodes"].count(), cli.nodeCount());
  EXPECT_FALSE(fs::exists(dir / "side_by_side.png"));
}

TEST(CliMap, UniformGridSavesATreeOfTheSameValues) {
  const Scratch scratch;
  const fs::path dir = scratch.out() / "room";
  const CliRun run = runAgm(scratch, {"map", "worlds/small_room.yaml", "-o", dir.string(), "--tree", "uniform"});
  ASSERT_EQ(run.exit_code, 0) << describe(run);
  const AdaptiveGrid<9> cli = io::loadMapAs<9>((dir / "map.agm").string());
  const SimulatedRun& sim = smallRoom();
  UniformGrid library(worldConfig(sim.world, 0.05));
  (void)mapping::insertAll(library, sim.records, BeamModel(), noReturnsTo(sim.world.lidar.range_max));
  ASSERT_EQ(library.width(), kRoomCols);
  ASSERT_EQ(library.height(), kRoomRows);
  std::size_t differing = 0, known = 0;
  library.forEachCell([&](CellKey key, LogOdds value) {
    known += !value.isUnknown();
    differing += !(cli.logOdds(key) == value);
  });
  EXPECT_GT(known, 0u);
  EXPECT_EQ(differing, 0u);
  const Json summary = readSummary(dir / "summary.json");
  EXPECT_EQ(summary["tree"].text, "uniform");
  EXPECT_EQ(summary["maps"]["uniform grid"]["memory_bytes"].count(), library.memoryBytes());
  // A flat grid has cells, not nodes: the summary must not claim "nodes 0".
  EXPECT_EQ(run.out.find("nodes 0"), std::string::npos) << run.out;
  EXPECT_EQ(numberAfter(run.out, "cells "), static_cast<double>(library.cellCount())) << run.out;
  EXPECT_TRUE(fs::exists(dir / "side_by_side.png"));
}

TEST(CliMap, PaperModelIsTheLibrarysPaperModel) {
  const Scratch scratch;
  const fs::path dir = mapSmallRoom(scratch, {"--model", "paper"});
  const AdaptiveGrid<9> cli = io::loadMapAs<9>((dir / "map.agm").string());
  const SimulatedRun& sim = smallRoom();
  AdaptiveGrid<9> paper(worldConfig(sim.world, 0.05)), beam(worldConfig(sim.world, 0.05));
  (void)mapping::insertAll(paper, sim.records, PaperModel(), noReturnsTo(sim.world.lidar.range_max));
  (void)mapping::insertAll(beam, sim.records, BeamModel(), noReturnsTo(sim.world.lidar.range_max));
  expectSameTree(cli, paper);
  EXPECT_NE(leavesOf(cli), leavesOf(beam)) << "--model paper made the beam model's map";
  EXPECT_EQ(readSummary(dir / "summary.json")["model"].text, "paper");
}

TEST(CliMap, RobotSizeAppliesThePapersRule) {
  // 8 m x 6 m, robot 0.42 m: cells stop at the largest 8 / k^d <= 0.21 m. For k = 3 that is
  // 8 / 81 = 0.0988 m at depth 4 (8 / 27 = 0.296 is too big); for k = 2, 8 / 64 = 0.125 m at
  // depth 6.
  const Scratch scratch;
  const fs::path nine = mapSmallRoom(scratch, {"--robot-size"}, "nine");
  const fs::path four = mapSmallRoom(scratch, {"--robot-size", "--tree", "4"}, "four");
  const CliRun info9 = runAgm(scratch, {"info", (nine / "map.agm").string()});
  ASSERT_EQ(info9.exit_code, 0) << describe(info9);
  EXPECT_NE(info9.out.find("depth 4, resolution 0.0988 m"), std::string::npos) << info9.out;
  const AdaptiveGrid<4> quadtree = io::loadMapAs<4>((four / "map.agm").string());
  EXPECT_EQ(quadtree.depth(), 6);
  EXPECT_NEAR(quadtree.resolution(), 0.125, 1e-12);
  EXPECT_NEAR(readSummary(nine / "summary.json")["resolution_m"].number, 8.0 / 81.0, 1e-12);
  EXPECT_NEAR(readSummary(four / "summary.json")["resolution_m"].number, 0.125, 1e-12);
  const AdaptiveGrid<9> cli = io::loadMapAs<9>((nine / "map.agm").string());
  EXPECT_EQ(cli.depth(), 4);
  EXPECT_NEAR(cli.resolution(), 8.0 / 81.0, 1e-12);
  // And it is the library's map of that config.
  const SimulatedRun& sim = smallRoom();
  ASSERT_DOUBLE_EQ(sim.world.robot.diameter, 0.42);
  AdaptiveGrid<9> library(GridConfig::forRobot(sim.world.map.origin, sim.world.map.size, 0.42));
  (void)mapping::insertAll(library, sim.records, BeamModel(), noReturnsTo(sim.world.lidar.range_max));
  expectSameTree(cli, library);
}

// Issue 14, item 3: a map too large for its pictures at their default scale (500 m at 5 cm:
// 10000 px, and 20000 px for map_cells.png at 40 px/m) is drawn at a scale that fits 2^26
// pixels, and summary.json says so, instead of failing after map.agm is written.
TEST(CliMap, LargeWorldsPicturesAreScaledToFitAndTheSummarySaysSo) {
  const Scratch scratch;
  const fs::path world = scratch.in() / "big.yaml";
  writeText(world, "name: big\nmap:\n  size: [500, 500]\nrobot:\n  start: [1, 1, 0]\n"
                   "trajectory:\n  waypoints: [[2, 1]]\n");
  const fs::path dir = scratch.out() / "big";
  const CliRun run = runAgm(scratch, {"map", world.string(), "-o", dir.string()});
  ASSERT_EQ(run.exit_code, 0) << describe(run);
  EXPECT_NE(run.err.find("agm: warning: the map is too large for its pictures"), std::string::npos) << run.err;
  EXPECT_EQ(filesUnder(dir), (std::set<std::string>{"map.agm", "map.png", "map_cells.png", "poses.csv", "summary.json"}));
  // sqrt(2^26) / 500 m = 16.38 px/m, less 0.1%: 8184 px a side.
  for (const char* name : {"map.png", "map_cells.png"}) {
    const cv::Mat png = cv::imread((dir / name).string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(png.cols, 8184) << name;
    EXPECT_EQ(png.rows, 8184) << name;
  }
  const std::string summary = readText(dir / "summary.json");
  EXPECT_NE(summary.find("\"scaled_down_to_fit\": true"), std::string::npos) << summary;
}

TEST(CliMap, MaxLikelihoodFileIsSmallerWithTheSameClasses) {
  const Scratch scratch;
  const fs::path lossless = mapSmallRoom(scratch, {}, "lossless");
  const fs::path ml = scratch.out() / "ml";
  const CliRun run = runAgm(scratch, {"map", "worlds/small_room.yaml", "-o", ml.string(), "--ml"});
  ASSERT_EQ(run.exit_code, 0) << describe(run);
  EXPECT_NE(run.out.find("(max-likelihood)"), std::string::npos) << run.out;
  const auto lossless_bytes = fs::file_size(lossless / "map.agm"), ml_bytes = fs::file_size(ml / "map.agm");
  EXPECT_LT(ml_bytes * 3, lossless_bytes) << "max-likelihood drops every int16 value";
  EXPECT_EQ(readSummary(lossless / "summary.json")["maps"]["adaptive N=9"]["ml_file_bytes"].count(), ml_bytes);
  EXPECT_EQ(io::readMapHeader((ml / "map.agm").string()).mode, io::SaveMode::MaxLikelihood);
  const AdaptiveGrid<9> exact = io::loadMapAs<9>((lossless / "map.agm").string());
  const AdaptiveGrid<9> classes = io::loadMapAs<9>((ml / "map.agm").string());
  // Loading merges equal classes, so each lossless leaf lies inside a max-likelihood leaf of
  // its class: then every finest cell has the same class in both.
  std::size_t differing = 0;
  exact.forEachLeaf([&](const LeafInfo<9>& leaf) {
    const auto other = classes.leafAt(leaf.min_key);
    differing += !other || other->occupancy != leaf.occupancy || other->cells < leaf.cells;
  });
  EXPECT_EQ(differing, 0u);
  EXPECT_LE(classes.leafCount(), exact.leafCount());
  const CliRun info = runAgm(scratch, {"info", (ml / "map.agm").string()});
  EXPECT_NE(info.out.find("max-likelihood"), std::string::npos) << info.out;
}

// ---- agm log ------------------------------------------------------------------------------

TEST(CliLog, IntelResearchLabIsTheLibrarysMapWithClosedWalls) {
  const Scratch scratch;
  const fs::path dir = scratch.out() / "intel";
  const CliRun run = runAgm(scratch, {"log", kIntelLog, "-o", dir.string()});
  ASSERT_EQ(run.exit_code, 0) << describe(run);
  EXPECT_EQ(run.err, "");
  EXPECT_NE(run.out.find("no-return ceiling 81.83 m (detected)"), std::string::npos) << run.out;
  EXPECT_EQ(filesUnder(dir), (std::set<std::string>{"map.agm", "map.png", "map_cells.png", "summary.json",
                                                     "poses.csv"}));
  const AdaptiveGrid<9> cli = io::loadMapAs<9>((dir / "map.agm").string());

  // The library: every laser line, poses as logged, a 10 m margin round the poses, no-returns
  // skipped.
  const io::CarmenLog log = io::readCarmenLog(kIntelLog);
  ASSERT_EQ(log.records.size(), 910u);
  const GridConfig config = mapping::logRun(log, kIntelLog, mapping::BoxOf::Poses, 10.0).config(0.05);
  AdaptiveGrid<9> library(config);
  const InsertStats stats = mapping::insertAll(library, log.records, BeamModel(), noReturnsTo(-1.0));
  expectSameTree(cli, library);
  const Json summary = readSummary(dir / "summary.json");
  EXPECT_EQ(summary["scans"].count(), 910u);
  EXPECT_EQ(summary["insert"]["skipped_no_return"].count(), stats.skipped_no_return);
  EXPECT_GT(stats.skipped_no_return, 0u);
  EXPECT_EQ(summary["maps"]["adaptive N=9"]["nodes"].count(), cli.nodeCount());
  EXPECT_EQ(numberAfter(run.out, "nodes "), static_cast<double>(cli.nodeCount())) << run.out;
  EXPECT_EQ(numberAfter(run.out, "leaves "), static_cast<double>(cli.leafCount())) << run.out;

  // Closed walls: the occupied cells form lines, not speckle.
  const auto occupied = cellsOf(cli, Occupancy::Occupied);
  EXPECT_GT(occupied.size(), 5000u);
  EXPECT_GT(shareWithNeighbour(occupied), 0.9);
  const cv::Mat picture = readImage(dir / "map.png");
  ASSERT_FALSE(picture.empty());
  EXPECT_EQ(picture.cols, static_cast<int>(std::lround(config.size.x() / 0.05)));
  EXPECT_EQ(picture.rows, static_cast<int>(std::lround(config.size.y() / 0.05)));
}

// ---- agm info -----------------------------------------------------------------------------

TEST(CliInfo, PrintsTheCountsLoadMapGives) {
  const Scratch scratch;
  const fs::path dir = mapSmallRoom(scratch);
  const std::string path = (dir / "map.agm").string();
  const CliRun run = runAgm(scratch, {"info", path});
  ASSERT_EQ(run.exit_code, 0) << describe(run);
  EXPECT_EQ(run.err, "");
  AdaptiveGrid<9> grid = io::loadMapAs<9>(path);
  EXPECT_NE(run.out.find("N = 9, lossless"), std::string::npos) << run.out;
  EXPECT_EQ(numberAfter(run.out, "nodes "), static_cast<double>(grid.nodeCount())) << run.out;
  EXPECT_EQ(numberAfter(run.out, "leaves "), static_cast<double>(grid.leafCount())) << run.out;
  EXPECT_EQ(numberAfter(run.out, "depth "), static_cast<double>(grid.depth())) << run.out;
  // Counts are of the leaves that overlap the map's 8 m x 6 m, not the whole root square.
  const Eigen::AlignedBox2d extent(grid.config().origin, grid.config().origin + grid.config().size);
  std::map<Occupancy, std::size_t> kinds;
  grid.forEachLeaf([&](const LeafInfo<9>& leaf) {
    const Eigen::AlignedBox2d inside = leaf.bounds.intersection(extent);
    if (!inside.isEmpty() && inside.volume() > 0.0) ++kinds[leaf.occupancy];
  });
  EXPECT_EQ(numberAfter(run.out, "occupied leaves "), static_cast<double>(kinds[Occupancy::Occupied])) << run.out;
  EXPECT_EQ(numberAfter(run.out, "free     leaves "), static_cast<double>(kinds[Occupancy::Free])) << run.out;
  EXPECT_EQ(numberAfter(run.out, "unknown  leaves "), static_cast<double>(kinds[Occupancy::Unknown])) << run.out;
  // The three areas cover the room's 8 x 6 = 48 m^2 exactly (printed to 0.0001 m^2).
  double area = 0.0;
  for (const char* kind : {"occupied", "free    ", "unknown "}) {
    const std::size_t at = run.out.find(std::string(kind) + " leaves ");
    ASSERT_NE(at, std::string::npos) << run.out;
    area += numberAfter(run.out.substr(at), ", ").value_or(-1.0);
  }
  EXPECT_NEAR(area, 48.0, 3e-4) << run.out;
  // "in memory" is the tree's true size, the figure `agm map` reported.
  grid.compact();
  EXPECT_NE(run.out.find("in memory " + io::formatBytes(grid.memoryBytes()) + ","), std::string::npos) << run.out;
  EXPECT_EQ(readSummary(dir / "summary.json")["maps"]["adaptive N=9"]["memory_bytes"].count(), grid.memoryBytes());
  // An imported quadtree says N = 4.
  const fs::path four = scratch.out() / "four.agm";
  ASSERT_EQ(runAgm(scratch, {"import", kTurtlebotMap, "-o", four.string(), "--tree", "4"}).exit_code, 0);
  const CliRun info4 = runAgm(scratch, {"info", four.string()});
  EXPECT_NE(info4.out.find("N = 4"), std::string::npos) << info4.out;
  EXPECT_EQ(numberAfter(info4.out, "nodes "), static_cast<double>(io::loadMapAs<4>(four.string()).nodeCount()));
}

// ---- agm render ---------------------------------------------------------------------------

TEST(CliRender, PlainCellsSideBySideAndScale) {
  const Scratch scratch;
  const std::string map = (mapSmallRoom(scratch) / "map.agm").string();
  const fs::path pictures = scratch.out() / "pictures";
  fs::create_directories(pictures);
  auto render = [&](const std::string& name, std::vector<std::string> flags) {
    std::vector<std::string> args = {"render", map, "-o", (pictures / name).string()};
    args.insert(args.end(), flags.begin(), flags.end());
    const CliRun run = runAgm(scratch, args);
    EXPECT_EQ(run.exit_code, 0) << describe(run);
    EXPECT_EQ(run.err, "");
    return readImage(pictures / name);
  };
  const cv::Mat plain = render("plain.png", {}), cells = render("cells.png", {"--cells"}),
                both = render("both.png", {"--side-by-side"}), big = render("big.png", {"--scale", "40"});
  ASSERT_FALSE(plain.empty() || cells.empty() || both.empty() || big.empty());
  EXPECT_EQ(plain.cols, kRoomCols);
  EXPECT_EQ(plain.rows, kRoomRows);
  EXPECT_EQ(plain.type(), CV_8UC3);
  ASSERT_EQ(cells.size(), plain.size());
  EXPECT_GT(cv::norm(plain, cells, cv::NORM_L1), 0.0) << "--cells drew no outline";
  EXPECT_GT(both.cols, 2 * plain.cols);
  EXPECT_EQ(big.cols, 8 * 40);
  EXPECT_EQ(big.rows, 6 * 40);
  // The plain picture is the one `agm map` wrote.
  const cv::Mat from_map = readImage(fs::path(map).parent_path() / "map.png");
  ASSERT_EQ(from_map.size(), plain.size());
  EXPECT_EQ(cv::norm(from_map, plain, cv::NORM_L1), 0.0);
  EXPECT_EQ(temporariesUnder(scratch.out()), std::vector<std::string>{});
}

// ---- agm export ---------------------------------------------------------------------------

TEST(CliExport, RosMapHoldsTheTreesOccupiedCells) {
  const Scratch scratch;
  const std::string map = (mapSmallRoom(scratch) / "map.agm").string();
  const fs::path base = scratch.out() / "ros" / "room";
  fs::create_directories(base.parent_path());
  const CliRun run = runAgm(scratch, {"export", map, "--ros", base.string()});
  ASSERT_EQ(run.exit_code, 0) << describe(run);
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(filesUnder(base.parent_path()), (std::set<std::string>{"room.pgm", "room.yaml"}));
  const io::RosMap ros = io::readRosMap(base.string() + ".yaml");
  ASSERT_EQ(ros.width(), kRoomCols);
  ASSERT_EQ(ros.height(), kRoomRows);
  EXPECT_DOUBLE_EQ(ros.resolution, 0.05);
  EXPECT_DOUBLE_EQ(ros.origin_x, 0.0);
  EXPECT_DOUBLE_EQ(ros.origin_y, 0.0);

  const AdaptiveGrid<9> grid = io::loadMapAs<9>(map);
  const auto occupied = cellsOf(grid, Occupancy::Occupied, kRoomCols, kRoomRows);
  const auto free = cellsOf(grid, Occupancy::Free, kRoomCols, kRoomRows);
  ASSERT_GT(occupied.size(), 500u);
  std::size_t zero = 0, white = 0, misplaced = 0;
  for (int row = 0; row < ros.height(); ++row) {
    for (int col = 0; col < ros.width(); ++col) {
      const std::uint8_t value = ros.image.at<std::uint8_t>(row, col);
      zero += value == 0;
      white += value == 254;
      // Row 0 is the top of the picture, the map's maximum y.
      const CellKey key{col, ros.height() - 1 - row};
      const std::uint8_t expected = occupied.count(key) ? 0 : free.count(key) ? 254 : 205;
      misplaced += value != expected;
    }
  }
  EXPECT_EQ(zero, occupied.size());
  EXPECT_EQ(white, free.size());
  EXPECT_EQ(misplaced, 0u);
}

TEST(CliExport, OctomapHoldsEveryObservedCell) {
  const Scratch scratch;
  const std::string map = (mapSmallRoom(scratch) / "map.agm").string();
  const fs::path bt = scratch.out() / "room.bt";
  const CliRun run = runAgm(scratch, {"export", map, "--octomap", bt.string()});
  ASSERT_EQ(run.exit_code, 0) << describe(run);
  ASSERT_TRUE(fs::exists(bt));
  EXPECT_GT(fs::file_size(bt), 0u);
  octomap::OcTree tree(0.1);
  ASSERT_TRUE(tree.readBinary(bt.string()));
  EXPECT_DOUBLE_EQ(tree.getResolution(), 0.05);
  std::size_t occupied = 0, free = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) (tree.isNodeOccupied(*it) ? occupied : free) += 1;
  // Every finest cell of the whole tree, one voxel each (one layer never prunes).
  const AdaptiveGrid<9> grid = io::loadMapAs<9>(map);
  EXPECT_EQ(occupied, cellsOf(grid, Occupancy::Occupied).size());
  EXPECT_EQ(free, cellsOf(grid, Occupancy::Free).size());
}

// ---- agm import ---------------------------------------------------------------------------

TEST(CliImport, TurtlebotWorldComesBackPixelForPixel) {
  const Scratch scratch;
  const fs::path agm = scratch.out() / "world.agm";
  const CliRun import = runAgm(scratch, {"import", kTurtlebotMap, "-o", agm.string()});
  ASSERT_EQ(import.exit_code, 0) << describe(import);
  EXPECT_EQ(import.err, "");
  const AdaptiveGrid<9> grid = io::loadMapAs<9>(agm.string());
  EXPECT_EQ(numberAfter(import.out, "pixels -> "), static_cast<double>(grid.leafCount())) << import.out;
  const fs::path base = scratch.out() / "again";
  const CliRun exported = runAgm(scratch, {"export", agm.string(), "--ros", base.string()});
  ASSERT_EQ(exported.exit_code, 0) << describe(exported);

  const cv::Mat input = readImage(kTurtlebotPgm), output = readImage(base.string() + ".pgm");
  ASSERT_FALSE(input.empty() || output.empty());
  ASSERT_EQ(input.type(), CV_8UC1);
  ASSERT_EQ(output.type(), CV_8UC1);
  ASSERT_EQ(input.size(), output.size());
  std::set<int> levels;
  for (int row = 0; row < input.rows; ++row) {
    for (int col = 0; col < input.cols; ++col) levels.insert(input.at<std::uint8_t>(row, col));
  }
  ASSERT_EQ(levels, (std::set<int>{0, 205, 254})) << "the input is no longer a trinary map";
  EXPECT_EQ(cv::countNonZero(input != output), 0);
  const io::RosMap in = io::readRosMap(kTurtlebotMap), out = io::readRosMap(base.string() + ".yaml");
  EXPECT_NEAR(out.resolution, in.resolution, 1e-12);
  EXPECT_NEAR(out.origin_x, in.origin_x, 1e-9);
  EXPECT_NEAR(out.origin_y, in.origin_y, 1e-9);

  // --ml keeps the classes in a smaller file.
  const fs::path ml = scratch.out() / "world_ml.agm";
  ASSERT_EQ(runAgm(scratch, {"import", kTurtlebotMap, "-o", ml.string(), "--ml"}).exit_code, 0);
  EXPECT_LT(fs::file_size(ml), fs::file_size(agm));
  const AdaptiveGrid<9> classes = io::loadMapAs<9>(ml.string());
  std::size_t differing = 0;
  grid.forEachLeaf([&](const LeafInfo<9>& leaf) {
    const auto other = classes.leafAt(leaf.min_key);
    differing += !other || other->occupancy != leaf.occupancy || other->cells < leaf.cells;
  });
  EXPECT_EQ(differing, 0u);
}

// ---- Bad input ------------------------------------------------------------------------------
// Placeholders in a case's arguments: {in} the test's input folder (holding good.agm, a real
// map; garbage.agm; truncated.agm, the first half of good.agm; and folder/), {out} the output
// folder (holding existing_file and existing_folder/), {world} small_room.yaml, {pgm} the
// TurtleBot3 PGM, {rosmap} its YAML, {log} the Intel log.

struct BadCase {
  std::string name;
  std::vector<std::string> args;
  int exit_code;        // 1: a file the command could not use; 2: bad flags (CLI11).
  std::string message;  // A part the one line must hold, so it says what went wrong.
};

std::vector<BadCase> badCases() {
  return {
      // agm map
      {"map_missing_world", {"map", "{in}/no_such_world.yaml", "-o", "{out}/run"}, 2, "does not exist"},
      {"map_output_file_is_a_symlink", {"map", "{world}", "-o", "{out}/linked_run"}, 1,
       "output '{out}/linked_run/map.agm' is a symbolic link"},
      {"map_world_is_a_folder", {"map", "{in}/folder", "-o", "{out}/run"}, 2, "directory"},
      {"map_pgm_as_world", {"map", "{pgm}", "-o", "{out}/run"}, 1, "map.pgm"},
      {"map_unknown_flag", {"map", "{world}", "-o", "{out}/run", "--bogus"}, 2, "--bogus"},
      {"map_no_return_nonsense", {"map", "{world}", "-o", "{out}/run", "--no-return", "nonsense"}, 2, "--no-return"},
      {"map_negative_resolution", {"map", "{world}", "-o", "{out}/run", "--resolution", "-1"}, 2, "--resolution"},
      {"map_robot_size_and_resolution",
       {"map", "{world}", "-o", "{out}/run", "--robot-size", "--resolution", "0.1"}, 2, "--robot-size"},
      {"map_output_is_a_file", {"map", "{world}", "-o", "{out}/existing_file"}, 1, "is a file"},
      // agm log
      {"log_missing_log", {"log", "{in}/no_such.log", "-o", "{out}/run"}, 2, "does not exist"},
      // Issue 14, item 8: --fov and --angle-min are checked in the degrees they are given in.
      {"log_negative_fov", {"log", "{in}/same.log", "--fov", "-5", "-o", "{out}/run"}, 2,
       "expected a field of view in (0, 360] degrees, got '-5'"},
      {"log_angle_min_nan", {"log", "{in}/same.log", "--angle-min", "nan", "-o", "{out}/run"}, 2,
       "expected a bearing in [-360, 360] degrees, got 'nan'"},
      // Issue 14, item 6: a log that would map nothing is an error, not an empty map.
      {"log_all_no_returns", {"log", "{in}/sick.log", "-o", "{out}/run"}, 1,
       "{in}/sick.log: all 3600 readings are no-returns (at or above the ceiling 81.83 m), so the map "
       "would be empty; expected a log with returns"},
      {"log_all_below_max_range", {"log", "{in}/same.log", "--max-range", "4", "-o", "{out}/run"}, 1,
       "all 3600 readings are no-returns (at or above the ceiling 4 m), so the map would be empty; "
       "expected a log with returns or a higher --max-range"},
      {"log_log_is_a_folder", {"log", "{in}/folder", "-o", "{out}/run"}, 2, "directory"},
      {"log_world_as_log", {"log", "{world}", "-o", "{out}/run"}, 1, "no FLASER or ROBOTLASER1 line"},
      {"log_unknown_flag", {"log", "{log}", "-o", "{out}/run", "--bogus"}, 2, "--bogus"},
      {"log_no_return_nonsense", {"log", "{log}", "-o", "{out}/run", "--no-return", "free:"}, 2, "--no-return"},
      {"log_output_is_a_file", {"log", "{log}", "-o", "{out}/existing_file"}, 1, "is a file"},
      // agm info
      {"info_missing_map", {"info", "{in}/no_such.agm"}, 2, "does not exist"},
      {"info_map_is_a_folder", {"info", "{in}/folder"}, 2, "directory"},
      {"info_pgm_as_map", {"info", "{pgm}"}, 1, "not an .agm map file"},
      {"info_garbage_map", {"info", "{in}/garbage.agm"}, 1, "not an .agm map file"},
      {"info_truncated_map", {"info", "{in}/truncated.agm"}, 1, "truncated"},
      {"info_unknown_flag", {"info", "{in}/good.agm", "--bogus"}, 2, "--bogus"},
      // agm render
      {"render_missing_map", {"render", "{in}/no_such.agm", "-o", "{out}/map.png"}, 2, "does not exist"},
      {"render_map_is_a_folder", {"render", "{in}/folder", "-o", "{out}/map.png"}, 2, "directory"},
      {"render_garbage_map", {"render", "{in}/garbage.agm", "-o", "{out}/map.png"}, 1, "not an .agm map file"},
      {"render_output_is_a_folder", {"render", "{in}/good.agm", "-o", "{out}/existing_folder"}, 1, "is a folder"},
      {"render_deep_map", {"render", "{in}/deep.agm", "-o", "{out}/map.png"}, 1,
       "renderMap: a 387420489 x 387420489 picture exceeds 2^28 pixels"},
      {"render_deep_map_side_by_side", {"render", "{in}/deep.agm", "--side-by-side", "-o", "{out}/map.png"}, 1,
       "render --side-by-side: the uniform grid of this map would be 387420489 x 387420489 cells"},
      {"render_wide_map", {"render", "{in}/wide1500.agm", "-o", "{out}/map.png"}, 1,
       "renderMap: a 30000 x 30000 picture exceeds 2^28 pixels"},
      {"render_300m_side_by_side", {"render", "{in}/wide300.agm", "--side-by-side", "-o", "{out}/map.png"}, 1,
       "the uniform grid of this map would be 6000 x 6000 cells of 0.05 m, more than the 2^24"},
      {"render_output_is_its_input", {"render", "{in}/good.agm", "-o", "{in}/good.agm"}, 1,
       "output '{in}/good.agm' is the input '{in}/good.agm'"},
      {"render_output_is_its_input_by_another_name", {"render", "{in}/good.agm", "-o", "{in}/folder/../good.agm"},
       1, "is the input '{in}/good.agm'"},
      {"render_output_is_a_symlink", {"render", "{in}/good.agm", "-o", "{out}/link"}, 1,
       "output '{out}/link' is a symbolic link"},
      {"render_output_is_a_device", {"render", "{in}/good.agm", "-o", "/dev/null"}, 1,
       "output '/dev/null' is a character device"},
      {"render_output_ends_in_slash", {"render", "{in}/good.agm", "-o", "{out}/run/"}, 1, "is a folder"},
      // A missing folder is made (as map -o makes its folder); a file in its place is an error.
      {"render_output_under_a_file", {"render", "{in}/good.agm", "-o", "{out}/existing_file/map.png"}, 1,
       "existing_file' is a file, expected a folder"},
      {"render_unknown_flag", {"render", "{in}/good.agm", "-o", "{out}/map.png", "--bogus"}, 2, "--bogus"},
      // agm export
      {"export_missing_map", {"export", "{in}/no_such.agm", "--ros", "{out}/map"}, 2, "does not exist"},
      {"export_map_is_a_folder", {"export", "{in}/folder", "--octomap", "{out}/map.bt"}, 2, "directory"},
      {"export_garbage_map", {"export", "{in}/garbage.agm", "--ros", "{out}/map"}, 1, "not an .agm map file"},
      {"export_no_target", {"export", "{in}/good.agm"}, 2, "--ros"},
      {"export_both_targets", {"export", "{in}/good.agm", "--ros", "{out}/map", "--octomap", "{out}/map.bt"}, 2,
       "--octomap"},
      {"export_octomap_to_a_folder", {"export", "{in}/good.agm", "--octomap", "{out}/existing_folder"}, 1,
       "is a folder"},
      {"export_ros_under_a_file", {"export", "{in}/good.agm", "--ros", "{out}/existing_file/map"}, 1,
       "existing_file' is a file, expected a folder"},
      {"export_octomap_under_a_file", {"export", "{in}/good.agm", "--octomap", "{out}/existing_file/map.bt"}, 1,
       "existing_file' is a file, expected a folder"},
      {"export_unknown_flag", {"export", "{in}/good.agm", "--ros", "{out}/map", "--bogus"}, 2, "--bogus"},
      {"export_ros_huge_map", {"export", "{in}/wide1500.agm", "--ros", "{out}/map"}, 1,
       "toRosMap: the map is 30000 x 30000 cells of 0.05 m, more than the 2^28 pixels"},
      // The root leaf covers 3^8 = 6561 cells a side: 43,046,721 voxels.
      {"export_octomap_huge_map", {"export", "{in}/wide300.agm", "--octomap", "{out}/map.bt"}, 1,
       "the map has 43046721 known cells of 0.05 m, more than the 8388608 voxels"},
      {"export_octomap_over_its_input", {"export", "{in}/good.agm", "--octomap", "{in}/good.agm"}, 1,
       "is the input"},
      {"export_ros_yaml_is_a_symlink", {"export", "{in}/good.agm", "--ros", "{out}/link_base"}, 1,
       "output '{out}/link_base.yaml' is a symbolic link"},
      // agm import
      {"import_missing_yaml", {"import", "{in}/no_such.yaml", "-o", "{out}/map.agm"}, 2, "does not exist"},
      // Issue 14, item 4: an output that is an input, a link or a device is refused.
      {"import_output_is_its_yaml", {"import", "{in}/ros/map.yaml", "-o", "{in}/ros/map.yaml"}, 1,
       "is the input"},
      {"import_output_is_its_image", {"import", "{in}/ros/map.yaml", "-o", "{in}/ros/map.pgm"}, 1,
       "output '{in}/ros/map.pgm' is the input '{in}/ros/map.pgm'"},
      {"import_output_is_a_symlink", {"import", "{in}/ros/map.yaml", "-o", "{out}/link"}, 1,
       "output '{out}/link' is a symbolic link"},
      {"import_yaml_is_a_folder", {"import", "{in}/folder", "-o", "{out}/map.agm"}, 2, "directory"},
      {"import_output_is_a_folder", {"import", "{rosmap}", "-o", "{out}/existing_folder"}, 1, "is a folder"},
      {"import_output_under_a_file", {"import", "{rosmap}", "-o", "{out}/existing_file/map.agm"}, 1,
       "existing_file' is a file, expected a folder"},
      {"import_world_as_rosmap", {"import", "{world}", "-o", "{out}/map.agm"}, 1, "resolution"},
      {"import_pgm_as_yaml", {"import", "{pgm}", "-o", "{out}/map.agm"}, 1, "map.pgm"},
      {"import_unknown_flag", {"import", "{rosmap}", "-o", "{out}/map.agm", "--bogus"}, 2, "--bogus"},
      // No command at all, or an unknown one.
      {"command_missing", {}, 2, "subcommand"},
      {"command_unknown", {"draw", "{in}/good.agm"}, 2, "unknown command 'draw'"},
  };
}

std::string substitute(std::string arg, const Scratch& scratch) {
  const std::vector<std::pair<std::string, std::string>> names = {
      {"{in}", scratch.in().string()}, {"{out}", scratch.out().string()}, {"{world}", kSmallRoom},
      {"{pgm}", kTurtlebotPgm},        {"{rosmap}", kTurtlebotMap},       {"{log}", kIntelLog}};
  for (const auto& [name, value] : names) {
    for (std::size_t at = arg.find(name); at != std::string::npos; at = arg.find(name)) {
      arg.replace(at, name.size(), value);
    }
  }
  return arg;
}

// The inputs the cases name, and an output folder holding a file and a folder of the user's.
void makeBadInputs(const Scratch& scratch) {
  GridConfig config;
  config.size = {8.0, 6.0};
  config.resolution = 0.05;
  AdaptiveGrid<9> grid(config);  // The library's, so these cases need no other command to work.
  for (std::int32_t x = 0; x < 160; ++x) grid.set(CellKey{x, 3}, grid.rules().clampMax());
  for (std::int32_t x = 0; x < 160; ++x) grid.set(CellKey{x, 2}, grid.rules().clampMin());
  io::saveMap(grid, (scratch.in() / "good.agm").string());
  const std::string good = readText(scratch.in() / "good.agm");
  writeText(scratch.in() / "garbage.agm", "this is not a map\n\x01\x02\xff");
  writeText(scratch.in() / "truncated.agm", good.substr(0, good.size() / 2));
  fs::create_directories(scratch.in() / "folder");
  // Issue 14, item 2: 146-byte trees of one free leaf that stand for huge pictures: 1 m at
  // depth 18 (3^18 cells a side), 1,500 m and 300 m at 5 cm.
  const auto oneLeaf = [&](const char* name, double size, double resolution) {
    GridConfig c;
    c.size = {size, size};
    c.resolution = resolution;
    const AdaptiveGrid<9> probe(c);
    const AdaptiveGrid<9> tree = AdaptiveGrid<9>::fromPreorder(c, probe.depth(), probe.rootMinKey(), [&] {
      return std::make_pair(false, probe.rules().clampMin());
    });
    io::saveMap(tree, (scratch.in() / name).string());
  };
  oneLeaf("deep.agm", 1.0, 1.0 / 387420489.0);
  oneLeaf("wide1500.agm", 1500.0, 0.05);
  oneLeaf("wide300.agm", 300.0, 0.05);
  // A ROS map of our own, so that a case that wrongly overwrote it would not touch the dataset.
  // Logs of identical readings: at a SICK no-echo value (all no-returns), and at 5 m.
  for (const auto& [name, value] : {std::pair<const char*, const char*>{"sick.log", "81.83"}, {"same.log", "5"}}) {
    std::string log;
    for (int k = 0; k < 20; ++k) {
      log += "FLASER 180";
      for (int i = 0; i < 180; ++i) log += std::string(" ") + value;
      log += " " + std::to_string(0.1 * k) + " 2 0.5 " + std::to_string(0.1 * k) + " 2 0.5 " +
             std::to_string(100 + k) + " host " + std::to_string(k) + "\n";
    }
    writeText(scratch.in() / name, log);
  }
  fs::create_directories(scratch.in() / "ros");
  fs::copy_file(kTurtlebotMap, scratch.in() / "ros/map.yaml");
  fs::copy_file(kTurtlebotPgm, scratch.in() / "ros/map.pgm");
}

void resetBadOutputs(const Scratch& scratch) {
  fs::remove_all(scratch.out());
  fs::create_directories(scratch.out() / "existing_folder");
  writeText(scratch.out() / "existing_file", "precious");
  // Links planted where an output goes: agm must not write through them to existing_file.
  fs::create_symlink("existing_file", scratch.out() / "link");
  fs::create_symlink("existing_file", scratch.out() / "link_base.yaml");
  fs::create_directories(scratch.out() / "linked_run");
  fs::create_symlink("../existing_file", scratch.out() / "linked_run/map.agm");
}

// Runs every case whose name starts with 'command' + "_", each against a fresh output folder.
// One test per command rather than per case: each case costs a process start of agm (OpenCV
// brings ~140 shared libraries), and one of the test binary on top would double it.
void checkBadCases(const std::string& command) {
  const Scratch scratch;
  makeBadInputs(scratch);
  const std::string good = readText(scratch.in() / "good.agm");
  const std::set<std::string> inputs = filesUnder(scratch.in());
  std::size_t cases = 0;
  for (const BadCase& c : badCases()) {
    if (c.name.rfind(command + "_", 0) != 0) continue;
    ++cases;
    SCOPED_TRACE(c.name);
    resetBadOutputs(scratch);
    const std::set<std::string> outputs = filesUnder(scratch.out());
    std::vector<std::string> args;
    for (const std::string& arg : c.args) args.push_back(substitute(arg, scratch));
    const CliRun run = runAgm(scratch, args);
    EXPECT_EQ(run.exit_code, c.exit_code) << describe(run);
    // Exactly one line, "agm: error: " and what went wrong, with no control bytes in it.
    EXPECT_EQ(run.err.rfind("agm: error: ", 0), 0u) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_TRUE(!run.err.empty() && run.err.back() == '\n') << run.err;
    EXPECT_NE(run.err.find(substitute(c.message, scratch)), std::string::npos) << run.err;
    EXPECT_TRUE(std::all_of(run.err.begin(), run.err.end(), [](char ch) {
      return ch == '\n' || (static_cast<unsigned char>(ch) >= 0x20 && ch != 0x7F);
    })) << "a control byte: " << run.err;
    EXPECT_EQ(run.out, "");
    // Nothing written, nothing half written, nothing changed.
    EXPECT_EQ(filesUnder(scratch.out()), outputs);
    EXPECT_EQ(readText(scratch.out() / "existing_file"), "precious");
    EXPECT_EQ(filesUnder(scratch.in()), inputs);
    EXPECT_EQ(readText(scratch.in() / "good.agm"), good);
    EXPECT_EQ(readText(scratch.in() / "ros/map.yaml"), readText(kTurtlebotMap));
    EXPECT_EQ(readText(scratch.in() / "ros/map.pgm"), readText(kTurtlebotPgm));
    EXPECT_TRUE(fs::is_symlink(scratch.out() / "link"));
    EXPECT_EQ(temporariesUnder(scratch.root()), std::vector<std::string>{});
  }
  EXPECT_GE(cases, 2u) << "no bad-input cases for '" << command << "'";
  EXPECT_EQ(temporariesUnder(fs::path(kSharedDir) / "datasets" / "turtlebot3_world"), std::vector<std::string>{});
  EXPECT_EQ(temporariesUnder(fs::path(kSourceDir) / "worlds"), std::vector<std::string>{});
}

// ---- What a user sees: version, folders, units, counts, log warnings ----------------------

// The version in CMakeLists.txt's project(agm VERSION x.y.z ...), read here, not from the build.
std::string projectVersion() {
  const std::string cmake = readText(fs::path(kSourceDir) / "CMakeLists.txt");
  std::smatch match;
  if (!std::regex_search(cmake, match, std::regex(R"(project\(agm VERSION ([0-9]+\.[0-9]+\.[0-9]+))"))) return "";
  return match[1].str();
}

TEST(CliVersion, PrintsTheProjectVersion) {
  const Scratch scratch;
  const std::string version = projectVersion();
  ASSERT_FALSE(version.empty());
  const CliRun run = runAgmBinary(scratch, {"--version"});
  EXPECT_EQ(run.exit_code, 0) << describe(run);
  EXPECT_EQ(run.out, "agm " + version + "\n");
  EXPECT_EQ(run.err, "");
}

// The binary itself, as a user starts it: its exit codes and streams are the function's. The
// other tests call agm::cli::run in this process; these few check that main() is that function.
TEST(CliBinary, ExitCodesAndStreamsAreTheInProcessRunsOnes) {
  const Scratch scratch;
  const fs::path dir = scratch.out() / "room";
  const std::vector<std::string> map = {"map", "worlds/small_room.yaml", "-o", dir.string(), "--resolution", "0.1"};
  const CliRun binary_map = runAgmBinary(scratch, map);
  ASSERT_EQ(binary_map.exit_code, 0) << describe(binary_map);
  EXPECT_EQ(binary_map.err, "");
  EXPECT_NE(binary_map.out.find("wrote " + (dir / "map.agm").string()), std::string::npos) << binary_map.out;
  const std::vector<std::string> info = {"info", (dir / "map.agm").string()};
  const CliRun binary_info = runAgmBinary(scratch, info), library_info = runAgm(scratch, info);
  EXPECT_EQ(binary_info.exit_code, 0) << describe(binary_info);
  EXPECT_EQ(binary_info.out, library_info.out);
  EXPECT_EQ(binary_info.err, library_info.err);
  for (const std::vector<std::string>& bad : {std::vector<std::string>{"info", "no_such_map.agm"},
                                              std::vector<std::string>{"mapp", "worlds/small_room.yaml"},
                                              std::vector<std::string>{"info", "worlds/small_room.yaml"}}) {
    const CliRun from_binary = runAgmBinary(scratch, bad), in_process = runAgm(scratch, bad);
    EXPECT_NE(from_binary.exit_code, 0) << describe(from_binary);
    EXPECT_EQ(from_binary.exit_code, in_process.exit_code) << bad[0] << " " << bad[1];
    EXPECT_EQ(from_binary.out, in_process.out);
    EXPECT_EQ(from_binary.err, in_process.err);
  }
}

TEST(CliOutputs, EveryCommandMakesTheFolderOfItsFile) {
  const Scratch scratch;
  GridConfig config;
  config.size = {4.0, 3.0};
  config.resolution = 0.05;
  AdaptiveGrid<9> grid(config);
  for (std::int32_t x = 0; x < 80; ++x) grid.set(CellKey{x, 30}, grid.rules().clampMax());
  const std::string map = (scratch.in() / "map.agm").string();
  io::saveMap(grid, map);
  const fs::path out = scratch.out();
  const std::vector<std::vector<std::string>> commands = {
      {"export", map, "--ros", (out / "ros" / "deeper" / "x").string()},
      {"export", map, "--octomap", (out / "bt" / "x.bt").string()},
      {"render", map, "-o", (out / "png" / "x.png").string()},
      {"import", kTurtlebotMap, "-o", (out / "agm" / "x.agm").string()},
  };
  for (const auto& args : commands) {
    const CliRun run = runAgm(scratch, args);
    EXPECT_EQ(run.exit_code, 0) << args[0] << " " << args[2] << "\n" << describe(run);
  }
  EXPECT_EQ(filesUnder(out), (std::set<std::string>{"ros", "ros/deeper", "ros/deeper/x.pgm", "ros/deeper/x.yaml",
                                                    "bt", "bt/x.bt", "png", "png/x.png", "agm", "agm/x.agm"}));
  // A run that fails before writing makes no folder.
  writeText(scratch.in() / "garbage.agm", "not a map");
  const CliRun bad = runAgm(scratch, {"render", (scratch.in() / "garbage.agm").string(), "-o",
                                      (out / "never" / "x.png").string()});
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_FALSE(fs::exists(out / "never"));
}

// A map of 50 m x 50 m at 0.05 m: the 9-ary root is 3^7 x 0.05 = 109.35 m wide, but info counts
// only the 2,500 m^2 of the map.
TEST(CliInfo, AreasAndCountsAreWithinTheMapsExtent) {
  const Scratch scratch;
  GridConfig config;
  config.size = {50.0, 50.0};
  config.resolution = 0.05;
  const AdaptiveGrid<9> empty(config);
  io::saveMap(empty, (scratch.in() / "empty.agm").string());
  const CliRun run = runAgm(scratch, {"info", (scratch.in() / "empty.agm").string()});
  ASSERT_EQ(run.exit_code, 0) << describe(run);
  EXPECT_NE(run.out.find("root 109.350 m square"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("unknown  leaves 1, 2500.0000 m^2\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("free     leaves 0, 0.0000 m^2\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("occupied leaves 0, 0.0000 m^2\n"), std::string::npos) << run.out;

  // One occupied finest cell of 0.05 x 0.05 = 0.0025 m^2; the rest of the 2,500 m^2 unknown.
  AdaptiveGrid<9> one(config);
  one.set(CellKey{0, 0}, one.rules().clampMax());
  io::saveMap(one, (scratch.in() / "one.agm").string());
  const CliRun info = runAgm(scratch, {"info", (scratch.in() / "one.agm").string()});
  ASSERT_EQ(info.exit_code, 0) << describe(info);
  EXPECT_NE(info.out.find("occupied leaves 1, 0.0025 m^2\n"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find(", 2499.9975 m^2\n"), std::string::npos) << info.out;
}

// The ROS map 'pixels' (rows top to bottom) at 0.05 m, written as 'name'.yaml under 'dir'.
std::string writeRosMapFile(const fs::path& dir, const std::string& name, const cv::Mat& pixels) {
  io::RosMap ros;
  ros.image = pixels;
  io::writeRosMap(ros, (dir / name).string());
  return (dir / (name + ".yaml")).string();
}

// The uniform grid of a 16 x 12 pixel map is 16 x 12 x 4 = 768 B (the issue's example). A
// checkerboard cannot merge, so its tree is larger; an all-free map is one leaf, smaller.
TEST(CliImport, SaysLargerWhenTheTreeIsLarger) {
  const Scratch scratch;
  cv::Mat board(12, 16, CV_8UC1);
  for (int r = 0; r < 12; ++r) {
    for (int c = 0; c < 16; ++c) board.at<std::uint8_t>(r, c) = (r + c) % 2 == 0 ? 0 : 254;
  }
  const std::string yaml = writeRosMapFile(scratch.in(), "board", board);
  const CliRun run = runAgm(scratch, {"import", yaml, "-o", (scratch.out() / "board.agm").string()});
  ASSERT_EQ(run.exit_code, 0) << describe(run);
  EXPECT_NE(run.out.find("16 x 12 pixels"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("uniform float grid 768 B"), std::string::npos) << run.out;
  // The library's tree of the same map, and the ratio to the 768 B worked out here.
  auto treeBytes = [](const std::string& path) {
    AdaptiveGrid<9> tree = io::fromRosMap<9>(io::readRosMap(path));
    tree.compact();
    return static_cast<double>(tree.memoryBytes());
  };
  const double tree = treeBytes(yaml);
  ASSERT_GT(tree, 768.0);
  char expected[64];
  std::snprintf(expected, sizeof expected, " in memory (%.1fx larger)", tree / 768.0);
  EXPECT_NE(run.out.find(expected), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("smaller"), std::string::npos) << run.out;

  const std::string free_yaml = writeRosMapFile(scratch.in(), "free", cv::Mat(12, 16, CV_8UC1, cv::Scalar(254)));
  const CliRun small = runAgm(scratch, {"import", free_yaml, "-o", (scratch.out() / "free.agm").string()});
  ASSERT_EQ(small.exit_code, 0) << describe(small);
  const double one_leaf = treeBytes(free_yaml);
  ASSERT_LT(one_leaf, 768.0);
  std::snprintf(expected, sizeof expected, " in memory (%.1fx smaller)", 768.0 / one_leaf);
  EXPECT_NE(small.out.find(expected), std::string::npos) << small.out;
  EXPECT_EQ(small.out.find("larger"), std::string::npos) << small.out;
}

// Units: every byte figure the commands print is SI (kB = 1000 B), as in the README.
TEST(CliUnits, BytesAreSiEverywhere) {
  const Scratch scratch;
  const CliRun run = runAgm(scratch, {"import", kTurtlebotMap, "-o", (scratch.out() / "t.agm").string()});
  ASSERT_EQ(run.exit_code, 0) << describe(run);
  const CliRun info = runAgm(scratch, {"info", (scratch.out() / "t.agm").string()});
  ASSERT_EQ(info.exit_code, 0) << describe(info);
  for (const std::string& text : {run.out, info.out}) {
    EXPECT_EQ(text.find("KB"), std::string::npos) << text;
    EXPECT_EQ(text.find("KiB"), std::string::npos) << text;
  }
  // The file's size, worked out here from its length: under 10^6 B it is "X.X kB" or "N B".
  const auto bytes = static_cast<double>(fs::file_size(scratch.out() / "t.agm"));
  char expected[64];
  if (bytes >= 1000.0) {
    std::snprintf(expected, sizeof expected, "file %.1f kB", bytes / 1000.0);
  } else {
    std::snprintf(expected, sizeof expected, "file %.0f B", bytes);
  }
  EXPECT_NE(info.out.find(expected), std::string::npos) << info.out;
}

// Small logs: timestamps 3000, 3010, then 10 (a step back of 3000 s, which printed
// "-2990.0 s of data"); a jump of two hours; all zero; a .clf without ODOM lines.
std::string flaserAt(double x, double time) {
  std::ostringstream line;
  line << "FLASER 4 1.0 1.5 2.0 2.5 " << x << " 0.5 0.1 " << x << " 0.5 0.1 " << time << " host " << time << "\n";
  return line.str();
}

TEST(CliLog, WarnsAboutTimestampsAndRawOdometryOnStderr) {
  const Scratch scratch;
  const fs::path in = scratch.in();
  writeText(in / "back.log", flaserAt(0.5, 3000) + flaserAt(0.6, 3010) + flaserAt(0.7, 10));
  writeText(in / "jump.log", flaserAt(0.5, 0) + flaserAt(0.6, 5) + flaserAt(0.7, 7205) + flaserAt(0.8, 7215));
  writeText(in / "zero.log", flaserAt(0.5, 0) + flaserAt(0.6, 0) + flaserAt(0.7, 0));
  writeText(in / "raw.clf", flaserAt(0.5, 1) + flaserAt(0.6, 2) + flaserAt(0.7, 3));
  writeText(in / "sane.log", flaserAt(0.5, 1) + flaserAt(0.6, 2) + flaserAt(0.7, 3));
  auto run = [&](const std::string& name) {
    return runAgm(scratch, {"log", (in / name).string(), "-o", (scratch.out() / name).string()});
  };
  const CliRun back = run("back.log");
  ASSERT_EQ(back.exit_code, 0) << describe(back);
  EXPECT_EQ(back.err, "agm: warning: " + (in / "back.log").string() +
                          ": timestamps step back by more than 1 s 1 time (first at line 3: 3010 s -> 10 s); "
                          "the duration leaves these steps out\n");
  EXPECT_NE(back.out.find("10.0 s of data"), std::string::npos) << back.out;  // 3010 - 3000.

  const CliRun jump = run("jump.log");
  ASSERT_EQ(jump.exit_code, 0) << describe(jump);
  EXPECT_EQ(std::count(jump.err.begin(), jump.err.end(), '\n'), 1) << jump.err;
  EXPECT_NE(jump.err.find("jump forward by more than an hour 1 time (first at line 3: 5 s -> 7205 s)"),
            std::string::npos) << jump.err;
  EXPECT_NE(jump.out.find("15.0 s of data"), std::string::npos) << jump.out;  // 5 + 10.

  const CliRun zero = run("zero.log");
  ASSERT_EQ(zero.exit_code, 0) << describe(zero);
  EXPECT_EQ(zero.err, "agm: warning: " + (in / "zero.log").string() +
                          ": timestamps stand still: all 3 scans have the timestamp 0 s; the log gives no duration\n");
  EXPECT_NE(zero.out.find("duration unknown"), std::string::npos) << zero.out;
  EXPECT_EQ(readSummary(scratch.out() / "zero.log" / "summary.json")["seconds"].kind, Json::Kind::Null);

  const CliRun raw = run("raw.clf");
  ASSERT_EQ(raw.exit_code, 0) << describe(raw);
  EXPECT_EQ(std::count(raw.err.begin(), raw.err.end(), '\n'), 1) << raw.err;
  EXPECT_NE(raw.err.find("agm: warning: " + (in / "raw.clf").string() +
                         ": the poses look like raw odometry, not corrected poses (a .clf log with no ODOM line)"),
            std::string::npos) << raw.err;
  EXPECT_NE(raw.out.find("2.0 s of data"), std::string::npos) << raw.out;

  const CliRun sane = run("sane.log");
  ASSERT_EQ(sane.exit_code, 0) << describe(sane);
  EXPECT_EQ(sane.err, "");
  EXPECT_NE(sane.out.find("2.0 s of data"), std::string::npos) << sane.out;
}

TEST(CliBadInput, Map) { checkBadCases("map"); }
TEST(CliBadInput, Log) { checkBadCases("log"); }
TEST(CliBadInput, Info) { checkBadCases("info"); }
TEST(CliBadInput, Render) { checkBadCases("render"); }
TEST(CliBadInput, Export) { checkBadCases("export"); }
TEST(CliBadInput, Import) { checkBadCases("import"); }
TEST(CliBadInput, Command) { checkBadCases("command"); }

}  // namespace
}  // namespace agm
