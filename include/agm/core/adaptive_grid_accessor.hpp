#pragma once
// Cached access for runs of nearby queries and updates on one AdaptiveGrid (Bonxai's
// VoxelGrid::Accessor idea). Each remembers the descent to the last leaf it found, so the next
// call starts from the deepest remembered ancestor that holds the new key instead of from the
// root. The cache is this object's own state, never a 'mutable' member of the map, so const
// queries on the map stay safe from many threads; use one accessor per thread.
//
// The cache carries the map's epoch: after growth, a merge, clear() or compact() (by anyone)
// it starts again from the root by itself, so an accessor stays valid across updates.
//
// - AdaptiveGridAccessor<N>: reads (grid.accessor()).
// - AdaptiveGridCursor<N>: reads and updates (grid.cursor()), e.g. the scan inserter applying
//   a scan's hits, which lie close to one another.

#include "agm/core/cell_key.hpp"
#include "agm/core/log_odds.hpp"
#include "agm/core/occupancy.hpp"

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
    return grid_->findAlong(path_, grid_->local(key));
  }
  [[nodiscard]] Occupancy occupancy(CellKey key) { return grid_->rules().classify(logOdds(key)); }

  // The last leaf found: its depth, and its minimum corner and side in finest cells.
  [[nodiscard]] int leafDepth() const { return path_.level; }
  [[nodiscard]] CellKey leafMinKey() const { return grid_->pathMinKey(path_); }
  [[nodiscard]] std::int64_t leafCells() const { return grid_->levelCells(path_.level); }

 protected:
  const AdaptiveGrid<N>* grid_;
  typename AdaptiveGrid<N>::Path path_;
};

// An accessor that also updates, from the same remembered descent.
template <int N>
class AdaptiveGridCursor : public AdaptiveGridAccessor<N> {
 public:
  explicit AdaptiveGridCursor(AdaptiveGrid<N>& grid) : AdaptiveGridAccessor<N>(grid), writable_(&grid) {}

  // As AdaptiveGrid::updateContained(key, delta), from the remembered descent.
  // Precondition: the grid contains 'key'.
  bool update(CellKey key, LogOddsDelta delta) {
    const OccupancyRules& rules = writable_->rules_;
    return writable_->modifyAlong(this->path_, writable_->local(key),
                                  [&](LogOdds old) { return rules.apply(old, delta); });
  }

 private:
  AdaptiveGrid<N>* writable_;
};

}  // namespace agm
