#pragma once
// Noise-free scans of a closed rectangular room with box obstacles, by analytic ray casting:
// an independent source of scans for the inserter tests.

#include "agm/sensor/laser_scan.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <vector>

namespace agm::test {

struct Room {
  Eigen::AlignedBox2d walls;               // The room's inside.
  std::vector<Eigen::AlignedBox2d> boxes;  // Solid obstacles inside.

  // Distance from 'from' along unit 'direction' to the first surface.
  [[nodiscard]] double cast(const Eigen::Vector2d& from, const Eigen::Vector2d& direction) const {
    double best = std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 2; ++axis) {  // Leaving the room through a wall.
      if (direction[axis] > 0) best = std::min(best, (walls.max()[axis] - from[axis]) / direction[axis]);
      if (direction[axis] < 0) best = std::min(best, (walls.min()[axis] - from[axis]) / direction[axis]);
    }
    for (const auto& box : boxes) {  // Entering a box (slab test).
      double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
      for (int axis = 0; axis < 2; ++axis) {
        if (direction[axis] == 0.0) {
          if (from[axis] < box.min()[axis] || from[axis] > box.max()[axis]) t0 = t1 + 1;
          continue;
        }
        double a = (box.min()[axis] - from[axis]) / direction[axis];
        double b = (box.max()[axis] - from[axis]) / direction[axis];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
      }
      if (t0 <= t1) best = std::min(best, t0);
    }
    return best;
  }

  // Distance from 'p' to the nearest surface (wall line or box outline).
  [[nodiscard]] double distanceToSurface(const Eigen::Vector2d& p) const {
    double best = std::min({std::abs(p.x() - walls.min().x()), std::abs(p.x() - walls.max().x()),
                            std::abs(p.y() - walls.min().y()), std::abs(p.y() - walls.max().y())});
    for (const auto& box : boxes) {
      const Eigen::Vector2d clamped = p.cwiseMax(box.min()).cwiseMin(box.max());
      double d = (p - clamped).norm();
      if (d == 0.0) {  // Inside: distance to the outline.
        d = std::min({p.x() - box.min().x(), box.max().x() - p.x(), p.y() - box.min().y(),
                      box.max().y() - p.y()});
      }
      best = std::min(best, d);
    }
    return best;
  }

  [[nodiscard]] LaserScan scan(const Pose2D& pose, int beams, double range_max) const {
    LaserScan scan;
    scan.angle_min = -3.14159265358979323846;
    scan.angle_increment = 2 * 3.14159265358979323846 / beams;
    scan.range_min = 0.15;
    scan.range_max = range_max;
    for (int i = 0; i < beams; ++i) {
      const double bearing = pose.theta + scan.angle(static_cast<std::size_t>(i));
      const double range = cast(pose.position(), {std::cos(bearing), std::sin(bearing)});
      scan.ranges.push_back(static_cast<float>(range < range_max ? range : range_max));
    }
    return scan;
  }
};

// The tests' office: an 11.4 m x 7.9 m room with two boxes, in a 12 m x 8.7 m map.
inline Room officeRoom() {
  Room room;
  room.walls = Eigen::AlignedBox2d(Eigen::Vector2d(0.3, 0.4), Eigen::Vector2d(11.7, 8.3));
  room.boxes.emplace_back(Eigen::Vector2d(3.0, 3.0), Eigen::Vector2d(4.2, 3.7));
  room.boxes.emplace_back(Eigen::Vector2d(8.0, 5.5), Eigen::Vector2d(8.6, 7.9));
  return room;
}

}  // namespace agm::test
