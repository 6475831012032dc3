// Queries on the built maps: random point look-ups, a scan's worth of nearby points through
// the tree's accessor, and castRay.
#include "map_runs.hpp"
#include "agm/core/angle.hpp"

#include "agm/sensor/cast_ray.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <optional>
#include <random>
#include <vector>

namespace agm::bench {
namespace {

constexpr std::size_t kPoints = 1 << 16;

std::vector<Eigen::Vector2d> randomPoints(const Dataset& data) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector2d> points(kPoints);
  for (auto& p : points) p = data.origin + Eigen::Vector2d(u(rng) * data.size.x(), u(rng) * data.size.y());
  return points;
}

// The end points of a few consecutive scans, in beam order: the access pattern of scan
// matching and of rendering a local window.
std::vector<Eigen::Vector2d> scanPoints(const Dataset& data) {
  std::vector<Eigen::Vector2d> points;
  for (std::size_t r = data.records.size() / 2; r < data.records.size() && points.size() < kPoints; ++r) {
    const ScanRecord& record = data.records[r];
    const Pose2D sensor = record.true_pose.compose(record.scan.mounting);
    for (std::size_t i = 0; i < record.scan.size(); ++i) {
      const double range = std::min<double>(record.scan.ranges[i], record.scan.range_max);
      if (!(range > 0.0)) continue;
      const double a = sensor.theta + record.scan.angle(i);
      points.push_back(sensor.position() + range * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
  }
  return points;
}

template <class Map>
void lookups(benchmark::State& state, const Map& map, const std::vector<Eigen::Vector2d>& points) {
  std::vector<CellKey> keys;
  for (const auto& p : points) keys.push_back(map.lattice().keyAt(p));
  for (auto _ : state) {
    int occupied = 0;
    for (const CellKey& key : keys) occupied += map.occupancy(key) == Occupancy::Occupied;
    benchmark::DoNotOptimize(occupied);
  }
  state.counters["lookups_per_s"] = benchmark::Counter(static_cast<double>(keys.size()),
                                                       benchmark::Counter::kIsIterationInvariantRate);
}

template <int N>
void accessorLookups(benchmark::State& state, const AdaptiveGrid<N>& map,
                     const std::vector<Eigen::Vector2d>& points) {
  std::vector<CellKey> keys;
  for (const auto& p : points) keys.push_back(map.lattice().keyAt(p));
  for (auto _ : state) {
    auto accessor = map.accessor();
    int occupied = 0;
    for (const CellKey& key : keys) occupied += accessor.occupancy(key) == Occupancy::Occupied;
    benchmark::DoNotOptimize(occupied);
  }
  state.counters["lookups_per_s"] = benchmark::Counter(static_cast<double>(keys.size()),
                                                       benchmark::Counter::kIsIterationInvariantRate);
}

// Rays from a sample of the data's poses in random directions, 8 m long.
using Rays = std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>;  // Origin, unit direction.
Rays castRaySample(const Dataset& data) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  Rays rays;
  for (std::size_t r = 0; r < data.records.size() && rays.size() < 4096; r += 1 + data.records.size() / 64) {
    for (int i = 0; i < 64; ++i) {
      const double a = angle(rng);
      rays.emplace_back(data.records[r].true_pose.position(), Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
  }
  return rays;
}
constexpr double kCastRange = 8.0;

// Times 'cast(origin, direction)', the distance to the first occupied cell or nullopt, on 'rays'.
template <class Cast>
void timeCasts(benchmark::State& state, const Rays& rays, Cast&& cast) {
  for (auto _ : state) {
    double total = 0.0;
    for (const auto& [origin, direction] : rays) {
      const std::optional<double> hit = cast(origin, direction);
      total += hit ? *hit : kCastRange;
    }
    benchmark::DoNotOptimize(total);
  }
  state.counters["rays_per_s"] = benchmark::Counter(static_cast<double>(rays.size()),
                                                    benchmark::Counter::kIsIterationInvariantRate);
}
// castRay on an agm map.
template <class Map>
void castRays(benchmark::State& state, const Map& map, const Dataset& data) {
  timeCasts(state, castRaySample(data), [&](const Eigen::Vector2d& origin, const Eigen::Vector2d& direction) {
    const auto hit = castRay(map, origin, direction, kCastRange);
    return hit ? std::optional<double>(hit->distance) : std::nullopt;
  });
}

// The textbook grid's answers checked against agm's UniformGrid fed the same scans, outside the
// timed loop: a baseline that answered something else would not be a baseline. The two grids
// round a few cells differently (float log-odds against agm's quantised steps, and walks that
// part at exact lattice corners), so 99% must agree; the share is the counter 'agreement'.
void checkAgreement(benchmark::State& state, std::size_t agreeing, std::size_t total) {
  const double share = total == 0 ? 1.0 : static_cast<double>(agreeing) / static_cast<double>(total);
  state.counters["agreement"] = share;
  if (share < 0.99) state.SkipWithError("the textbook grid disagrees with UniformGrid on more than 1% of the queries");
}

// The textbook grid's look-ups of 'points', as every map's are timed: each point's cell worked
// out beforehand, the bounds test in the loop. Checked against UniformGrid's.
void textbookLookups(benchmark::State& state, const std::string& name, double resolution,
                     const std::vector<Eigen::Vector2d>& points) {
  const TextbookGrid& grid = builtTextbook(name, resolution);
  const UniformGrid& reference = builtUniform(name, resolution);
  std::vector<std::pair<int, int>> cells;
  std::size_t agreeing = 0;
  for (const Eigen::Vector2d& p : points) {
    int x = 0, y = 0;
    grid.cellOf(p.x(), p.y(), x, y);
    cells.emplace_back(x, y);
    agreeing += grid.classAt(x, y) == static_cast<int>(reference.occupancy(reference.lattice().keyAt(p)));
  }
  checkAgreement(state, agreeing, cells.size());
  for (auto _ : state) {
    int occupied = 0;
    for (const auto& [x, y] : cells) occupied += grid.classAt(x, y) == 2;
    benchmark::DoNotOptimize(occupied);
  }
  state.counters["lookups_per_s"] = benchmark::Counter(static_cast<double>(cells.size()),
                                                       benchmark::Counter::kIsIterationInvariantRate);
}
void pointTextbook(benchmark::State& state, const std::string& name, double resolution) {
  textbookLookups(state, name, resolution, randomPoints(dataset(name)));
}
void scanTextbook(benchmark::State& state, const std::string& name, double resolution) {
  textbookLookups(state, name, resolution, scanPoints(dataset(name)));
}
void castTextbook(benchmark::State& state, const std::string& name, double resolution) {
  const TextbookGrid& grid = builtTextbook(name, resolution);
  const UniformGrid& reference = builtUniform(name, resolution);
  auto cast = [&](const Eigen::Vector2d& origin, const Eigen::Vector2d& direction) {
    return grid.castRay(origin.x(), origin.y(), direction.x(), direction.y(), kCastRange);
  };
  const Rays rays = castRaySample(dataset(name));
  std::size_t agreeing = 0;
  for (const auto& [origin, direction] : rays) {
    // Not through 'cast': called from two places, the compiler stopped inlining the grid's
    // castRay into the timed loop (3.9 M rays a second on office50 at 5 cm instead of 4.8 M).
    const std::optional<double> mine = grid.castRay(origin.x(), origin.y(), direction.x(), direction.y(), kCastRange);
    const auto theirs = castRay(reference, origin, direction, kCastRange);
    agreeing += mine.has_value() == theirs.has_value() &&
                (!mine || std::abs(*mine - theirs->distance) <= 1.5 * reference.resolution());
  }
  checkAgreement(state, agreeing, rays.size());
  timeCasts(state, rays, cast);
}

void pointUniform(benchmark::State& state, const std::string& name, double resolution) {
  lookups(state, builtUniform(name, resolution), randomPoints(dataset(name)));
}
template <int N>
void pointTree(benchmark::State& state, const std::string& name, double resolution) {
  lookups(state, builtTree<N>(name, resolution), randomPoints(dataset(name)));
}
void scanUniform(benchmark::State& state, const std::string& name, double resolution) {
  lookups(state, builtUniform(name, resolution), scanPoints(dataset(name)));
}
template <int N>
void scanTreeAccessor(benchmark::State& state, const std::string& name, double resolution) {
  accessorLookups(state, builtTree<N>(name, resolution), scanPoints(dataset(name)));
}
void castUniform(benchmark::State& state, const std::string& name, double resolution) {
  castRays(state, builtUniform(name, resolution), dataset(name));
}
template <int N>
void castTree(benchmark::State& state, const std::string& name, double resolution) {
  castRays(state, builtTree<N>(name, resolution), dataset(name));
}

void pointTree9(benchmark::State& s, const std::string& n, double r) { pointTree<9>(s, n, r); }
void pointTree4(benchmark::State& s, const std::string& n, double r) { pointTree<4>(s, n, r); }
void scanTree9Accessor(benchmark::State& s, const std::string& n, double r) { scanTreeAccessor<9>(s, n, r); }
void scanTree4Accessor(benchmark::State& s, const std::string& n, double r) { scanTreeAccessor<4>(s, n, r); }
void castTree9(benchmark::State& s, const std::string& n, double r) { castTree<9>(s, n, r); }
void castTree4(benchmark::State& s, const std::string& n, double r) { castTree<4>(s, n, r); }

#define AGM_QUERY_BENCHMARKS(NAME, RES_NAME, RES)                   \
  BENCHMARK_CAPTURE(pointTextbook, NAME##_##RES_NAME, #NAME, RES);   \
  BENCHMARK_CAPTURE(scanTextbook, NAME##_##RES_NAME, #NAME, RES);    \
  BENCHMARK_CAPTURE(castTextbook, NAME##_##RES_NAME, #NAME, RES);    \
  BENCHMARK_CAPTURE(pointUniform, NAME##_##RES_NAME, #NAME, RES);    \
  BENCHMARK_CAPTURE(pointTree9, NAME##_##RES_NAME, #NAME, RES);    \
  BENCHMARK_CAPTURE(pointTree4, NAME##_##RES_NAME, #NAME, RES);    \
  BENCHMARK_CAPTURE(scanUniform, NAME##_##RES_NAME, #NAME, RES);     \
  BENCHMARK_CAPTURE(scanTree9Accessor, NAME##_##RES_NAME, #NAME, RES); \
  BENCHMARK_CAPTURE(scanTree4Accessor, NAME##_##RES_NAME, #NAME, RES); \
  BENCHMARK_CAPTURE(castUniform, NAME##_##RES_NAME, #NAME, RES);     \
  BENCHMARK_CAPTURE(castTree9, NAME##_##RES_NAME, #NAME, RES);     \
  BENCHMARK_CAPTURE(castTree4, NAME##_##RES_NAME, #NAME, RES)

AGM_QUERY_BENCHMARKS(small_room, 5cm, 0.05);
AGM_QUERY_BENCHMARKS(office50, 5cm, 0.05);
AGM_QUERY_BENCHMARKS(office50, paper, 0.0);
AGM_QUERY_BENCHMARKS(intel, 5cm, 0.05);
AGM_QUERY_BENCHMARKS(freiburg079, 5cm, 0.05);
AGM_QUERY_BENCHMARKS(aces, 5cm, 0.05);

}  // namespace
}  // namespace agm::bench
