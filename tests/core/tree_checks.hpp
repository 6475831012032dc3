#pragma once
// Test helpers that look at a tree's shape through its public pre-order stream.

#include "agm/core/adaptive_grid.hpp"

#include <cstddef>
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
