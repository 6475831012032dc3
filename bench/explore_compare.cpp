// agm_explore_compare: the tree-guided explorer (agm::explore on AdaptiveGrid<9>) against the
// nearest-frontier baseline on a flat grid (flat_explorer.hpp), in the same simulator with the
// same options, world by world; prints one Markdown row per explorer and world.
//
//   agm_explore_compare [--resolution 0.05] [--max-time 6000] [--lookahead 0.25] [--turn-in-place 0.1]
//                       [--explorer tree|flat|both] WORLD.yaml...
// (--lookahead, --turn-in-place: the follower's, ExploreOptions::follow_lookahead and
// follow_turn_in_place; a lookahead of 0 heads straight for each waypoint.)
#include "program_main.hpp"
#include "flat_explorer.hpp"

#include "agm/core/error.hpp"
#include "agm/explore/explorer.hpp"
#include "agm/sim/world_file.hpp"

#include <cstdio>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace {

// When the map first covered 99% of the reachable space, and the path driven by then (from the
// progress calls, every coverage sample).
struct FirstCover {
  double time = -1.0;
  double path = 0.0;
  std::function<void(const agm::explore::ExploreProgress&)> watch() {
    return [this](const agm::explore::ExploreProgress& p) {
      if (time >= 0.0 || p.coverage < 0.99) return;
      time = p.sim_time;
      for (std::size_t i = 1; i < p.trail->size(); ++i) path += ((*p.trail)[i] - (*p.trail)[i - 1]).norm();
    };
  }
};

void printRow(const std::string& world, const std::string& explorer, const agm::explore::ExploreResult& r,
              const FirstCover& cover) {
  char reached[64] = "not reached";
  if (cover.time >= 0.0) std::snprintf(reached, sizeof(reached), "%.0f s, %.0f m", cover.time, cover.path);
  std::printf("| %s | %s | %.2f%% | %zu | %s | %.0f s | %.0f m | %s | %zu | %zu | %zu | %.0f | %.0f s |\n",
              world.c_str(), explorer.c_str(), 100.0 * r.coverage, r.collisions, r.finished ? "yes" : "no",
              r.sim_time_s, r.path_length_m, reached, r.goals, r.replans, r.plans,
              r.plans == 0 ? 0.0 : static_cast<double>(r.expanded) / static_cast<double>(r.plans), r.wall_time_s);
  std::fflush(stdout);
}

int run(int argc, char** argv) {
  double resolution = 0.05;
  agm::explore::ExploreOptions options;
  options.max_time = 6000.0;
  std::vector<std::string> worlds;
  std::string explorer = "both";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> double {
      if (i + 1 >= argc) throw agm::Error(arg + ": expected a number");
      return std::stod(argv[++i]);
    };
    if (arg == "--resolution") resolution = value();
    else if (arg == "--max-time") options.max_time = value();
    else if (arg == "--lookahead") options.follow_lookahead = value();
    else if (arg == "--turn-in-place") options.follow_turn_in_place = value();
    else if (arg == "--explorer" && i + 1 < argc) explorer = argv[++i];
    else if (!arg.empty() && arg[0] == '-') throw agm::Error("unknown option '" + arg + "' (expected --resolution, --max-time, --lookahead, --turn-in-place, --explorer)");
    else worlds.push_back(arg);
  }
  if (worlds.empty()) throw agm::Error("expected one or more world files");
  if (explorer != "tree" && explorer != "flat" && explorer != "both") {
    throw agm::Error("--explorer: expected tree, flat or both, got '" + explorer + "'");
  }
  std::printf("| world | explorer | coverage | collisions | stopped by itself | simulated time | path | 99%% coverage at | "
              "goals | replans | searches | mean expanded a search | wall time |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const std::string& file : worlds) {
    const agm::sim::World world = agm::sim::loadWorld(file);
    agm::GridConfig config;
    config.origin = world.map.origin;
    config.size = world.map.size;
    config.resolution = resolution;
    agm::AdaptiveGrid<9> tree(config);
    if (explorer != "flat") {
      FirstCover cover;
      const auto result = agm::explore::explore(world, tree, options, cover.watch());
      printRow(world.name, "tree N=9 (agm::explore)", result, cover);
    }
    if (explorer != "tree") {
      FirstCover cover;
      const auto result = agm::bench::exploreNearestFrontier(world, resolution, options, cover.watch());
      printRow(world.name, "flat nearest frontier", result, cover);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return agm::bench::runProgram("agm_explore_compare", argc, argv, run); }
