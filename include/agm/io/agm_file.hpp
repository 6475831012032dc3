#pragma once
// The .agm map file: an AdaptiveGrid<N> on disk, in the spirit of OctoMap's .bt (two bits a
// node, depth first) plus what .bt lacks: a version, the branching factor, the map's extent
// and occupancy parameters, exact log-odds (lossless mode) and a checksum.
//
// Layout (every number little-endian, written field by field, so there is no padding):
//
//   offset size  field
//        0    4  magic "AGMT"
//        4    2  u16 format version (kMapFileVersion)
//        6    1  u8  branching factor N (4, 9 or 16)
//        7    1  u8  mode: 0 lossless, 1 max-likelihood
//        8    1  u8  depth: levels below the root; the finest cells are at this depth
//        9    1  u8  GridConfig::max_depth (0: no limit)
//       10    1  u8  flags: bit 0 GridConfig::allow_growth; other bits 0
//       11    4  i32 root min key x (the root's minimum finest cell)
//       15    4  i32 root min key y
//       19    8  f64 resolution, metres (side of the finest cells)
//       27    8  f64 origin x, metres (GridConfig::origin)
//       35    8  f64 origin y
//       43    8  f64 size a, metres (GridConfig::size)
//       51    8  f64 size b
//       59    8  f64 GridConfig::robot_size
//       67    8  f64 OccupancyParams::clamp_min
//       75    8  f64 OccupancyParams::clamp_max
//       83    8  f64 OccupancyParams::free_threshold
//       91    8  f64 OccupancyParams::occupied_threshold
//       99    8  u64 GridConfig::max_nodes
//      107    8  f64 GridConfig::max_extent, metres (0: no limit)
//      115    8  u64 node count (inner nodes and leaves)
//      123    8  u64 unknown-class leaf count (leaves coded 00)
//      131    8  u64 value count (int16 values in the value section)
//      139       end of the header (MapFileHeader::kBytes)
//
//   structure  ceil(node count / 4) bytes: 2 bits per node in depth-first pre-order,
//              children in digit order, the first node in the two most significant bits of
//              the first byte; 00 unknown, 01 free, 10 occupied (a leaf's class under the
//              file's thresholds), 11 inner. Unused bits of the last byte are 0.
//   observed   lossless only: ceil(unknown-class leaf count / 8) bytes, one bit per leaf
//              coded 00 in stream order (most significant bit first): 1 when the leaf was
//              observed (a value in between the thresholds, e.g. p = 0.5), 0 when it never
//              was (LogOdds::unknown()). Unused bits of the last byte are 0.
//   values     lossless only: one i16 (LogOdds steps) per leaf coded 01 or 10 and per leaf
//              whose observed bit is 1, in stream order.
//   crc        u32 CRC-32 (zlib's) of every byte before it.
//
// Why the observed bits: a leaf's 2-bit code is its class, as in .bt, so any reader gets the
// max-likelihood map from the structure alone. But "unknown class" covers both cells never
// seen (no value to store) and cells seen but undecided, whose exact value a lossless file
// must keep; one bit per 00 leaf tells them apart for far less than an int16 each.
//
// Max-likelihood mode stores the structure only; on load a free leaf gets the clamp minimum,
// an occupied leaf the clamp maximum and a 00 leaf is unknown, and equal sibling leaves merge.

#include "agm/core/adaptive_grid.hpp"
#include "agm/core/grid_config.hpp"
#include "agm/core/uniform_grid.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <type_traits>
#include <variant>

namespace agm::io {

enum class SaveMode : std::uint8_t {
  Lossless = 0,       // Every leaf's exact value: load gives back the identical map.
  MaxLikelihood = 1,  // Only each leaf's class: the smallest file.
};

inline constexpr std::uint16_t kMapFileVersion = 1;

// The fixed-size start of an .agm file, decoded. The file holds these fields in this order
// with no padding (see the layout above); the struct is for callers, not for memcpy.
struct MapFileHeader {
  static constexpr std::size_t kBytes = 139;
  static constexpr std::array<char, 4> kMagic = {'A', 'G', 'M', 'T'};

