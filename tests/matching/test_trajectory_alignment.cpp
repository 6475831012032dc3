#include "agm/matching/trajectory_alignment.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace agm {
namespace {

std::vector<Pose2D> loop() {
  std::vector<Pose2D> poses;
  for (int i = 0; i < 50; ++i) poses.push_back({3.0 * std::cos(0.13 * i), 2.0 * std::sin(0.13 * i) + 0.1 * i, 0.13 * i});
  return poses;
}

// The reference: the same loop moved by a known rigid transform.
std::vector<Pose2D> moved(const std::vector<Pose2D>& poses, const Pose2D& by) {
  std::vector<Pose2D> out;
  for (const Pose2D& p : poses) out.push_back(by.compose(p));
  return out;
}

TEST(AlignedError, RecoversARigidMotionExactly) {
  const Pose2D by{555.3, -35.4, 1.1};
  const AlignedError error = alignedError(loop(), moved(loop(), by));
  EXPECT_NEAR(error.rms_position, 0.0, 1e-9);
  EXPECT_NEAR(error.rms_heading, 0.0, 1e-9);
  EXPECT_NEAR(error.rotation, by.theta, 1e-9);
  EXPECT_NEAR(error.translation.x(), by.x, 1e-7);
  EXPECT_NEAR(error.translation.y(), by.y, 1e-7);
  EXPECT_EQ(error.pairs, 50u);
}

// Against a hand-computed value: two points 2 m apart in the estimate, 2.2 m in the reference,
// both centred at the origin: the best rigid fit leaves 0.1 m at each end.
TEST(AlignedError, LeavesWhatNoRigidMotionExplains) {
  const std::vector<Pose2D> estimate{{-1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
  const std::vector<Pose2D> reference{{0.0, -1.1, 0.0}, {0.0, 1.1, 0.0}};
  const AlignedError error = alignedError(estimate, reference);
  EXPECT_NEAR(error.rms_position, 0.1, 1e-12);
  EXPECT_NEAR(std::abs(error.rotation), 3.14159265358979323846 / 2, 1e-12);
}

}  // namespace
}  // namespace agm
