#pragma once
// Compile-time facts about a tree whose cells split into N = k x k children.

#include <cstdint>

namespace agm {

// The side k of a branching factor N = k * k, or 0 when N is not a square greater than 1.
[[nodiscard]] constexpr int sideOfBranching(int n) {
  for (int k = 2; k * k <= n; ++k) {
    if (k * k == n) return k;
  }
  return 0;
}

// The deepest tree whose finest cells still have 32-bit keys with room to grow: k^depth must
// not exceed 2^30, so keys of a grown root stay inside std::int32_t.
[[nodiscard]] constexpr int maxDepthForSide(int k) {
  int depth = 0;
  std::int64_t cells = 1;
  while (cells * k <= (std::int64_t{1} << 30)) {
    cells *= k;
    ++depth;
  }
  return depth;
}

// k^exponent as a 64-bit integer.
[[nodiscard]] constexpr std::int64_t power(int k, int exponent) {
  std::int64_t result = 1;
  for (int i = 0; i < exponent; ++i) result *= k;
  return result;
}

}  // namespace agm
