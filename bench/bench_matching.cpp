// Scan-to-map matching (agm::matching): one 400-beam scan matched against a map of the whole
// tour, from a guess 0.1 m and 3 degrees off the true pose, on each map type. The map is built
// once from the true poses; the timing covers matchScan alone (window read, pyramid, branch and
// bound, refinement); tree9_points adds what PoseTracker does after it, the refinement on the
// points of the tour's other scans (point_map.hpp; its map of points built once too, and the
// scan's own insertion into it, a few hash updates, not timed). The issue's
// target: at most 10 ms a scan on one core.
#include "agm/core/adaptive_grid.hpp"
#include "agm/core/angle.hpp"
#include "agm/core/uniform_grid.hpp"
#include "agm/matching/point_map.hpp"
#include "agm/matching/scan_matcher.hpp"
#include "agm/sensor/scan_inserter.hpp"
#include "map_runs.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace agm::bench {
namespace {

template <class Map>
const Map& truthMap(const Dataset& data, double resolution) {
  static const Map map = [&] {
    Map built(data.config(resolution));
    (void)insertAll(built, data);
    return built;
  }();
  return map;
}

// The returns of every other scan of the tour (the odd ones) at the true poses, as the tracker's
// point map holds them; the points variant refines only the even ones, so no scan is fitted to
// its own returns. (One map, of small_room's run: the only dataset this benchmark runs.)
const PointMap& truthPoints(const Dataset& data) {
  static const PointMap points = [&] {
    PointMap built;
    for (std::size_t i = 1; i < data.records.size(); i += 2) {
      const ScanRecord& record = data.records[i];
      built.add(record.true_pose, scanPoints(record.scan), PointMap::everywhere(), record.scan.mounting.position());
    }
    return built;
  }();
  return points;
}

template <class Map, bool kWithPoints = false>
void matchScans(benchmark::State& state, const char* name, double resolution) {
  const Dataset& data = dataset(name);
  const Map& map = truthMap<Map>(data, resolution);
  std::size_t i = 0, candidates = 0, points = 0, scans = 0;
  double error_sq = 0.0;
  for (auto _ : state) {
    const ScanRecord& record = data.records[kWithPoints ? i - i % 2 : i];
    i = (i + 7) % data.records.size();
    const Pose2D& truth = record.true_pose;
    const Pose2D guess{truth.x + 0.1, truth.y - 0.08, truth.theta + radians(3.0)};
    MatchResult result = matchScan(map, record.scan, guess);
    if constexpr (kWithPoints) {
      if (result.found) result.pose = refineOnPoints(truthPoints(data), scanPoints(record.scan), result.pose, PointRefineOptions(),
                                     record.scan.mounting.position()).pose;
    }
    benchmark::DoNotOptimize(result.pose);
    candidates += result.candidates;
    points += result.points;
    error_sq += std::pow(result.pose.x - truth.x, 2) + std::pow(result.pose.y - truth.y, 2);
    ++scans;
  }
  const double n = static_cast<double>(std::max<std::size_t>(scans, 1));
  state.counters["scans_per_s"] = benchmark::Counter(static_cast<double>(scans), benchmark::Counter::kIsRate);
  state.counters["points"] = static_cast<double>(points) / n;
  state.counters["candidates"] = static_cast<double>(candidates) / n;
  state.counters["rms_error_m"] = std::sqrt(error_sq / n);
}

}  // namespace
}  // namespace agm::bench

// One capture per map type: the same scans, the same guesses.
namespace {
void matchTree9(benchmark::State& state) { agm::bench::matchScans<agm::AdaptiveGrid<9>>(state, "small_room", 0.05); }
void matchTree4(benchmark::State& state) { agm::bench::matchScans<agm::AdaptiveGrid<4>>(state, "small_room", 0.05); }
void matchUniform(benchmark::State& state) { agm::bench::matchScans<agm::UniformGrid>(state, "small_room", 0.05); }
void matchTree9Points(benchmark::State& state) {
  agm::bench::matchScans<agm::AdaptiveGrid<9>, true>(state, "small_room", 0.05);
}
}  // namespace
BENCHMARK(matchTree9)->Name("match_small_room_0.05/tree9")->Unit(benchmark::kMillisecond);
BENCHMARK(matchTree4)->Name("match_small_room_0.05/tree4")->Unit(benchmark::kMillisecond);
BENCHMARK(matchUniform)->Name("match_small_room_0.05/uniform")->Unit(benchmark::kMillisecond);
BENCHMARK(matchTree9Points)->Name("match_small_room_0.05/tree9_points")->Unit(benchmark::kMillisecond);
