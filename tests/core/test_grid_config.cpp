#include "agm/core/grid_config.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace agm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string validationError(const GridConfig& config) {
  try {
    config.validate();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(GridConfig, PaperRuleMatchesHandComputedCellSize) {
  // 50 m, robot 0.42 m: 50 / 3^5 = 0.2058 <= 0.21 < 50 / 3^4 = 0.617.
  EXPECT_DOUBLE_EQ(GridConfig::forRobot({0, 0}, {50, 50}, 0.42).resolution, 50.0 / 243.0);
  // k = 2: 50 / 2^8 = 0.195 <= 0.21 < 50 / 2^7 = 0.39.
  EXPECT_DOUBLE_EQ(GridConfig::forRobot({0, 0}, {50, 50}, 0.42, 2).resolution, 50.0 / 256.0);
}

// Item 9 of issue 14: forRobot with an infinite size looped for ever (inf / 3 == inf); it must
// return at once and leave the bad field for validate() to name.
TEST(GridConfig, ForRobotReturnsOnNonFiniteInputsAndValidateNamesTheField) {
  const GridConfig infinite = GridConfig::forRobot({0, 0}, {kInf, 50}, 0.42);
  EXPECT_EQ(infinite.resolution, 0.0);
  EXPECT_NE(validationError(infinite).find("GridConfig.size.x"), std::string::npos)
      << validationError(infinite);
  const GridConfig nan_size = GridConfig::forRobot({0, 0}, {50, kNaN}, 0.42);
  EXPECT_NE(validationError(nan_size).find("GridConfig.size.y"), std::string::npos);
  // A negative robot made the loop run for ever once the cell reached 0 (0 > -0.1).
  for (double robot : {-0.2, 0.0, kNaN, kInf}) {
    const GridConfig bad_robot = GridConfig::forRobot({0, 0}, {50, 50}, robot);
    EXPECT_EQ(bad_robot.resolution, 0.0) << robot;
    EXPECT_NE(validationError(bad_robot).find("GridConfig.robot_size"), std::string::npos)
        << robot << ": " << validationError(bad_robot);
  }
  // k = 1 would divide by 1 for ever.
  EXPECT_EQ(GridConfig::forRobot({0, 0}, {50, 50}, 0.42, 1).resolution, 0.0);
  // Extreme but valid: the loop ends (about 1,300 divisions) with a positive cell.
  const GridConfig extreme = GridConfig::forRobot({0, 0}, {1e300, 1e300}, 1e-300);
  EXPECT_GT(extreme.resolution, 0.0);
  EXPECT_LE(extreme.resolution, 0.5e-300);
}

// Issue 14, item 8: numbers in messages are the shortest that read back, never six decimals
// (1e300 was 301 digits, 1e-30 was "0.000000").
TEST(GridConfig, MessagesUseShortestNumbers) {
  GridConfig config;
  config.size = {-0.8, 50.0};
  EXPECT_EQ(validationError(config), "GridConfig.size.x: expected a positive finite size in metres, got -0.8");
  config.size = {50.0, 1e300 * 1e300};
  EXPECT_EQ(validationError(config), "GridConfig.size.y: expected a positive finite size in metres, got inf");
  config = GridConfig{};
  config.resolution = -1e-30;
  EXPECT_EQ(validationError(config),
            "GridConfig.resolution: expected a positive finite cell size in metres (or 0 to use robot_size), got -1e-30");
  EXPECT_EQ(shortestNumber(0.1), "0.1");
  EXPECT_EQ(shortestNumber(1e300), "1e+300");
  EXPECT_EQ(shortestNumber(81.83f), "81.83");
}

}  // namespace
}  // namespace agm
