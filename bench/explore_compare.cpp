// agm_explore_compare: the tree-guided explorer (agm::explore on AdaptiveGrid<9>) against the
// nearest-frontier baseline on a flat grid (flat_explorer.hpp), in the same simulator with the
// same options, world by world; prints one Markdown row per explorer and world, and one for the
// world's hand-written tour mapped the same way (its coverage is what the tour's time buys).
//
//   agm_explore_compare [--resolution 0.05] [--max-time 6000] [--lookahead 0.25] [--turn-in-place 0.1]
//                       [--speed-gain 3] [--turn-gain 5] [--corner-cut 0.03] [--seed N]
//                       [--explorer tree|flat|tour|both|all] WORLD.yaml...
// (--lookahead, --turn-in-place, --speed-gain, --turn-gain, --corner-cut: the follower's,
// ExploreOptions::follow_lookahead, follow_turn_in_place, follow_speed_gain, follow_turn_gain
// and follow_corner_cut; a lookahead of 0 heads straight for each waypoint; gains 1 and 2.5 and
// a cut of 0 are the tours'. --seed: the simulator's noise drawn from N instead of each world's
// seed:, as agm explore --seed. --explorer: both is the two explorers, all (the default) those
// and the tour's row.)
#include "program_main.hpp"
#include "flat_explorer.hpp"

#include "agm/core/error.hpp"
#include "agm/explore/explorer.hpp"
#include "agm/sensor/beam_model.hpp"
#include "agm/sensor/scan_inserter.hpp"
#include "agm/sim/simulator.hpp"
#include "agm/sim/world_file.hpp"

#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

// When the map first covered 'share' of the reachable space, and the path driven by then (from
// the progress calls, every coverage sample).
struct FirstCover {
  double share = 0.99;
  double time = -1.0;
  double path = 0.0;
  std::function<void(const agm::explore::ExploreProgress&)> watch() {
    return [this](const agm::explore::ExploreProgress& p) {
      if (time >= 0.0 || p.coverage < share) return;
      time = p.sim_time;
      for (std::size_t i = 1; i < p.trail->size(); ++i) path += ((*p.trail)[i] - (*p.trail)[i - 1]).norm();
    };
  }
};

// One progress callback that feeds both covers.
std::function<void(const agm::explore::ExploreProgress&)> both(FirstCover& a, FirstCover& b) {
  return [first = a.watch(), second = b.watch()](const agm::explore::ExploreProgress& p) {
    first(p);
    second(p);
  };
}

// The run's last coverage, which ExploreLoop::run records after its last progress call (when
// the robot stops), fed to both covers: a map that first covers their share then (the maze's
// 100%, which its tour's map has too) reached it there.
void finishCovers(const agm::explore::ExploreResult& result, FirstCover& a, FirstCover& b) {
  const agm::explore::ExploreProgress last{result.sim_time_s, result.coverage, result.goals, agm::Pose2D(), &result.trail};
  a.watch()(last);
  b.watch()(last);
}

// A cover's "time, path", or "not reached".
std::string reachedAt(const FirstCover& cover) {
  char text[64] = "not reached";
  if (cover.time >= 0.0) std::snprintf(text, sizeof(text), "%.0f s, %.0f m", cover.time, cover.path);
  return text;
}

void printRow(const std::string& world, const std::string& explorer, const agm::explore::ExploreResult& r,
              const FirstCover& cover, const FirstCover* tour_cover) {
  std::printf("| %s | %s | %.2f%% | %zu | %s | %.0f s | %.0f m | %s | %s | %zu | %zu | %zu | %.0f | %.0f s |\n",
              world.c_str(), explorer.c_str(), 100.0 * r.coverage, r.collisions, r.finished ? "yes" : "no",
              r.sim_time_s, r.path_length_m, reachedAt(cover).c_str(), tour_cover ? reachedAt(*tour_cover).c_str() : "-", r.goals,
              r.replans, r.plans,
              r.plans == 0 ? 0.0 : static_cast<double>(r.expanded) / static_cast<double>(r.plans), r.wall_time_s);
  std::fflush(stdout);
}

// The world's own tour (its trajectory, followed as the world file says), every scan mapped into
// 'tree' at its true pose as the explorers map theirs, with the same coverage samples and
// contact count: what the "within 2x the tour's time" target compares against.
agm::explore::ExploreResult mapTheTour(const agm::sim::World& world, agm::AdaptiveGrid<9>& tree, double period,
                                       FirstCover& cover, FirstCover& tour_cover) {
  const double radius = world.robot.diameter / 2.0;
  const agm::explore::ReachableSpace reachable(world, tree.resolution(), radius);
  agm::InsertOptions insert;
  insert.no_return_free_length = world.lidar.range_max;
  agm::ScanInserter<agm::BeamModel> inserter(agm::BeamModel(), insert);
  const auto wall_start = std::chrono::steady_clock::now();
  agm::sim::Simulator simulator(world);
  agm::explore::ExploreResult result;
  std::vector<Eigen::Vector2d> trail;
  bool in_contact = false;
  double next_sample = 0.0;
  while (const std::optional<agm::ScanRecord> record = simulator.next()) {
    (void)inserter.insertScan(tree, record->true_pose, record->scan);
    const Eigen::Vector2d at = record->true_pose.position();
    if (trail.empty() || (at - trail.back()).norm() >= 0.1) trail.push_back(at);
    const bool contact = agm::explore::inContact(world, at, radius);
    result.collisions += contact && !in_contact;
    in_contact = contact;
    if (record->time >= next_sample) {
      next_sample += period;
      cover.watch()({record->time, reachable.coverage(tree), 0, record->true_pose, &trail});
    }
  }
  result.finished = true;
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.sim_time_s = simulator.time();
  result.path_length_m = simulator.distance();
  result.coverage = reachable.coverage(tree);
  if (trail.back() != simulator.truePose().position()) trail.push_back(simulator.truePose().position());
  const agm::explore::ExploreProgress last{result.sim_time_s, result.coverage, 0, simulator.truePose(), &trail};
  cover.watch()(last);
  tour_cover.share = result.coverage;
  tour_cover.watch()(last);
  return result;
}

