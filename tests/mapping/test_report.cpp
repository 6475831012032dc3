// Tests for agm/mapping/report.hpp: Table 1's units and ratios on rows whose figures are chosen so
// that every ratio is worked out by hand.
#include "agm/mapping/report.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace agm::mapping {
namespace {

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(Table1, SiUnitsAndRatiosBothWays) {
  MapFigures uniform;
  uniform.label = "uniform grid";
  uniform.memory_bytes = 4'000'000;
  uniform.file_bytes = 4'000'000;
  uniform.build_seconds = 10.0;
  MapFigures small;
  small.label = "small";
  small.memory_bytes = 250'000;    // 16x smaller.
  small.file_bytes = 200'000;      // 20x smaller.
  small.ml_file_bytes = 25'000;    // 160x smaller.
  small.nodes = 1234;
  small.build_seconds = 5.0;       // 0.50x time.
  small.agreement = 1.0;
  MapFigures big;
  big.label = "big";
  big.memory_bytes = 40'000'000;   // 10x larger.
  big.file_bytes = 800'000;        // 5x smaller.
  big.build_seconds = 120.0;       // 12x time.
  const std::vector<std::string> lines = linesOf(formatTable1("title", {uniform, small, big}));
  ASSERT_EQ(lines.size(), 10u);
  EXPECT_EQ(lines[0], "title");
  // The paper's 3.6 MB and 0.25 MB, in the same units as ours.
  EXPECT_EQ(lines[2].substr(36, 15), "3.60 MB        ");
  EXPECT_EQ(lines[3].substr(36, 15), "250.0 kB       ");
  EXPECT_EQ(lines[4].substr(36, 30), "14.4x smaller  -              ");
  EXPECT_EQ(lines[6].substr(0, 81),
            "agm: small                          250.0 kB       200.0 kB       25.0 kB        ");
  EXPECT_EQ(lines[8],
            "ratio: uniform grid / small         16.0x smaller  20.0x smaller  160.0x smaller 0.50x time     ");
  EXPECT_EQ(lines[9],
            "ratio: uniform grid / big           10.0x larger   5.0x smaller   -              12.00x time    ");
}

}  // namespace
}  // namespace agm::mapping
