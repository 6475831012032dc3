#include "agm/sim/random.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace agm::sim {
namespace {

TEST(Rng, EngineIsTheStandardMersenneTwister) {
  // The C++ standard ([rand.predef]) fixes the 10000th output of a default-seeded mt19937_64.
  Rng rng(5489u);
  for (int i = 0; i < 9999; ++i) (void)rng.engine()();
  EXPECT_EQ(rng.engine()(), 9981545732273789042ull);
}

TEST(Rng, SameSeedSameNormals) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    differs = differs || x != c.normal();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, NormalHasUnitVarianceAndZeroMean) {
  Rng rng(7);
  constexpr int kN = 200000;
  double sum = 0.0, sum2 = 0.0;
  int beyond2 = 0;
  for (int i = 0; i < kN; ++i) {
    const double x = rng.normal(0.5);
    sum += x;
    sum2 += x * x;
    if (std::abs(x) > 1.0) ++beyond2;  // Two sigma.
  }
  const double mean = sum / kN;
  // Standard error of the mean is 0.5 / sqrt(kN) = 0.0011; five of them.
  EXPECT_NEAR(mean, 0.0, 0.0056);
  EXPECT_NEAR(std::sqrt(sum2 / kN - mean * mean), 0.5, 0.005);
  // P(|z| > 2) = 0.0455 for a Gaussian.
  EXPECT_NEAR(static_cast<double>(beyond2) / kN, 0.0455, 0.003);
}

TEST(Rng, UniformStaysInUnitInterval) {
  Rng rng(3);
  double lo = 1.0, hi = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  EXPECT_LT(lo, 1e-3);
  EXPECT_GT(hi, 1.0 - 1e-3);
}

TEST(DeriveSeed, StreamsDiffer) {
  EXPECT_NE(deriveSeed(1, 0), deriveSeed(1, 1));
  EXPECT_NE(deriveSeed(1, 0), deriveSeed(2, 0));
  EXPECT_EQ(deriveSeed(9, 4), deriveSeed(9, 4));
}

}  // namespace
}  // namespace agm::sim
