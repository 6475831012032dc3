#include "agm/core/finest_block.hpp"

#include <gtest/gtest.h>

#include <array>
#include <random>

namespace agm {
namespace {

// Every value a cell can hold (+-kMaxSteps and unknown) comes back from every cell, and a write
// leaves the other cells as they were: checked against a plain array fed the same writes.
template <int N>
void checkAgainstAnArray() {
  FinestBlock<N> block(LogOdds::unknown());
  std::array<LogOdds, N> reference;
  reference.fill(LogOdds::unknown());
  std::mt19937 rng(N);
  std::uniform_int_distribution<int> cell(0, N - 1);
  auto write = [&](int i, LogOdds value) {
    block.set(i, value);
    reference[static_cast<std::size_t>(i)] = value;
    for (int j = 0; j < N; ++j) ASSERT_EQ(block.get(j), reference[static_cast<std::size_t>(j)]) << "cell " << j;
  };
  for (int steps = -LogOdds::kMaxSteps; steps <= LogOdds::kMaxSteps; ++steps) {
    write(cell(rng), LogOdds::fromSteps(steps));
    if (steps % 97 == 0) write(cell(rng), LogOdds::unknown());
  }
  for (int i = 0; i < N; ++i) {
    for (const LogOdds value : {LogOdds::fromSteps(LogOdds::kMaxSteps), LogOdds::fromSteps(-LogOdds::kMaxSteps),
                                LogOdds::unknown(), LogOdds::fromSteps(0), LogOdds::fromSteps(-1)}) {
      write(i, value);
    }
  }
}

TEST(FinestBlock, NineCellsIn16BytesHoldEveryValue) { checkAgainstAnArray<9>(); }
TEST(FinestBlock, FourCellsHoldEveryValue) { checkAgainstAnArray<4>(); }

TEST(FinestBlock, AFillSetsEveryCell) {
  for (const LogOdds fill : {LogOdds::unknown(), LogOdds::fromSteps(-2048), LogOdds::fromSteps(LogOdds::kMaxSteps),
                             LogOdds::fromSteps(-LogOdds::kMaxSteps)}) {
    const FinestBlock<9> block(fill);
    for (int i = 0; i < 9; ++i) EXPECT_EQ(block.get(i), fill) << "cell " << i;
  }
  // A default block is all unknown, in both layouts.
  const FinestBlock<9> nine;
  for (int i = 0; i < 9; ++i) EXPECT_EQ(nine.get(i), LogOdds::unknown());
  const FinestBlock<4> four;
  for (int i = 0; i < 4; ++i) EXPECT_EQ(four.get(i), LogOdds::unknown());
}

// A value past +-kMaxSteps (only fromStepsUnchecked makes one) saturates instead of wrapping
// into another value or into unknown (8192 steps would be the unknown code in 14 bits).
TEST(FinestBlock, AWideValueSaturates) {
  FinestBlock<9> block(LogOdds::fromSteps(5));
  for (const int steps : {8192, 8193, 20000, 32767}) {
    block.set(4, LogOdds::fromStepsUnchecked(static_cast<LogOdds::Steps>(steps)));
    EXPECT_EQ(block.get(4), LogOdds::fromSteps(LogOdds::kMaxSteps)) << steps;
    block.set(8, LogOdds::fromStepsUnchecked(static_cast<LogOdds::Steps>(-steps)));
    EXPECT_EQ(block.get(8), LogOdds::fromSteps(-LogOdds::kMaxSteps)) << -steps;
  }
  for (const int i : {0, 1, 2, 3, 5, 6, 7}) EXPECT_EQ(block.get(i), LogOdds::fromSteps(5)) << "cell " << i;
}

}  // namespace
}  // namespace agm
