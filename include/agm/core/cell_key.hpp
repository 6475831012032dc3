#pragma once
// Integer cell coordinates at the finest level of a map's lattice.

#include <cstddef>
#include <cstdint>
#include <functional>

namespace agm {

// A CellKey names the finest cell [x * res, (x + 1) * res) x [y * res, (y + 1) * res),
// measured from the map's configured origin. Keys are stable: growing a tree does not change
// the key of any cell (unlike its CellCode, which gains a leading digit).
struct CellKey {
  std::int32_t x = 0;
  std::int32_t y = 0;

  constexpr bool operator==(const CellKey& o) const { return x == o.x && y == o.y; }
  constexpr bool operator!=(const CellKey& o) const { return !(*this == o); }
  // Row-major order (y, then x), so sorted keys sweep the map row by row.
  constexpr bool operator<(const CellKey& o) const { return y != o.y ? y < o.y : x < o.x; }

  // A 64-bit number unique to this key, for hashing and sorting.
  [[nodiscard]] constexpr std::uint64_t packed() const {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(y)) << 32) |
           static_cast<std::uint32_t>(x);
  }
};

struct CellKeyHash {
  std::size_t operator()(const CellKey& key) const {
    // splitmix64 finaliser: packed keys of neighbouring cells differ in few bits.
    std::uint64_t z = key.packed() + 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return static_cast<std::size_t>(z ^ (z >> 31));
  }
};

}  // namespace agm
