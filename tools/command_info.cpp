// agm info MAP.agm: what a map file holds.
#include "commands.hpp"

#include "agm/io/agm_file.hpp"
#include "agm/io/format.hpp"

#include <iostream>
#include <map>
#include <memory>

namespace agm::cli {

CommandRunner addInfoCommand(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand(
      "info", "Print a map file's header, extent, counts and bytes. Leaf counts and areas are those\n"
              "within the map's extent (origin + size), not the whole root square the tree spans");
  command->add_option("map", *path, "Map file (.agm)")->required()->check(CLI::ExistingFile);
  return [path](const Streams& streams) {
    using io::formatFixed;
    const io::MapFileHeader header = io::readMapHeader(*path);
    io::AnyAdaptiveGrid any = io::loadMap(*path);
    std::visit(
        [&](auto& grid) {
          // Compacted, so "in memory" is the tree's true size, the figure `agm map` reports,
          // rather than the spare capacity the arenas grew while loading.
          grid.compact();
          const GridConfig& config = grid.config();
          const Eigen::AlignedBox2d extent(config.origin, config.origin + config.size);
          // Per class and depth: the leaves that overlap the extent, and the area of that overlap.
          std::map<int, std::size_t> per_depth;
          std::size_t counts[3] = {0, 0, 0};
          double area[3] = {0, 0, 0};
          grid.forEachLeaf([&](const auto& leaf) {
            const Eigen::AlignedBox2d inside = leaf.bounds.intersection(extent);
            if (inside.isEmpty() || inside.volume() <= 0.0) return;
            ++per_depth[leaf.depth()];
            const auto kind = static_cast<std::size_t>(leaf.occupancy);
            ++counts[kind];
            area[kind] += inside.volume();
          });
          std::ostream& out = streams.out;
          out << *path << "\n";
          out << "  format version " << header.version << ", N = " << grid.kBranching << ", "
              << (header.mode == io::SaveMode::Lossless ? "lossless" : "max-likelihood") << "\n";
          out << "  extent: origin (" << formatFixed(config.origin.x(), 3) << ", " << formatFixed(config.origin.y(), 3)
              << "), " << formatFixed(config.size.x(), 3) << " x " << formatFixed(config.size.y(), 3) << " m; root "
              << formatFixed(grid.bounds().sizes().x(), 3) << " m square\n";
          out << "  depth " << grid.depth() << ", resolution " << formatFixed(grid.resolution(), 4) << " m\n";
          out << "  nodes " << grid.nodeCount() << ", leaves " << grid.leafCount() << " (the whole tree), in memory "
              << io::formatBytes(grid.memoryBytes()) << ", file "
              << io::formatBytes(static_cast<std::uint64_t>(std::filesystem::file_size(*path))) << "\n";
          out << "  within the extent, leaves per depth:";
          for (const auto& [depth, count] : per_depth) out << " " << depth << ":" << count;
          out << "\n";
          const char* names[3] = {"unknown ", "free    ", "occupied"};
          for (int k = 0; k < 3; ++k) {
            out << "  " << names[k] << " leaves " << counts[k] << ", " << formatFixed(area[k], 4) << " m^2\n";
          }
        },
        any);
  };
}

}  // namespace agm::cli
