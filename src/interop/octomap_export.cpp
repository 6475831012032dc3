#include "agm/io/octomap_export.hpp"

#include "agm/core/error.hpp"
#include "agm/io/atomic_file.hpp"
#include "agm/io/format.hpp"

#include <octomap/OcTree.h>

#include <cmath>
#include <cstdint>
#include <string>

namespace agm::io {
namespace {

// OctoMap's keys are 16 bits centred on 32768: cell index i (the cell i * res <= x <
// (i + 1) * res) has key i + 32768, so i must lie in [-32768, 32767].
constexpr std::int64_t kKeyCentre = 32768;
constexpr std::int64_t kMinIndex = -kKeyCentre;
constexpr std::int64_t kMaxIndex = kKeyCentre - 1;

// The whole number of cells from OctoMap's 0 to the grid's origin, along one axis.
std::int64_t shiftOf(double origin, double resolution) {
  const double cells = std::round(origin / resolution);
  if (!(std::abs(cells) <= double(kKeyCentre) * 4)) {
    throw Error("writeOctomap: the map's origin " + shortestNumber(origin) +
                " m is outside OctoMap's 16-bit key range at resolution " +
                shortestNumber(resolution) + " m");
  }
  return static_cast<std::int64_t>(cells);
}

}  // namespace

template <int N>
void writeOctomap(const AdaptiveGrid<N>& grid, const std::string& path) {
  const double res = grid.resolution();
  const OccupancyParams& params = grid.config().occupancy;
  octomap::OcTree tree(res);
  tree.setOccupancyThres(params.occupied_threshold);
  tree.setClampingThresMin(params.clamp_min);
  tree.setClampingThresMax(params.clamp_max);
  const float occupied = static_cast<float>(grid.rules().clampMax().value());
  const float free = static_cast<float>(grid.rules().clampMin().value());
  const std::int64_t shift_x = shiftOf(grid.config().origin.x(), res);
  const std::int64_t shift_y = shiftOf(grid.config().origin.y(), res);

  // Each known finest cell becomes an OctoMap voxel of ~80 bytes (a node, its share of child
  // arrays, allocator overhead): counted before any is made, so that a 146-byte all-free map
  // of 300 m cannot take 3 GB and half a minute.
  double voxels = 0.0;
  grid.forEachLeaf([&](const LeafInfo<N>& leaf) {
    if (leaf.occupancy != Occupancy::Unknown) {
      voxels += static_cast<double>(leaf.cells) * static_cast<double>(leaf.cells);
    }
  });
  if (voxels > static_cast<double>(kMaxOctomapVoxels)) {
    throw Error("writeOctomap('" + path + "'): the map has " + shortestNumber(voxels) +
                " known cells of " + shortestNumber(res) + " m, more than the " +
                std::to_string(kMaxOctomapVoxels) + " voxels (about 700 MB in OctoMap) agm "
                "exports; expected a smaller map or a coarser resolution");
  }

  grid.forEachLeaf([&](const LeafInfo<N>& leaf) {
    if (leaf.occupancy == Occupancy::Unknown) return;
    const std::int64_t x0 = leaf.min_key.x + shift_x, y0 = leaf.min_key.y + shift_y;
    const std::int64_t x1 = x0 + leaf.cells - 1, y1 = y0 + leaf.cells - 1;
    if (x0 < kMinIndex || y0 < kMinIndex || x1 > kMaxIndex || y1 > kMaxIndex) {
      throw Error("writeOctomap('" + path + "'): the " + toString(leaf.occupancy) + " leaf '" +
                  leaf.code.toString() + "' lies outside OctoMap's 16-bit key range (+-32768 "
                  "cells of " + shortestNumber(res) + " m around 0)");
    }
    const float value = leaf.occupancy == Occupancy::Occupied ? occupied : free;
    // Lazy evaluation: inner nodes are brought up to date once, after the last voxel.
    for (std::int64_t y = y0; y <= y1; ++y) {
      for (std::int64_t x = x0; x <= x1; ++x) {
        const octomap::OcTreeKey key(static_cast<octomap::key_type>(x + kKeyCentre),
                                     static_cast<octomap::key_type>(y + kKeyCentre),
                                     static_cast<octomap::key_type>(kKeyCentre));
        tree.setNodeValue(key, value, true);
      }
    }
  });
  tree.updateInnerOccupancy();
  // With a single voxel layer no block of 8 children is ever complete, so nothing prunes;
  // prune() is called anyway so the file is canonical whatever OctoMap decides.
  tree.prune();

  // The .bt header as OcTree::writeBinaryConst() writes it, then the nodes. Written here
  // because Debian's liboctomap is built with debug output, and its writers print progress
  // on stderr.
  AtomicFile file(path);
  std::ostream& out = file.stream();
  // The first line is OctoMap's AbstractOccupancyOcTree::binaryFileHeader (protected there).
  out << "# Octomap OcTree binary file\n"
      << "# (feel free to add / change comments, but leave the first line as it is!)\n#\n"
      << "id " << tree.getTreeType() << "\n"
      << "size " << tree.size() << "\n"
      << "res " << tree.getResolution() << "\n"
      << "data\n";
  if (tree.getRoot() != nullptr) tree.writeBinaryNode(out, tree.getRoot());
  if (!out) throw Error("writeOctomap('" + path + "'): OctoMap failed to write the tree");
  file.commit();
}

template void writeOctomap<4>(const AdaptiveGrid<4>&, const std::string&);
template void writeOctomap<9>(const AdaptiveGrid<9>&, const std::string&);
template void writeOctomap<16>(const AdaptiveGrid<16>&, const std::string&);

}  // namespace agm::io
