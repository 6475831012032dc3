#pragma once
// An AdaptiveGrid as an OctoMap .bt file, for viewers and tools of the OctoMap world
// (octovis, octomap_server). OctoMap's headers stay in the .cpp: including this header does
// not need them.

#include "agm/core/adaptive_grid.hpp"

#include <cstdint>
#include <string>

namespace agm::io {

// The most voxels writeOctomap() makes (one a known finest cell), about 700 MB in OctoMap.
inline constexpr std::int64_t kMaxOctomapVoxels = std::int64_t{1} << 23;

// Writes 'grid' to 'path' as an octomap::OcTree binary file (.bt, OcTree::writeBinary) of the
// grid's resolution holding one layer of voxels, the one at 0 <= z < resolution. Every finest
// cell of every observed leaf of the whole tree (not only the a x b) becomes a voxel:
// occupied cells with the clamp maximum's log-odds, free cells with the clamp minimum's;
// unknown cells are left out. The tree's occupancy threshold and clamping range are the
// grid's OccupancyParams.
//
// OctoMap's voxels are aligned to multiples of the resolution from 0, so a grid whose origin
// is not such a multiple is shifted by less than half a cell: cell key (x, y) becomes voxel
// key (x + round(origin.x / res), y + round(origin.y / res)) in OctoMap's key space, and no
// two cells ever share a voxel.
//
// The file is written to a temporary and renamed into place. Throws agm::Error when a cell
// lies outside OctoMap's 16-bit key range (+-32768 cells around 0) or the file cannot be
// written.
template <int N>
void writeOctomap(const AdaptiveGrid<N>& grid, const std::string& path);

}  // namespace agm::io