int run(int argc, char** argv) {
  double resolution = 0.05;
  agm::explore::ExploreOptions options;
  options.max_time = 6000.0;
  std::vector<std::string> worlds;
  std::string explorer = "all";
  std::optional<std::uint64_t> seed;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> double {
      if (i + 1 >= argc) throw agm::Error(arg + ": expected a number");
      return agm::bench::numberArg(arg, argv[++i]);
    };
    if (arg == "--resolution") resolution = value();
    else if (arg == "--max-time") options.max_time = value();
    else if (arg == "--lookahead") options.follow_lookahead = value();
    else if (arg == "--turn-in-place") options.follow_turn_in_place = value();
    else if (arg == "--speed-gain") options.follow_speed_gain = value();
    else if (arg == "--turn-gain") options.follow_turn_gain = value();
    else if (arg == "--corner-cut") options.follow_corner_cut = value();
    else if (arg == "--seed" && i + 1 < argc) {
      const std::string text = argv[++i];
      std::uint64_t parsed = 0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), parsed);
      if (error != std::errc() || end != text.data() + text.size()) {
        throw agm::Error("--seed: expected a whole number from 0 to 18446744073709551615, got '" + text + "'");
      }
      seed = parsed;
    }
    else if (arg == "--explorer" && i + 1 < argc) explorer = argv[++i];
    else if (!arg.empty() && arg[0] == '-') throw agm::Error("unknown option '" + arg + "' (expected --resolution, --max-time, --lookahead, --turn-in-place, --speed-gain, --turn-gain, --corner-cut, --seed, --explorer)");
    else worlds.push_back(arg);
  }
  if (worlds.empty()) throw agm::Error("expected one or more world files");
  if (explorer != "tree" && explorer != "flat" && explorer != "tour" && explorer != "both" && explorer != "all") {
    throw agm::Error("--explorer: expected tree, flat, tour, both or all, got '" + explorer + "'");
  }
  const auto runs = [&explorer](const char* one) { return explorer == one || explorer == "all" || (explorer == "both" && std::string(one) != "tour"); };
  std::printf("| world | explorer | coverage | collisions | stopped by itself | simulated time | path | 99%% coverage at | "
              "the tour's coverage at | goals | replans | searches | mean expanded a search | wall time |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const std::string& file : worlds) {
    agm::sim::World world = agm::sim::loadWorld(file);
    if (seed) world.seed = *seed;
    agm::GridConfig config;
    config.origin = world.map.origin;
    config.size = world.map.size;
    config.resolution = resolution;
    // The explorers' rows say when they first mapped as much as the tour does, so the tour is
    // mapped (a few seconds) even when its row is not printed; a world without one has "-".
    FirstCover tour_cover;
    const bool toured = !world.trajectory.waypoints.empty();
    if (toured) {
      agm::AdaptiveGrid<9> tour_map(config);
      FirstCover cover;
      const auto result = mapTheTour(world, tour_map, options.coverage_period, cover, tour_cover);
      if (runs("tour")) printRow(world.name, "hand-written tour (mapped)", result, cover, nullptr);
    }
    agm::AdaptiveGrid<9> tree(config);
    if (runs("tree")) {
      FirstCover cover;
      FirstCover as_toured{tour_cover.share};
      const auto result = agm::explore::explore(world, tree, options, both(cover, as_toured));
      finishCovers(result, cover, as_toured);
      printRow(world.name, "tree N=9 (agm::explore)", result, cover, toured ? &as_toured : nullptr);
    }
    if (runs("flat")) {
      FirstCover cover;
      FirstCover as_toured{tour_cover.share};
      const auto result = agm::bench::exploreNearestFrontier(world, resolution, options, both(cover, as_toured));
      finishCovers(result, cover, as_toured);
      printRow(world.name, "flat nearest frontier", result, cover, toured ? &as_toured : nullptr);
    }
  }
  return 0;
}

}  // namespace

constexpr const char* kUsage =
    "agm_explore_compare: the tree-guided explorer against a nearest-frontier explorer on a flat grid, and the\n"
    "world's tour, in the same simulator; one Markdown row per explorer and world.\n\n"
    "  agm_explore_compare [--resolution 0.05] [--max-time 6000] [--lookahead 0.25] [--turn-in-place 0.1]\n"
    "                      [--speed-gain 3] [--turn-gain 5] [--corner-cut 0.03] [--seed N]\n"
    "                      [--explorer tree|flat|tour|both|all] WORLD.yaml...\n";

int main(int argc, char** argv) { return agm::bench::runProgram("agm_explore_compare", kUsage, argc, argv, run); }
