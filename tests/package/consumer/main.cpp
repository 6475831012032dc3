// A program outside the agm tree that only knows the installed package.
#include <agm/core.hpp>

#include <iostream>

int main() {
  agm::GridConfig config;
  config.size = {10.0, 10.0};
  config.resolution = 0.1;
  agm::AdaptiveGrid<9> grid(config);
  grid.update(Eigen::Vector2d(2.0, 3.0), agm::LogOddsDelta::fromProbability(0.7));
  if (grid.occupancy(Eigen::Vector2d(2.0, 3.0)) != agm::Occupancy::Occupied) return 1;
  std::cout << "consumer ok: " << grid.nodeCount() << " nodes\n";
  return 0;
}
