// agm: adaptive occupancy grid maps from simulated worlds and real laser logs.
#include "cli.hpp"

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  return agm::cli::run(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr);
}
