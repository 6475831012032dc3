// A program outside the agm tree that maps a world file with the installed agm::mapping: the
// simulator's scans streamed into the paper's 9-ary tree and the flat grid, with Table 1's rows.
#include <agm/mapping/build_maps.hpp>
#include <agm/mapping/runs.hpp>
#include <agm/sim/world_file.hpp>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const agm::mapping::MappingRun run = agm::mapping::simulatedRun(agm::sim::loadWorld(argv[1]), argv[1]);
  agm::mapping::MapRequest request;
  request.compare = true;
  request.robot_size_rule = true;
  const agm::mapping::BuiltMaps maps = agm::mapping::buildMaps(run, request);
  if (maps.scans == 0 || maps.rows.size() != 3 || !maps.tree9 || maps.tree9->nodeCount() < 10) return 1;
  std::cout << "mapping consumer ok: " << maps.scans << " scans, " << maps.tree9->nodeCount() << " nodes, "
            << maps.rows.front().memory_bytes << " B flat\n";
  return 0;
}
