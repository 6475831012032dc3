#pragma once
// The cells one scan has already updated in a tree (a flat grid's are CellStamps, a byte a
// cell at the cell's own index): one bit per finest cell of the scan's window (the
// box of finest cells its beams can reach), reused from scan to scan. This is Cartographer's
// update marker (kUpdateMarker in grid_2d.cc) kept beside the map instead of inside each cell,
// so the tree's values, and so its merges, never see it. A window of 16 m x 16 m at 5 cm is
// 12.8 kB, which stays in the first-level caches while the scan is inserted.

#include "agm/core/always_inline.hpp"
#include "agm/core/cell_key.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace agm {

class ScanMarks {
 public:
  // Windows above this many cells (a 2,000 m square at 5 cm... or a scan of hostile ranges)
  // are not marked: the inserter gathers such a scan's updates in a hash set instead.
  static constexpr std::uint64_t kMaxCells = std::uint64_t{1} << 28;

  // Starts a scan whose cells all lie in [min, max] (inclusive on both axes), with no cell
  // marked. Returns false, keeping nothing, when the window holds more than kMaxCells.
  bool reset(CellKey min, CellKey max) {
    const std::uint64_t width = static_cast<std::uint64_t>(std::int64_t{max.x} - min.x + 1);
    const std::uint64_t height = static_cast<std::uint64_t>(std::int64_t{max.y} - min.y + 1);
    if (max.x < min.x || max.y < min.y || width > kMaxCells / height) return false;
    min_ = min;
    width_ = width;
    height_ = height;
    const std::size_t words = static_cast<std::size_t>((width * height + 63) / 64);
    if (bits_.size() < words) bits_.resize(words);
    std::fill_n(bits_.begin(), words, std::uint64_t{0});
    return true;
  }

  // The marks as a loop holds them: the window's bounds copied out, so that writing a mark
  // (a 64-bit store) does not make the compiler load them again for the next cell, as it must
  // for the members of this object, which such a store might alias. Valid until reset().
  class Window {
   public:
    // Marks 'key'. Returns true when it was not marked yet in this scan.
    // Precondition: 'key' is inside the window given to reset() (checked: a key outside is a
    // bug in the caller, reported as std::logic_error).
    // Forced inline: as a call (g++ 12 made one in the tree's ray walk) it cost the 9-ary
    // tree's insertion a few percent (bench/README.md).
    AGM_MEMBER_INLINE bool mark(CellKey key) {
      const auto x = static_cast<std::uint64_t>(std::int64_t{key.x} - min_.x);
      const auto y = static_cast<std::uint64_t>(std::int64_t{key.y} - min_.y);
      if (x >= width_ || y >= height_) outside();
      const std::uint64_t index = y * width_ + x;
      std::uint64_t& word = bits_[static_cast<std::size_t>(index >> 6)];
      const std::uint64_t bit = std::uint64_t{1} << (index & 63);
      if ((word & bit) != 0) return false;
      word |= bit;
      return true;
    }

   private:
    friend class ScanMarks;
    Window(std::uint64_t* bits, CellKey min, std::uint64_t width, std::uint64_t height)
        : bits_(bits), min_(min), width_(width), height_(height) {}
    std::uint64_t* bits_;
    CellKey min_;
    std::uint64_t width_, height_;
  };
  [[nodiscard]] Window window() { return Window(bits_.data(), min_, width_, height_); }

  // Marks 'key' (Window::mark).
  bool mark(CellKey key) { return window().mark(key); }

  // The heap bytes the marks hold (their largest window so far).
  [[nodiscard]] std::size_t heapBytes() const { return bits_.capacity() * sizeof(std::uint64_t); }

 private:
  // Out of line, so that mark() stays small enough to inline in a ray walk.
  [[noreturn]] static void outside() { throw std::logic_error("ScanMarks: a key outside the scan's window"); }

  CellKey min_{0, 0};
  std::uint64_t width_ = 0;
  std::uint64_t height_ = 0;
  std::vector<std::uint64_t> bits_;
};

}  // namespace agm
