// Tests for agm/io/format.hpp: every figure below is worked out by hand (SI: 1 kB = 1000 B).
#include "agm/core/error.hpp"
#include "agm/io/format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace agm::io {
namespace {

TEST(FormatBytes, SiPrefixes) {
  EXPECT_EQ(formatBytes(0), "0 B");
  EXPECT_EQ(formatBytes(772), "772 B");
  EXPECT_EQ(formatBytes(999), "999 B");
  EXPECT_EQ(formatBytes(1000), "1.0 kB");
  EXPECT_EQ(formatBytes(24'800), "24.8 kB");
  EXPECT_EQ(formatBytes(268'300), "268.3 kB");
  EXPECT_EQ(formatBytes(4'000'000), "4.00 MB");
  // The caption: 3906.4 KB of 1024 B is 4,000,154 B, which is 4.00 MB.
  EXPECT_EQ(formatBytes(4'000'154), "4.00 MB");
  EXPECT_EQ(formatBytes(39'860'000), "39.86 MB");
  EXPECT_EQ(formatBytes(2'500'000'000), "2.50 GB");
}

TEST(FormatBytes, NeverPrintsAThousandOfAUnit) {
  EXPECT_EQ(formatBytes(999'949), "999.9 kB");
  EXPECT_EQ(formatBytes(999'950), "1.00 MB");   // 999.95 kB would round to "1000.0 kB".
  EXPECT_EQ(formatBytes(999'999), "1.00 MB");
  EXPECT_EQ(formatBytes(999'994'999), "999.99 MB");
  EXPECT_EQ(formatBytes(999'995'000), "1.00 GB");
}

TEST(FormatSizeRatio, SaysSmallerOrLargerAsItIs) {
  EXPECT_EQ(formatSizeRatio(4'000'000, 268'300), "14.9x smaller");  // 14.908...
  EXPECT_EQ(formatSizeRatio(3.6, 0.25), "14.4x smaller");
  EXPECT_EQ(formatSizeRatio(768, 772), "1.0x larger");   // 1.0052: larger, not "1.0x smaller".
  EXPECT_EQ(formatSizeRatio(100, 300), "3.0x larger");   // Not "0.3x smaller".
  EXPECT_EQ(formatSizeRatio(300, 100), "3.0x smaller");
  EXPECT_EQ(formatSizeRatio(5, 5), "same size");
  EXPECT_EQ(formatSizeRatio(0, 5), "-");
  EXPECT_EQ(formatSizeRatio(5, 0), "-");
  EXPECT_EQ(formatSizeRatio(std::numeric_limits<double>::quiet_NaN(), 5), "-");
}

TEST(FormatNumbers, FixedAndShortest) {
  EXPECT_EQ(formatFixed(1.23456, 2), "1.23");
  EXPECT_EQ(formatFixed(2499.9975, 4), "2499.9975");
  EXPECT_EQ(formatFixed(-0.5, 1), "-0.5");
  EXPECT_EQ(formatFixed(7.0, 0), "7");
  EXPECT_EQ(formatFixed(std::numeric_limits<double>::quiet_NaN(), 2), "nan");
  EXPECT_EQ(formatFixed(-std::numeric_limits<double>::infinity(), 2), "-inf");
  EXPECT_EQ(shortestNumber(0.05), "0.05");
  EXPECT_EQ(shortestNumber(-0.445999), "-0.445999");
  EXPECT_EQ(shortestNumber(4294970000.0), "4294970000");
  EXPECT_EQ(shortestNumber(0.0), "0");
}

}  // namespace
}  // namespace agm::io
