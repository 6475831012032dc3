#pragma once
// The storage of an AdaptiveGrid: blocks of N sibling cells in one std::vector, addressed by a
// 32-bit index, with pruned blocks kept on an intrusive free list (the first bytes of a free
// block hold the index of the next free block), so reuse costs no extra memory and no node
// is ever a heap allocation of its own. Layout as in UFOMap's index_node.h.
//
// 'Cell' is Node for blocks of inner levels and LogOdds for blocks of finest cells, which
// need no inner bit and no child index: 2 bytes a cell instead of 4.

#include "agm/core/node.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

namespace agm {

template <int N, class Cell>
class BlockArena {
  static_assert(std::is_trivially_copyable_v<Cell>, "arena cells are copied as bytes");
  static_assert(N * sizeof(Cell) >= sizeof(std::uint32_t), "a free block must hold a 32-bit link");

 public:
  static constexpr std::uint32_t kNoBlock = Node::kMaxBlocks;  // Ends the free list.

  // A block of N cells, each set to 'fill'. Reuses a freed block when there is one. The caller
  // checks the node budget (both arenas share it).
  [[nodiscard]] std::uint32_t allocate(Cell fill) {
    std::uint32_t block;
    if (free_head_ != kNoBlock) {
      block = free_head_;
      std::memcpy(&free_head_, static_cast<const void*>(cells_.data() + index(block, 0)), sizeof free_head_);
      --free_count_;
    } else {
      block = static_cast<std::uint32_t>(cells_.size() / N);
      if (cells_.capacity() - cells_.size() < static_cast<std::size_t>(N)) {
        // Grow by an eighth, not the vector's doubling: a map being built then holds at most
        // 1/8 spare capacity, at the price of copying each block about eight times over. In
        // whole blocks: a capacity between two blocks would let the resize below double it.
        const std::size_t blocks = cells_.size() / N;
        cells_.reserve((blocks + std::max<std::size_t>(blocks / 8, kMinGrowthBlocks)) * N);
      }
      cells_.resize(cells_.size() + N);
    }
    std::fill_n(cells_.begin() + static_cast<std::ptrdiff_t>(index(block, 0)), N, fill);
    return block;
  }

  // Returns 'block' to the free list. Its cells must no longer be referenced.
  void release(std::uint32_t block) {
    std::memcpy(static_cast<void*>(cells_.data() + index(block, 0)), &free_head_, sizeof free_head_);
    free_head_ = block;
    ++free_count_;
  }

  [[nodiscard]] Cell& at(std::uint32_t block, int child) { return cells_[index(block, child)]; }
  [[nodiscard]] const Cell& at(std::uint32_t block, int child) const { return cells_[index(block, child)]; }
  [[nodiscard]] const Cell* blockData(std::uint32_t block) const { return cells_.data() + index(block, 0); }
  [[nodiscard]] Cell* blockData(std::uint32_t block) { return cells_.data() + index(block, 0); }

  [[nodiscard]] std::size_t blocksInUse() const { return cells_.size() / N - free_count_; }
  [[nodiscard]] std::size_t freeBlocks() const { return free_count_; }
  // The arena's heap bytes: its vector's capacity.
  [[nodiscard]] std::size_t heapBytes() const { return cells_.capacity() * sizeof(Cell); }

  void clear() {
    cells_.clear();
    free_head_ = kNoBlock;
    free_count_ = 0;
  }
  void swap(BlockArena& other) noexcept {
    cells_.swap(other.cells_);
    std::swap(free_head_, other.free_head_);
    std::swap(free_count_, other.free_count_);
  }
  void reserveBlocks(std::size_t blocks) { cells_.reserve(blocks * N); }

 private:
  static constexpr std::size_t kMinGrowthBlocks = 16;

  static constexpr std::size_t index(std::uint32_t block, int child) {
    return static_cast<std::size_t>(block) * N + static_cast<std::size_t>(child);
  }

  std::vector<Cell> cells_;
  std::uint32_t free_head_ = kNoBlock;
  std::size_t free_count_ = 0;
};

}  // namespace agm
