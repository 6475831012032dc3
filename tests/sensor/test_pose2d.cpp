#include "agm/sensor/pose2d.hpp"

#include <gtest/gtest.h>

namespace agm {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Pose2D, TransformsAndComposes) {
  const Pose2D robot{1.0, 2.0, kPi / 2};
  const Eigen::Vector2d p = robot.transform({1.0, 0.0});  // One metre ahead: +y in the map.
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.y(), 3.0, 1e-12);
  const Pose2D sensor = robot.compose(Pose2D{0.2, 0.0, kPi});
  EXPECT_NEAR(sensor.x, 1.0, 1e-12);
  EXPECT_NEAR(sensor.y, 2.2, 1e-12);
  EXPECT_NEAR(sensor.theta, -kPi / 2, 1e-12);  // 3 pi / 2 wrapped into [-pi, pi).
}

TEST(Pose2D, NormalisesAngles) {
  EXPECT_NEAR(Pose2D::normalizeAngle(3 * kPi), -kPi, 1e-12);
  EXPECT_NEAR(Pose2D::normalizeAngle(-kPi / 3 - 4 * kPi), -kPi / 3, 1e-12);
  EXPECT_FALSE((Pose2D{0.0, std::nan(""), 0.0}).isFinite());
}

}  // namespace
}  // namespace agm
