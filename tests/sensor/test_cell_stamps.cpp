#include "agm/sensor/cell_stamps.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace agm {
namespace {

// 600 scans: the scan number wraps twice (it counts to 255, then the stamps are cleared), and
// each scan must start with no cell marked however its cells were stamped before. Cell 0 is
// marked in every scan; cell 1 + s only in scan s and 255 scans later, when a scan number that
// wrapped without clearing would equal its stamp; and random cells besides.
TEST(CellStamps, MarksEachCellOnceAgainstASetAndStartsEmptyEveryScanAcrossTheWrap) {
  CellStamps stamps;
  std::mt19937 rng(11);
  constexpr std::size_t kScans = 600, kRandomCells = 400, kCells = 1 + kScans + kRandomCells;
  for (std::size_t scan = 0; scan < kScans; ++scan) {
    stamps.reset(kCells);
    CellStamps::Window marks = stamps.window();
    std::set<std::size_t> seen;
    auto expectFirstMark = [&](std::size_t index) {
      EXPECT_TRUE(marks.mark(index)) << "scan " << scan << ", cell " << index;
      EXPECT_FALSE(marks.mark(index)) << "scan " << scan << ", cell " << index;
      seen.insert(index);
    };
    expectFirstMark(0);
    expectFirstMark(1 + scan);
    if (scan >= 255) expectFirstMark(1 + scan - 255);
    std::uniform_int_distribution<std::size_t> cell(1 + kScans, kCells - 1);
    for (int i = 0; i < 200; ++i) {
      const std::size_t index = cell(rng);
      ASSERT_EQ(marks.mark(index), seen.insert(index).second) << "scan " << scan << ", cell " << index;
    }
  }
}

TEST(CellStamps, AGridOfAnotherSizeStartsFromNothingMarked) {
  CellStamps stamps;
  stamps.reset(10);
  CellStamps::Window marks = stamps.window();
  for (std::size_t i = 0; i < 10; ++i) EXPECT_TRUE(marks.mark(i));
  stamps.reset(20);
  marks = stamps.window();
  for (std::size_t i = 0; i < 20; ++i) EXPECT_TRUE(marks.mark(i)) << i;
  for (std::size_t i = 0; i < 20; ++i) EXPECT_FALSE(marks.mark(i)) << i;
  EXPECT_GE(stamps.heapBytes(), 20u);
}

}  // namespace
}  // namespace agm
