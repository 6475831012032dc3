// A program outside the agm tree that turns a map into a ROS map with the installed
// agm::interop.
#include <agm/core/adaptive_grid.hpp>
#include <agm/io/ros_export.hpp>

#include <iostream>

int main() {
  agm::GridConfig config;
  config.size = {10.0, 10.0};
  config.resolution = 0.1;
  agm::AdaptiveGrid<9> grid(config);
  grid.update(Eigen::Vector2d(2.0, 3.0), agm::LogOddsDelta::fromProbability(0.7));
  const agm::io::RosMap ros = agm::io::toRosMap(grid);
  if (ros.width() < 100 || ros.height() < 100) return 1;  // The tree's root may reach past 10 m.
  std::cout << "interop consumer ok: " << ros.width() << " x " << ros.height() << " pixels\n";
  return 0;
}
