// Path planning on the built maps: planPath on both trees against the flat 8-connected A*
// (flat_astar.hpp), the same queries, the same clearance (the robot's radius) and smoothing.
// Counters per query: path length, expanded nodes, found paths; time per query is the
// benchmark's time divided by 'queries'. The flat planner's map-wide clearance precomputation
// is reported apart ('setup_s'), not in its query time. nearest*: the nearest of several goals
// (planPathToNearest against one planPath a goal).
#include "flat_astar.hpp"
#include "map_runs.hpp"

#include "agm/planning/plan_path.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace agm::bench {
namespace {

constexpr int kQueries = 8;

double radiusOf(const Dataset& data) { return data.robot_size / 2.0; }

struct FlatSetup {
  std::unique_ptr<FlatPlanner> planner;
  double seconds = 0.0;
};

const FlatSetup& flatPlanner(const std::string& name, double resolution) {
  static std::map<std::pair<std::string, double>, FlatSetup> cache;
  FlatSetup& slot = cache[{name, resolution}];
  if (!slot.planner) {
    const auto begin = std::chrono::steady_clock::now();
    slot.planner = std::make_unique<FlatPlanner>(builtUniform(name, resolution), radiusOf(dataset(name)));
    slot.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  }
  return slot;
}

// Start and goal pairs at least a third of the map apart, both clear free positions in the
// flat grid and in both trees, the same for every planner of one dataset.
const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& queries(const std::string& name, double resolution) {
  static std::map<std::pair<std::string, double>, std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>> cache;
  auto& slot = cache[{name, resolution}];
  if (!slot.empty()) return slot;
  const Dataset& data = dataset(name);
  const UniformGrid& flat = builtUniform(name, resolution);
  const FlatPlanner& planner = *flatPlanner(name, resolution).planner;
  const planning::Clearance<9> tree9(builtTree<9>(name, resolution), {radiusOf(data), false});
  const planning::Clearance<4> tree4(builtTree<4>(name, resolution), {radiusOf(data), false});
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto clearPoint = [&](const Eigen::Vector2d& p) {
    return flat.occupancy(p) == Occupancy::Free && tree9.map().occupancy(p) == Occupancy::Free &&
           tree4.map().occupancy(p) == Occupancy::Free && planner.pointClear(p) && tree9.pointClear(p) &&
           tree4.pointClear(p);
  };
  const double apart = std::max(data.size.x(), data.size.y()) / 3.0;
  for (int tries = 0; tries < 200000 && static_cast<int>(slot.size()) < kQueries; ++tries) {
    const Eigen::Vector2d a = data.origin + Eigen::Vector2d(u(rng) * data.size.x(), u(rng) * data.size.y());
    const Eigen::Vector2d b = data.origin + Eigen::Vector2d(u(rng) * data.size.x(), u(rng) * data.size.y());
    if ((a - b).norm() < apart || !clearPoint(a) || !clearPoint(b)) continue;
    slot.emplace_back(a, b);
  }
  return slot;
}

struct Totals {
  double length = 0.0;
  double expanded = 0.0;
  int found = 0;
  int collisions = 0;
};

// Counts a found path: its length, and its segments the flat grid's own clearance refuses.
void addFound(Totals& totals, const planning::PlanResult& path, const FlatPlanner& check) {
  ++totals.found;
  totals.length += path.length;
  for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
    totals.collisions += !check.segmentClear(path.waypoints[i - 1], path.waypoints[i]);
  }
}

