#include "agm/core/uniform_grid.hpp"

#include <gtest/gtest.h>

namespace agm {
namespace {

TEST(UniformGrid, SizeFollowsConfig) {
  GridConfig c;
  c.origin = {-2.0, 1.0};
  c.size = {5.0, 2.0};
  c.resolution = 0.05;
  const UniformGrid grid(c);
  EXPECT_EQ(grid.width(), 100);
  EXPECT_EQ(grid.height(), 40);
  EXPECT_EQ(grid.cellCount(), 4000u);
  EXPECT_EQ(grid.memoryBytes(), sizeof(grid) + 4000 * sizeof(float));
  // The paper's rule for a 0.42 m robot on 50 m: 243 cells of 0.206 m.
  GridConfig paper;
  paper.size = {50.0, 50.0};
  paper.robot_size = 0.42;
  EXPECT_EQ(UniformGrid(paper).width(), 243);
}

TEST(UniformGrid, PointsMapToHalfOpenCells) {
  GridConfig c;
  c.size = {1.0, 1.0};
  c.resolution = 0.25;
  UniformGrid grid(c);
  EXPECT_EQ(grid.lattice().keyAt({0.0, 0.0}), (CellKey{0, 0}));
  EXPECT_EQ(grid.lattice().keyAt({0.2499, 0.5}), (CellKey{0, 2}));
  EXPECT_EQ(grid.lattice().keyAt({0.25, 0.75}), (CellKey{1, 3}));
  EXPECT_EQ(grid.lattice().keyAt({-0.01, 0.0}), (CellKey{-1, 0}));
  EXPECT_FALSE(grid.contains(Eigen::Vector2d(1.0, 0.5)));
  EXPECT_TRUE(grid.update(Eigen::Vector2d(0.3, 0.3), LogOddsDelta::fromProbability(0.7)));
  EXPECT_EQ(grid.occupancy(CellKey{1, 1}), Occupancy::Occupied);
  EXPECT_NEAR(grid.probability(CellKey{1, 1}), 0.7, 1e-3);
  // The float cell holds the log-odds itself.
  EXPECT_FLOAT_EQ(grid.cells()[5], 868.0f / 1024.0f);
}

TEST(UniformGrid, OutsidePointsAreErrorsNotClamped) {
  GridConfig c;
  c.size = {1.0, 1.0};
  c.resolution = 0.25;
  UniformGrid grid(c);
  try {
    grid.update(Eigen::Vector2d(1.5, 0.5), LogOddsDelta{100});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("outside the grid"), std::string::npos) << e.what();
  }
  EXPECT_EQ(grid.occupancy(CellKey{3, 2}), Occupancy::Unknown);  // The edge cell is untouched.
  EXPECT_EQ(grid.logOdds(Eigen::Vector2d(7.0, 7.0)), LogOdds::unknown());
}

TEST(UniformGrid, RefusesGridsPastTheBudget) {
  GridConfig c;
  c.size = {1000.0, 1000.0};
  c.resolution = 0.001;
  try {
    UniformGrid grid(c);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("max_nodes"), std::string::npos) << e.what();
  }
}

// The float form the scan inserter writes with is LogOdds arithmetic exactly, for every value a
// cell can hold (unknown, each step between the clamps) and deltas of every size and sign.
TEST(UniformGrid, FloatUpdatesEqualLogOddsUpdates) {
  GridConfig config;
  config.size = {1.0, 1.0};
  config.resolution = 0.5;
  const UniformGrid grid(config);
  const OccupancyRules& rules = grid.rules();
  std::vector<LogOdds> values{LogOdds::unknown()};
  for (int steps = rules.clampMin().steps(); steps <= rules.clampMax().steps(); ++steps) {
    values.push_back(LogOdds::fromSteps(steps));
  }
  std::size_t checked = 0;
  for (const int delta : {-40000, -4096, -415, -1, 0, 1, 868, 4096, 40000}) {
    for (const LogOdds value : values) {
      const float expected = UniformGrid::cellValue(rules.apply(value, LogOddsDelta{delta}));
      ASSERT_EQ(grid.applied(UniformGrid::cellValue(value), LogOddsDelta{delta}), expected)
          << "value " << value.steps() << " steps, delta " << delta;
      ++checked;
    }
  }
  EXPECT_GT(checked, 9u * 3000u);
}

// A query classifies the cell as stored (a float) without decoding it: the same class as
// rules().classify() of the decoded value, for every value a cell can hold (unknown, every step
// of the saturated range, so both thresholds and their neighbours), with the default thresholds
// and others, through a key and a point; a key or point outside is unknown.
TEST(UniformGrid, QueriesClassifyAsTheRulesDo) {
  for (const auto& [free_threshold, occupied_threshold] : {std::pair{0.25, 0.65}, std::pair{0.4, 0.5}, std::pair{0.01, 0.99}}) {
    GridConfig config;
    config.size = {1.0, 1.0};
    config.resolution = 0.5;
    config.occupancy.free_threshold = free_threshold;
    config.occupancy.occupied_threshold = occupied_threshold;
    config.occupancy.clamp_min = 0.0004;
    config.occupancy.clamp_max = 0.9996;
    UniformGrid grid(config);
    const OccupancyRules& rules = grid.rules();
    const CellKey key{1, 0};
    const Eigen::Vector2d point = grid.lattice().centreOf(key);
    std::size_t each[3] = {0, 0, 0};
    for (int steps = -LogOdds::kMaxSteps - 1; steps <= LogOdds::kMaxSteps; ++steps) {
      const LogOdds value = steps < -LogOdds::kMaxSteps ? LogOdds::unknown() : LogOdds::fromSteps(steps);
      grid.set(key, value);
      const Occupancy expected = rules.classify(value);
      ASSERT_EQ(grid.occupancy(key), expected) << "steps " << steps;
      ASSERT_EQ(grid.occupancy(point), expected) << "steps " << steps;
      ASSERT_EQ(grid.cellOccupancy(UniformGrid::cellValue(value)), expected) << "steps " << steps;
      ++each[static_cast<int>(expected)];
    }
    EXPECT_GT(each[0], 0u);
    EXPECT_GT(each[1], 0u);
    EXPECT_GT(each[2], 0u);
    EXPECT_EQ(grid.occupancy(CellKey{2, 0}), Occupancy::Unknown);
    EXPECT_EQ(grid.occupancy(CellKey{-1, 1}), Occupancy::Unknown);
    EXPECT_EQ(grid.occupancy(Eigen::Vector2d(0.25, 1.25)), Occupancy::Unknown);
  }
}

}  // namespace
}  // namespace agm
