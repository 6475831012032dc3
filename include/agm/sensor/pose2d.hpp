#pragma once
// A planar pose: position in metres and heading in radians, in the map frame.

#include "agm/core/angle.hpp"

#include <Eigen/Core>

#include <cmath>

namespace agm {

struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;  // Heading, radians, counter-clockwise from the map's +x axis.

  [[nodiscard]] Eigen::Vector2d position() const { return {x, y}; }

  // Maps 'local' (a point in this pose's frame) into the parent frame.
  [[nodiscard]] Eigen::Vector2d transform(const Eigen::Vector2d& local) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * local.x() - s * local.y(), y + s * local.x() + c * local.y()};
  }

  // Composition: the pose 'child', given in this pose's frame, expressed in the parent frame.
  [[nodiscard]] Pose2D compose(const Pose2D& child) const {
    const Eigen::Vector2d p = transform(child.position());
    return {p.x(), p.y(), normalizeAngle(theta + child.theta)};
  }

  [[nodiscard]] bool isFinite() const {
    return std::isfinite(x) && std::isfinite(y) && std::isfinite(theta);
  }

  // Wraps 'angle' into [-pi, pi).
  [[nodiscard]] static double normalizeAngle(double angle) {
    angle = std::fmod(angle + kPi, 2.0 * kPi);
    if (angle < 0.0) angle += 2.0 * kPi;
    return angle - kPi;
  }
};

// The pose 'to' in the frame of 'from': from^-1 * to (so from.compose(result) == to).
[[nodiscard]] inline Pose2D relativePose(const Pose2D& from, const Pose2D& to) {
  const double c = std::cos(from.theta), s = std::sin(from.theta);
  const double dx = to.x - from.x, dy = to.y - from.y;
  return {c * dx + s * dy, -s * dx + c * dy, Pose2D::normalizeAngle(to.theta - from.theta)};
}

}  // namespace agm
