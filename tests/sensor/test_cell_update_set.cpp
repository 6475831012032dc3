#include "agm/sensor/cell_update_set.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace agm {
namespace {

TEST(CellUpdateSet, KeepsOneUpdatePerCellTheLargestWinning) {
  CellUpdateSet set;
  set.add({1, 2}, LogOddsDelta{-415});
  set.add({1, 2}, LogOddsDelta{868});
  set.add({1, 2}, LogOddsDelta{-415});
  set.add({2, 1}, LogOddsDelta{-415});
  ASSERT_EQ(set.size(), 2u);
  EXPECT_EQ(set.entries()[0].key, (CellKey{1, 2}));
  EXPECT_EQ(set.entries()[0].delta.steps, 868);  // The hit beat the misses.
  EXPECT_EQ(set.entries()[1].delta.steps, -415);
}

TEST(CellUpdateSet, AgreesWithAMapThroughGrowthAndClears) {
  CellUpdateSet set;
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> coord(-300, 300), delta(-1000, 1000);
  for (int round = 0; round < 5; ++round) {
    std::map<std::uint64_t, int> reference;
    for (int i = 0; i < 20000; ++i) {
      const CellKey key{coord(rng), coord(rng)};
      const int d = delta(rng);
      set.add(key, LogOddsDelta{d});
      auto [it, inserted] = reference.emplace(key.packed(), d);
      if (!inserted) it->second = std::max(it->second, d);
    }
    ASSERT_EQ(set.size(), reference.size());
    for (const auto& entry : set.entries()) EXPECT_EQ(entry.delta.steps, reference.at(entry.key.packed()));
    set.clear();
    EXPECT_EQ(set.size(), 0u);
  }
}

}  // namespace
}  // namespace agm
