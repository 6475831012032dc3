#include "agm/sim/world_file.hpp"

#include "agm/core/error.hpp"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace agm::sim {
namespace {

namespace fs = std::filesystem;

// A valid world, one line an entry, that the tests below break one way each.
std::vector<std::string> baseLines() {
  return {
      "name: t",                                              // 1
      "map:",                                                 // 2
      "  size: [10, 10]",                                     // 3
      "obstacles:",                                           // 4
      "  - {type: circle, centre: [5, 5], radius: 1}",        // 5
      "robot:",                                               // 6
      "  start: [2, 2, 0]",                                   // 7
      "trajectory:",                                          // 8
      "  waypoints: [[8, 8]]",                                // 9
  };
}

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

// "t.yaml:L:C" for the first 'token' on line 'line' (1-based) of 'lines': where a reader of the
// file would point.
std::string at(const std::vector<std::string>& lines, int line, const std::string& token) {
  const std::size_t column = lines[static_cast<std::size_t>(line - 1)].find(token);
  EXPECT_NE(column, std::string::npos) << token;
  return "t.yaml:" + std::to_string(line) + ":" + std::to_string(column + 1);
}

// The message parseWorld throws for 'lines', or "" when it does not throw.
std::string errorOf(const std::vector<std::string>& lines, const std::string& base_dir = ".") {
  try {
    (void)parseWorld(join(lines), "t.yaml", base_dir);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> with(std::vector<std::string> lines, int line, const std::string& text) {
  lines[static_cast<std::size_t>(line - 1)] = text;
  return lines;
}

#define EXPECT_STARTS_WITH(text, prefix) EXPECT_EQ((text).substr(0, std::string(prefix).size()), prefix) << (text)
#define EXPECT_CONTAINS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(WorldFile, BaseWorldIsValidAndGetsDefaults) {
  const World world = parseWorld(join(baseLines()), "t.yaml");
  EXPECT_EQ(world.name, "t");
  EXPECT_EQ(world.source, "t.yaml");
  EXPECT_DOUBLE_EQ(world.map.size.x(), 10.0);
  EXPECT_DOUBLE_EQ(world.map.origin.x(), 0.0);
  ASSERT_EQ(world.obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(std::get<Circle>(world.obstacles[0]).radius, 1.0);
  EXPECT_DOUBLE_EQ(world.robot.diameter, 0.42);
  EXPECT_EQ(world.lidar.beams, 400);
  EXPECT_DOUBLE_EQ(world.lidar.range_max, 8.0);
  EXPECT_DOUBLE_EQ(world.odometry.scale, OdometryNoise::kDefaultScale);
  EXPECT_DOUBLE_EQ(world.odometry.sigma_along, 0.1);
  EXPECT_EQ(world.seed, 1u);
  EXPECT_DOUBLE_EQ(world.physics_rate, 100.0);
  EXPECT_EQ(world.trajectory.on_blocked, OnBlocked::Skip);
  EXPECT_FALSE(world.image);
}

TEST(WorldFile, ReadsSmallRoom) {
  const World world = loadWorld(AGM_SOURCE_DIR "/worlds/small_room.yaml");
  EXPECT_EQ(world.name, "small_room");
  EXPECT_DOUBLE_EQ(world.map.size.x(), 8.0);
  EXPECT_DOUBLE_EQ(world.map.size.y(), 6.0);
  ASSERT_EQ(world.obstacles.size(), 4u);
  EXPECT_STREQ(kindName(world.obstacles[0]), "wall");
  EXPECT_EQ(std::get<Wall>(world.obstacles[0]).points.size(), 5u);
  EXPECT_DOUBLE_EQ(std::get<Wall>(world.obstacles[0]).thickness, 0.2);
  EXPECT_DOUBLE_EQ(std::get<Box>(world.obstacles[1]).size.x(), 1.6);
  EXPECT_DOUBLE_EQ(std::get<Circle>(world.obstacles[2]).centre.y(), 4.4);
  EXPECT_EQ(std::get<Polygon>(world.obstacles[3]).points.size(), 6u);
  EXPECT_DOUBLE_EQ(world.robot.start.x, 1.2);
  EXPECT_DOUBLE_EQ(world.lidar.bearing_noise, 0.2 * kPi / 360);
  EXPECT_DOUBLE_EQ(world.odometry.scale, 0.01);
  ASSERT_EQ(world.trajectory.waypoints.size(), 5u);
  EXPECT_DOUBLE_EQ(world.trajectory.waypoints[4].x(), 2.5);
  EXPECT_EQ(world.seed, 42u);
}

TEST(WorldFile, OdometryPresets) {
  std::vector<std::string> lines = baseLines();
  lines.push_back("odometry: paper");
  EXPECT_DOUBLE_EQ(parseWorld(join(lines), "t.yaml").odometry.scale, 1.0);
  lines.back() = "odometry: none";
  EXPECT_DOUBLE_EQ(parseWorld(join(lines), "t.yaml").odometry.scale, 0.0);
  lines.back() = "odometry: {sigma: [0.2, 0.1, 0.03], scale: 0.5}";
  const OdometryNoise noise = parseWorld(join(lines), "t.yaml").odometry;
  EXPECT_DOUBLE_EQ(noise.sigma_along, 0.2);
  EXPECT_DOUBLE_EQ(noise.sigma_theta, 0.03);
  EXPECT_DOUBLE_EQ(noise.scale, 0.5);
  lines.back() = "odometry: perfect";
  EXPECT_EQ(errorOf(lines), at(lines, 10, "perfect") +
                                ": field 'odometry': expected one of paper, default, none, or a "
                                "mapping with sigma and scale, got 'perfect'");
}

TEST(WorldFile, UnknownKeys) {
  std::vector<std::string> lines = baseLines();
  lines.push_back("colour: red");
  EXPECT_EQ(errorOf(lines), "t.yaml:10:1: field 'colour': unknown key, expected one of: name, "
                            "image, image_unknown, map, obstacles, robot, lidar, odometry, trajectory, "
                            "seed, physics_rate");
  lines = baseLines();
  lines.insert(lines.begin() + 7, "  wheels: 2");
  EXPECT_STARTS_WITH(errorOf(lines), "t.yaml:8:3: field 'robot.wheels': unknown key, expected one "
                                     "of: diameter, max_speed,");
  lines = with(baseLines(), 5, "  - {type: circle, centre: [5, 5], radius: 1, height: 2}");
  EXPECT_EQ(errorOf(lines), at(lines, 5, "height") +
                                ": field 'obstacles[0].height': unknown key, expected one of: "
                                "type, centre, radius");
}

TEST(WorldFile, MissingFields) {
  std::vector<std::string> lines = baseLines();
  lines.erase(lines.begin());  // No name.
  EXPECT_EQ(errorOf(lines), "t.yaml:1:1: field 'name': missing, expected a string");
  lines = with(baseLines(), 5, "  - {type: circle, centre: [5, 5]}");
  EXPECT_EQ(errorOf(lines), at(lines, 5, "{") +
                                ": field 'obstacles[0].radius': missing, expected a positive number");
  lines = baseLines();
  lines.erase(lines.begin() + 1, lines.begin() + 3);  // No map and no image.
  EXPECT_EQ(errorOf(lines), "t.yaml:1:1: field 'map': missing, expected a mapping");
}

// A world without a tour is one for the explorer: it reads, with no waypoints.
TEST(WorldFile, TrajectoryIsOptional) {
  std::vector<std::string> lines = baseLines();
  lines.erase(lines.begin() + 7, lines.end());
  const World world = parseWorld(join(lines), "t.yaml");
  EXPECT_TRUE(world.trajectory.waypoints.empty());
  lines.push_back("trajectory:");  // But a trajectory, when there is one, is a mapping...
  EXPECT_EQ(errorOf(lines), "t.yaml:9:1: field 'trajectory': expected a mapping, got nothing");
  lines.push_back("  tolerance: 0.1");  // ... with its waypoints.
  EXPECT_EQ(errorOf(lines), at(lines, 9, "tolerance") + ": field 'trajectory.waypoints': missing, expected a list of at least 1 points [x, y]");
}

TEST(WorldFile, WrongTypes) {
  std::vector<std::string> lines = with(baseLines(), 5, "  - {type: circle, centre: [5, 5], radius: big}");
  EXPECT_EQ(errorOf(lines), at(lines, 5, "big") +
                                ": field 'obstacles[0].radius': expected a positive number, got 'big'");
  lines = with(baseLines(), 9, "  waypoints: 5");
  EXPECT_EQ(errorOf(lines), at(lines, 9, "5") +
                                ": field 'trajectory.waypoints': expected a list of at least 1 "
                                "points [x, y], got '5'");
  lines = with(baseLines(), 7, "  start: [2, 2]");
  EXPECT_EQ(errorOf(lines), at(lines, 7, "[") +
                                ": field 'robot.start': expected a list of 3 numbers, got a list of 2");
  lines = with(baseLines(), 5, "  - {type: circle, centre: [5, x], radius: 1}");
  EXPECT_EQ(errorOf(lines), at(lines, 5, "x]") + ": field 'obstacles[0].centre[1]': expected a "
                                                 "finite number, got 'x'");
  lines = with(baseLines(), 5, "  - {type: circle, centre: [.inf, 5], radius: 1}");
  EXPECT_EQ(errorOf(lines), at(lines, 5, ".inf") + ": field 'obstacles[0].centre[0]': expected a "
                                                   "finite number, got '.inf'");
  lines = with(baseLines(), 6, "robot: fast");
  lines.erase(lines.begin() + 6);
  EXPECT_EQ(errorOf(lines), at(lines, 6, "fast") + ": field 'robot': expected a mapping, got 'fast'");
  lines = baseLines();
  lines.push_back("seed: -3");
  EXPECT_EQ(errorOf(lines), "t.yaml:10:7: field 'seed': expected an integer >= 0, got '-3'");
  lines.back() = "seed: [1]";
  EXPECT_EQ(errorOf(lines), "t.yaml:10:7: field 'seed': expected an integer >= 0, got a list of 1");
  lines.back() = "lidar: {beams: 12.5}";
  EXPECT_EQ(errorOf(lines), at(lines, 10, "12.5") +
                                ": field 'lidar.beams': expected a positive integer, got '12.5'");
  lines = with(baseLines(), 5, "  - {type: triangle, centre: [5, 5], radius: 1}");
  EXPECT_EQ(errorOf(lines), at(lines, 5, "triangle") +
                                ": field 'obstacles[0].type': expected one of wall, box, circle, "
                                "polygon, got 'triangle'");
}

TEST(WorldFile, NonPositiveSizes) {
  std::vector<std::string> lines = with(baseLines(), 3, "  size: [0, 10]");
  EXPECT_EQ(errorOf(lines), at(lines, 3, "[") +
                                ": field 'map.size': expected two positive numbers, got [0, 10]");
  lines = with(baseLines(), 5, "  - {type: circle, centre: [5, 5], radius: -1}");
  EXPECT_EQ(errorOf(lines), at(lines, 5, "-1") +
                                ": field 'obstacles[0].radius': expected a positive number, got '-1'");
  lines = with(baseLines(), 5, "  - {type: box, centre: [5, 5], size: [1, -2]}");
  EXPECT_EQ(errorOf(lines), at(lines, 5, "[1") +
                                ": field 'obstacles[0].size': expected two positive numbers, got [1, -2]");
  lines = with(baseLines(), 5, "  - {type: wall, points: [[1, 1], [4, 1]], thickness: 0}");
  EXPECT_EQ(errorOf(lines), at(lines, 5, "0}") +
                                ": field 'obstacles[0].thickness': expected a positive number, got '0'");
  lines = baseLines();
  lines.push_back("lidar: {range_min: 2, range_max: 1}");
  EXPECT_EQ(errorOf(lines), at(lines, 10, "1}") +
                                ": field 'lidar.range_max': expected a number above range_min (2), got '1'");
  lines.back() = "lidar: {fov: 7}";
  EXPECT_EQ(errorOf(lines), at(lines, 10, "7") +
                                ": field 'lidar.fov': expected a field of view in (0, 2 pi] radians, got '7'");
  lines.back() = "physics_rate: 95";
  EXPECT_EQ(errorOf(lines), at(lines, 10, "95") +
                                ": field 'physics_rate': physics_rate 95 Hz is not a multiple of "
                                "lidar.rate 10 Hz; expected physics steps to divide into scans");
}

TEST(WorldFile, DegeneratePolygons) {
  std::vector<std::string> lines = with(baseLines(), 5, "  - {type: polygon, points: [[1, 1], [3, 1]]}");
  EXPECT_EQ(errorOf(lines), at(lines, 5, "[[") +
                                ": field 'obstacles[0].points': expected a list of at least 3 "
                                "points [x, y], got a list of 2");
  lines = with(baseLines(), 5, "  - {type: polygon, points: [[1, 1], [2, 2], [3, 3]]}");
  EXPECT_EQ(errorOf(lines), at(lines, 5, "[[") +
                                ": field 'obstacles[0].points': expected a simple polygon, but its "
                                "area is zero (the points are collinear)");
  lines = with(baseLines(), 5, "  - {type: polygon, points: [[6, 6], [8, 8], [8, 6], [6, 7]]}");
  EXPECT_EQ(errorOf(lines), at(lines, 5, "[[") +
                                ": field 'obstacles[0].points': expected a simple polygon, but "
                                "edges 0 and 2 cross");
  lines = with(baseLines(), 5, "  - {type: polygon, points: [[6, 6], [8, 6], [8, 6], [6, 8]]}");
  EXPECT_STARTS_WITH(errorOf(lines), at(lines, 5, "[[") +
                                         ": field 'obstacles[0].points': expected a simple "
                                         "polygon, but points 1 and 2 are closer than 0.01");
  lines = with(baseLines(), 5, "  - {type: wall, points: [[6, 6], [6, 6], [8, 6]]}");
  EXPECT_EQ(errorOf(lines), at(lines, 5, "[[") +
                                ": field 'obstacles[0].points': points 0 and 1 are closer than "
                                "0.01 m, expected a polyline with distinct consecutive points");
}

TEST(WorldFile, ObstaclesOutsideTheMap) {
  std::vector<std::string> lines = with(baseLines(), 5, "  - {type: circle, centre: [9.5, 5], radius: 1}");
  EXPECT_EQ(errorOf(lines), at(lines, 5, "{") +
                                ": field 'obstacles[0]': the circle spans [8.5, 10.5] x [4, 6], "
                                "outside the map [0, 10] x [0, 10]; expected it inside the map");
  // A wall's thickness counts: its centre line on the edge puts half of it outside.
  lines = with(baseLines(), 5, "  - {type: wall, points: [[0, 5], [0, 8]], thickness: 0.2}");
  EXPECT_EQ(errorOf(lines), at(lines, 5, "{") +
                                ": field 'obstacles[0]': the wall spans [-0.1000000000000001, 0.1000000000000001] x [4.9, 8.1], "
                                "outside the map [0, 10] x [0, 10]; expected it inside the map");
}

TEST(WorldFile, StartOrWaypointInsideAnObstacle) {
  std::vector<std::string> lines = with(baseLines(), 7, "  start: [5, 5, 0]");
  EXPECT_EQ(errorOf(lines), at(lines, 7, "[") +
                                ": field 'robot.start': the robot (diameter 0.42 m) at (5, 5) (its "
                                "start) would overlap obstacles[0] (a circle, it is inside it); "
                                "expected a position at least 0.21 m from every obstacle and the "
                                "map's edge");
  // Outside the circle but closer than the robot's radius: the robot would still overlap it.
  lines = with(baseLines(), 7, "  start: [6.1, 5, 0]");
  EXPECT_STARTS_WITH(errorOf(lines), at(lines, 7, "[") +
                                         ": field 'robot.start': the robot (diameter 0.42 m) at "
                                         "(6.1, 5) (its start) would overlap obstacles[0] (a circle);");
  lines = with(baseLines(), 9, "  waypoints: [[8, 8], [5.5, 5]]");
  EXPECT_STARTS_WITH(errorOf(lines), at(lines, 9, "[5.5") +
                                         ": field 'trajectory.waypoints[1]': the robot (diameter "
                                         "0.42 m) at (5.5, 5) (waypoint 1) would overlap "
                                         "obstacles[0] (a circle, it is inside it);");
  lines = with(baseLines(), 9, "  waypoints: [[12, 5]]");
  EXPECT_EQ(errorOf(lines), at(lines, 9, "[12") +
                                ": field 'trajectory.waypoints[0]': the robot (diameter 0.42 m) at "
                                "(12, 5) (waypoint 0) does not fit inside the map [0, 10] x [0, 10]; "
                                "expected a position at least 0.21 m from every obstacle and the "
                                "map's edge");
  // Moving the map's origin moves its edge onto the start.
  lines = baseLines();
  lines.insert(lines.begin() + 3, "  origin: [2, 0]");
  EXPECT_STARTS_WITH(errorOf(lines), at(lines, 8, "[") +
                                         ": field 'robot.start': the robot (diameter 0.42 m) at (2, "
                                         "2) (its start) does not fit inside the map [2, 12] x [0, 10];");
}

TEST(WorldFile, SyntaxErrorsAndDuplicates) {
  std::vector<std::string> lines = with(baseLines(), 3, "  size: [10, 10");
  EXPECT_STARTS_WITH(errorOf(lines), "t.yaml:4:");
  EXPECT_CONTAINS(errorOf(lines), ": YAML syntax error: ");
  lines = baseLines();
  lines.push_back("name: u");
  EXPECT_EQ(errorOf(lines), "t.yaml:10:1: field 'name': duplicate key");
  EXPECT_EQ(errorOf({"- 1", "- 2"}), "t.yaml:1:1: expected a mapping, got a list of 2");
  EXPECT_EQ(errorOf({""}), "t.yaml: expected a mapping, got nothing");
}

TEST(WorldFile, OnBlockedModes) {
  std::vector<std::string> lines = baseLines();
  lines.push_back("  on_blocked: stop");
  EXPECT_EQ(parseWorld(join(lines), "t.yaml").trajectory.on_blocked, OnBlocked::Stop);
  lines.back() = "  on_blocked: retry";
  EXPECT_EQ(errorOf(lines), at(lines, 10, "retry") +
                                ": field 'trajectory.on_blocked': expected skip or stop, got 'retry'");
}

TEST(WorldFile, LookaheadIsADistance) {
  std::vector<std::string> lines = baseLines();
  EXPECT_EQ(parseWorld(join(lines), "t.yaml").trajectory.lookahead, 0.0);
  lines.push_back("  lookahead: 0.3");
  EXPECT_EQ(parseWorld(join(lines), "t.yaml").trajectory.lookahead, 0.3);
  lines.back() = "  lookahead: -0.1";
  EXPECT_CONTAINS(errorOf(lines), ": field 'trajectory.lookahead': expected ");
  lines.back() = "  lookahead: 1e30";
  EXPECT_EQ(errorOf(lines), at(lines, 10, "1e30") +
                                ": field 'trajectory.lookahead': expected a distance in [0, 10000] m, got '1e30'");
}

TEST(WorldFile, CornerCutIsADistanceUpToAMetre) {
  std::vector<std::string> lines = baseLines();
  EXPECT_EQ(parseWorld(join(lines), "t.yaml").trajectory.corner_cut, 0.0);
  lines.push_back("  corner_cut: 0.02");
  EXPECT_EQ(parseWorld(join(lines), "t.yaml").trajectory.corner_cut, 0.02);
  lines.back() = "  corner_cut: -0.01";
  EXPECT_CONTAINS(errorOf(lines), ": field 'trajectory.corner_cut': expected ");
  lines.back() = "  corner_cut: 2";
  EXPECT_EQ(errorOf(lines), at(lines, 10, "2") + ": field 'trajectory.corner_cut': expected a distance in [0, 1] m, got '2'");
}

TEST(WorldFile, TurnInPlaceIsAnAngleUpToPi) {
  std::vector<std::string> lines = baseLines();
  EXPECT_EQ(parseWorld(join(lines), "t.yaml").trajectory.turn_in_place, 0.3);
  lines.push_back("  turn_in_place: 0.1");
  EXPECT_EQ(parseWorld(join(lines), "t.yaml").trajectory.turn_in_place, 0.1);
  lines.back() = "  turn_in_place: 0";
  EXPECT_EQ(errorOf(lines), at(lines, 10, "0") + ": field 'trajectory.turn_in_place': expected a positive number, got '0'");
  lines.back() = "  turn_in_place: 4";
  EXPECT_EQ(errorOf(lines), at(lines, 10, "4") +
                                ": field 'trajectory.turn_in_place': expected an angle in (0, 3.141592653589793] rad, got '4'");
}

TEST(WorldFile, FollowerGainsArePositiveRates) {
  std::vector<std::string> lines = baseLines();
  EXPECT_EQ(parseWorld(join(lines), "t.yaml").trajectory.speed_gain, 1.0);
  EXPECT_EQ(parseWorld(join(lines), "t.yaml").trajectory.turn_gain, 2.5);
  lines.push_back("  speed_gain: 3");
  lines.push_back("  turn_gain: 5");
  const World brisk = parseWorld(join(lines), "t.yaml");
  EXPECT_EQ(brisk.trajectory.speed_gain, 3.0);
  EXPECT_EQ(brisk.trajectory.turn_gain, 5.0);
  lines.back() = "  turn_gain: 0";
  EXPECT_EQ(errorOf(lines), at(lines, 11, "0") + ": field 'trajectory.turn_gain': expected a positive number, got '0'");
  lines.back() = "  turn_gain: 20000";
  EXPECT_EQ(errorOf(lines), at(lines, 11, "20000") +
                                ": field 'trajectory.turn_gain': expected a gain in (0, 10000] 1/s, got '20000'");
}

TEST(WorldFile, MissingWorldFileIsNamed) {
  try {
    (void)loadWorld("no/such/world.yaml");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "world file 'no/such/world.yaml' does not exist");
  }
}

// Writes ROS map_server maps into a fresh folder, for the image tests.
class ImageWorldFile : public ::testing::Test {
 protected:
  void SetUp() override {
#ifndef AGM_TEST_HAVE_IO
    GTEST_SKIP() << "agm::io is not built";
#endif
    dir_ = fs::temp_directory_path() /
           ("agm_sim_world_file_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
  }
  // A ROS map 'name'.yaml naming 'image' at 0.1 m per pixel, origin (-1, -2).
  void writeMap(const std::string& name, const std::string& image) const {
    write(name + ".yaml", "image: " + image +
                              "\nresolution: 0.1\norigin: [-1, -2, 0]\nnegate: 0\n"
                              "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  }
  // A 40 x 30 picture, free but for a 10 x 5 block of occupied pixels at columns 20 ... 29
  // and rows 5 ... 9 from the top.
  static cv::Mat picture() {
    cv::Mat image(30, 40, CV_8UC1, cv::Scalar(254));
    image(cv::Rect(20, 5, 10, 5)).setTo(0);
    return image;
  }
  std::vector<std::string> imageWorld(const std::string& image_line) const {
    return {"name: t", image_line, "robot:", "  start: [0, 0, 0]", "trajectory:",
            "  waypoints: [[0.5, -1]]"};
  }

  fs::path dir_;
};

TEST_F(ImageWorldFile, GoodImageWorldTakesItsExtentFromTheMap) {
  cv::imwrite((dir_ / "block.pgm").string(), picture());
  writeMap("block", "block.pgm");
  const World world = parseWorld(join(imageWorld("image: block.yaml")), "t.yaml", dir_.string());
  ASSERT_TRUE(world.image);
  EXPECT_DOUBLE_EQ(world.map.origin.x(), -1.0);
  EXPECT_DOUBLE_EQ(world.map.origin.y(), -2.0);
  EXPECT_DOUBLE_EQ(world.map.size.x(), 4.0);
  EXPECT_DOUBLE_EQ(world.map.size.y(), 3.0);
  EXPECT_EQ(std::count(world.image->occupied.begin(), world.image->occupied.end(), 1), 50);
  // Rows 5 ... 9 from the top of 30 are rows 20 ... 24 from the bottom.
  EXPECT_TRUE(world.image->occupiedPixel(20, 20));
  EXPECT_TRUE(world.image->occupiedPixel(29, 24));
  EXPECT_FALSE(world.image->occupiedPixel(19, 20));
  EXPECT_FALSE(world.image->occupiedPixel(20, 25));
  EXPECT_EQ(world.image->outlines.size(), 1u);
}

// image_unknown: occupied makes the map's unknown pixels obstacles too (a ROS map's unmapped
// outside then bounds the world, as its walls do); free, the default, leaves them open.
TEST_F(ImageWorldFile, UnknownPixelsAreObstaclesWhenAsked) {
  cv::Mat image = picture();
  image(cv::Rect(0, 25, 40, 5)).setTo(205);  // The bottom five rows unknown (205: p = 0.196..0.65).
  cv::imwrite((dir_ / "block.pgm").string(), image);
  writeMap("block", "block.pgm");
  std::vector<std::string> lines = imageWorld("image: block.yaml");
  const World open = parseWorld(join(lines), "t.yaml", dir_.string());
  EXPECT_EQ(std::count(open.image->occupied.begin(), open.image->occupied.end(), 1), 50);
  lines.push_back("image_unknown: free");
  const World free = parseWorld(join(lines), "t.yaml", dir_.string());
  EXPECT_EQ(free.image->occupied, open.image->occupied);
  lines.back() = "image_unknown: occupied";
  const World closed = parseWorld(join(lines), "t.yaml", dir_.string());
  EXPECT_EQ(std::count(closed.image->occupied.begin(), closed.image->occupied.end(), 1), 50 + 5 * 40);
  EXPECT_TRUE(closed.image->occupiedPixel(0, 0));
  EXPECT_TRUE(closed.image->occupiedPixel(39, 4));
  EXPECT_FALSE(closed.image->occupiedPixel(0, 5));
  EXPECT_EQ(closed.image->outlines.size(), 2u);
  lines.back() = "image_unknown: maybe";
  EXPECT_EQ(errorOf(lines, dir_.string()),
            at(lines, 7, "maybe") + ": field 'image_unknown': expected free or occupied, got 'maybe'");
  std::vector<std::string> no_image = {"name: t", "map:", "  size: [4, 3]", "robot:", "  start: [1, 1, 0]",
                                       "image_unknown: occupied"};
  EXPECT_EQ(errorOf(no_image, dir_.string()),
            at(no_image, 6, "occupied") +
                ": field 'image_unknown': is set, but the world has no 'image'; expected it only with an image");
}

TEST_F(ImageWorldFile, StartOnOccupiedPixelsIsRejected) {
  cv::imwrite((dir_ / "block.pgm").string(), picture());
  writeMap("block", "block.pgm");
  // The block covers x = -1 + [2, 3] = [1, 2] and y = -2 + [2.0, 2.5] = [0, 0.5].
  std::vector<std::string> lines = imageWorld("image: block.yaml");
  lines[3] = "  start: [1.5, 0.25, 0]";
  EXPECT_EQ(errorOf(lines, dir_.string()),
            at(lines, 4, "[") + ": field 'robot.start': the robot (diameter 0.42 m) at (1.5, 0.25) "
                                "(its start) would overlap occupied pixels of the map image; "
                                "expected a position at least 0.21 m from every obstacle and the "
                                "map's edge");
  lines = imageWorld("image: block.yaml");
  lines[5] = "  waypoints: [[0.5, -1], [1.5, 0.6]]";
  EXPECT_STARTS_WITH(errorOf(lines, dir_.string()),
                     at(lines, 6, "[1.5") + ": field 'trajectory.waypoints[1]': the robot "
                                            "(diameter 0.42 m) at (1.5, 0.6) (waypoint 1) would "
                                            "overlap occupied pixels");
}

TEST_F(ImageWorldFile, MissingMapYaml) {
  const std::vector<std::string> lines = imageWorld("image: nothing.yaml");
  EXPECT_EQ(errorOf(lines, dir_.string()),
            at(lines, 2, "nothing") + ": field 'image': cannot open the map '" +
                (dir_ / "nothing.yaml").string() + "', expected an existing ROS map YAML");
}

TEST_F(ImageWorldFile, ImageGivenInsteadOfItsYaml) {
  const std::vector<std::string> lines = imageWorld("image: block.pgm");
  EXPECT_EQ(errorOf(lines, dir_.string()),
            at(lines, 2, "block") + ": field 'image': expected the YAML file of a ROS map_server "
                                    "map (.yaml), got 'block.pgm'");
}

TEST_F(ImageWorldFile, MissingImage) {
  writeMap("lost", "lost.pgm");
  const std::vector<std::string> lines = imageWorld("image: lost.yaml");
  const std::string message = errorOf(lines, dir_.string());
  EXPECT_STARTS_WITH(message, at(lines, 2, "lost") + ": field 'image': cannot load the map: ");
  EXPECT_CONTAINS(message, (dir_ / "lost.pgm").string());
  EXPECT_CONTAINS(message, "does not exist");
}

TEST_F(ImageWorldFile, ImageThatIsNotAPicture) {
  write("text.pgm", "this is not a picture\n");
  writeMap("text", "text.pgm");
  const std::vector<std::string> lines = imageWorld("image: text.yaml");
  const std::string message = errorOf(lines, dir_.string());
  EXPECT_STARTS_WITH(message, at(lines, 2, "text") + ": field 'image': cannot load the map: ");
  EXPECT_CONTAINS(message, "text.pgm");
  EXPECT_CONTAINS(message, "PGM or PNG");
}

TEST_F(ImageWorldFile, ImageThatIsNeitherPgmNorPng) {
  cv::imwrite((dir_ / "block.jpg").string(), picture());
  writeMap("jpeg", "block.jpg");
  const std::vector<std::string> lines = imageWorld("image: jpeg.yaml");
  const std::string message = errorOf(lines, dir_.string());
  EXPECT_STARTS_WITH(message, at(lines, 2, "jpeg") + ": field 'image': cannot load the map: ");
  // Refused before OpenCV decodes it: only PGM and PNG headers are checked for their size.
  EXPECT_CONTAINS(message, "cannot decode '");
  EXPECT_CONTAINS(message, "block.jpg'; expected an 8-bit grey PGM or PNG image");
}

TEST_F(ImageWorldFile, ExplicitMapMustHoldTheImage) {
  cv::imwrite((dir_ / "block.pgm").string(), picture());
  writeMap("block", "block.pgm");
  std::vector<std::string> lines = imageWorld("image: block.yaml");
  lines.push_back("map: {size: [3, 3], origin: [-1, -2]}");
  EXPECT_EQ(errorOf(lines, dir_.string()),
            at(lines, 2, "block") + ": field 'image': the map image spans [-1, 3] x [-2, 1], "
                                    "outside the map [-1, 2] x [-2, 1]; expected it inside the map");
}

}  // namespace
}  // namespace agm::sim
