#pragma once
// A block of the N finest cells under one node: what most of a mapped tree is made of (three
// quarters of its nodes on a mapped floor), so its size is most of the map's.
//
// For N = 9 the cells are packed into 16 bytes, 14 bits each, instead of 9 x 2 bytes: a LogOdds
// spans +-LogOdds::kMaxSteps (8191) plus the unknown code, which is 16,384 codes. Read and
// written one cell at a time, as the ray walk does; a block is one aligned 16-byte word, so a
// cell never costs more than that word's load. Other N keep one 2-byte LogOdds a cell (N = 4:
// 8 bytes either way).

#include "agm/core/log_odds.hpp"

#include <array>
#include <cstdint>
#include <cstring>

namespace agm {

template <int N>
class FinestBlock {
 public:
  FinestBlock() : FinestBlock(LogOdds::unknown()) {}  // Every cell unknown.
  explicit FinestBlock(LogOdds fill) { cells_.fill(fill); }

  [[nodiscard]] LogOdds get(int i) const { return cells_[static_cast<std::size_t>(i)]; }
  void set(int i, LogOdds value) { cells_[static_cast<std::size_t>(i)] = value; }
  [[nodiscard]] bool allEqual() const {
    for (const LogOdds cell : cells_) {
      if (cell != cells_[0]) return false;
    }
    return true;
  }

 private:
  std::array<LogOdds, N> cells_;
};

template <>
class FinestBlock<9> {
 public:
  FinestBlock() : FinestBlock(LogOdds::unknown()) {}  // Every cell unknown.
  explicit FinestBlock(LogOdds fill) {
    const Word code = encode(fill);
    for (int i = 0; i < 9; ++i) bits_ |= code << (kBits * i);
  }

  // A cell is read from the 8 bytes that hold it (at most 8 bytes in: 14 bits never cross
  // the last 8), one load and a shift instead of a 128-bit shift; this needs the word's low
  // bits first in memory.
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "get() reads the word's bytes little-endian");
  [[nodiscard]] LogOdds get(int i) const {
    const int bit = kBits * i;
    const int byte = bit >> 3 < 8 ? bit >> 3 : 8;
    std::uint64_t window;
    std::memcpy(&window, reinterpret_cast<const unsigned char*>(&bits_) + byte, sizeof window);
    return decode(static_cast<std::uint32_t>(window >> (bit - 8 * byte)) & kMask);
  }
  void set(int i, LogOdds value) {
    const int shift = kBits * i;
    bits_ = (bits_ & ~(Word{kMask} << shift)) | (encode(value) << shift);
  }
  // Whether all nine cells hold one value: the bits of nine copies of the first cell's code.
  [[nodiscard]] bool allEqual() const {
    const Word code = bits_ & kMask;
    Word all = 0;
    for (int i = 0; i < 9; ++i) all |= code << (kBits * i);
    return bits_ == all;
  }

 private:
  __extension__ using Word = unsigned __int128;
  static constexpr int kBits = 14;
  static constexpr std::uint32_t kMask = (1u << kBits) - 1;
  static constexpr int kUnknownCode = -(1 << (kBits - 1));  // -8192: one past -kMaxSteps.
  static_assert(LogOdds::kMaxSteps == (1 << (kBits - 1)) - 1, "14 bits hold +-kMaxSteps and the unknown code");

  // Two's complement in 14 bits; unknown (INT16_MIN) becomes -8192, the one code no value takes.
  // A value past +-kMaxSteps (only LogOdds::fromStepsUnchecked makes one) saturates through
  // LogOdds::fromSteps rather than wrap into another value or into unknown.
  static Word encode(LogOdds value) {
    const int steps = value.isUnknown() ? kUnknownCode : LogOdds::fromSteps(value.steps()).steps();
    return Word{static_cast<std::uint32_t>(steps) & kMask};
  }
  static LogOdds decode(std::uint32_t code) {
    // Sign-extend the 14 bits: flip the sign bit, then take it back off.
    const int steps = static_cast<int>(code ^ kSignBit) - static_cast<int>(kSignBit);
    return LogOdds::fromStepsUnchecked(
        static_cast<LogOdds::Steps>(steps == kUnknownCode ? LogOdds::kUnknownSteps : steps));
  }
  static constexpr std::uint32_t kSignBit = 1u << (kBits - 1);

  Word bits_ = 0;
};

static_assert(sizeof(FinestBlock<9>) == 16, "nine finest cells in 16 bytes");
static_assert(sizeof(FinestBlock<4>) == 8, "four finest cells in 8 bytes");

}  // namespace agm