  std::uint16_t version = kMapFileVersion;
  std::uint8_t branching = 9;
  SaveMode mode = SaveMode::Lossless;
  std::uint8_t depth = 0;
  std::uint8_t max_depth = 0;
  bool allow_growth = true;
  std::int32_t root_min_x = 0;
  std::int32_t root_min_y = 0;
  double resolution = 0.0;
  double origin_x = 0.0;
  double origin_y = 0.0;
  double size_x = 0.0;
  double size_y = 0.0;
  double robot_size = 0.0;
  OccupancyParams occupancy;
  std::uint64_t max_nodes = 0;
  double max_extent = 0.0;
  std::uint64_t node_count = 0;
  std::uint64_t unknown_leaf_count = 0;
  std::uint64_t value_count = 0;

  // The GridConfig the map was made with (its resolution already resolved).
  [[nodiscard]] GridConfig config() const;
};
static_assert(std::is_trivially_copyable_v<MapFileHeader>, "MapFileHeader is a plain record");

// A map of any branching factor that .agm files can hold, for loadMap().
using AnyAdaptiveGrid = std::variant<AdaptiveGrid<4>, AdaptiveGrid<9>, AdaptiveGrid<16>>;

// The bytes of 'grid' as an .agm file. Throws agm::Error for SaveMode::MaxLikelihood when the
// grid's clamp range does not classify as free and occupied (its clamp_min above the free
// threshold or clamp_max below the occupied one), since such a file would not load as the
// same classes.
template <int N>
[[nodiscard]] std::string encodeMap(const AdaptiveGrid<N>& grid, SaveMode mode = SaveMode::Lossless);

// Writes encodeMap(grid, mode) to 'path' atomically (a temporary, then a rename): 'path' is
// either the complete new file or untouched. Throws agm::Error naming the file on failure.
template <int N>
void saveMap(const AdaptiveGrid<N>& grid, const std::string& path,
             SaveMode mode = SaveMode::Lossless);

// The size in bytes of the file saveMap(grid, path, mode) writes, computed without writing.
template <int N>
[[nodiscard]] std::uint64_t serializedSize(const AdaptiveGrid<N>& grid,
                                           SaveMode mode = SaveMode::Lossless);

// The header of the .agm file 'path', so a caller can choose N before loading. Checks the
// magic, the version and that the header is complete, not the checksum (loadMap does).
[[nodiscard]] MapFileHeader readMapHeader(const std::string& path);

// Loads the .agm file 'path' into a map of branching factor N. Throws agm::Error naming the
// file and the problem when it is missing, truncated, corrupted (checksum mismatch), not an
// .agm map, of a newer format version, of another N, or inconsistent (sections too short or
// too long, an inner node at the finest depth, counts that the file size cannot hold, a value
// that contradicts its leaf's class); never returns a partial map. Counts are checked against
// the file size before anything is allocated.
template <int N>
[[nodiscard]] AdaptiveGrid<N> loadMapAs(const std::string& path);

// As loadMapAs, for whichever N (4, 9 or 16) the file holds.
[[nodiscard]] AnyAdaptiveGrid loadMap(const std::string& path);

// ---- The uniform grid, stored the same way ------------------------------------------------
// For comparing file sizes: a header then every cell as a float, no compression.
//
//   offset size  field
//        0    4  magic "AGMU"
//        4    2  u16 format version (kMapFileVersion)
//        6    4  i32 width (cells along x)
//       10    4  i32 height (cells along y)
//       14    8  f64 resolution, metres
//       22    8  f64 origin x, metres
//       30    8  f64 origin y
//       38    8  f64 size a, metres
//       46    8  f64 size b
//       54   32  f64 x 4: clamp_min, clamp_max, free_threshold, occupied_threshold
//       86       cells: width * height f32 log-odds, row by row from the minimum y
//                (UniformGrid::cells()); NaN is unknown
//     then    4  u32 CRC-32 of every byte before it
inline constexpr std::size_t kUniformFileHeaderBytes = 86;

// Writes 'grid' to 'path' atomically. Throws agm::Error naming the file on failure.
void saveUniformGrid(const UniformGrid& grid, const std::string& path);

// The size in bytes of the file saveUniformGrid writes for 'grid'.
[[nodiscard]] std::uint64_t serializedSize(const UniformGrid& grid);

// Reads a file written by saveUniformGrid. Throws agm::Error naming the file and the problem
// for the same kinds of damage loadMap detects.
[[nodiscard]] UniformGrid loadUniformGrid(const std::string& path);

}  // namespace agm::io
