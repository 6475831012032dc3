// Insertion: every map type takes the same recorded scans; time for the whole dataset, beams
// per second, and what the map then holds (bytes in memory and on disk, nodes, leaves,
// agreement with the flat grid) as counters.
#include "map_runs.hpp"

#include <benchmark/benchmark.h>

namespace agm::bench {
namespace {

void setCommonCounters(benchmark::State& state, const Dataset& data) {
  state.counters["beams_per_s"] = benchmark::Counter(
      static_cast<double>(data.beams), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["scans"] = static_cast<double>(data.records.size());
}

// The honest baseline (textbook_grid.hpp). Its cell steps are counted as UniformGrid's walk
// counts them (the same cells), so ns_per_cell_step compares like with like.
void insertTextbook(benchmark::State& state, const std::string& name, double resolution) {
  const Dataset& data = dataset(name);
  const TextbookShape shape = textbookShape(data, resolution);
  for (auto _ : state) {
    TextbookGrid map(shape);
    insertAll(map, data);
    benchmark::DoNotOptimize(map.logOdds(0, 0));
  }
  setCommonCounters(state, data);
  UniformGrid counted(data.config(resolution));
  const InsertStats stats = insertAll(counted, data);
  state.counters["cell_steps"] = static_cast<double>(stats.ray_steps);
  state.counters["s_per_cell_step"] = benchmark::Counter(
      static_cast<double>(stats.ray_steps), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["memory_bytes"] = static_cast<double>(counted.cellCount() * sizeof(float));
  state.counters["mark_bytes"] = static_cast<double>(counted.cellCount());
}

void insertUniform(benchmark::State& state, const std::string& name, double resolution) {
  const Dataset& data = dataset(name);
  const GridConfig config = data.config(resolution);
  InsertStats stats;
  for (auto _ : state) {
    UniformGrid map(config);
    stats = insertAll(map, data);
    benchmark::DoNotOptimize(stats);
  }
  setCommonCounters(state, data);
  state.counters["cell_steps"] = static_cast<double>(stats.ray_steps);
  state.counters["s_per_cell_step"] = benchmark::Counter(
      static_cast<double>(stats.ray_steps), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  const UniformGrid& map = builtUniform(name, resolution);
  state.counters["resolution_m"] = map.resolution();
  state.counters["memory_bytes"] = static_cast<double>(map.memoryBytes());
  state.counters["cells"] = static_cast<double>(map.cellCount());
  state.counters["file_raw_bytes"] = static_cast<double>(uniformRawBytes(map));
  state.counters["file_pgm_bytes"] = static_cast<double>(uniformPgmBytes(map));
  state.counters["agreement"] = 1.0;
}

template <int N>
void insertTree(benchmark::State& state, const std::string& name, double resolution) {
  const Dataset& data = dataset(name);
  const GridConfig config = data.config(resolution);
  std::size_t as_built = 0;
  InsertStats stats;
  for (auto _ : state) {
    AdaptiveGrid<N> map(config);
    stats = insertAll(map, data);
    as_built = map.memoryBytes();
    benchmark::DoNotOptimize(stats);
  }
  setCommonCounters(state, data);
  state.counters["ray_steps"] = static_cast<double>(stats.ray_steps);
  state.counters["cell_updates"] = static_cast<double>(stats.cell_updates);
  state.counters["cells_changed"] = static_cast<double>(stats.cells_updated);
  state.counters["leaves_split"] = static_cast<double>(stats.leaves_split);
  const AdaptiveGrid<N>& map = builtTree<N>(name, resolution);  // Compacted.
  const FileSizes files = agmFileSizes(map);
  state.counters["resolution_m"] = map.resolution();
  state.counters["memory_bytes"] = static_cast<double>(as_built);
  state.counters["memory_compacted_bytes"] = static_cast<double>(map.memoryBytes());
  state.counters["nodes"] = static_cast<double>(map.nodeCount());
  state.counters["leaves"] = static_cast<double>(map.leafCount());
  state.counters["depth"] = map.depth();
  state.counters["file_lossless_bytes"] = static_cast<double>(files.lossless);
  state.counters["file_ml_bytes"] = static_cast<double>(files.max_likelihood);
  state.counters["agreement"] = agreementWith(
      builtUniform(name, resolution), [&](CellKey key, const Eigen::Vector2d&) { return map.occupancy(key); });
}

void insertTree9(benchmark::State& state, const std::string& name, double resolution) {
  insertTree<9>(state, name, resolution);
}
void insertTree4(benchmark::State& state, const std::string& name, double resolution) {
  insertTree<4>(state, name, resolution);
}

void insertOctomap(benchmark::State& state, const std::string& name, double resolution) {
  const Dataset& data = dataset(name);
  const double cell = data.config(resolution).resolution;
  for (auto _ : state) {
    OctomapSlice map(cell);
    insertAll(map, data);
    benchmark::DoNotOptimize(map.nodeCount());
  }
  setCommonCounters(state, data);
  const OctomapSlice& map = builtOctomap(name, resolution);
  state.counters["resolution_m"] = cell;
  state.counters["memory_bytes"] = static_cast<double>(map.memoryBytes());
  state.counters["nodes"] = static_cast<double>(map.nodeCount());
  state.counters["leaves"] = static_cast<double>(map.leafCount());
  state.counters["file_bt_bytes"] = static_cast<double>(map.binaryBytes());
  state.counters["file_ot_bytes"] = static_cast<double>(map.fullBytes());
  state.counters["agreement"] = agreementWith(
      builtUniform(name, resolution), [&](CellKey, const Eigen::Vector2d& c) { return map.occupancy(c.x(), c.y()); });
}

// Each dataset at the paper's resolution (0: half the robot, 0.206 m on 50 m) and at 5 cm.
#define AGM_INSERT_BENCHMARKS(NAME)                                                              \
  BENCHMARK_CAPTURE(insertTextbook, NAME##_paper, #NAME, 0.0)->Unit(benchmark::kMillisecond);    \
  BENCHMARK_CAPTURE(insertUniform, NAME##_paper, #NAME, 0.0)->Unit(benchmark::kMillisecond);     \
  BENCHMARK_CAPTURE(insertTree9, NAME##_paper, #NAME, 0.0)->Unit(benchmark::kMillisecond);     \
  BENCHMARK_CAPTURE(insertTree4, NAME##_paper, #NAME, 0.0)->Unit(benchmark::kMillisecond);     \
  BENCHMARK_CAPTURE(insertOctomap, NAME##_paper, #NAME, 0.0)->Unit(benchmark::kMillisecond);     \
  BENCHMARK_CAPTURE(insertTextbook, NAME##_5cm, #NAME, 0.05)->Unit(benchmark::kMillisecond);     \
  BENCHMARK_CAPTURE(insertUniform, NAME##_5cm, #NAME, 0.05)->Unit(benchmark::kMillisecond);      \
  BENCHMARK_CAPTURE(insertTree9, NAME##_5cm, #NAME, 0.05)->Unit(benchmark::kMillisecond);      \
  BENCHMARK_CAPTURE(insertTree4, NAME##_5cm, #NAME, 0.05)->Unit(benchmark::kMillisecond);      \
  BENCHMARK_CAPTURE(insertOctomap, NAME##_5cm, #NAME, 0.05)->Unit(benchmark::kMillisecond)

AGM_INSERT_BENCHMARKS(small_room);
AGM_INSERT_BENCHMARKS(office50);
AGM_INSERT_BENCHMARKS(intel);
AGM_INSERT_BENCHMARKS(freiburg079);
AGM_INSERT_BENCHMARKS(aces);
AGM_INSERT_BENCHMARKS(campus);

}  // namespace
}  // namespace agm::bench
