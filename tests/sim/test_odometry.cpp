#include "agm/sim/odometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace agm::sim {
namespace {

TEST(Odometry, RelativePoseInvertsCompose) {
  const Pose2D from{1, 2, 0.7}, delta{0.3, -0.2, 0.4};
  const Pose2D rel = relativePose(from, from.compose(delta));
  EXPECT_NEAR(rel.x, delta.x, 1e-12);
  EXPECT_NEAR(rel.y, delta.y, 1e-12);
  EXPECT_NEAR(rel.theta, delta.theta, 1e-12);
}

TEST(Odometry, WheelTravel) {
  EXPECT_DOUBLE_EQ(Odometry::wheelTravel({2, 0, 0}, 0.23), 2.0);
  EXPECT_DOUBLE_EQ(Odometry::wheelTravel({-2, 0, 0}, 0.23), 2.0);
  // On the spot each wheel rolls wheel_base / 2 per radian.
  EXPECT_DOUBLE_EQ(Odometry::wheelTravel({0, 0, kPi}, 0.23), 0.115 * kPi);
  // A gentle arc: both wheels roll forward, their mean is the forward motion.
  EXPECT_DOUBLE_EQ(Odometry::wheelTravel({1, 0, 0.1}, 0.23), 1.0);
  // A tight arc: one wheel goes back 0.105, the other forward 0.125.
  EXPECT_NEAR(Odometry::wheelTravel({0.01, 0, 1}, 0.23), 0.115, 1e-15);
}

TEST(Odometry, NoNoiseFollowsTheTruth) {
  Odometry odometry(OdometryNoise::none(), 0.23, {1, 1, 0.5}, 9);
  Pose2D truth{1, 1, 0.5};
  for (int i = 0; i < 100; ++i) {
    truth = truth.compose({0.05, 0.0, 0.03});
    const Pose2D odom = odometry.update(truth);
    ASSERT_NEAR(odom.x, truth.x, 1e-9);
    ASSERT_NEAR(odom.y, truth.y, 1e-9);
    ASSERT_NEAR(odom.theta, truth.theta, 1e-9);
  }
}

// Drives 'length' metres straight in 'steps' equal steps with the paper's Q and returns the
// odometry pose's error in the start frame, for many seeds.
std::vector<Pose2D> straightRunErrors(double length, int steps, int runs) {
  std::vector<Pose2D> errors;
  for (int run = 0; run < runs; ++run) {
    Odometry odometry(OdometryNoise::paper(), 0.23, {}, deriveSeed(123, static_cast<std::uint64_t>(run)));
    for (int i = 1; i <= steps; ++i) (void)odometry.update({length * i / steps, 0.0, 0.0});
    const Pose2D end = odometry.pose();
    errors.push_back({end.x - length, end.y, end.theta});
  }
  return errors;
}

double stddev(const std::vector<Pose2D>& errors, double Pose2D::*field) {
  double sum = 0.0, sum2 = 0.0;
  for (const Pose2D& e : errors) {
    sum += e.*field;
    sum2 += e.*field * e.*field;
  }
  const double n = static_cast<double>(errors.size());
  return std::sqrt(sum2 / n - (sum / n) * (sum / n));
}

TEST(Odometry, PaperNoiseGrowsWithTheSquareRootOfDistance) {
  // Over 4 m the paper's Q gives sigma 0.1 * 2 = 0.2 m forward and 0.02 * 2 = 0.04 rad, however
  // finely the run is cut up.
  for (const int steps : {4, 40}) {
    const std::vector<Pose2D> errors = straightRunErrors(4.0, steps, 4000);
    EXPECT_NEAR(stddev(errors, &Pose2D::x), 0.2, 0.2 * 0.05) << steps << " steps";
    EXPECT_NEAR(stddev(errors, &Pose2D::theta), 0.04, 0.04 * 0.05) << steps << " steps";
    // Sideways: the across noise (0.1^2 * 4) plus the heading error carried along. With N steps
    // of D = 4 / N, step k moves sideways by D times the heading error so far, the sum of the
    // first k - 1 heading draws (variance 0.02^2 * D each); draw j counts in N - j steps, so
    // the variance is 0.02^2 * D^3 * sum (N - j)^2 = 0.02^2 * D^3 (N - 1) N (2N - 1) / 6.
    const double d = 4.0 / steps;
    const double lateral =
        std::sqrt(0.04 + 0.0004 * d * d * d * (steps - 1) * steps * (2 * steps - 1) / 6.0);
    EXPECT_NEAR(stddev(errors, &Pose2D::y), lateral, lateral * 0.05) << steps << " steps";
  }
}

TEST(Odometry, TurningOnTheSpotDrifts) {
  // A full turn rolls each wheel 0.115 * 2 pi = 0.7226 m: heading sigma 0.02 * sqrt(0.7226).
  double sum2 = 0.0;
  constexpr int kRuns = 4000;
  for (int run = 0; run < kRuns; ++run) {
    Odometry odometry(OdometryNoise::paper(), 0.23, {}, deriveSeed(5, static_cast<std::uint64_t>(run)));
    for (int i = 1; i <= 8; ++i) (void)odometry.update({0, 0, Pose2D::normalizeAngle(i * kPi / 4)});
    sum2 += odometry.pose().theta * odometry.pose().theta;
  }
  EXPECT_NEAR(std::sqrt(sum2 / kRuns), 0.02 * std::sqrt(0.115 * 2 * kPi), 0.0006);
}

TEST(Odometry, ScaleMultipliesTheSigmas) {
  OdometryNoise half = OdometryNoise::paper();
  half.scale = 0.5;
  Odometry a(OdometryNoise::paper(), 0.23, {}, 77), b(half, 0.23, {}, 77);
  const Pose2D pa = a.update({1, 0, 0}), pb = b.update({1, 0, 0});
  // Same draws, half the size.
  EXPECT_NEAR(pb.theta, 0.5 * pa.theta, 1e-15);
  EXPECT_NE(pa.theta, 0.0);
}

}  // namespace
}  // namespace agm::sim
