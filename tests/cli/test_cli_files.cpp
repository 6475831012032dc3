// `agm info`, `render`, `export` and `import`, and what a user sees of every command (version,
// folders, units, counts, log warnings), checked against the library or by hand.
#include "cli_test_support.hpp"

#include "agm/io/map_image.hpp"
#include "agm/planning/plan_path.hpp"

#include <opencv2/videoio.hpp>

#include <sstream>

namespace agm {
namespace {

// ---- agm explore --------------------------------------------------------------------------

TEST(CliExplore, WritesTheMapItsPicturesTheFiguresAndAVideoOfAFrameASample) {
  const Scratch scratch;
  const fs::path dir = scratch.out() / "explore";
  const CliRun run = runAgm(scratch, {"explore", "worlds/small_room.yaml", "-o", dir.string(), "--max-time", "600"});
  ASSERT_EQ(run.exit_code, 0) << describe(run);
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"explore.avi", "explore.json", "map.agm", "map.png", "map_cells.png"}));
  const test::Json figures = readSummary(dir / "explore.json");
  EXPECT_TRUE(figures["finished"].boolean);
  EXPECT_EQ(figures["collisions"].number, 0.0);
  EXPECT_GE(figures["searches"].number, figures["goals"].number) << "a search at least for each goal";
  EXPECT_GT(figures["expanded"].number, figures["searches"].number);
  EXPECT_EQ(figures["searches_ruled_out"].number, 0.0) << "every goal of the room is reachable";
  EXPECT_EQ(figures["bare_radius_goals"].number, 0.0);
  // A frame at every coverage sample: the samples but the last, then the finished map.
  const std::size_t samples = figures["coverage_over_time"].items.size();
  ASSERT_GE(samples, 2u);
  cv::VideoCapture video((dir / "explore.avi").string(), cv::CAP_OPENCV_MJPEG);
  ASSERT_TRUE(video.isOpened());
  EXPECT_EQ(video.get(cv::CAP_PROP_FRAME_COUNT), static_cast<double>(samples));
  cv::Mat frame;
  ASSERT_TRUE(video.read(frame));
  const cv::Mat map = readImage(dir / "map.png");
  EXPECT_EQ(frame.size(), map.size()) << "a pixel a cell, as map.png";
  // "explored in 59.9 s simulated (0.3 s wall)": tenths, not every digit of a double.
  EXPECT_TRUE(std::regex_search(run.out, std::regex(R"(explored in [0-9]+(\.[0-9])? s simulated \([0-9]+(\.[0-9])? s wall\))")))
      << run.out;
}

