#pragma once
// The cells one scan has already updated in a flat grid: one byte per cell of the grid, at the
// cell's own index, holding the number of the scan that last updated it (Cartographer's update
// marker kept beside the map). A scan starts by counting on, not by clearing, so marking a cell
// is a load, a comparison and a store, with no index of its own and no bounds of its own to
// keep in registers; the bytes are cleared once every 255 scans, when the number wraps. The textbook grid of bench/ keeps
// the same byte a cell.

#include "agm/core/always_inline.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace agm {

class CellStamps {
 public:
  // Starts a scan over a grid of 'cells' cells, with no cell marked.
  void reset(std::size_t cells) {
    if (stamps_.size() != cells) {
      stamps_.assign(cells, 0);
      scan_ = 0;
    }
    if (++scan_ == 0) {  // Wrapped: every stamp may equal a later scan's number.
      std::fill(stamps_.begin(), stamps_.end(), std::uint8_t{0});
      scan_ = 1;
    }
  }

  // The marks as a loop holds them (a pointer and the scan's number, in registers).
  class Window {
   public:
    // Marks cell 'index' (< the 'cells' given to reset()). Returns true when it was not marked
    // yet in this scan.
    AGM_MEMBER_INLINE bool mark(std::size_t index) {
      if (stamps_[index] == scan_) return false;
      stamps_[index] = scan_;
      return true;
    }

   private:
    friend class CellStamps;
    Window(std::uint8_t* stamps, std::uint8_t scan) : stamps_(stamps), scan_(scan) {}
    std::uint8_t* stamps_;
    std::uint8_t scan_;
  };
  [[nodiscard]] Window window() { return Window(stamps_.data(), scan_); }

  // The heap bytes the stamps hold.
  [[nodiscard]] std::size_t heapBytes() const { return stamps_.capacity(); }

 private:
  std::vector<std::uint8_t> stamps_;
  std::uint8_t scan_ = 0;
};

}  // namespace agm
