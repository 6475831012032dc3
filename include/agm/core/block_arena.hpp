#pragma once
// The storage of an AdaptiveGrid: blocks of N sibling cells in one buffer, addressed by a
// 32-bit index, with pruned blocks kept on an intrusive free list (the first bytes of a free
// block hold the index of the next free block), so reuse costs no extra memory and no node
// is ever a heap allocation of its own. Layout as in UFOMap's index_node.h.
//
// 'Cell' is Node for blocks of inner levels (N cells a block), and for the finest cells, which
// need no inner bit and no child index, a whole FinestBlock (one cell a block, finest_block.hpp).
//
// Why a realloc'd buffer and not a std::vector: the cells are bytes (trivially copyable), and a
// large buffer's realloc moves its pages (glibc's mremap) instead of copying them, so the arena
// can grow in small steps, holding little spare capacity, without copying a large map at each.

#include "agm/core/node.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>

namespace agm {

template <int N, class Cell>
class BlockArena {
  static_assert(std::is_trivially_copyable_v<Cell> && std::is_trivially_destructible_v<Cell>,
                "arena cells are copied and dropped as bytes");
  static_assert(alignof(Cell) <= alignof(std::max_align_t), "malloc aligns every cell");
  static_assert(N * sizeof(Cell) >= sizeof(std::uint32_t), "a free block must hold a 32-bit link");

 public:
  static constexpr std::uint32_t kNoBlock = Node::kMaxBlocks;  // Ends the free list.

  BlockArena() = default;
  BlockArena(const BlockArena& other) {
    if (other.capacity_ == 0) return;
    reallocate(other.capacity_);
    std::memcpy(static_cast<void*>(cells_), other.cells_, other.blocks_ * kBlockBytes);
    blocks_ = other.blocks_;
    free_head_ = other.free_head_;
    free_count_ = other.free_count_;
  }
  // Member by member, not a swap with this one's defaults: g++ 12 then sees uninitialised reads
  // when an arena is moved inside a std::variant (-Wmaybe-uninitialized).
  BlockArena(BlockArena&& other) noexcept
      : cells_(std::exchange(other.cells_, nullptr)),
        blocks_(std::exchange(other.blocks_, 0)),
        capacity_(std::exchange(other.capacity_, 0)),
        free_head_(std::exchange(other.free_head_, kNoBlock)),
        free_count_(std::exchange(other.free_count_, 0)) {}
  BlockArena& operator=(BlockArena other) noexcept {
    swap(other);
    return *this;
  }
  ~BlockArena() { std::free(cells_); }

  // A block of N cells, each set to 'fill'. Reuses a freed block when there is one. The caller
  // checks the node budget (both arenas share it).
  [[nodiscard]] std::uint32_t allocate(Cell fill) {
    std::uint32_t block;
    if (free_head_ != kNoBlock) {
      block = free_head_;
      std::memcpy(&free_head_, static_cast<const void*>(cells_ + index(block, 0)), sizeof free_head_);
      --free_count_;
    } else {
      // Grow by a 32nd, in whole blocks: a map being built holds at most 1/32 spare capacity.
      if (blocks_ == capacity_) reallocate(capacity_ + std::max<std::size_t>(capacity_ / kGrowthDivisor, kMinGrowthBlocks));
      block = static_cast<std::uint32_t>(blocks_++);
    }
    std::uninitialized_fill_n(cells_ + index(block, 0), N, fill);
    return block;
  }

  // Returns 'block' to the free list. Its cells must no longer be referenced.
  void release(std::uint32_t block) {
    std::memcpy(static_cast<void*>(cells_ + index(block, 0)), &free_head_, sizeof free_head_);
    free_head_ = block;
    ++free_count_;
  }

  [[nodiscard]] Cell& at(std::uint32_t block, int child) { return cells_[index(block, child)]; }
  [[nodiscard]] const Cell& at(std::uint32_t block, int child) const { return cells_[index(block, child)]; }
  [[nodiscard]] const Cell* blockData(std::uint32_t block) const { return cells_ + index(block, 0); }
  [[nodiscard]] Cell* blockData(std::uint32_t block) { return cells_ + index(block, 0); }

  [[nodiscard]] std::size_t blocksInUse() const { return blocks_ - free_count_; }
  [[nodiscard]] std::size_t freeBlocks() const { return free_count_; }
  // The arena's heap bytes: its buffer's capacity.
  [[nodiscard]] std::size_t heapBytes() const { return capacity_ * kBlockBytes; }

  // Drops every block; the capacity stays, as a vector's does.
  void clear() {
    blocks_ = 0;
    free_head_ = kNoBlock;
    free_count_ = 0;
  }
  void swap(BlockArena& other) noexcept {
    std::swap(cells_, other.cells_);
    std::swap(blocks_, other.blocks_);
    std::swap(capacity_, other.capacity_);
    std::swap(free_head_, other.free_head_);
    std::swap(free_count_, other.free_count_);
  }
  void reserveBlocks(std::size_t blocks) {
    if (blocks > capacity_) reallocate(blocks);
  }

 private:
  static constexpr std::size_t kMinGrowthBlocks = 16;
  static constexpr std::size_t kGrowthDivisor = 32;
  static constexpr std::size_t kBlockBytes = N * sizeof(Cell);

  static constexpr std::size_t index(std::uint32_t block, int child) {
    return static_cast<std::size_t>(block) * N + static_cast<std::size_t>(child);
  }
  // Throws std::bad_alloc, leaving the arena as it was, when the memory is not there.
  void reallocate(std::size_t blocks) {
    void* grown = std::realloc(static_cast<void*>(cells_), blocks * kBlockBytes);
    if (grown == nullptr) throw std::bad_alloc();
    cells_ = static_cast<Cell*>(grown);
    capacity_ = blocks;
  }

  Cell* cells_ = nullptr;
  std::size_t blocks_ = 0;    // Blocks handed out, free ones included.
  std::size_t capacity_ = 0;  // Blocks the buffer holds.
  std::uint32_t free_head_ = kNoBlock;
  std::size_t free_count_ = 0;
};

}  // namespace agm
