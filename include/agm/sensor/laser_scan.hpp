#pragma once
// One sweep of a planar laser range finder, shaped like ROS sensor_msgs/LaserScan.

#include "agm/core/error.hpp"
#include "agm/sensor/pose2d.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace agm {

struct LaserScan {
  double angle_min = 0.0;        // Bearing of beam 0 in the sensor frame, radians.
  double angle_increment = 0.0;  // Bearing step between consecutive beams, radians.
  double range_min = 0.0;        // Readings below this are invalid, metres.
  double range_max = 0.0;        // Readings at or above this mean "no return", metres.
  std::vector<float> ranges;     // One reading per beam, metres.
  // Optional per-beam bearings for sensors that are not evenly spaced. When not empty it
  // must have the size of 'ranges', and it overrides angle_min / angle_increment.
  std::vector<float> angles;
  // Where the sensor sits on the robot (in the robot's frame).
  Pose2D mounting;

  [[nodiscard]] std::size_t size() const { return ranges.size(); }

  // Throws agm::Error, the message starting with 'who', when 'angles' is neither empty nor one
  // a range (angle(i) would read past its end).
  void requireAnglesMatchRanges(const char* who) const {
    if (!angles.empty() && angles.size() != ranges.size()) {
      throw Error(std::string(who) + ": the scan has " + std::to_string(ranges.size()) + " ranges but " +
                  std::to_string(angles.size()) + " angles");
    }
  }

  // Bearing of beam 'i' in the sensor frame.
  [[nodiscard]] double angle(std::size_t i) const {
    return angles.empty() ? angle_min + static_cast<double>(i) * angle_increment
                          : static_cast<double>(angles[i]);
  }
};

// The scan's returns in the robot frame (mounting applied): finite readings with
// range_min <= r < range_max, at a stride so at most 'max_points' remain (0: all). Throws
// agm::Error when the scan has per-beam angles, but not one a range.
inline std::vector<Eigen::Vector2d> scanPoints(const LaserScan& scan, std::size_t max_points = 0) {
  scan.requireAnglesMatchRanges("scanPoints");
  std::vector<Eigen::Vector2d> points;
  std::size_t valid = 0;
  for (float r : scan.ranges) valid += std::isfinite(r) && r >= scan.range_min && r < scan.range_max;
  const std::size_t stride =
      max_points == 0 || valid <= max_points ? 1 : (valid + max_points - 1) / max_points;
  std::size_t seen = 0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double r = scan.ranges[i];
    if (!(std::isfinite(r) && r >= scan.range_min && r < scan.range_max)) continue;
    if (seen++ % stride != 0) continue;
    const double a = scan.angle(i);
    points.push_back(scan.mounting.transform({r * std::cos(a), r * std::sin(a)}));
  }
  return points;
}

// One step of a recorded or simulated run: the scan and the poses it was taken at.
struct ScanRecord {
  double time = 0.0;     // Seconds since the start of the run.
  Pose2D true_pose;      // Ground truth (simulation) or the best pose known (logs).
  Pose2D odometry_pose;  // Dead-reckoned pose as the robot believed it.
  LaserScan scan;
};

}  // namespace agm
