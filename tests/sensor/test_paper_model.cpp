#include "agm/sensor/paper_model.hpp"

#include <gtest/gtest.h>

#include <random>

namespace agm {
namespace {

Beam axisBeam(double range, double range_min = 0.0) {
  Beam beam;
  beam.origin = {0.0, 0.0};
  beam.bearing = 0.0;
  beam.range = range;
  beam.range_min = range_min;
  beam.angular_width = 0.01;
  beam.end = {range, 0.0};
  return beam;
}

// The expected values were computed by hand from equations (2), (3) and (14), with the terms
// clamped to [0.02, 0.98].
TEST(PaperModel, OnTheAxisHalfwayToTheReading) {
  const PaperModel model;
  // a = (2 / 4)^2 = 0.25, b = 1 -> 0.98; p = 0.245 / (0.245 + 0.75 * 0.02) = 0.942308.
  EXPECT_NEAR(model.rangeTerm(axisBeam(4.0), 2.0), 0.25, 1e-12);
  EXPECT_NEAR(model.occupancyProbability(axisBeam(4.0), {2.0, 0.0}), 0.942308, 1e-6);
  // logit(0.942308) = 2.79321 -> 2860 steps.
  EXPECT_EQ(model.freeCell(axisBeam(4.0), {2.0, 0.0}).steps, 2860);
}

TEST(PaperModel, HalfABeamWidthOffTheAxis) {
  const PaperModel model;
  // d = 1.0000125: a = 0.0625016; off-axis atan(0.005) = 0.00499996: b = 1 - 0.25 = 0.750004;
  // p = 0.046876 / (0.046876 + 0.937498 * 0.249996) = 0.166673.
  EXPECT_NEAR(model.angleTerm(axisBeam(4.0), 0.005), 0.75, 1e-12);
  EXPECT_NEAR(model.occupancyProbability(axisBeam(4.0), {1.0, 0.005}), 0.166673, 1e-6);
}

TEST(PaperModel, RangeMinShiftsTheRangeTerm) {
  const PaperModel model;
  // d = 3.0000027, a = ((d - 0.5) / 3.5)^2 = 0.510205; b = 1 - (0.0013333 / 0.01)^2 = 0.98222
  // -> clamped 0.98; p = 0.5 * ... = 0.980785.
  EXPECT_NEAR(model.occupancyProbability(axisBeam(4.0, 0.5), {3.0, -0.004}), 0.980785, 1e-6);
}

TEST(PaperModel, CellsOutsideTheBeamAreFree) {
  const PaperModel model;
  // Off-axis 0.0499 rad > the width 0.01: b = 0 -> 0.02; a = 0.250625; p = 0.00677915.
  EXPECT_NEAR(model.occupancyProbability(axisBeam(4.0), {2.0, 0.1}), 0.00677915, 1e-7);
  EXPECT_LT(model.freeCell(axisBeam(4.0), {2.0, 0.1}).steps, 0);
}

TEST(PaperModel, EquationFourteenIsTheIndependentOpinionPool) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.01, 0.99);
  for (int i = 0; i < 1000; ++i) {
    const double a = u(rng), b = u(rng);
    const double printed = a * b / (1.0 + 2.0 * a * b - a - b);  // Eq. (14) as printed.
    EXPECT_NEAR(PaperModel::pool(a, b), printed, 1e-12);
  }
  EXPECT_DOUBLE_EQ(PaperModel::pool(0.3, 0.5), 0.3);  // A neutral opinion changes nothing.
}

TEST(PaperModel, LogOddsStayFiniteAtTheExtremes) {
  const PaperModel model;
  const Beam beam = axisBeam(4.0);
  for (const Eigen::Vector2d& centre : {Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 0),
                                       Eigen::Vector2d(9, 0), Eigen::Vector2d(-3, 0.1)}) {
    const double p = model.occupancyProbability(beam, centre);
    EXPECT_GT(p, 0.0);
    EXPECT_LT(p, 1.0);
  }
  EXPECT_THROW(PaperModel(0.0), Error);
}

}  // namespace
}  // namespace agm
