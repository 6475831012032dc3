#pragma once
// One node of an AdaptiveGrid: a single 32-bit word.
//
// Why 4 bytes: OctoMap spends 16 B per node plus a 64 B child-pointer array per inner node.
// Here a leaf is its quantised log-odds, and an inner node is the index of its block of N
// children in the arena plus a 3-bit summary of what its subtree contains (UFOMap's
// contains_free / contains_unknown idea), so "is anything occupied here?" stops high up.
//
//   leaf:  bit 31 = 0, bits 0..15 = LogOdds steps (int16; INT16_MIN means unknown)
//   inner: bit 31 = 1, bits 28..30 = summary (unknown, free, occupied), bits 0..27 = block

#include "agm/core/log_odds.hpp"
#include "agm/core/occupancy.hpp"

#include <cstdint>

namespace agm {

// Which kinds of space a subtree holds, as bits.
struct Summary {
  static constexpr std::uint8_t kUnknown = 1;
  static constexpr std::uint8_t kFree = 2;
  static constexpr std::uint8_t kOccupied = 4;

  // One bit per Occupancy value, so this is a shift, not a branch.
  [[nodiscard]] static constexpr std::uint8_t of(Occupancy occupancy) {
    return static_cast<std::uint8_t>(1u << static_cast<unsigned>(occupancy));
  }
};

static_assert(Summary::of(Occupancy::Unknown) == Summary::kUnknown && Summary::of(Occupancy::Free) == Summary::kFree &&
                  Summary::of(Occupancy::Occupied) == Summary::kOccupied,
              "Summary's bits are 1 << Occupancy");

class Node {
 public:
  static constexpr std::uint32_t kMaxBlocks = std::uint32_t{1} << 28;

  constexpr Node() : word_(leafWord(LogOdds::unknown())) {}

  [[nodiscard]] static constexpr Node leaf(LogOdds value) { return Node(leafWord(value)); }
  [[nodiscard]] static constexpr Node inner(std::uint32_t block, std::uint8_t summary) {
    return Node(kInnerBit | (static_cast<std::uint32_t>(summary & 7u) << 28) |
                (block & kBlockMask));
  }

  [[nodiscard]] constexpr bool isLeaf() const { return (word_ & kInnerBit) == 0; }
  [[nodiscard]] constexpr bool isInner() const { return !isLeaf(); }
  // Precondition: isLeaf().
  [[nodiscard]] constexpr LogOdds value() const {
    return LogOdds::fromStepsUnchecked(static_cast<LogOdds::Steps>(word_ & 0xFFFFu));
  }
  // Precondition: isInner().
  [[nodiscard]] constexpr std::uint32_t block() const { return word_ & kBlockMask; }
  [[nodiscard]] constexpr std::uint8_t summary() const {
    return static_cast<std::uint8_t>((word_ >> 28) & 7u);
  }
  [[nodiscard]] constexpr std::uint32_t word() const { return word_; }
  [[nodiscard]] static constexpr Node fromWord(std::uint32_t word) { return Node(word); }

  constexpr bool operator==(Node other) const { return word_ == other.word_; }
  constexpr bool operator!=(Node other) const { return word_ != other.word_; }

 private:
  static constexpr std::uint32_t kInnerBit = std::uint32_t{1} << 31;
  static constexpr std::uint32_t kBlockMask = kMaxBlocks - 1;

  constexpr explicit Node(std::uint32_t word) : word_(word) {}
  static constexpr std::uint32_t leafWord(LogOdds value) {
    return static_cast<std::uint16_t>(value.steps());
  }

  std::uint32_t word_;
};

static_assert(sizeof(Node) == 4, "a node is one 32-bit word");

}  // namespace agm