// --seed on explore: the run of a copy of the world that says that seed, not the world's own.
TEST(CliExplore, SeedGivesTheRunOfAWorldFileWithThatSeed) {
  const Scratch scratch;
  const SeedRuns runs = runSmallRoomWithSeed7(scratch, "explore", {"--max-time", "600"});
  EXPECT_EQ(readText(runs.flag / "map.agm"), readText(runs.copy / "map.agm"));
  EXPECT_NE(readText(runs.flag / "map.agm"), readText(runs.own / "map.agm"));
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

// A file may hold a tree far deeper than its extent needs: here one free leaf at depth 18
// (3^18 cells a side) over a 0.8 x 0.6 m extent. --side-by-side draws the flat grid of the
// extent (16 x 12 cells), filled from the leaf's cells clipped to it; filled cell by cell over
// the whole leaf it took 1.5e17 steps (a hang, found by a probe of hostile files).
TEST(CliRender, SideBySideOfADeepLeafDrawsOnlyTheExtentsCells) {
  const Scratch scratch;
  GridConfig config;
  config.size = {0.8, 0.6};
  config.resolution = 0.05;
  const AdaptiveGrid<9> probe(config);
  const AdaptiveGrid<9> tree = AdaptiveGrid<9>::fromPreorder(config, 18, probe.rootMinKey(), [&] {
    return std::make_pair(false, probe.rules().clampMin());
  });
  ASSERT_EQ(tree.depth(), 18);
  const fs::path map = scratch.out() / "deep.agm";
  io::saveMap(tree, map.string());
  const fs::path picture = scratch.out() / "both.png";
  const CliRun run = runAgm(scratch, {"render", map.string(), "--side-by-side", "-o", picture.string()});
  ASSERT_EQ(run.exit_code, 0) << describe(run);
  const cv::Mat both = readImage(picture);
  ASSERT_FALSE(both.empty());
  ASSERT_GE(both.cols, 10 + 16);
  ASSERT_GE(both.rows, 10 + 12);
  // The flat grid's picture (16 x 12 pixels, 10 from the top left corner): its cells free (the
  // leaf's), none left unknown.
  int unknown = 0;
  for (int row = 10; row < 10 + 12; ++row) {
    for (int col = 10; col < 10 + 16; ++col) unknown += both.at<cv::Vec3b>(row, col) == cv::Vec3b(io::kUnknownGrey, io::kUnknownGrey, io::kUnknownGrey);
  }
  EXPECT_EQ(unknown, 0);
}

// ---- agm plan -----------------------------------------------------------------------------

// The path is the library's planPath on the map file, printed and written as CSV (x,y, every
// waypoint's shortest digits, so it reads back exactly).
TEST(CliPlan, PathIsTheLibrarysAndItsCsvHoldsItsWaypoints) {
  const Scratch scratch;
  const fs::path map = mapSmallRoom(scratch) / "map.agm";
  const fs::path csv = scratch.out() / "path.csv";
  const CliRun run = runAgm(scratch, {"plan", map.string(), "--from", "1,1", "--to", "7,5", "--radius", "0.21", "-o", csv.string()});
  ASSERT_EQ(run.exit_code, 0) << describe(run);
  EXPECT_EQ(run.err, "");
  planning::PlanOptions options;
  options.radius = 0.21;
  const planning::PlanResult plan = planning::planPath(io::loadMapAs<9>(map.string()), {1.0, 1.0}, {7.0, 5.0}, options);
  ASSERT_TRUE(plan.ok()) << plan.message;
  EXPECT_EQ(run.out.rfind("a path of " + io::formatFixed(plan.length, 3) + " m through " + std::to_string(plan.waypoints.size()) +
                              " waypoints (" + std::to_string(plan.expanded) + " nodes expanded):\n", 0), 0u) << run.out;
  EXPECT_NE(run.out.find("wrote " + csv.string() + "\n"), std::string::npos) << run.out;
  std::istringstream lines(readText(csv));
  std::string line;
  ASSERT_TRUE(std::getline(lines, line));
  EXPECT_EQ(line, "x,y");
  std::size_t rows = 0;
  for (; std::getline(lines, line); ++rows) {
    ASSERT_LT(rows, plan.waypoints.size());
    const std::size_t comma = line.find(',');
    ASSERT_NE(comma, std::string::npos) << line;
    EXPECT_EQ(std::stod(line.substr(0, comma)), plan.waypoints[rows].x()) << line;
    EXPECT_EQ(std::stod(line.substr(comma + 1)), plan.waypoints[rows].y()) << line;
  }
  EXPECT_EQ(rows, plan.waypoints.size());
  EXPECT_EQ(plan.waypoints.front(), Eigen::Vector2d(1.0, 1.0));
  EXPECT_EQ(plan.waypoints.back(), Eigen::Vector2d(7.0, 5.0));
  // Into the wall the room's tour maps at x = 8 m: the goal is blocked, said in one line, no CSV.
  fs::remove(csv);
  const CliRun blocked = runAgm(scratch, {"plan", map.string(), "--from", "1,1", "--to", "7.99,3", "-o", csv.string()});
  EXPECT_EQ(blocked.exit_code, 1) << describe(blocked);
  EXPECT_NE(blocked.err.find("no path from (1, 1) to (7.99, 3) (goal blocked)"), std::string::npos) << blocked.err;
  EXPECT_FALSE(fs::exists(csv));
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


}  // namespace
}  // namespace agm
