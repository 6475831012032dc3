// `agm map` and `agm log` as a user runs them, on small_room.yaml and the Intel Research Lab
// log: every figure printed or written is the library's, fed the same input, or worked out by hand.
#include "cli_test_support.hpp"
#include "mapping_session.hpp"

namespace agm {
namespace {

// ---- agm map ------------------------------------------------------------------------------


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
  EXPECT_EQ(line,
            "index,time,x,y,theta,true_x,true_y,true_theta,match_found,match_score,match_information,"
            "match_kept_directions");
  std::size_t rows = 0, found = 0;
  double sum_sq = 0.0;
  const double min_information = MatchOptions().min_information;
  while (std::getline(csv, line)) {
    std::vector<double> v;
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) v.push_back(std::stod(field));
    ASSERT_EQ(v.size(), 12u) << line;
    EXPECT_EQ(v[0], static_cast<double>(rows));
    sum_sq += (v[2] - v[5]) * (v[2] - v[5]) + (v[3] - v[6]) * (v[3] - v[6]);
    // The match columns: a match found keeps the prediction in exactly the directions whose
    // information is below MatchOptions::min_information, so some are kept iff the least is;
    // one not found (the first scan: an empty map) keeps all three.
    EXPECT_TRUE(v[8] == 0.0 || v[8] == 1.0) << line;
    EXPECT_GE(v[9], 0.0) << line;
    EXPECT_LE(v[9], 1.0) << line;
    if (v[8] == 1.0) {
      ++found;
      EXPECT_EQ(v[11] > 0.0, v[10] < min_information) << line;
    } else {
      EXPECT_EQ(v[11], 3.0) << line;
    }
    ++rows;
  }
  EXPECT_EQ(found + 1, rows) << "every scan but the first matched";
  const Json summary = readSummary(dir / "summary.json");
  EXPECT_EQ(rows, summary["scans"].count());
  const double rms = summary["pose_error"]["rms_position_m"].number;
  EXPECT_NEAR(rms, std::sqrt(sum_sq / static_cast<double>(rows)), 1e-9);
  EXPECT_LT(rms, 0.05);
  // --pose graph: loops closed over keyframes, said in the summary; within issue 12's 0.05 m too.
  const fs::path graph_dir = scratch.out() / "graph";
  const CliRun graph = runAgm(scratch, {"map", "worlds/small_room.yaml", "-o", graph_dir.string(), "--pose", "graph",
                                        "--odometry", "paper"});
  ASSERT_EQ(graph.exit_code, 0) << describe(graph);
  EXPECT_NE(graph.out.find("pose graph: "), std::string::npos) << graph.out;
  const Json graph_summary = readSummary(graph_dir / "summary.json");
  EXPECT_EQ(graph_summary["pose"].text, "graph");
  EXPECT_GT(graph_summary["pose_graph"]["keyframes"].number, 10.0);
  EXPECT_GT(graph_summary["pose_graph"]["loops"].number, 0.0);
  EXPECT_LT(graph_summary["pose_error"]["rms_position_m"].number, 0.05);
  EXPECT_GT(summary["pose_error"]["truth_map_agreement"].number, 0.95);

  const fs::path truth = scratch.out() / "truth";
  const CliRun truth_run = runAgm(scratch, {"map", "worlds/small_room.yaml", "-o", truth.string()});
  ASSERT_EQ(truth_run.exit_code, 0) << describe(truth_run);
  EXPECT_EQ(readSummary(truth / "summary.json")["pose_error"]["rms_position_m"].number, 0.0);
}

// The tracker's options reach it: a voxel cap of 0 is the default's run and one of 30 is not,
// a share of new space changes the run of the same thresholds, and the default map update rule
// is 0.4 m, 15 degrees, 1 %, not every scan (small_room, the paper's Q).
TEST(CliMap, TrackerFlagsReachTheTracker) {
  const Scratch scratch;
  auto rms = [&](const std::string& name, std::vector<std::string> flags) {
    const fs::path dir = scratch.out() / name;
    std::vector<std::string> args = {"map", "worlds/small_room.yaml", "-o", dir.string(), "--pose", "matched",
                                     "--odometry", "paper"};
    args.insert(args.end(), flags.begin(), flags.end());
    const CliRun run = runAgm(scratch, args);
    EXPECT_EQ(run.exit_code, 0) << describe(run);
    return readSummary(dir / "summary.json")["pose_error"]["rms_position_m"].number;
  };
  const double plain = rms("plain", {});
  EXPECT_EQ(rms("cap0", {"--point-voxel-cap", "0"}), plain);
  EXPECT_NE(rms("cap30", {"--point-voxel-cap", "30"}), plain);
  const double share = rms("share", {"--map-update", "0.4,15,0.01"});
  EXPECT_NE(share, rms("thresholds", {"--map-update", "0.4,15"}));
  EXPECT_EQ(share, plain);
  EXPECT_NE(rms("every", {"--map-update", "0,0"}), plain);
}

