// agm explore WORLD.yaml -o OUT_DIR: the robot maps the world by itself (agm::explore), with no
// tour: frontier goals chosen on the tree, planned on it and driven with the follower. Writes
// the map, its pictures, explore.json and explore.avi (a video of the map growing), all or none.
#include "commands.hpp"
#include "progress_bar.hpp"

#include "agm/explore/explorer.hpp"
#include "agm/io/agm_file.hpp"
#include "agm/io/atomic_file.hpp"
#include "agm/io/map_image.hpp"
#include "agm/io/map_video.hpp"
#include "agm/sim/limits.hpp"
#include "agm/sim/world_file.hpp"

#include <charconv>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

namespace agm::cli {
namespace {

// Shortest round-trip text of 'value' (std::to_chars); "null" when it is not finite.
std::string number(double value) {
  if (!std::isfinite(value)) return "null";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string exploreJson(const std::string& world, const std::string& tree, double resolution,
                        const explore::ExploreResult& r) {
  std::string json = "{\n";
  auto field = [&](const std::string& key, const std::string& value, bool last = false) {
    json += "  \"" + key + "\": " + value + (last ? "\n" : ",\n");
  };
  std::string quoted_world;
  for (const char c : world) {
    if (c == '"' || c == '\\') quoted_world += '\\';
    quoted_world += c;
  }
  field("world", "\"" + quoted_world + "\"");
  field("tree", "\"" + tree + "\"");
  field("resolution_m", number(resolution));
  field("finished", r.finished ? "true" : "false");
  field("coverage", number(r.coverage));
  field("collisions", std::to_string(r.collisions));
  field("path_length_m", number(r.path_length_m));
  field("sim_time_s", number(r.sim_time_s));
  field("goals", std::to_string(r.goals));
  field("replans", std::to_string(r.replans));
  field("scans", std::to_string(r.scans));
  field("searches", std::to_string(r.plans));
  field("expanded", std::to_string(r.expanded));
  field("searches_ruled_out", std::to_string(r.plans_ruled_out));
  field("bare_radius_goals", std::to_string(r.bare_radius_goals));
  field("wall_time_s", number(r.wall_time_s));
  std::string samples = "[";
  for (std::size_t i = 0; i < r.coverage_over_time.size(); ++i) {
    samples += (i == 0 ? "" : ", ") + std::string("[") + number(r.coverage_over_time[i].first) + ", " +
               number(r.coverage_over_time[i].second) + "]";
  }
  field("coverage_over_time", samples + "]", true);
  return json + "}\n";
}

template <int N>
void runExplore(const sim::World& world, const std::string& source, const std::string& out_dir, double resolution,
                const explore::ExploreOptions& options, std::ostream& out) {
  GridConfig config;
  config.origin = world.map.origin;
  config.size = world.map.size;
  config.resolution = resolution;
  AdaptiveGrid<N> map(config);
  // The folder and the first temporary before the run, so that a folder that cannot be written
  // fails now, not after an hour of exploring; the set is written all or nothing at the end.
  io::OutputFolder made(out_dir);
  io::AtomicFileSet files;
  const std::filesystem::path dir(out_dir);
  std::ostream& json = files.add((dir / "explore.json").string());
  // A frame at every coverage sample (10 s simulated), shown at 10 a second: 100x real time.
  io::MapVideo video(files.addNamed((dir / "explore.avi").string()), config);
  const double radius = world.robot.diameter / 2.0;
  ProgressBar bar("exploring " + world.name, 1000);
  const explore::ExploreResult result = explore::explore(world, map, options, [&](const explore::ExploreProgress& p) {
    bar.update(static_cast<std::size_t>(p.coverage * 1000.0));
    video.addFrame(map, *p.trail, p.pose, radius);
  });
  bar.finish();
  video.addFrame(map, result.trail, Pose2D{result.trail.back().x(), result.trail.back().y(), 0.0}, radius);
  video.close();
  map.compact();
  const std::string map_png = (dir / "map.png").string(), cells_png = (dir / "map_cells.png").string();
  files.write((dir / "map.agm").string(), io::encodeMap(map, io::SaveMode::Lossless));
  files.write(map_png, io::encodePng(io::renderMap(map), map_png));
  io::RenderOptions cells;
  cells.draw_cells = true;
  cells.pixels_per_metre = std::max(40.0, 1.0 / resolution);
  files.write(cells_png, io::encodePng(io::renderMap(map, cells), cells_png));
  json << exploreJson(source, std::to_string(N), resolution, result);
  files.commit();
  made.keep();
  auto tenths = [](double x) { return number(std::round(x * 10.0) / 10.0); };
  out << world.name << ": " << (result.finished ? "explored" : "stopped at --max-time") << " in "
      << tenths(result.sim_time_s) << " s simulated (" << tenths(result.wall_time_s) << " s wall), coverage "
      << number(std::round(result.coverage * 10000.0) / 100.0) << "%, " << result.collisions
      << " collisions, path " << number(std::round(result.path_length_m * 100.0) / 100.0) << " m, "
      << result.goals << " goals, " << result.replans << " replans; wrote " << out_dir << "\n";
}

}  // namespace

CommandRunner addExploreCommand(CLI::App& app) {
  struct State {
    std::string world;
    std::string out_dir;
    std::string tree = "9";
    double resolution = 0.05;
    double max_time = explore::ExploreOptions{}.max_time;
    double lookahead = explore::ExploreOptions{}.follow_lookahead;
    double turn_in_place = explore::ExploreOptions{}.follow_turn_in_place;
    double speed_gain = explore::ExploreOptions{}.follow_speed_gain;
    double turn_gain = explore::ExploreOptions{}.follow_turn_gain;
    double corner_cut = explore::ExploreOptions{}.follow_corner_cut;
    std::uint64_t seed = 0;
    bool seed_given = false;
  };
  auto state = std::make_shared<State>();
  CLI::App* command = app.add_subcommand(
      "explore", "Let the robot map WORLD.yaml by itself: frontier goals chosen, planned and driven on the tree\n"
                 "(the world's trajectory is not used). Writes OUT/map.agm, map.png, map_cells.png, explore.json and explore.avi\n"
                 "(the map growing with the robot's path, Motion-JPEG).");
  command->add_option("world", state->world, "World file (worlds/*.yaml)")->required()->check(CLI::ExistingFile);
  command->add_option("-o,--out", state->out_dir, "Output folder")->required();
  command->add_option("--tree", state->tree, "Branching of the tree: 9 (the paper's) or 4 (a quadtree)")
      ->check(CLI::IsMember({"9", "4"}));
  command->add_option("--resolution", state->resolution, "Finest cell size, metres")->check(cellSize());
  command->add_option("--max-time", state->max_time, "Simulated seconds before the run is stopped")
      ->check(finiteNumber(false));
  command->add_option("--lookahead", state->lookahead,
                      "The follower steers for the point this far (metres) ahead on the planned path's segment; 0 heads straight for each waypoint")
      ->check(finiteNumberWhere([](double value) { return value >= 0.0 && value <= sim::limits::kMaxLookahead; },
                                "a distance in [0, " + shortestNumber(sim::limits::kMaxLookahead) + "] m", "METRES"))
      ->capture_default_str();
  command->add_option("--turn-in-place", state->turn_in_place,
                      "The follower turns on the spot while its heading is more than this (radians, at most pi) off the path")
      ->check(finiteNumberWhere([](double value) { return value > 0.0 && value <= sim::limits::kMaxTurnInPlace; },
                                "an angle in (0, pi] radians", "RADIANS"))
      ->capture_default_str();
  const CLI::Validator gain = finiteNumberWhere(
      [](double value) { return sim::limits::isFollowerGain(value); },
      "a gain in (0, " + shortestNumber(sim::limits::kMaxFollowerGain) + "] 1/s", "1/S");
  command->add_option("--speed-gain", state->speed_gain,
                      "The follower drives at this many times its distance to the waypoint a second (1 on the tours)")
      ->check(gain)
      ->capture_default_str();
  command->add_option("--turn-gain", state->turn_gain,
                      "The follower turns at this many times its heading error a second (2.5 on the tours)")
      ->check(gain)
      ->capture_default_str();
  command->add_option("--corner-cut", state->corner_cut,
                      "The follower keeps moving through the path's corners on arcs that cut at most this far (metres, at most 1) "
                      "inside them; 0 stops on every corner")
      ->check(finiteNumberWhere([](double value) { return value >= 0.0 && value <= sim::limits::kMaxCornerCut; },
                                "a distance in [0, " + shortestNumber(sim::limits::kMaxCornerCut) + "] m", "METRES"))
      ->capture_default_str();
  addSeedOption(*command, state->seed, state->seed_given);
  return [state](const Streams& streams) {
    io::checkOutputFolder(state->out_dir);
    sim::World world = sim::loadWorld(state->world);
    for (const char* name : {"map.agm", "map.png", "map_cells.png", "explore.json", "explore.avi"}) {
      io::checkWritableOutput((std::filesystem::path(state->out_dir) / name).string(), world.files());  // An image world's map too.
    }
    if (state->seed_given) world.seed = state->seed;
    explore::ExploreOptions options;
    options.max_time = state->max_time;
    options.follow_lookahead = state->lookahead;
    options.follow_turn_in_place = state->turn_in_place;
    options.follow_speed_gain = state->speed_gain;
    options.follow_turn_gain = state->turn_gain;
    options.follow_corner_cut = state->corner_cut;
    if (state->tree == "4") {
      runExplore<4>(world, state->world, state->out_dir, state->resolution, options, streams.out);
    } else {
      runExplore<9>(world, state->world, state->out_dir, state->resolution, options, streams.out);
    }
  };
}

}  // namespace agm::cli
