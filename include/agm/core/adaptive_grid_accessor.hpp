#pragma once
// A read cache for runs of nearby queries on one AdaptiveGrid (Bonxai's VoxelGrid::Accessor
// idea). It remembers the path to the last leaf it found, so the next query starts from the
// deepest remembered ancestor that holds the new key instead of from the root. The cache is
// this object's own state, never a 'mutable' member of the map, so const queries on the map
// stay safe from many threads; use one accessor per thread.
//
// Any update of the map invalidates its accessors (blocks may move or be reused): make a new
// one after updating.

#include "agm/core/cell_key.hpp"
#include "agm/core/log_odds.hpp"
#include "agm/core/node.hpp"
#include "agm/core/occupancy.hpp"

#include <array>
#include <cstdint>

namespace agm {

template <int N>
class AdaptiveGrid;

template <int N>
class AdaptiveGridAccessor {
 public:
  explicit AdaptiveGridAccessor(const AdaptiveGrid<N>& grid) : grid_(&grid) {}

  // The value at 'key'; unknown outside the map.
  [[nodiscard]] LogOdds logOdds(CellKey key) {
    if (!grid_->contains(key)) return LogOdds::unknown();
    descendTo(grid_->local(key));
    return value_;
  }
  [[nodiscard]] Occupancy occupancy(CellKey key) { return grid_->rules().classify(logOdds(key)); }

  // The last leaf found: its depth, and its minimum corner and side in finest cells.
  [[nodiscard]] int leafDepth() const { return level_; }
  [[nodiscard]] CellKey leafMinKey() const {
    const CellKey root = grid_->rootMinKey();
    const std::size_t level = static_cast<std::size_t>(level_);
    return {static_cast<std::int32_t>(root.x + mins_[level].x),
            static_cast<std::int32_t>(root.y + mins_[level].y)};
  }
  [[nodiscard]] std::int64_t leafCells() const { return cells_[static_cast<std::size_t>(level_)]; }

 private:
  static constexpr int kSide = AdaptiveGrid<N>::kSide;
  static constexpr std::size_t kLevels = AdaptiveGrid<N>::kMaxDepth + 1;

  void descendTo(CellKey l) {
    const int depth = grid_->depth();
    if (level_ < 0 || cached_depth_ != depth) {
      level_ = 0;
      cached_depth_ = depth;
      nodes_[0] = grid_->root_;
      mins_[0] = CellKey{0, 0};
      cells_[0] = grid_->rootCells();
    } else if (holds(static_cast<std::size_t>(level_), l)) {
      return;  // Same leaf as last time.
    }
    // Climb to the deepest cached ancestor whose square holds 'l'.
    while (level_ > 0 && !holds(static_cast<std::size_t>(level_), l)) --level_;
    for (;;) {
      const std::size_t level = static_cast<std::size_t>(level_);
      const Node node = nodes_[level];
      if (node.isLeaf()) {
        value_ = node.value();
        return;
      }
      const std::int64_t cells = cells_[level] / kSide;
      const int col = AdaptiveGrid<N>::childIndex(l.x - mins_[level].x, cells);
      const int row = AdaptiveGrid<N>::childIndex(l.y - mins_[level].y, cells);
      const int digit = row * kSide + col;
      mins_[level + 1] = CellKey{static_cast<std::int32_t>(mins_[level].x + col * cells),
                                 static_cast<std::int32_t>(mins_[level].y + row * cells)};
      cells_[level + 1] = cells;
      ++level_;
      if (level_ == depth) {  // Finest cells are bare values in their own arena.
        value_ = grid_->leaves_.at(node.block(), digit);
        return;
      }
      nodes_[level + 1] = grid_->inners_.at(node.block(), digit);
    }
  }
  [[nodiscard]] bool holds(std::size_t level, CellKey l) const {
    return l.x >= mins_[level].x && l.y >= mins_[level].y && l.x - mins_[level].x < cells_[level] &&
           l.y - mins_[level].y < cells_[level];
  }

  const AdaptiveGrid<N>* grid_;
  int level_ = -1;
  int cached_depth_ = -1;
  LogOdds value_;
  std::array<Node, kLevels> nodes_{};     // Copies of the nodes on the cached path.
  std::array<CellKey, kLevels> mins_{};   // Local to the root's corner.
  std::array<std::int64_t, kLevels> cells_{};
};

}  // namespace agm
