#pragma once
// What the CLI tests share: the scratch folders, running `agm` in this process or as the
// binary, reading what it wrote, and the library fed the same input to compare with.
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

using test::Scratch;

using test::CliRun;

// Runs `agm args...` in this process from the source folder (so "worlds/small_room.yaml"
// works as in the README). 'scratch' is where the test's outputs go.
inline CliRun runAgm(const Scratch& /*scratch*/, const std::vector<std::string>& args) {
  return test::runAgmInProcess(kSourceDir, args);
}

// The same, as the binary this build made: for the smoke tests of the process itself.
inline CliRun runAgmBinary(const Scratch& scratch, const std::vector<std::string>& args) {
  return test::runAgmBinary(AGM_CLI_PATH, kSourceDir, args, scratch.capture());
}

inline std::string describe(const CliRun& run) {
  return "exit " + std::to_string(run.exit_code) + "\n--- stdout\n" + run.out + "--- stderr\n" + run.err;
}

// Every file and folder under 'dir', relative, sorted.
inline std::set<std::string> filesUnder(const fs::path& dir) {
  std::set<std::string> files;
  if (!fs::exists(dir)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    files.insert(fs::relative(entry.path(), dir).string());
  }
  return files;
}

inline std::vector<std::string> temporariesUnder(const fs::path& dir) {
  std::vector<std::string> found;
  for (const std::string& file : filesUnder(dir)) {
    // The old fixed name, and AtomicFile's mkstemp names ("map.agm.Xa3b9Q").
    static const std::regex kTemporary(R"(.*(\.tmp|\.(agm|png|json|pgm|yaml|bt)\.[A-Za-z0-9]{6}))");
    if (std::regex_match(file, kTemporary)) found.push_back(file);
  }
  return found;
}

// The number right after the first 'label' in 'text', e.g. numberAfter("nodes 12, ...", "nodes ").
inline std::optional<double> numberAfter(const std::string& text, const std::string& label) {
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

inline Json readSummary(const fs::path& path) { return JsonParser(readText(path)).parse(); }

// The 8 m x 6 m room at 0.05 m: 160 x 120 finest cells, worked out by hand.
constexpr int kRoomCols = 160;
constexpr int kRoomRows = 120;

// ---- The library, fed the same input -----------------------------------------------------

struct SimulatedRun {
  sim::World world;
  std::vector<ScanRecord> records;
};

// small_room, simulated once for the binary: its cases share it when they run in one process
// (AGM_TEST_EACH_CASE=OFF, as scripts/test.sh runs them).
inline const SimulatedRun& smallRoom() {
  static const SimulatedRun run = [] {
    SimulatedRun made{sim::loadWorld(kSmallRoom), {}};
    made.records = mapping::heldRun(mapping::simulatedRun(made.world, kSmallRoom)).records;
    return made;
  }();
  return run;
}

// small_room.yaml with its `seed:` line changed to 'seed', written to the test's input folder:
// what `--seed` must give without the copy.
inline fs::path smallRoomWithSeed(const Scratch& scratch, const std::string& seed) {
  std::string world = readText(kSmallRoom);
  const std::string line = "\nseed: 42\n";
  const std::size_t at = world.find(line);
  if (at == std::string::npos) throw std::runtime_error(kSmallRoom + ": no 'seed: 42' line");
  world.replace(at, line.size(), "\nseed: " + seed + "\n");
  const fs::path path = scratch.in() / ("small_room_seed_" + seed + ".yaml");
  writeText(path, world);
  return path;
}

// `agm COMMAND WORLD -o DIR EXTRA...` three times on small_room, each expected to succeed: with
// --seed 7 (into 'flag'), on a copy of the world that says seed: 7 ('copy'), and on the world
// as it is, seed 42 ('own').
struct SeedRuns {
  fs::path flag, copy, own;
};
inline SeedRuns runSmallRoomWithSeed7(const Scratch& scratch, const std::string& command,
                                      const std::vector<std::string>& extra) {
  const SeedRuns dirs{scratch.out() / "flag", scratch.out() / "copy", scratch.out() / "own"};
  const auto run = [&](const std::string& world, const fs::path& dir, const std::vector<std::string>& seed) {
    std::vector<std::string> args = {command, world, "-o", dir.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.end(), seed.begin(), seed.end());
    const CliRun result = runAgm(scratch, args);
    EXPECT_EQ(result.exit_code, 0) << describe(result);
  };
  run(kSmallRoom, dirs.flag, {"--seed", "7"});
  run(smallRoomWithSeed(scratch, "7").string(), dirs.copy, {});
  run(kSmallRoom, dirs.own, {});
  return dirs;
}

// Clearing no-returns to 'length' metres, as `agm map` does to the lidar's range_max (a
// negative length skips them, as `agm log` does).
inline InsertOptions noReturnsTo(double length) {
  InsertOptions options;
  options.no_return_free_length = length;
  return options;
}

// The config `agm map` documents: the world's a x b, its robot, the given cell size.
inline GridConfig worldConfig(const sim::World& world, double resolution) {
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
inline std::vector<Leaf> leavesOf(const AdaptiveGrid<N>& grid) {
  std::vector<Leaf> leaves;
  grid.forEachLeaf([&](const LeafInfo<N>& leaf) {
    leaves.push_back({leaf.min_key.x, leaf.min_key.y, leaf.cells, static_cast<int>(leaf.value.steps())});
  });
  return leaves;
}

// The same tree: same root, same node count, the same leaves with the same values.
template <int N>
inline void expectSameTree(const AdaptiveGrid<N>& cli, const AdaptiveGrid<N>& library) {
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
inline double shareWithNeighbour(const std::unordered_set<CellKey, CellKeyHash>& cells) {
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

inline cv::Mat readImage(const fs::path& path) { return cv::imread(path.string(), cv::IMREAD_UNCHANGED); }

// The small room at the default 0.05 m, made by the CLI into scratch.out() / "room".
inline fs::path mapSmallRoom(const Scratch& scratch, std::vector<std::string> extra = {}, const std::string& name = "room") {
  const fs::path dir = scratch.out() / name;
  std::vector<std::string> args = {"map", "worlds/small_room.yaml", "-o", dir.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const CliRun run = runAgm(scratch, args);
  EXPECT_EQ(run.exit_code, 0) << describe(run);
  return dir;
}


}  // namespace
}  // namespace agm
