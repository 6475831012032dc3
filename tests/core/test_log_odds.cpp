#include "agm/core/log_odds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace agm {
namespace {

// The helpers must really be usable at compile time.
static_assert(LogOdds::fromProbability(0.5).steps() == 0);
static_assert(LogOddsDelta::fromProbability(kDefaultHitProbability).steps == 868);
static_assert(OccupancyRules().classify(LogOdds::unknown()) == Occupancy::Unknown);

TEST(ConstexprLog, MatchesStdLog) {
  for (double x : {1e-9, 0.001, 0.1192, 0.25, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 33.3, 1e6, 1e12}) {
    EXPECT_NEAR(detail::constexprLog(x), std::log(x), 1e-13 * std::max(1.0, std::abs(std::log(x))))
        << "x = " << x;
  }
  EXPECT_TRUE(std::isnan(detail::constexprLog(0.0)));
  EXPECT_TRUE(std::isnan(detail::constexprLog(-1.0)));
}

TEST(LogOdds, QuantisesToNearestStep) {
  // logit(0.7) = ln(7/3) = 0.847298; / (1/1024) = 867.63 -> 868 steps.
  EXPECT_EQ(LogOdds::fromProbability(0.7).steps(), 868);
  // logit(0.4) = -0.405465 -> -415.2 -> -415.
  EXPECT_EQ(LogOddsDelta::fromProbability(0.4).steps, -415);
  EXPECT_NEAR(LogOdds::fromProbability(0.7).probability(), 0.7, 1e-4);
  EXPECT_TRUE(LogOdds().isUnknown());
  EXPECT_DOUBLE_EQ(LogOdds().probability(), 0.5);
}

TEST(LogOdds, SaturatesInsteadOfWrapping) {
  EXPECT_EQ(LogOdds::fromValue(1e9).steps(), LogOdds::kMaxSteps);
  EXPECT_EQ(LogOdds::fromValue(-1e9).steps(), -LogOdds::kMaxSteps);
  EXPECT_FALSE(LogOdds::fromValue(-1e9).isUnknown());
  EXPECT_EQ(LogOdds::fromSteps(100000).steps(), LogOdds::kMaxSteps);
}

TEST(OccupancyRules, ClampsAtOctoMapDefaults) {
  const OccupancyRules rules;
  // logit(0.971) = 3.5110 -> 3595 steps; logit(0.1192) = ln(0.1192 / 0.8808) = -2.00003 -> -2048 steps.
  EXPECT_EQ(rules.clampMax().steps(), 3595);
  EXPECT_EQ(rules.clampMin().steps(), -2048);
  LogOdds cell;
  for (int i = 0; i < 10; ++i) cell = rules.apply(cell, LogOddsDelta::fromProbability(0.7));
  EXPECT_EQ(cell, rules.clampMax());
  for (int i = 0; i < 30; ++i) cell = rules.apply(cell, LogOddsDelta::fromProbability(0.4));
  EXPECT_EQ(cell, rules.clampMin());
}

TEST(OccupancyRules, ClassifiesByThresholds) {
  const OccupancyRules rules;  // free <= 0.25, occupied >= 0.65.
  const LogOddsDelta hit = LogOddsDelta::fromProbability(0.7);
  const LogOddsDelta miss = LogOddsDelta::fromProbability(0.4);
  EXPECT_EQ(rules.classify(rules.apply(LogOdds(), hit)), Occupancy::Occupied);  // p = 0.70
  LogOdds cell = rules.apply(LogOdds(), miss);                                     // p = 0.40
  EXPECT_EQ(rules.classify(cell), Occupancy::Unknown);
  cell = rules.apply(cell, miss);  // p = 0.31
  EXPECT_EQ(rules.classify(cell), Occupancy::Unknown);
  cell = rules.apply(cell, miss);  // p = 0.23
  EXPECT_EQ(rules.classify(cell), Occupancy::Free);
  // Exactly at a threshold counts as past it.
  const OccupancyRules half(OccupancyParams{0.1, 0.9, 0.25, 0.65});
  EXPECT_EQ(half.classify(LogOdds::fromProbability(0.65)), Occupancy::Occupied);
  EXPECT_EQ(half.classify(LogOdds::fromProbability(0.25)), Occupancy::Free);
  EXPECT_EQ(half.classify(LogOdds::fromProbability(0.5)), Occupancy::Unknown);
}

// Item 9 of issue 14: every double and every int must give a defined, saturated result.
TEST(LogOddsDelta, SaturatesHugeAndInfiniteValuesAndTakesNanAsNoEvidence) {
  // 2 * 8191 steps moves any cell across the whole range, so that is the largest delta.
  EXPECT_EQ(LogOddsDelta::kMaxSteps, 16382);
  EXPECT_EQ(LogOddsDelta::fromValue(1e300).steps, 16382);
  EXPECT_EQ(LogOddsDelta::fromValue(-1e300).steps, -16382);
  EXPECT_EQ(LogOddsDelta::fromValue(std::numeric_limits<double>::infinity()).steps, 16382);
  EXPECT_EQ(LogOddsDelta::fromValue(-std::numeric_limits<double>::infinity()).steps, -16382);
  EXPECT_EQ(LogOddsDelta::fromValue(std::numeric_limits<double>::quiet_NaN()).steps, 0);
  // Just inside the limit still rounds: 15 log-odds = 15360 steps.
  EXPECT_EQ(LogOddsDelta::fromValue(15.0).steps, 15360);
  EXPECT_EQ(LogOddsDelta::fromProbability(0.0).steps, -16382);
  EXPECT_EQ(LogOddsDelta::fromProbability(1.0).steps, 16382);
  EXPECT_EQ(LogOddsDelta::fromProbability(std::numeric_limits<double>::quiet_NaN()).steps, 0);
}

TEST(OccupancyRules, ApplyClampsDeltasUpToIntLimitsWithoutOverflow) {
  const OccupancyRules rules;  // Clamps at [-2048, 3595] steps.
  const LogOdds top = LogOdds::fromSteps(3595);
  const LogOdds bottom = LogOdds::fromSteps(-2048);
  const int max = std::numeric_limits<int>::max();
  const int min = std::numeric_limits<int>::min();
  // base + delta in int would overflow for the first two (3595 + INT_MAX, -2048 + INT_MIN).
  EXPECT_EQ(rules.apply(top, LogOddsDelta{max}), rules.clampMax());
  EXPECT_EQ(rules.apply(bottom, LogOddsDelta{min}), rules.clampMin());
  EXPECT_EQ(rules.apply(top, LogOddsDelta{min}), rules.clampMin());
  EXPECT_EQ(rules.apply(bottom, LogOddsDelta{max}), rules.clampMax());
  EXPECT_EQ(rules.apply(LogOdds::unknown(), LogOddsDelta{max}), rules.clampMax());
  EXPECT_EQ(rules.apply(LogOdds::fromSteps(100), LogOddsDelta{-50}).steps(), 50);
}

// changes() is the scan inserter's shortcut for apply(cell, delta) != cell: checked against it
// for every int16 cell value (unknown included) and deltas of both signs, zero and the limits.
TEST(OccupancyRules, ChangesIsExactlyApplyDiffers) {
  for (const OccupancyRules& rules : {OccupancyRules(), OccupancyRules(OccupancyParams{0.3, 0.9, 0.4, 0.6})}) {
    for (const int d : {std::numeric_limits<int>::min(), -70000, -405, -1, 0, 1, 847, 70000,
                        std::numeric_limits<int>::max()}) {
      const LogOddsDelta delta{d};
      for (int steps = std::numeric_limits<std::int16_t>::min(); steps <= std::numeric_limits<std::int16_t>::max(); ++steps) {
        const LogOdds cell = LogOdds::fromStepsUnchecked(static_cast<LogOdds::Steps>(steps));
        ASSERT_EQ(rules.changes(cell, delta), rules.apply(cell, delta) != cell) << "cell " << steps << " delta " << d;
      }
    }
  }
}

TEST(OccupancyParams, RejectsBadValuesByName) {
  OccupancyParams params;
  params.clamp_min = 0.0;
  try {
    params.validate();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("clamp_min"), std::string::npos) << e.what();
  }
  params = OccupancyParams{};
  params.free_threshold = 0.7;
  EXPECT_THROW(params.validate(), Error);
  // Thresholds no cell could reach (log-odds saturate at 8191 / 1024 = 7.999: p = 0.999664):
  // refused by name; ones just inside, and clamps past it (they saturate), are not.
  for (const double occupied : {0.99967, 0.9999}) {
    params = OccupancyParams{};
    params.occupied_threshold = occupied;
    try {
      params.validate();
      FAIL() << "expected an error for " << occupied;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("occupied_threshold: expected at most 0.99966"), std::string::npos) << e.what();
    }
  }
  params = OccupancyParams{};
  params.free_threshold = 0.00033;
  EXPECT_THROW(params.validate(), Error);
  params = OccupancyParams{0.00001, 0.99999, 0.00034, 0.99966};
  EXPECT_NO_THROW(params.validate());
  const OccupancyRules rules(params);
  EXPECT_EQ(rules.classify(rules.clampMax()), Occupancy::Occupied);
  EXPECT_EQ(rules.classify(rules.clampMin()), Occupancy::Free);
}

}  // namespace
}  // namespace agm
