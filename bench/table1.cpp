// agm_table1: the paper's Table 1 (storage and build time, uniform grid against adaptive map)
// for a world, with the textbook flat grid (the baseline of every ratio: bench/README.md),
// agm's maps and OctoMap's slice fed the same scans, timed side by side in one run (median of
// --repeats runs each), plus a plot of the figures.
//
//   agm_table1 [--world worlds/office50.yaml] [--resolution 0.05] [--repeats 3] [--out DIR]

#include "program_main.hpp"
#include "agm/io/atomic_file.hpp"
#include "agm/io/map_image.hpp"
#include "agm/mapping/report.hpp"
#include "map_runs.hpp"

#include <algorithm>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

namespace {

using agm::bench::Dataset;

// The median CPU time of 'repeats' builds (CPU, not wall, time: the machine is shared, and a
// build is one thread).
template <class Build>
double medianSeconds(int repeats, Build&& build) {
  std::vector<double> times;
  for (int i = 0; i < repeats; ++i) {
    const std::clock_t start = std::clock();
    build();
    times.push_back(static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC);
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

template <int N>
agm::mapping::MapFigures treeRow(const std::string& label, const Dataset& data, const agm::GridConfig& config,
                            const agm::UniformGrid& uniform, int repeats) {
  agm::mapping::MapFigures row;
  row.label = label;
  row.build_seconds = medianSeconds(repeats, [&] {
    agm::AdaptiveGrid<N> map(config);
    agm::bench::insertAll(map, data);
  });
  agm::AdaptiveGrid<N> map(config);
  agm::bench::insertAll(map, data);
  map.compact();
  const auto files = agm::bench::agmFileSizes(map);
  row.memory_bytes = map.memoryBytes();
  row.file_bytes = files.lossless;
  row.ml_file_bytes = files.max_likelihood;
  row.nodes = map.nodeCount();
  row.leaves = map.leafCount();
  row.depth = map.depth();
  row.agreement = agm::agreementWith(uniform, [&](agm::CellKey key, const Eigen::Vector2d&) {
    return map.occupancy(key);
  });
  return row;
}

int run(int argc, char** argv) {
  std::string world = AGM_SOURCE_DIR "/worlds/office50.yaml";
  std::string out_dir;
  double resolution = 0.05;
  int repeats = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw agm::Error(arg + ": expected a value");
      return argv[++i];
    };
    if (arg == "--world") world = value();
    else if (arg == "--resolution") resolution = agm::bench::numberArg(arg, value());
    else if (arg == "--repeats") repeats = static_cast<int>(std::clamp(agm::bench::numberArg(arg, value()), 1.0, 1000.0));
    else if (arg == "--out") out_dir = value();
    else throw agm::Error("unknown option '" + arg + "' (expected --world, --resolution, --repeats, --out)");
  }
  const Dataset data = agm::bench::simulatedDataset(world);
  const agm::GridConfig config = data.config(resolution);

  std::vector<agm::mapping::MapFigures> rows;
  agm::mapping::MapFigures textbook_row;
  textbook_row.label = "textbook flat grid";
  const agm::bench::TextbookShape textbook_shape = agm::bench::textbookShape(data, resolution);
  textbook_row.build_seconds = medianSeconds(repeats, [&] {
    agm::bench::TextbookGrid map(textbook_shape);
    agm::bench::insertAll(map, data);
  });
  textbook_row.memory_bytes = agm::bench::TextbookGrid(textbook_shape).cellBytes();
  agm::mapping::MapFigures uniform_row;
  uniform_row.label = "UniformGrid";
  uniform_row.build_seconds = medianSeconds(repeats, [&] {
    agm::UniformGrid map(config);
    agm::bench::insertAll(map, data);
  });
  agm::UniformGrid uniform(config);
  agm::bench::insertAll(uniform, data);
  uniform_row.memory_bytes = uniform.memoryBytes();
  uniform_row.file_bytes = agm::bench::uniformRawBytes(uniform);
  textbook_row.file_bytes = uniform_row.file_bytes;  // The same cells, raw.
  rows.push_back(textbook_row);
  rows.push_back(uniform_row);
  rows.push_back(treeRow<9>("adaptive N=9", data, config, uniform, repeats));
  rows.push_back(treeRow<4>("quadtree N=4", data, config, uniform, repeats));

  agm::mapping::MapFigures octo_row;
  octo_row.label = "OctoMap slice";
  octo_row.build_seconds = medianSeconds(repeats, [&] {
    agm::bench::OctomapSlice map(config.resolution);
    agm::bench::insertAll(map, data);
  });
  agm::bench::OctomapSlice octo(config.resolution);
  agm::bench::insertAll(octo, data);
  octo_row.memory_bytes = octo.memoryBytes();
  octo_row.file_bytes = octo.binaryBytes();
  octo_row.nodes = octo.nodeCount();
  octo_row.leaves = octo.leafCount();
  octo_row.agreement = agm::agreementWith(
      uniform, [&](agm::CellKey, const Eigen::Vector2d& c) { return octo.occupancy(c.x(), c.y()); });
  rows.push_back(octo_row);

  char title[512];
  std::snprintf(title, sizeof title,
                "Table 1: %s, %.0f x %.0f m, %.3f m cells, %zu scans, %zu beams, %.0f s simulated "
                "(build time: CPU, median of %d; file: lossless .agm / raw float grid / OctoMap .bt)",
                data.name.c_str(), data.size.x(), data.size.y(), config.resolution, data.records.size(), data.beams,
                data.seconds, repeats);
  std::cout << agm::mapping::formatTable1(title, rows);
  if (!out_dir.empty()) {
    std::filesystem::create_directories(out_dir);
    agm::io::writePng(agm::mapping::plotFigures(data.name + ", " + std::to_string(config.resolution).substr(0, 5) + " m", rows),
                      out_dir + "/table1.png");
    agm::io::writeFileAtomically(out_dir + "/table1.txt", agm::mapping::formatTable1(title, rows));
  }
  return 0;
}

}  // namespace

constexpr const char* kUsage =
    "agm_table1: the paper's Table 1 for a world (storage and build time), the textbook flat grid, agm's maps\n"
    "and OctoMap's slice fed the same scans, timed side by side (median of --repeats runs each).\n\n"
    "  agm_table1 [--world worlds/office50.yaml] [--resolution 0.05] [--repeats 3] [--out DIR]\n";

int main(int argc, char** argv) { return agm::bench::runProgram("agm_table1", kUsage, argc, argv, run); }
