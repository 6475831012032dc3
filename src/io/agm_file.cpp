#include "agm/io/agm_file.hpp"

#include "agm/core/error.hpp"
#include "agm/io/atomic_file.hpp"
#include "agm/io/format.hpp"
#include "binary_stream.hpp"
#include "crc32.hpp"
#include "file_checks.hpp"
#include "read_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string_view>
#include <system_error>
#include <utility>

namespace agm::io {
namespace {

using detail::BitReader;
using detail::BitWriter;
using detail::ByteReader;
using detail::ByteWriter;
using detail::checkMagicAndVersion;
using detail::hex32;
using detail::kCrcBytes;
using detail::readWholeFile;

// The 2-bit node codes of the structure section.
constexpr std::uint8_t kCodeUnknown = 0;  // Equal to Occupancy::Unknown,
constexpr std::uint8_t kCodeFree = 1;     // Occupancy::Free
constexpr std::uint8_t kCodeOccupied = 2; // and Occupancy::Occupied, on purpose.
constexpr std::uint8_t kCodeInner = 3;

constexpr std::uint64_t ceilDiv(std::uint64_t a, std::uint64_t b) { return a / b + (a % b != 0); }

// The three sections of a map, filled in one pre-order pass.
struct Sections {
  BitWriter<2> structure;
  BitWriter<1> observed;
  ByteWriter values;
  std::uint64_t unknown_leaves = 0;
  std::uint64_t value_count = 0;
};

void checkMaxLikelihoodClasses(const OccupancyRules& rules, const char* context) {
  if (rules.classify(rules.clampMin()) != Occupancy::Free ||
      rules.classify(rules.clampMax()) != Occupancy::Occupied) {
    throw Error(std::string(context) +
                ": max-likelihood mode needs clamp_min at or below free_threshold and clamp_max "
                "at or above occupied_threshold, so that a free leaf loads as the clamp "
                "minimum and stays free (and likewise occupied)");
  }
}

template <int N>
Sections buildSections(const AdaptiveGrid<N>& grid, SaveMode mode) {
  Sections s;
  const OccupancyRules& rules = grid.rules();
  const bool lossless = mode == SaveMode::Lossless;
  grid.visitPreorder([&](bool inner, LogOdds value) {
    if (inner) {
      s.structure.push(kCodeInner);
      return;
    }
    const auto code = static_cast<std::uint8_t>(rules.classify(value));
    s.structure.push(code);
    if (code == kCodeUnknown) {
      ++s.unknown_leaves;
      if (!lossless) return;
      s.observed.push(value.isUnknown() ? 0 : 1);
      if (value.isUnknown()) return;
    } else if (!lossless) {
      return;
    }
    s.values.i16(value.steps());
    ++s.value_count;
  });
  return s;
}

template <int N>
MapFileHeader headerOf(const AdaptiveGrid<N>& grid, SaveMode mode) {
  const GridConfig& c = grid.config();
  MapFileHeader h;
  h.branching = static_cast<std::uint8_t>(N);
  h.mode = mode;
  h.depth = static_cast<std::uint8_t>(grid.depth());
  // A max_depth past the keys' limit acts as the limit; storing the limit keeps it in a u8.
  h.max_depth = static_cast<std::uint8_t>(std::min(c.max_depth, AdaptiveGrid<N>::kMaxDepth));
  h.allow_growth = c.allow_growth;
  h.root_min_x = grid.rootMinKey().x;
  h.root_min_y = grid.rootMinKey().y;
  h.resolution = grid.resolution();
  h.origin_x = c.origin.x();
  h.origin_y = c.origin.y();
  h.size_x = c.size.x();
  h.size_y = c.size.y();
  h.robot_size = c.robot_size;
  h.occupancy = c.occupancy;
  h.max_nodes = c.max_nodes;
  h.max_extent = c.max_extent;
  h.node_count = grid.nodeCount();
  return h;
}

void writeHeader(ByteWriter& w, const MapFileHeader& h) {
  for (char c : MapFileHeader::kMagic) w.u8(static_cast<std::uint8_t>(c));
  w.u16(h.version);
  w.u8(h.branching);
  w.u8(static_cast<std::uint8_t>(h.mode));
  w.u8(h.depth);
  w.u8(h.max_depth);
  w.u8(h.allow_growth ? 1 : 0);
  w.i32(h.root_min_x);
  w.i32(h.root_min_y);
  w.f64(h.resolution);
  w.f64(h.origin_x);
  w.f64(h.origin_y);
  w.f64(h.size_x);
  w.f64(h.size_y);
  w.f64(h.robot_size);
  w.f64(h.occupancy.clamp_min);
  w.f64(h.occupancy.clamp_max);
  w.f64(h.occupancy.free_threshold);
  w.f64(h.occupancy.occupied_threshold);
  w.u64(h.max_nodes);
  w.f64(h.max_extent);
  w.u64(h.node_count);
  w.u64(h.unknown_leaf_count);
  w.u64(h.value_count);
}

MapFileHeader parseHeader(std::string_view bytes, const std::string& path) {
  checkMagicAndVersion(bytes, MapFileHeader::kMagic, path, "an .agm map file");
  if (bytes.size() < MapFileHeader::kBytes) {
    throw Error(path + ": truncated: " + std::to_string(bytes.size()) +
                " bytes end inside the " + std::to_string(MapFileHeader::kBytes) + "-byte header");
  }
  ByteReader r(bytes, path);
  (void)r.raw(4, "magic");
  MapFileHeader h;
  h.version = r.u16("version");
  h.branching = r.u8("branching factor");
  const std::uint8_t mode = r.u8("mode");
  h.depth = r.u8("depth");
  h.max_depth = r.u8("max depth");
  const std::uint8_t flags = r.u8("flags");
  h.root_min_x = r.i32("root min key x");
  h.root_min_y = r.i32("root min key y");
  h.resolution = r.f64("resolution");
  h.origin_x = r.f64("origin x");
  h.origin_y = r.f64("origin y");
  h.size_x = r.f64("size a");
  h.size_y = r.f64("size b");
  h.robot_size = r.f64("robot size");
  h.occupancy.clamp_min = r.f64("clamp_min");
  h.occupancy.clamp_max = r.f64("clamp_max");
  h.occupancy.free_threshold = r.f64("free_threshold");
  h.occupancy.occupied_threshold = r.f64("occupied_threshold");
  h.max_nodes = r.u64("max nodes");
  h.max_extent = r.f64("max extent");
  h.node_count = r.u64("node count");
  h.unknown_leaf_count = r.u64("unknown leaf count");
  h.value_count = r.u64("value count");
  if (mode > 1) {
    throw Error(path + ": inconsistent header: mode " + std::to_string(mode) +
                " is neither 0 (lossless) nor 1 (max-likelihood)");
  }
  if ((flags & ~1u) != 0) {
    throw Error(path + ": inconsistent header: unknown flag bits " + std::to_string(flags));
  }
  h.mode = static_cast<SaveMode>(mode);
  h.allow_growth = (flags & 1u) != 0;
  return h;
}

// The file size the header's counts imply, or 0 when they are absurd (more bits than 'limit'
// bytes could hold), so no later sum overflows.
std::uint64_t impliedFileSize(const MapFileHeader& h, std::uint64_t limit) {
  const std::uint64_t cap = limit * 8 + 64;
  if (h.node_count > cap || h.unknown_leaf_count > cap || h.value_count > cap) return 0;
  const bool lossless = h.mode == SaveMode::Lossless;
  return MapFileHeader::kBytes + ceilDiv(h.node_count, 4) +
         (lossless ? ceilDiv(h.unknown_leaf_count, 8) : 0) + 2 * h.value_count + kCrcBytes;
}

// Verifies the checksum and the size the counts imply, before anything is allocated.
void checkCrcAndSize(std::string_view bytes, const MapFileHeader& h, const std::string& path) {
  const std::uint64_t implied = impliedFileSize(h, bytes.size());
  const std::uint64_t size = bytes.size();
  const bool has_crc = size >= MapFileHeader::kBytes + kCrcBytes;
  std::uint32_t stored = 0, computed = 0;
  if (has_crc) {
    ByteReader tail(bytes.substr(size - kCrcBytes), path);
    stored = tail.u32("crc");
    computed = crc32(bytes.substr(0, size - kCrcBytes));
  }
  if (!has_crc || stored != computed) {
    if (implied != 0 && size < implied) {
      throw Error(path + ": truncated: the header's counts need " + std::to_string(implied) +
                  " bytes, the file has " + std::to_string(size));
    }
    // Counts too large for 8 times the file: cut to below an eighth of its size, or damaged
    // counts; the bytes cannot tell which, so the message names both (it said "corrupted").
    const std::uint64_t needed = impliedFileSize(h, std::uint64_t{1} << 56);
    if (implied == 0 && needed != 0 && size < needed) {
      throw Error(path + ": truncated or corrupted: the header's counts need " +
                  std::to_string(needed) + " bytes, the file has " + std::to_string(size) +
                  ", and its CRC-32 does not match");
    }
    if (!has_crc) throw Error(path + ": truncated: no room for the CRC-32 after the header");
    if (implied != 0 && size > implied) {
      // A complete file with something appended: say so rather than "corrupted".
      ByteReader end(bytes.substr(implied - kCrcBytes, kCrcBytes), path);
      if (end.u32("crc") == crc32(bytes.substr(0, implied - kCrcBytes))) {
        throw Error(path + ": inconsistent: " + std::to_string(size - implied) +
                    " bytes of trailing data after the " + std::to_string(implied) +
                    "-byte map");
      }
    }
    throw Error(path + ": corrupted: CRC-32 mismatch (stored " + hex32(stored) + ", computed " +
                hex32(computed) + ")");
  }
  if (implied == 0) {
    throw Error(path + ": inconsistent header: counts (" + std::to_string(h.node_count) +
                " nodes, " + std::to_string(h.value_count) + " values) cannot fit a file of " +
                std::to_string(size) + " bytes");
  }
  if (implied != size) {
    throw Error(path + ": inconsistent: the header's counts need " + std::to_string(implied) +
                " bytes, the file has " + std::to_string(size));
  }
}

template <int N>
void checkCounts(const MapFileHeader& h, const std::string& path) {
  auto bad = [&](const std::string& problem) { throw Error(path + ": inconsistent header: " + problem); };
  if (h.branching != N) {
    throw Error(path + ": holds a tree with N = " + std::to_string(h.branching) +
                ", expected N = " + std::to_string(N));
  }
  if (h.depth > AdaptiveGrid<N>::kMaxDepth) {
    bad("depth " + std::to_string(h.depth) + " (max depth " + std::to_string(h.max_depth) +
        ") is past the limit " + std::to_string(AdaptiveGrid<N>::kMaxDepth) + " for N = " +
        std::to_string(N));
  }
  // The field at fault is named: a bad max depth beside a good depth blamed the depth.
  if (h.max_depth > AdaptiveGrid<N>::kMaxDepth) {
    bad("max depth " + std::to_string(h.max_depth) + " (depth " + std::to_string(h.depth) +
        ") is past the limit " + std::to_string(AdaptiveGrid<N>::kMaxDepth) + " for N = " +
        std::to_string(N));
  }
  if (h.node_count == 0 || (h.node_count - 1) % N != 0) {
    bad("node count " + std::to_string(h.node_count) + " is not 1 + " + std::to_string(N) +
        " x (inner nodes)");
  }
  const std::uint64_t leaves = h.node_count - (h.node_count - 1) / N;
  if (h.unknown_leaf_count > leaves || h.value_count > leaves) {
    bad(std::to_string(h.unknown_leaf_count) + " unknown leaves and " +
        std::to_string(h.value_count) + " values, but only " + std::to_string(leaves) + " leaves");
  }
  if (h.mode == SaveMode::MaxLikelihood && h.value_count != 0) {
    bad("a max-likelihood file with " + std::to_string(h.value_count) + " values");
  }
  if (h.node_count > h.max_nodes) {
    bad(std::to_string(h.node_count) + " nodes exceed the stored node budget " +
        std::to_string(h.max_nodes));
  }
  if (!(h.resolution > 0.0) || !std::isfinite(h.resolution)) {
    bad("resolution " + shortestNumber(h.resolution) + " is not a positive finite number");
  }
}

// Rebuilds the tree from the sections. Problems inside the streams are collected rather than
// thrown mid-build, so the core's builder always finishes and the message names the section.
template <int N>
AdaptiveGrid<N> decodeTree(std::string_view bytes, const MapFileHeader& h, const std::string& path) {
  checkCounts<N>(h, path);
  const bool lossless = h.mode == SaveMode::Lossless;
  ByteReader r(bytes, path);
  (void)r.raw(MapFileHeader::kBytes, "header");
  const std::string_view structure_bytes = r.raw(ceilDiv(h.node_count, 4), "structure");
  const std::string_view observed_bytes =
      r.raw(lossless ? ceilDiv(h.unknown_leaf_count, 8) : 0, "observed bits");
  ByteReader values(r.raw(2 * h.value_count, "values"), path);

  GridConfig config;
  try {
    config = h.config();
    config.validate();
    if (!lossless) {
      checkMaxLikelihoodClasses(OccupancyRules(config.occupancy), "the stored thresholds");
    }
  } catch (const Error& e) {
    throw Error(path + ": inconsistent header: " + e.what());
  }
  const OccupancyRules rules(config.occupancy);

  BitReader<2> structure(structure_bytes, h.node_count);
  BitReader<1> observed(observed_bytes, lossless ? h.unknown_leaf_count : 0);
  std::uint64_t unknown_leaves = 0, values_read = 0;
  bool overrun = false;
  std::string problem;
  auto note = [&](const std::string& text) {
    if (problem.empty()) problem = text;
  };
  auto nextValue = [&](LogOdds& value) {
    if (values_read >= h.value_count) {
      note("the value section ends after " + std::to_string(h.value_count) +
           " values, but the structure needs more");
      return false;
    }
    ++values_read;
    // Any int16: unknown, or steps saturated at +-kMaxSteps (files before 2026-12-24 could hold
    // a wider range), as every map's updates are.
    const std::int16_t steps = values.i16("value");
    value = steps == LogOdds::kUnknownSteps ? LogOdds::unknown() : LogOdds::fromSteps(steps);
    return true;
  };
  auto source = [&]() -> std::pair<bool, LogOdds> {
    std::uint8_t code = 0;
    if (!structure.next(code)) {
      overrun = true;
      return {false, LogOdds::unknown()};
    }
    if (code == kCodeInner) return {true, LogOdds::unknown()};
    const std::uint64_t node = structure.consumed() - 1;
    if (code == kCodeUnknown) ++unknown_leaves;
    if (!lossless) {
      if (code == kCodeFree) return {false, rules.clampMin()};
      if (code == kCodeOccupied) return {false, rules.clampMax()};
      return {false, LogOdds::unknown()};
    }
    LogOdds value;
    if (code == kCodeUnknown) {
      std::uint8_t seen = 0;
      if (!observed.next(seen)) {
        note("the observed bits end after " + std::to_string(h.unknown_leaf_count) +
             " unknown leaves, but the structure has more");
        return {false, LogOdds::unknown()};
      }
      if (seen == 0 || !nextValue(value)) return {false, LogOdds::unknown()};
      if (value.isUnknown() || rules.classify(value) != Occupancy::Unknown) {
        note("node " + std::to_string(node) + " is coded unknown but its stored value " +
             std::to_string(value.steps()) + " steps is " + toString(rules.classify(value)) +
             (value.isUnknown() ? " (the never-observed code)" : ""));
      }
      return {false, value};
    }
    if (!nextValue(value)) return {false, code == kCodeFree ? rules.clampMin() : rules.clampMax()};
    const auto coded = static_cast<Occupancy>(code);
    if (rules.classify(value) != coded) {
      note("node " + std::to_string(node) + " is coded " + toString(coded) +
           " but its stored value " + std::to_string(value.steps()) + " steps is " +
           toString(rules.classify(value)));
    }
    return {false, value};
  };

  std::optional<AdaptiveGrid<N>> grid;
  try {
    const CellKey root_min{h.root_min_x, h.root_min_y};
    grid.emplace(AdaptiveGrid<N>::fromPreorder(config, h.depth, root_min, source));
  } catch (const Error& e) {
    throw Error(path + ": inconsistent structure: " + e.what());
  }
  if (overrun) {
    throw Error(path + ": inconsistent structure: the stream of " + std::to_string(h.node_count) +
                " nodes ends before the tree is complete");
  }
  if (structure.consumed() != h.node_count) {
    throw Error(path + ": inconsistent structure: the tree is complete after " +
                std::to_string(structure.consumed()) + " nodes, but the stream holds " +
                std::to_string(h.node_count));
  }
  if (!problem.empty()) throw Error(path + ": inconsistent: " + problem);
  if (unknown_leaves != h.unknown_leaf_count || values_read != h.value_count) {
    throw Error(path + ": inconsistent: the structure has " + std::to_string(unknown_leaves) +
                " unknown leaves and uses " + std::to_string(values_read) +
                " values; the header says " + std::to_string(h.unknown_leaf_count) + " and " +
                std::to_string(h.value_count));
  }
  if (!structure.paddingIsZero() || !observed.paddingIsZero()) {
    throw Error(path + ": inconsistent: unused bits at the end of a section are not 0");
  }
  return std::move(*grid);
}

template <int N>
AdaptiveGrid<N> decodeMap(std::string_view bytes, const std::string& path) {
  const MapFileHeader h = parseHeader(bytes, path);
  checkCrcAndSize(bytes, h, path);
  return decodeTree<N>(bytes, h, path);
}

}  // namespace

GridConfig MapFileHeader::config() const {
  GridConfig c;
  c.origin = {origin_x, origin_y};
  c.size = {size_x, size_y};
  c.resolution = resolution;
  c.robot_size = robot_size;
  c.occupancy = occupancy;
  c.allow_growth = allow_growth;
  c.max_depth = max_depth;
  c.max_nodes = static_cast<std::size_t>(max_nodes);
  c.max_extent = max_extent;
  return c;
}

namespace {

// The tree a max-likelihood file stores: every leaf snapped to its class (free to the clamp
// minimum, occupied to the clamp maximum, the rest to unknown), then blocks of equal leaves
// merged, as the loader would merge them. This is the paper's black / white / gray tree, and
// smaller than the online tree, whose free (or occupied) leaves may differ in value.
template <int N>
AdaptiveGrid<N> classTree(const AdaptiveGrid<N>& grid) {
  const OccupancyRules& rules = grid.rules();
  std::vector<std::pair<bool, LogOdds>> stream;
  stream.reserve(grid.nodeCount());
  grid.visitPreorder([&](bool inner, LogOdds value) {
    const Occupancy occupancy = rules.classify(value);
    stream.emplace_back(inner, inner ? LogOdds::unknown()
                               : occupancy == Occupancy::Free     ? rules.clampMin()
                               : occupancy == Occupancy::Occupied ? rules.clampMax()
                                                                  : LogOdds::unknown());
  });
  std::size_t at = 0;
  return AdaptiveGrid<N>::fromPreorder(grid.config(), grid.depth(), grid.rootMinKey(),
                                       [&] { return stream[at++]; });
}

template <int N>
std::string encodeTree(const AdaptiveGrid<N>& grid, SaveMode mode) {
  const Sections s = buildSections(grid, mode);
  MapFileHeader h = headerOf(grid, mode);
  h.unknown_leaf_count = s.unknown_leaves;
  h.value_count = s.value_count;
  ByteWriter w;
  w.reserve(MapFileHeader::kBytes + s.structure.bytes().size() + s.observed.bytes().size() +
            s.values.size() + kCrcBytes);
  writeHeader(w, h);
  w.raw(s.structure.bytes());
  w.raw(s.observed.bytes());
  w.raw(s.values.bytes());
  w.u32(crc32(w.bytes()));
  return w.take();
}

}  // namespace

template <int N>
std::string encodeMap(const AdaptiveGrid<N>& grid, SaveMode mode) {
  if (mode != SaveMode::Lossless && mode != SaveMode::MaxLikelihood) {
    throw Error("encodeMap: unknown SaveMode " + std::to_string(static_cast<int>(mode)));
  }
  if (mode == SaveMode::Lossless) return encodeTree(grid, mode);
  checkMaxLikelihoodClasses(grid.rules(), "encodeMap");
  return encodeTree(classTree(grid), mode);
}

template <int N>
void saveMap(const AdaptiveGrid<N>& grid, const std::string& path, SaveMode mode) {
  const std::string bytes = encodeMap(grid, mode);
  writeFileAtomically(path, bytes);
}

template <int N>
std::uint64_t serializedSize(const AdaptiveGrid<N>& grid, SaveMode mode) {
  if (mode == SaveMode::MaxLikelihood) {
    checkMaxLikelihoodClasses(grid.rules(), "serializedSize");
    return MapFileHeader::kBytes + ceilDiv(classTree(grid).nodeCount(), 4) + kCrcBytes;
  }
  std::uint64_t nodes = 0, unknown = 0, values = 0;
  const OccupancyRules& rules = grid.rules();
  grid.visitPreorder([&](bool inner, LogOdds value) {
    ++nodes;
    if (inner) return;
    const Occupancy occupancy = rules.classify(value);
    if (occupancy == Occupancy::Unknown) ++unknown;
    if (mode == SaveMode::Lossless && !value.isUnknown()) ++values;
  });
  return MapFileHeader::kBytes + ceilDiv(nodes, 4) +
         (mode == SaveMode::Lossless ? ceilDiv(unknown, 8) : 0) + 2 * values + kCrcBytes;
}

MapFileHeader readMapHeader(const std::string& path) {
  const std::string bytes =
      detail::readRegularFile(path, "map file", MapFileHeader::kBytes, /*whole=*/false);
  return parseHeader(bytes, path);
}

template <int N>
AdaptiveGrid<N> loadMapAs(const std::string& path) {
  const std::string bytes = readWholeFile(path, "map file");
  return decodeMap<N>(bytes, path);
}

AnyAdaptiveGrid loadMap(const std::string& path) {
  const std::string bytes = readWholeFile(path, "map file");
  const MapFileHeader h = parseHeader(bytes, path);
  checkCrcAndSize(bytes, h, path);
  switch (h.branching) {
    case 4: return decodeTree<4>(bytes, h, path);
    case 9: return decodeTree<9>(bytes, h, path);
    case 16: return decodeTree<16>(bytes, h, path);
    default:
      throw Error(path + ": holds a tree with N = " + std::to_string(h.branching) +
                  ", expected N = 4, 9 or 16");
  }
}

#define AGM_INSTANTIATE(N)                                                                  \
  template std::string encodeMap<N>(const AdaptiveGrid<N>&, SaveMode);                      \
  template void saveMap<N>(const AdaptiveGrid<N>&, const std::string&, SaveMode);           \
  template std::uint64_t serializedSize<N>(const AdaptiveGrid<N>&, SaveMode);               \
  template AdaptiveGrid<N> loadMapAs<N>(const std::string&);
AGM_INSTANTIATE(4)
AGM_INSTANTIATE(9)
AGM_INSTANTIATE(16)
#undef AGM_INSTANTIATE

}  // namespace agm::io
