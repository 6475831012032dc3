#include "agm/io/agm_file.hpp"

#include "agm/core/error.hpp"
#include "agm/io/atomic_file.hpp"
#include "agm/io/format.hpp"
#include "binary_stream.hpp"
#include "crc32.hpp"
#include "file_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

// The uniform grid's file (layout in agm_file.hpp): a header, then every cell as a float.
namespace agm::io {
namespace {

using detail::ByteReader;
using detail::ByteWriter;
using detail::checkMagicAndVersion;
using detail::hex32;
using detail::kCrcBytes;
using detail::kUniformMagic;
using detail::readWholeFile;

std::uint64_t uniformFileSize(std::uint64_t cells) {
  return kUniformFileHeaderBytes + 4 * cells + kCrcBytes;
}

}  // namespace

void saveUniformGrid(const UniformGrid& grid, const std::string& path) {
  const GridConfig& c = grid.config();
  ByteWriter w;
  w.reserve(static_cast<std::size_t>(serializedSize(grid)));
  for (char m : kUniformMagic) w.u8(static_cast<std::uint8_t>(m));
  w.u16(kMapFileVersion);
  w.i32(grid.width());
  w.i32(grid.height());
  w.f64(grid.resolution());
  w.f64(c.origin.x());
  w.f64(c.origin.y());
  w.f64(c.size.x());
  w.f64(c.size.y());
  w.f64(c.occupancy.clamp_min);
  w.f64(c.occupancy.clamp_max);
  w.f64(c.occupancy.free_threshold);
  w.f64(c.occupancy.occupied_threshold);
  for (const float cell : grid.cells()) w.f32(cell);
  w.u32(crc32(w.bytes()));
  writeFileAtomically(path, w.bytes());
}

std::uint64_t serializedSize(const UniformGrid& grid) { return uniformFileSize(grid.cellCount()); }

UniformGrid loadUniformGrid(const std::string& path) {
  const std::string bytes = readWholeFile(path, "uniform grid file");
  checkMagicAndVersion(bytes, kUniformMagic, path, "a uniform grid file");
  if (bytes.size() < kUniformFileHeaderBytes + kCrcBytes) {
    throw Error(path + ": truncated: " + std::to_string(bytes.size()) +
                " bytes end inside the header");
  }
  ByteReader r(bytes, path);
  (void)r.raw(6, "magic and version");
  const std::int32_t width = r.i32("width");
  const std::int32_t height = r.i32("height");
  GridConfig c;
  c.resolution = r.f64("resolution");
  c.origin.x() = r.f64("origin x");
  c.origin.y() = r.f64("origin y");
  c.size.x() = r.f64("size a");
  c.size.y() = r.f64("size b");
  c.occupancy.clamp_min = r.f64("clamp_min");
  c.occupancy.clamp_max = r.f64("clamp_max");
  c.occupancy.free_threshold = r.f64("free_threshold");
  c.occupancy.occupied_threshold = r.f64("occupied_threshold");

  // A cell count past the file's size is absurd; rejecting it first keeps the sums below
  // from overflowing.
  const std::uint64_t cells =
      width > 0 && height > 0 ? std::uint64_t(width) * std::uint64_t(height) : 0;
  const bool sane = cells > 0 && cells <= bytes.size();
  const std::uint64_t implied = sane ? uniformFileSize(cells) : 0;
  const std::string_view body(bytes.data(), bytes.size() - kCrcBytes);
  ByteReader tail(std::string_view(bytes).substr(bytes.size() - kCrcBytes), path);
  const std::uint32_t stored = tail.u32("crc");
  const std::uint32_t computed = crc32(body);
  if (stored != computed) {
    if (sane && bytes.size() < implied) {
      throw Error(path + ": truncated: " + std::to_string(width) + " x " + std::to_string(height) +
                  " cells need " + std::to_string(implied) + " bytes, the file has " +
                  std::to_string(bytes.size()));
    }
    throw Error(path + ": corrupted: CRC-32 mismatch (stored " + hex32(stored) + ", computed " +
                hex32(computed) + ")");
  }
  if (!sane || implied != bytes.size()) {
    throw Error(path + ": inconsistent: " + std::to_string(width) + " x " +
                std::to_string(height) + " cells do not fit a file of " +
                std::to_string(bytes.size()) + " bytes");
  }
  c.max_nodes = std::max<std::size_t>(c.max_nodes, static_cast<std::size_t>(cells));
  std::optional<UniformGrid> grid;
  try {
    grid.emplace(c);
  } catch (const Error& e) {
    throw Error(path + ": inconsistent header: " + e.what());
  }
  if (grid->width() != width || grid->height() != height) {
    throw Error(path + ": inconsistent header: a " + shortestNumber(c.size.x()) + " x " +
                shortestNumber(c.size.y()) + " m grid at " + shortestNumber(c.resolution) +
                " m has " + std::to_string(grid->width()) + " x " +
                std::to_string(grid->height()) + " cells, the header says " +
                std::to_string(width) + " x " + std::to_string(height));
  }
  for (std::int32_t y = 0; y < height; ++y) {
    for (std::int32_t x = 0; x < width; ++x) {
      const float cell = r.f32("cell");
      if (std::isnan(cell)) continue;
      const double steps = static_cast<double>(cell) / LogOdds::kQuantum;
      // Files of any version hold int16 steps; values past +-kMaxSteps (a wider range before
      // 2026-12-24) saturate there, as every map's updates do.
      if (!(std::abs(steps) <= std::numeric_limits<std::int16_t>::max()) || steps != std::floor(steps)) {
        throw Error(path + ": inconsistent: cell (" + std::to_string(x) + ", " +
                    std::to_string(y) + ") holds " + std::to_string(cell) +
                    ", not a whole number of 1/1024 log-odds steps within +-32");
      }
      grid->set(CellKey{x, y}, LogOdds::fromSteps(static_cast<int>(steps)));
    }
  }
  return std::move(*grid);
}

}  // namespace agm::io
