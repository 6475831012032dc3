// A program outside the agm tree that saves and loads a map with the installed agm::io only.
#include <agm/core/adaptive_grid.hpp>
#include <agm/io/agm_file.hpp>

#include <cstdio>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "agm_io_consumer.agm";
  agm::GridConfig config;
  config.size = {10.0, 10.0};
  config.resolution = 0.1;
  agm::AdaptiveGrid<9> grid(config);
  grid.update(Eigen::Vector2d(2.0, 3.0), agm::LogOddsDelta::fromProbability(0.7));
  agm::io::saveMap(grid, path, agm::io::SaveMode::Lossless);
  const agm::AdaptiveGrid<9> loaded = agm::io::loadMapAs<9>(path);
  std::remove(path.c_str());
  if (loaded.occupancy(Eigen::Vector2d(2.0, 3.0)) != agm::Occupancy::Occupied) return 1;
  if (loaded.nodeCount() != grid.nodeCount()) return 1;
  std::cout << "io consumer ok: " << loaded.nodeCount() << " nodes\n";
  return 0;
}
