#pragma once
// Scoring a trajectory against a reference given in another frame: one rigid alignment
// (rotation and translation, no scale) of the estimated positions onto the reference ones, then
// the RMS of the remaining position error. The alignment is the least-squares one (Kabsch /
// Umeyama without scale), in its 2D closed form: about the centroids, the rotation angle is
// atan2(sum a x b, sum a . b) over the centred pairs (a estimate, b reference). (Eigen::umeyama
// gives the same, but trips GCC 12's -Wstringop-overread inside Eigen.)
// This is how a SLAM result in the odometry frame is compared with corrected poses of a log.

#include "agm/sensor/pose2d.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <vector>

namespace agm {

struct AlignedError {
  double rms_position = 0.0;     // Metres, after the alignment.
  double rms_heading = 0.0;      // Radians, after the alignment's rotation.
  double rotation = 0.0;         // The alignment: estimate -> reference, radians ...
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();  // ... and metres.
  std::size_t pairs = 0;
};

// Aligns 'estimate' onto 'reference' (pairs by index; equal sizes) and scores the rest.
// With fewer than two pairs the alignment is the identity.
[[nodiscard]] inline AlignedError alignedError(const std::vector<Pose2D>& estimate,
                                               const std::vector<Pose2D>& reference) {
  AlignedError result;
  const std::size_t n = std::min(estimate.size(), reference.size());
  result.pairs = n;
  if (n == 0) return result;
  Eigen::Vector2d mean_from = Eigen::Vector2d::Zero(), mean_to = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    mean_from += estimate[i].position();
    mean_to += reference[i].position();
  }
  mean_from /= static_cast<double>(n);
  mean_to /= static_cast<double>(n);
  double cross = 0.0, dot = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = estimate[i].position() - mean_from, b = reference[i].position() - mean_to;
    cross += a.x() * b.y() - a.y() * b.x();
    dot += a.dot(b);
  }
  const double angle = n >= 2 ? std::atan2(cross, dot) : 0.0;
  const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(angle).toRotationMatrix();
  result.translation = n >= 2 ? Eigen::Vector2d(mean_to - rotation * mean_from) : Eigen::Vector2d::Zero();
  result.rotation = angle;
  double position = 0.0, heading = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d p = rotation * estimate[i].position() + result.translation;
    position += (p - reference[i].position()).squaredNorm();
    heading += std::pow(Pose2D::normalizeAngle(estimate[i].theta + result.rotation - reference[i].theta), 2);
  }
  result.rms_position = std::sqrt(position / static_cast<double>(n));
  result.rms_heading = std::sqrt(heading / static_cast<double>(n));
  return result;
}

}  // namespace agm
