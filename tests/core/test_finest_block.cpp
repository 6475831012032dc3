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
  // A value-initialised block is all zero bits: every cell holds 0 steps.
  const FinestBlock<9> zero{};
  for (int i = 0; i < 9; ++i) EXPECT_EQ(zero.get(i), LogOdds::fromSteps(0));
}

}  // namespace
}  // namespace agm
