#pragma once
// The storage of an AdaptiveGrid: blocks of N sibling nodes in one std::vector, addressed by a
// 32-bit index, with pruned blocks kept on an intrusive free list (the first node of a free
// block holds the index of the next free block), so reuse costs no extra memory and no node
// is ever a heap allocation of its own. Layout as in UFOMap's index_node.h.

#include "agm/core/error.hpp"
#include "agm/core/node.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace agm {

template <int N>
class BlockArena {
 public:
  static constexpr std::uint32_t kNoBlock = Node::kMaxBlocks;  // Ends the free list.

  // 'max_blocks' bounds allocate(): past it, allocate() throws instead of growing.
  explicit BlockArena(std::size_t max_blocks = Node::kMaxBlocks)
      : max_blocks_(std::min<std::size_t>(max_blocks, Node::kMaxBlocks)) {}

  // A block of N nodes, each set to 'fill'. Reuses a freed block when there is one.
  [[nodiscard]] std::uint32_t allocate(Node fill) {
    std::uint32_t block;
    if (free_head_ != kNoBlock) {
      block = free_head_;
      free_head_ = nodes_[index(block, 0)].word();
      --free_count_;
    } else {
      const std::size_t blocks = nodes_.size() / N;
      if (blocks >= max_blocks_) {
        throw Error("AdaptiveGrid: node budget exhausted: " + std::to_string(blocks * N) +
                    " nodes in use, limit " + std::to_string(max_blocks_ * N) +
                    " (GridConfig::max_nodes)");
      }
      block = static_cast<std::uint32_t>(blocks);
      nodes_.resize(nodes_.size() + N);
    }
    std::fill_n(nodes_.begin() + static_cast<std::ptrdiff_t>(index(block, 0)), N, fill);
    return block;
  }

  // Returns 'block' to the free list. Its nodes must no longer be referenced.
  void release(std::uint32_t block) {
    nodes_[index(block, 0)] = Node::fromWord(free_head_);
    free_head_ = block;
    ++free_count_;
  }

  [[nodiscard]] Node& at(std::uint32_t block, int child) { return nodes_[index(block, child)]; }
  [[nodiscard]] const Node& at(std::uint32_t block, int child) const {
    return nodes_[index(block, child)];
  }
  [[nodiscard]] const Node* blockData(std::uint32_t block) const {
    return nodes_.data() + index(block, 0);
  }

  [[nodiscard]] std::size_t blocksInUse() const { return nodes_.size() / N - free_count_; }
  [[nodiscard]] std::size_t freeBlocks() const { return free_count_; }
  // The arena's heap bytes: its vector's capacity.
  [[nodiscard]] std::size_t heapBytes() const { return nodes_.capacity() * sizeof(Node); }

  void clear() {
    nodes_.clear();
    free_head_ = kNoBlock;
    free_count_ = 0;
  }
  // Drops all storage, including capacity.
  void swap(BlockArena& other) noexcept {
    nodes_.swap(other.nodes_);
    std::swap(free_head_, other.free_head_);
    std::swap(free_count_, other.free_count_);
    std::swap(max_blocks_, other.max_blocks_);
  }
  void reserveBlocks(std::size_t blocks) { nodes_.reserve(blocks * N); }
  void shrinkToFit() { nodes_.shrink_to_fit(); }

 private:
  static constexpr std::size_t index(std::uint32_t block, int child) {
    return static_cast<std::size_t>(block) * N + static_cast<std::size_t>(child);
  }

  std::vector<Node> nodes_;
  std::uint32_t free_head_ = kNoBlock;
  std::size_t free_count_ = 0;
  std::size_t max_blocks_;
};

}  // namespace agm
