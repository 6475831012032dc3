// Bad input of every kind to every command: exit 1 (a file the command could not use) or 2
// (bad flags), exactly one line "agm: error: ..." on stderr, nothing on stdout, and no output
// file, partial file or temporary left behind.
#include "cli_test_support.hpp"

namespace agm {
namespace {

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
      {"map_map_update_one_number", {"map", "{world}", "-o", "{out}/run", "--map-update", "0.4"}, 2,
       "--map-update: expected 'METRES,DEGREES[,SHARE]' (all >= 0, SHARE at most 1), got '0.4'"},
      {"map_map_update_share_past_one", {"map", "{world}", "-o", "{out}/run", "--map-update", "0.4,15,1.5"}, 2,
       "--map-update: expected 'METRES,DEGREES[,SHARE]' (all >= 0, SHARE at most 1), got '0.4,15,1.5'"},
      {"log_map_update_four_numbers", {"log", "{log}", "-o", "{out}/run", "--map-update", "0.4,15,0.01,2"}, 2,
       "got '0.4,15,0.01,2'"},
      {"map_map_update_negative", {"map", "{world}", "-o", "{out}/run", "--map-update", "0.4,-1"}, 2,
       "got '0.4,-1'"},
      {"map_window_growth_negative", {"map", "{world}", "-o", "{out}/run", "--match-window-growth", "-1"}, 2,
       "--match-window-growth: expected a number >= 0 (metres per square-root metre), got '-1'"},
      {"log_window_growth_not_a_number", {"log", "{log}", "-o", "{out}/run", "--match-window-growth", "wide"}, 2,
       "--match-window-growth: expected a number >= 0 (metres per square-root metre), got 'wide'"},
      {"map_match_prior_not_numbers", {"map", "{world}", "-o", "{out}/run", "--match-prior", "strong"}, 2,
       "--match-prior: expected 'PER_M2,PER_RAD2' (both >= 0), got 'strong'"},
      {"map_tracking_miss_past_a_half", {"map", "{world}", "-o", "{out}/run", "--tracking-miss", "0.6"}, 2,
       "--tracking-miss: expected a miss probability in (0, 0.5) or 'map', got '0.6'"},
      {"map_match_score_unknown", {"map", "{world}", "-o", "{out}/run", "--match-score", "hits"}, 2,
       "--match-score: expected 'evidence' or 'probability', got 'hits'"},
      {"map_match_information_negative", {"map", "{world}", "-o", "{out}/run", "--match-information", "-0.1"}, 2,
       "--match-information: expected a number >= 0, got '-0.1'"},
      {"map_point_refine_unknown", {"map", "{world}", "-o", "{out}/run", "--point-refine", "yes"}, 2,
       "--point-refine: expected 'on' or 'off', got 'yes'"},
      {"map_point_voxel_cap_negative", {"map", "{world}", "-o", "{out}/run", "--point-voxel-cap", "-1"}, 2,
       "--point-voxel-cap: expected a whole number from 0 to 1000000000, got '-1'"},
      {"log_point_voxel_cap_fraction", {"log", "{log}", "-o", "{out}/run", "--point-voxel-cap", "2.5"}, 2,
       "--point-voxel-cap: expected a whole number from 0 to 1000000000, got '2.5'"},
      {"map_point_voxel_cap_too_large", {"map", "{world}", "-o", "{out}/run", "--point-voxel-cap", "1000000001"}, 2,
       "got '1000000001'"},
      {"map_seed_negative", {"map", "{world}", "-o", "{out}/run", "--seed", "-3"}, 2,
       "--seed: expected a whole number from 0 to 18446744073709551615, got '-3'"},
      {"map_seed_past_64_bits", {"map", "{world}", "-o", "{out}/run", "--seed", "18446744073709551616"}, 2,
       "got '18446744073709551616'"},
      {"explore_output_is_its_worlds_image", {"explore", "{in}/img/world.yaml", "-o", "{in}/img"}, 1,
       "output '{in}/img/map.png' is the input '{in}/img/map.png'"},
      {"explore_seed_empty", {"explore", "{world}", "-o", "{out}/run", "--seed", ""}, 2,
       "--seed: expected a whole number from 0 to 18446744073709551615, got ''"},
      {"log_odometry_seed_negative", {"log", "{log}", "-o", "{out}/run", "--odometry-seed", "-1"}, 2,
       "--odometry-seed: expected a whole number from 0 to 18446744073709551615, got '-1'"},
      {"log_odometry_unknown", {"log", "{log}", "-o", "{out}/run", "--odometry", "wheels"}, 2, "--odometry"},
      {"map_negative_resolution", {"map", "{world}", "-o", "{out}/run", "--resolution", "-1"}, 2, "--resolution"},
      // A cell finer than 5 mm: rays of thousands of cells each, gigabytes for a small room.
      {"map_resolution_too_fine", {"map", "{world}", "-o", "{out}/run", "--resolution", "1e-4"}, 2,
       "--resolution: expected a cell size of at least 0.005 m, got '1e-4'"},
      {"log_resolution_too_fine", {"log", "{log}", "-o", "{out}/run", "--resolution", "0.001"}, 2,
       "--resolution: expected a cell size of at least 0.005 m, got '0.001'"},
      {"explore_resolution_too_fine", {"explore", "{world}", "-o", "{out}/run", "--resolution", "1e-4"}, 2,
       "--resolution: expected a cell size of at least 0.005 m, got '1e-4'"},
      {"explore_negative_lookahead", {"explore", "{world}", "-o", "{out}/run", "--lookahead", "-0.1"}, 2,
       "--lookahead: expected a distance in [0, 10000] m, got '-0.1'"},
      {"explore_huge_lookahead", {"explore", "{world}", "-o", "{out}/run", "--lookahead", "1e300"}, 2,
       "--lookahead: expected a distance in [0, 10000] m, got '1e300'"},
      {"explore_turn_in_place_past_pi", {"explore", "{world}", "-o", "{out}/run", "--turn-in-place", "4"}, 2,
       "--turn-in-place: expected an angle in (0, pi] radians, got '4'"},
      {"explore_zero_speed_gain", {"explore", "{world}", "-o", "{out}/run", "--speed-gain", "0"}, 2,
       "--speed-gain: expected a gain in (0, 10000] 1/s, got '0'"},
      {"explore_corner_cut_past_a_metre", {"explore", "{world}", "-o", "{out}/run", "--corner-cut", "1.5"}, 2,
       "--corner-cut: expected a distance in [0, 1] m, got '1.5'"},
      {"explore_turn_gain_not_a_number", {"explore", "{world}", "-o", "{out}/run", "--turn-gain", "fast"}, 2,
       "--turn-gain: expected a gain in (0, 10000] 1/s, got 'fast'"},
      {"map_robot_size_and_resolution",
       {"map", "{world}", "-o", "{out}/run", "--robot-size", "--resolution", "0.1"}, 2, "--robot-size"},
      {"map_output_is_a_file", {"map", "{world}", "-o", "{out}/existing_file"}, 1, "is a file"},
      {"map_output_empty", {"map", "{world}", "-o", ""}, 1, "the output folder path is empty; expected a folder name"},
      {"explore_output_empty", {"explore", "{world}", "-o", ""}, 1, "the output folder path is empty; expected a folder name"},
      // An image world's map is an input too: writing the folder it lies in would replace it.
      {"map_output_is_its_worlds_image", {"map", "{in}/img/world.yaml", "-o", "{in}/img"}, 1,
       "output '{in}/img/map.png' is the input '{in}/img/map.png'"},
      {"map_world_without_a_tour", {"map", "{in}/no_tour.yaml", "-o", "{out}/run"}, 1,
       "{in}/no_tour.yaml: the world has no trajectory, and mapping a simulated world follows its tour; expected a "
       "'trajectory' with waypoints, or let the robot map the world by itself: agm explore {in}/no_tour.yaml -o DIR"},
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
      {"render_output_empty", {"render", "{in}/good.agm", "-o", ""}, 1, "the output path is empty; expected a file name"},
      // agm plan
      {"plan_from_not_a_point", {"plan", "{in}/good.agm", "--from", "1,x", "--to", "2,2"}, 2,
       "--from: expected 'X,Y' in metres, got '1,x'"},
      {"plan_to_three_numbers", {"plan", "{in}/good.agm", "--from", "1,1", "--to", "2,2,2"}, 2,
       "--to: expected 'X,Y' in metres, got '2,2,2'"},
      {"plan_negative_radius", {"plan", "{in}/good.agm", "--from", "1,1", "--to", "2,2", "--radius", "-1"}, 2,
       "--radius: expected a radius in [0, 100] m, got '-1'"},
      {"plan_garbage_map", {"plan", "{in}/garbage.agm", "--from", "1,1", "--to", "2,2"}, 1, "not an .agm map file"},
      {"plan_goal_outside_the_map", {"plan", "{in}/good.agm", "--from", "1,1", "--to", "100,5", "-o", "{out}/path.csv"}, 1,
       "{in}/good.agm: no path from (1, 1) to (100, 5)"},
      {"plan_output_is_its_map", {"plan", "{in}/good.agm", "--from", "1,1", "--to", "2,2", "-o", "{in}/good.agm"}, 1,
       "output '{in}/good.agm' is the input '{in}/good.agm'"},
      {"plan_output_is_a_folder", {"plan", "{in}/good.agm", "--from", "1,1", "--to", "2,2", "-o", "{out}/existing_folder"},
       1, "is a folder"},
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
  // The small room without its tour.
  const std::string room = readText(kSmallRoom);
  writeText(scratch.in() / "no_tour.yaml", room.substr(0, room.find("trajectory:")) + "seed: 42\n");
  fs::create_directories(scratch.in() / "ros");
  fs::copy_file(kTurtlebotMap, scratch.in() / "ros/map.yaml");
  fs::copy_file(kTurtlebotPgm, scratch.in() / "ros/map.pgm");
  // An image world whose map image is named as agm's picture of a map is (map.png): a room of
  // 6 x 4 m at 0.1 m, its walls one pixel thick.
  fs::create_directories(scratch.in() / "img");
  cv::Mat picture(40, 60, CV_8UC1, cv::Scalar(254));
  picture.row(0).setTo(0);
  picture.row(39).setTo(0);
  picture.col(0).setTo(0);
  picture.col(59).setTo(0);
  ASSERT_TRUE(cv::imwrite((scratch.in() / "img/map.png").string(), picture));
  writeText(scratch.in() / "img/map.yaml",
            "image: map.png\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  writeText(scratch.in() / "img/world.yaml",
            "name: img\nimage: map.yaml\nrobot:\n  start: [1.5, 2.0, 0.0]\n"
            "trajectory:\n  waypoints:\n    - [1.5, 2.0]\n    - [4.5, 2.0]\nseed: 1\n");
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
  const std::string image = readText(scratch.in() / "img/map.png");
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
    EXPECT_EQ(readText(scratch.in() / "img/map.png"), image);
    EXPECT_EQ(readText(scratch.in() / "ros/map.yaml"), readText(kTurtlebotMap));
    EXPECT_EQ(readText(scratch.in() / "ros/map.pgm"), readText(kTurtlebotPgm));
    EXPECT_TRUE(fs::is_symlink(scratch.out() / "link"));
    EXPECT_EQ(temporariesUnder(scratch.root()), std::vector<std::string>{});
  }
  EXPECT_GE(cases, 2u) << "no bad-input cases for '" << command << "'";
  EXPECT_EQ(temporariesUnder(fs::path(kSharedDir) / "datasets" / "turtlebot3_world"), std::vector<std::string>{});
  EXPECT_EQ(temporariesUnder(fs::path(kSourceDir) / "worlds"), std::vector<std::string>{});
}


TEST(CliBadInput, Map) { checkBadCases("map"); }
TEST(CliBadInput, Log) { checkBadCases("log"); }
TEST(CliBadInput, Explore) { checkBadCases("explore"); }
TEST(CliBadInput, Info) { checkBadCases("info"); }
TEST(CliBadInput, Render) { checkBadCases("render"); }
TEST(CliBadInput, Export) { checkBadCases("export"); }
TEST(CliBadInput, Import) { checkBadCases("import"); }
TEST(CliBadInput, Plan) { checkBadCases("plan"); }
TEST(CliBadInput, Command) { checkBadCases("command"); }

}  // namespace
}  // namespace agm
