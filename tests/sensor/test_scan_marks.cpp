#include "agm/sensor/scan_marks.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <stdexcept>
#include <utility>

namespace agm {
namespace {

TEST(ScanMarks, MarksEachCellOnceAgainstASetAndStartsEmptyEachScan) {
  ScanMarks marks;
  std::mt19937 rng(5);
  for (int scan = 0; scan < 20; ++scan) {
    const CellKey min{static_cast<std::int32_t>(rng() % 200) - 100, static_cast<std::int32_t>(rng() % 200) - 100};
    const CellKey max{min.x + static_cast<std::int32_t>(rng() % 90), min.y + static_cast<std::int32_t>(rng() % 70)};
    ASSERT_TRUE(marks.reset(min, max));
    std::uniform_int_distribution<std::int32_t> x(min.x, max.x), y(min.y, max.y);
    std::set<std::pair<std::int32_t, std::int32_t>> seen;
    for (int i = 0; i < 3000; ++i) {
      const CellKey key{x(rng), y(rng)};
      EXPECT_EQ(marks.mark(key), seen.insert({key.x, key.y}).second);
    }
    // The window's corners are inside it.
    marks.reset(min, max);
    EXPECT_TRUE(marks.mark(min));
    EXPECT_TRUE(marks.mark(max));
    EXPECT_FALSE(marks.mark(max));
  }
}

TEST(ScanMarks, RefusesHugeWindowsAndKeysOutside) {
  ScanMarks marks;
  EXPECT_FALSE(marks.reset({0, 0}, {1 << 20, 1 << 20}));  // 2^40 cells.
  EXPECT_FALSE(marks.reset({5, 5}, {4, 9}));               // Empty.
  ASSERT_TRUE(marks.reset({-3, -3}, {3, 3}));
  EXPECT_THROW(marks.mark({4, 0}), std::logic_error);
  EXPECT_THROW(marks.mark({0, -4}), std::logic_error);
  EXPECT_LE(marks.heapBytes(), 64u);  // 49 bits: one word.
}

}  // namespace
}  // namespace agm