// The tracker's flags land in the request the pipeline gets; absent, the library's defaults.
TEST(CliMap, TrackerFlagsFillTheRequest) {
  cli::MappingOptions options;
  mapping::MapRequest request = options.request();
  EXPECT_EQ(request.tracking_match.kept_window_growth, MatchOptions().kept_window_growth);
  EXPECT_EQ(request.tracking_match.kept_window_growth, 0.3);
  EXPECT_EQ(request.tracking_map_update.new_space, kDefaultMapUpdate.new_space);
  options.window_growth = "0";
  options.point_voxel_cap = "30";
  options.map_update = "0,0";
  request = options.request();
  EXPECT_EQ(request.tracking_match.kept_window_growth, 0.0);
  EXPECT_EQ(request.tracking_match.points.max_voxel_points, 30u);
  EXPECT_TRUE(request.tracking_map_update.everyScan());
  options.window_growth = "1.5";
  EXPECT_EQ(options.request().tracking_match.kept_window_growth, 1.5);
  options.window_growth = "-1";
  EXPECT_THROW((void)options.request(), Error);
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
  // At 0.1 m: at 0.05 m the paper's model (its equations 2-15 for every cell a beam's cone
  // covers) mapped this room in over ten times the beam model's time (8 s against 0.6 s under
  // the sanitizers), and what is checked does not depend on the cell size.
  const fs::path dir = mapSmallRoom(scratch, {"--model", "paper", "--resolution", "0.1"});
  const AdaptiveGrid<9> cli = io::loadMapAs<9>((dir / "map.agm").string());
  const SimulatedRun& sim = smallRoom();
  AdaptiveGrid<9> paper(worldConfig(sim.world, 0.1)), beam(worldConfig(sim.world, 0.1));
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

// --seed draws the simulator's noise as a world file's own seed would: the same poses and map as
// a copy of the world that says that seed, and other ones than the world's seed 42.
TEST(CliMap, SeedGivesTheRunOfAWorldFileWithThatSeed) {
  const Scratch scratch;
  const SeedRuns runs = runSmallRoomWithSeed7(scratch, "map", {"--odometry", "paper", "--pose", "odometry"});
  EXPECT_EQ(readText(runs.flag / "poses.csv"), readText(runs.copy / "poses.csv"));
  EXPECT_EQ(readText(runs.flag / "map.agm"), readText(runs.copy / "map.agm"));
  EXPECT_NE(readText(runs.flag / "poses.csv"), readText(runs.own / "poses.csv"));
}

// --odometry on a corrected log: its poses become the truth, the odometry the library's
// simulated drift along them (seeded), and the pose error is reported: 0 when mapping with the
// truth's own poses as odometry (--odometry none --pose odometry), more with the paper's Q.
TEST(CliLog, SimulatedOdometryOnACorrectedLogIsScoredAgainstItsPoses) {
  const Scratch scratch;
  const fs::path exact_dir = scratch.out() / "exact", noisy_dir = scratch.out() / "noisy";
  const CliRun exact = runAgm(scratch, {"log", kIntelLog, "-o", exact_dir.string(), "--resolution", "0.2",
                                        "--odometry", "none", "--pose", "odometry"});
  ASSERT_EQ(exact.exit_code, 0) << describe(exact);
  EXPECT_NEAR(readSummary(exact_dir / "summary.json")["pose_error"]["rms_position_m"].number, 0.0, 1e-6);
  const CliRun noisy = runAgm(scratch, {"log", kIntelLog, "-o", noisy_dir.string(), "--resolution", "0.2",
                                        "--odometry", "paper", "--odometry-seed", "3", "--pose", "odometry"});
  ASSERT_EQ(noisy.exit_code, 0) << describe(noisy);
  EXPECT_NE(noisy.out.find("pose error (RMS against the truth)"), std::string::npos) << noisy.out;
  const double rms = readSummary(noisy_dir / "summary.json")["pose_error"]["rms_position_m"].number;
  EXPECT_GT(rms, 0.3);
  // The library's run, the same seed: the same odometry poses, so the same error.
  const mapping::MappingRun run = mapping::withSimulatedOdometry(
      mapping::logRun(io::readCarmenLog(kIntelLog), kIntelLog, mapping::BoxOf::Poses, 10.0),
      sim::OdometryNoise::paper(), sim::RobotConfig().wheel_base, 3);
  double sum_sq = 0.0;
  for (const ScanRecord& record : run.records) {
    sum_sq += (record.odometry_pose.position() - record.true_pose.position()).squaredNorm();
  }
  EXPECT_NEAR(rms, std::sqrt(sum_sq / static_cast<double>(run.records.size())), 1e-9);
}

}  // namespace
}  // namespace agm
