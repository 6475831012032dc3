#pragma once
// Hashes of raw bytes, for telling scans apart without keeping them: defined here rather than
// taken from std::hash, whose values differ between standard libraries (MSVC's std::hash of a
// string is FNV-1a itself, so the two would not be independent there).

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace agm::mapping::detail {

// FNV-1a, 64 bits (Fowler, Noll, Vo). Chained through 'hash', it is the hash of the
// concatenated bytes.
constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ULL;
inline std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t hash = kFnvOffsetBasis) {
  const auto* byte = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) hash = (hash ^ byte[i]) * 1099511628211ULL;
  return hash;
}

// A second hash of other construction: each 8-byte word (the last zero-padded) added in and
// stirred by SplitMix64's finaliser (Steele, Lea and Flood 2014), the length mixed in last.
inline std::uint64_t splitMixHash(const void* data, std::size_t bytes) {
  auto stir = [](std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  const auto* byte = static_cast<const unsigned char*>(data);
  std::uint64_t hash = 0x9e3779b97f4a7c15ULL;
  for (std::size_t i = 0; i < bytes; i += 8) {
    std::uint64_t word = 0;
    std::memcpy(&word, byte + i, bytes - i < 8 ? bytes - i : 8);
    hash = stir(hash + word);
  }
  return stir(hash ^ bytes);
}

}  // namespace agm::mapping::detail
