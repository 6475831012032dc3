#pragma once
// Test helpers that look at a tree's shape through its public pre-order stream.

#include "agm/core/adaptive_grid.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace agm::test {

struct PreorderNode {
  bool inner;
  LogOdds value;
};

template <int N>
std::vector<PreorderNode> preorderOf(const AdaptiveGrid<N>& grid) {
  std::vector<PreorderNode> nodes;
  grid.visitPreorder([&](bool inner, LogOdds value) { nodes.push_back({inner, value}); });
  return nodes;
}

// How many finest cells of the root 'grid' answers differently (logOdds) from expected(key).
template <int N, class Expected>
std::size_t cellsDiffering(const AdaptiveGrid<N>& grid, Expected&& expected) {
  const CellKey min = grid.rootMinKey();
  std::size_t differing = 0;
  for (std::int64_t y = 0; y < grid.rootCells(); ++y) {
    for (std::int64_t x = 0; x < grid.rootCells(); ++x) {
      const CellKey key{static_cast<std::int32_t>(min.x + x), static_cast<std::int32_t>(min.y + y)};
      differing += grid.logOdds(key) != expected(key);
    }
  }
  return differing;
}

// True when no inner node has N leaf children of equal value. 'at' walks the stream.
template <int N>
bool isFullyMerged(const std::vector<PreorderNode>& nodes, std::size_t& at) {
  const PreorderNode node = nodes[at++];
  if (!node.inner) return true;
  bool all_equal_leaves = true;
  bool merged = true;
  LogOdds first;
  for (int i = 0; i < N; ++i) {
    const PreorderNode child = nodes[at];
    if (child.inner) all_equal_leaves = false;
    if (i == 0) first = child.value;
    if (!child.inner && child.value != first) all_equal_leaves = false;
    merged = isFullyMerged<N>(nodes, at) && merged;
  }
  return merged && !all_equal_leaves;
}

template <int N>
bool isFullyMerged(const AdaptiveGrid<N>& grid) {
  const auto nodes = preorderOf(grid);
  std::size_t at = 0;
  return isFullyMerged<N>(nodes, at) && at == nodes.size();
}

}  // namespace agm::test