void report(benchmark::State& state, const Totals& totals, std::size_t count) {
  const double found = std::max(1, totals.found);
  state.counters["queries"] = static_cast<double>(count);
  state.counters["found"] = totals.found;
  state.counters["length_m"] = totals.length / found;
  state.counters["expanded"] = totals.expanded / static_cast<double>(std::max<std::size_t>(1, count));
  state.counters["collisions"] = totals.collisions;
  state.counters["s_per_query"] = benchmark::Counter(
      static_cast<double>(count), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <int N>
void planTree(benchmark::State& state, const std::string& name, double resolution) {
  const AdaptiveGrid<N>& map = builtTree<N>(name, resolution);
  const auto& pairs = queries(name, resolution);
  const FlatPlanner& check = *flatPlanner(name, resolution).planner;
  planning::PlanOptions options;
  options.radius = radiusOf(dataset(name));
  Totals totals;
  for (auto _ : state) {
    totals = Totals();
    for (const auto& [start, goal] : pairs) {
      const planning::PlanResult result = planning::planPath(map, start, goal, options);
      totals.expanded += static_cast<double>(result.expanded);
      if (result.ok()) addFound(totals, result, check);
    }
  }
  report(state, totals, pairs.size());
}

void planFlat(benchmark::State& state, const std::string& name, double resolution) {
  const FlatSetup& setup = flatPlanner(name, resolution);
  const auto& pairs = queries(name, resolution);
  Totals totals;
  for (auto _ : state) {
    totals = Totals();
    for (const auto& [start, goal] : pairs) {
      const FlatPlanResult result = setup.planner->plan(start, goal);
      totals.expanded += static_cast<double>(result.expanded);
      if (!result.found) continue;
      ++totals.found;
      totals.length += result.length;
    }
  }
  report(state, totals, pairs.size());
  state.counters["setup_s"] = setup.seconds;
}

// The nearest of several goals, as an explorer asks for it: from each query's start, the 8
// queries' goals, by one planPathToNearest ('one_search') or by one planPath a goal keeping the
// shortest. Counters as above, per start; 'length_m' is the path to the goal each picks.
template <int N>
void nearestTree(benchmark::State& state, const std::string& name, double resolution, bool one_search) {
  const AdaptiveGrid<N>& map = builtTree<N>(name, resolution);
  const auto& pairs = queries(name, resolution);
  const FlatPlanner& check = *flatPlanner(name, resolution).planner;
  std::vector<Eigen::Vector2d> goals;
  for (const auto& pair : pairs) goals.push_back(pair.second);
  planning::PlanOptions options;
  options.radius = radiusOf(dataset(name));
  Totals totals;
  for (auto _ : state) {
    totals = Totals();
    for (const auto& pair : pairs) {
      const Eigen::Vector2d& start = pair.first;
      planning::PlanResult best;
      if (one_search) {
        best = planning::planPathToNearest(map, start, goals, options);
        totals.expanded += static_cast<double>(best.expanded);
      } else {
        for (const Eigen::Vector2d& goal : goals) {
          planning::PlanResult result = planning::planPath(map, start, goal, options);
          totals.expanded += static_cast<double>(result.expanded);
          if (result.ok() && (!best.ok() || result.length < best.length)) best = std::move(result);
        }
      }
      if (best.ok()) addFound(totals, best, check);
    }
  }
  report(state, totals, pairs.size());
}

void nearestOneSearch9(benchmark::State& s, const std::string& n, double r) { nearestTree<9>(s, n, r, true); }
void nearestEachGoal9(benchmark::State& s, const std::string& n, double r) { nearestTree<9>(s, n, r, false); }

void planTree9(benchmark::State& s, const std::string& n, double r) { planTree<9>(s, n, r); }
void planTree4(benchmark::State& s, const std::string& n, double r) { planTree<4>(s, n, r); }

#define AGM_PLANNING_BENCHMARKS(NAME, RES_NAME, RES)                                       \
  BENCHMARK_CAPTURE(planFlat, NAME##_##RES_NAME, #NAME, RES)->Unit(benchmark::kMillisecond);  \
  BENCHMARK_CAPTURE(planTree9, NAME##_##RES_NAME, #NAME, RES)->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(planTree4, NAME##_##RES_NAME, #NAME, RES)->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(nearestEachGoal9, NAME##_##RES_NAME, #NAME, RES)->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(nearestOneSearch9, NAME##_##RES_NAME, #NAME, RES)->Unit(benchmark::kMillisecond)

AGM_PLANNING_BENCHMARKS(small_room, 5cm, 0.05);
AGM_PLANNING_BENCHMARKS(office50, 5cm, 0.05);
AGM_PLANNING_BENCHMARKS(warehouse, 5cm, 0.05);
AGM_PLANNING_BENCHMARKS(willow_garage, 5cm, 0.05);
AGM_PLANNING_BENCHMARKS(intel, 5cm, 0.05);

}  // namespace
}  // namespace agm::bench
