// Line-of-sight smoothing against hand-worked polylines.
#include "agm/planning/smooth_path.hpp"

#include <gtest/gtest.h>

namespace agm::planning {
namespace {

TEST(SmoothPath, DropsEveryWaypointInOpenSpace) {
  const std::vector<Eigen::Vector2d> path{{0, 0}, {1, 1}, {2, 0}, {3, 1}, {4, 0}};
  const auto out = smoothPath(path, [](const Eigen::Vector2d&, const Eigen::Vector2d&) { return true; });
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out.back(), Eigen::Vector2d(4, 0));
  EXPECT_DOUBLE_EQ(pathLength(out), 4.0);
}

TEST(SmoothPath, KeepsTheCornerAroundAWall) {
  // A wall on x = 1 for y < 2: segments crossing it are blocked.
  auto clear = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    if ((a.x() - 1) * (b.x() - 1) >= 0) return true;
    const double t = (1 - a.x()) / (b.x() - a.x());
    return a.y() + t * (b.y() - a.y()) >= 2.0;
  };
  const std::vector<Eigen::Vector2d> path{{0, 0}, {0, 1}, {0, 2}, {1, 2}, {2, 2}, {2, 1}, {2, 0}};
  const auto out = skipVisible(path, clear);
  // (0,0) sees up to (1,2), the wall's top, but not (2,2); from (1,2) the rest is in sight.
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[1], Eigen::Vector2d(1, 2));
  for (std::size_t i = 1; i < out.size(); ++i) EXPECT_TRUE(clear(out[i - 1], out[i]));
}

TEST(SmoothPath, CutsOpenCornersButNotTheWallTop) {
  auto always = [](const Eigen::Vector2d&, const Eigen::Vector2d&) { return true; };
  const std::vector<Eigen::Vector2d> open{{0, 0}, {1, 1}, {2, 0}};
  const auto cut = cutCorners(open, always);
  ASSERT_EQ(cut.size(), 4u);
  EXPECT_NEAR(cut[1].x(), 0.5, 1e-3);  // Bisection towards half of each segment.
  EXPECT_NEAR(cut[2].x(), 1.5, 1e-3);
  EXPECT_LT(pathLength(cut), pathLength(open));
  // The wall on x = 1 below y = 2: any cut of the corner (1, 2) crosses it.
  auto wall = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    if ((a.x() - 1) * (b.x() - 1) >= 0) return true;
    const double t = (1 - a.x()) / (b.x() - a.x());
    return a.y() + t * (b.y() - a.y()) >= 2.0;
  };
  const std::vector<Eigen::Vector2d> around{{0, 0}, {1, 2}, {2, 0}};
  EXPECT_EQ(cutCorners(around, wall), around);
  EXPECT_EQ(smoothPath(around, wall), around);
}

TEST(SmoothPath, ShortPathsComeBackUnchanged) {
  const std::vector<Eigen::Vector2d> path{{0, 0}, {1, 0}};
  EXPECT_EQ(smoothPath(path, [](const Eigen::Vector2d&, const Eigen::Vector2d&) { return false; }), path);
}

}  // namespace
}  // namespace agm::planning
