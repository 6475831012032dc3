#pragma once
// The cells one scan changes, each once (Cartographer's update-marker idea, without marking
// the map itself): an open-addressing table from CellKey to the update chosen for it, reused
// across scans. When a cell is reached twice, the larger update wins, so a hit beats a miss.

#include "agm/core/cell_key.hpp"
#include "agm/core/log_odds.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace agm {

class CellUpdateSet {
 public:
  struct Entry {
    CellKey key;
    LogOddsDelta delta;
  };

  CellUpdateSet() { slots_.assign(kInitialSlots, kEmpty); }

  // Records 'delta' for 'key', keeping the larger of it and any update already recorded.
  void add(CellKey key, LogOddsDelta delta) {
    if ((entries_.size() + 1) * 2 > slots_.size()) rehash(slots_.size() * 2);
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t slot = hash(key) & mask;; slot = (slot + 1) & mask) {
      const std::uint32_t index = slots_[slot];
      if (index == kEmpty) {
        slots_[slot] = static_cast<std::uint32_t>(entries_.size());
        entries_.push_back({key, delta});
        entry_slots_.push_back(static_cast<std::uint32_t>(slot));
        return;
      }
      Entry& entry = entries_[index];
      if (entry.key == key) {
        if (delta.steps > entry.delta.steps) entry.delta = delta;
        return;
      }
    }
  }

  // The updates in the order their cells were first reached.
  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }
  [[nodiscard]] std::size_t size() const { return entries_.size(); }

  // Empties the set, keeping its memory for the next scan.
  void clear() {
    for (const std::uint32_t slot : entry_slots_) slots_[slot] = kEmpty;
    entries_.clear();
    entry_slots_.clear();
  }

 private:
  static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
  static constexpr std::size_t kInitialSlots = 1024;

  static std::size_t hash(CellKey key) { return CellKeyHash{}(key); }

  void rehash(std::size_t slot_count) {
    slots_.assign(slot_count, kEmpty);
    const std::size_t mask = slot_count - 1;
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      std::size_t slot = hash(entries_[i].key) & mask;
      while (slots_[slot] != kEmpty) slot = (slot + 1) & mask;
      slots_[slot] = static_cast<std::uint32_t>(i);
      entry_slots_[i] = static_cast<std::uint32_t>(slot);
    }
  }

  std::vector<std::uint32_t> slots_;
  std::vector<Entry> entries_;
  std::vector<std::uint32_t> entry_slots_;  // Where each entry sits, so clear() is exact.
};

}  // namespace agm
