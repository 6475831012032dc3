// agm info MAP.agm: what a map file holds.
#include "commands.hpp"

#include "agm/io/agm_file.hpp"
#include "agm/io/report.hpp"

#include <cstdio>
#include <iostream>
#include <map>
#include <memory>

namespace agm::cli {

CommandRunner addInfoCommand(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand("info", "Print a map file's header, extent, counts and bytes");
  command->add_option("map", *path, "Map file (.agm)")->required()->check(CLI::ExistingFile);
  return [path] {
    const io::MapFileHeader header = io::readMapHeader(*path);
    io::AnyAdaptiveGrid any = io::loadMap(*path);
    std::visit(
        [&](auto& grid) {
          // Compacted, so "in memory" is the tree's true size, the figure `agm map` reports,
          // rather than the spare capacity the arenas grew while loading.
          grid.compact();
          std::map<int, std::size_t> per_depth;
          std::size_t counts[3] = {0, 0, 0};
          double area[3] = {0, 0, 0};
          grid.forEachLeaf([&](const auto& leaf) {
            ++per_depth[leaf.depth()];
            const auto kind = static_cast<std::size_t>(leaf.occupancy);
            ++counts[kind];
            area[kind] += leaf.bounds.volume();
          });
          char line[256];
          std::cout << *path << "\n";
          std::snprintf(line, sizeof line, "  format version %u, N = %d, %s\n", header.version, grid.kBranching,
                        header.mode == io::SaveMode::Lossless ? "lossless" : "max-likelihood");
          std::cout << line;
          std::snprintf(line, sizeof line, "  extent: origin (%.3f, %.3f), %.3f x %.3f m; root %.3f m square\n",
                        grid.config().origin.x(), grid.config().origin.y(), grid.config().size.x(),
                        grid.config().size.y(), grid.bounds().sizes().x());
          std::cout << line;
          std::snprintf(line, sizeof line, "  depth %d, resolution %.4f m\n", grid.depth(), grid.resolution());
          std::cout << line;
          std::snprintf(line, sizeof line, "  nodes %zu, leaves %zu, in memory %s, file %s\n", grid.nodeCount(),
                        grid.leafCount(), io::formatBytes(grid.memoryBytes()).c_str(),
                        io::formatBytes(static_cast<std::size_t>(std::filesystem::file_size(*path))).c_str());
          std::cout << line;
          std::cout << "  leaves per depth:";
          for (const auto& [depth, count] : per_depth) std::cout << " " << depth << ":" << count;
          std::cout << "\n";
          const char* names[3] = {"unknown", "free", "occupied"};
          for (int k = 0; k < 3; ++k) {
            std::snprintf(line, sizeof line, "  %-8s leaves %zu, %.2f m^2\n", names[k], counts[k], area[k]);
            std::cout << line;
          }
        },
        any);
  };
}

}  // namespace agm::cli
