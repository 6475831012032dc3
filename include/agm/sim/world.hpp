#pragma once
// The description of a simulated world: its geometry, the robot, the lidar, the odometry noise
// and the tour. Plain data: world_file.hpp reads it from YAML and tests build it in code.
// Units are metres, radians, seconds; every position is in the map frame.

#include "agm/core/angle.hpp"
#include "agm/sensor/pose2d.hpp"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace agm::sim {


// The rectangle the map covers: [origin.x, origin.x + size.x] x [origin.y, origin.y + size.y].
struct MapExtent {
  Eigen::Vector2d origin{0.0, 0.0};  // Lower-left corner.
  Eigen::Vector2d size{0.0, 0.0};    // The paper's a x b.

  [[nodiscard]] Eigen::Vector2d max() const { return origin + size; }
  // True when 'p' lies inside the rectangle shrunk by 'margin' on every side.
  [[nodiscard]] bool contains(const Eigen::Vector2d& p, double margin = 0.0) const {
    return p.x() >= origin.x() + margin && p.y() >= origin.y() + margin &&
           p.x() <= origin.x() + size.x() - margin && p.y() <= origin.y() + size.y() - margin;
  }
};

// A wall along the polyline 'points', 'thickness' wide and centred on it. Each segment is a
// rectangle that extends thickness / 2 past both of its ends, so corners close.
struct Wall {
  std::vector<Eigen::Vector2d> points;
  double thickness = 0.1;
};

// A rectangle of 'size' (width along its own x, height along its own y) centred on 'centre'
// and turned by 'angle' counter-clockwise.
struct Box {
  Eigen::Vector2d centre{0.0, 0.0};
  Eigen::Vector2d size{1.0, 1.0};
  double angle = 0.0;
};

struct Circle {
  Eigen::Vector2d centre{0.0, 0.0};
  double radius = 0.5;
};

// A simple polygon (convex or not, either winding) given by its corners, not closed: the last
// point connects back to the first.
struct Polygon {
  std::vector<Eigen::Vector2d> points;
};

using Obstacle = std::variant<Wall, Box, Circle, Polygon>;

// The static geometry traced from the occupied pixels of a ROS map_server map. Unknown pixels
// count as free: they make no geometry.
struct ImageObstacles {
  std::string yaml_path;   // The map's YAML, as resolved from the world file.
  std::string image_path;  // The PGM/PNG it names.
  double resolution = 0.05;
  Eigen::Vector2d origin{0.0, 0.0};  // Lower-left corner of the lower-left pixel.
  int width = 0;                     // Pixels.
  int height = 0;
  // One byte a pixel, 1 when occupied, row-major with row 0 the BOTTOM row (minimum y).
  std::vector<std::uint8_t> occupied;
  // Closed outlines in the map frame (the last point connects to the first): the simplified
  // contours of the occupied regions, outer boundaries and holes alike. They run through the
  // centres of the boundary pixels, so obstacles come out up to half a pixel thinner than drawn.
  std::vector<std::vector<Eigen::Vector2d>> outlines;

  [[nodiscard]] MapExtent extent() const {
    return {origin, {width * resolution, height * resolution}};
  }
  // Whether the pixel at column 'col' and row 'row' (from the bottom) is occupied; pixels
  // outside the image are free.
  [[nodiscard]] bool occupiedPixel(int col, int row) const {
    if (col < 0 || row < 0 || col >= width || row >= height) return false;
    return occupied[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                    static_cast<std::size_t>(col)] != 0;
  }
};

// A Turtlebot2 (Kobuki base) by default.
struct RobotConfig {
  double diameter = 0.42;
  double max_speed = 0.5;        // m/s (the Kobuki does 0.7; slower scans overlap more).
  double max_turn_rate = 1.5;    // rad/s.
  double max_accel = 1.0;        // m/s^2.
  double max_turn_accel = 4.0;   // rad/s^2.
  double wheel_base = 0.23;      // Distance between the wheels; only the odometry noise uses it.
  Pose2D start;
};

// An RPLIDAR A2 as in the paper by default.
struct LidarConfig {
  int beams = 400;
  double angle_min = -kPi;     // Bearing of beam 0 in the sensor frame.
  double fov = 2.0 * kPi;      // A full circle spaces beams fov / beams apart; anything less
                               // spaces them fov / (beams - 1), so both ends are measured.
  double range_min = 0.15;
  double range_max = 8.0;
  double rate = 10.0;          // Scans a second.
  double range_noise = 0.02;               // Sigma, metres (the paper's R).
  double bearing_noise = 0.2 * kPi / 360;  // Sigma, radians (the paper's R).
  Pose2D mounting;             // Sensor pose in the robot frame.

  [[nodiscard]] double angleIncrement() const {
    const bool full_circle = fov >= 2.0 * kPi - 1e-9;
    return beams <= 1 ? 0.0 : fov / (full_circle ? beams : beams - 1);
  }
};

// Odometry drift as a random walk: over a stretch where the wheels travel 'd' metres, the pose
// increment (forward, sideways, heading, in the robot frame) gets zero-mean Gaussian noise of
// variance (scale * sigma)^2 * d. This reads the paper's Q(s) = diag{0.1^2, 0.1^2, 0.02^2} as
// a covariance per metre travelled: the error grows with the square root of the distance,
// whatever the step size. "Travelled" is the mean distance the two wheels roll, so turning on
// the spot drifts too (wheel_base / 2 metres per radian).
struct OdometryNoise {
  double sigma_along = 0.1;    // m / sqrt(m).
  double sigma_across = 0.1;   // m / sqrt(m).
  double sigma_theta = 0.02;   // rad / sqrt(m).
  // Multiplies all three sigmas. The paper's Q at scale 1 drifts the heading by 0.02 rad per
  // sqrt(m): over office50's 524 m tour the odometry strays 16-35 m, far too much to map a
  // floor from odometry alone. The default keeps the paper's proportions at a hundredth of its
  // size, which keeps that tour within 0.16-0.34 m (worlds/README.md has the numbers).
  double scale = kDefaultScale;

  static constexpr double kDefaultScale = 0.01;

  // The paper's Q, unscaled.
  [[nodiscard]] static OdometryNoise paper() { return {0.1, 0.1, 0.02, 1.0}; }
  // Perfect odometry.
  [[nodiscard]] static OdometryNoise none() { return {0.1, 0.1, 0.02, 0.0}; }
  // The presets by name (a world file's `odometry:`, the commands' --odometry): paper, default
  // (the default scale) or none; nothing for any other name.
  [[nodiscard]] static std::optional<OdometryNoise> preset(std::string_view name) {
    if (name == "paper") return paper();
    if (name == "default") return OdometryNoise{};
    if (name == "none") return none();
    return std::nullopt;
  }
  static constexpr std::array<std::string_view, 3> kPresetNames{"paper", "default", "none"};
};

enum class OnBlocked : std::uint8_t { Skip, Stop };

struct Trajectory {
  std::vector<Eigen::Vector2d> waypoints;
  double tolerance = 0.05;        // A waypoint is reached within this distance.
  // A waypoint whose distance has not shrunk by 2 cm for this long is reported blocked.
  double blocked_timeout = 10.0;
  OnBlocked on_blocked = OnBlocked::Skip;  // Go on with the next waypoint, or end the run.
  // 0: the follower heads straight for the current waypoint (and drifts off the line between
  // waypoints after a wide turn). Above 0: it steers for the point this far (metres) along the
  // segment from the previous waypoint (the start, for the first) ahead of its own projection
  // onto it, the waypoint itself at the end (pure pursuit of the segment), so it closes on the
  // line as a planner drew it.
  double lookahead = 0.0;
  // Heading errors (radians, to the point steered for) above this turn the robot on the spot;
  // below it the robot drives and steers. A robot that sets off with an error just under it
  // swings off the line for the first few centimetres, so paths planned close to walls want
  // less (the explorer's ExploreOptions::follow_turn_in_place).
  double turn_in_place = 0.3;
  // The controller's gains (1/s): it drives at speed_gain * distance to the waypoint and turns
  // at turn_gain * heading error, within the robot's limits. The defaults stop the robot on
  // each waypoint of a scripted tour gently; above them it reaches each sooner, and below
  // 2 max_accel / max_speed and 2 max_turn_accel / max_turn_rate (4 and 5.3 for the
  // Turtlebot2) it can still brake in time from full speed (the explorer's
  // ExploreOptions::follow_speed_gain and follow_turn_gain).
  double speed_gain = 1.0;
  double turn_gain = 2.5;
  // 0: the robot stops on every waypoint (the tours). Above 0 (metres): it keeps moving through
  // a waypoint that is not the last, on an arc that cuts inside the corner by at most this
  // much, at the speed with which max_turn_rate turns it round that arc (full speed through a
  // slight bend, slowly round a sharp one; the explorer's ExploreOptions::follow_corner_cut).
  double corner_cut = 0.0;
};

struct World {
  std::string name;
  std::string source;  // The world file, or empty when built in code.
  MapExtent map;
  std::vector<Obstacle> obstacles;
  std::optional<ImageObstacles> image;
  RobotConfig robot;
  LidarConfig lidar;
  OdometryNoise odometry;
  Trajectory trajectory;
  std::uint64_t seed = 1;
  double physics_rate = 100.0;  // Physics steps a second; a multiple of lidar.rate.

  // The files the world was read from: the world file and, for an image world, the map YAML and
  // the image it names (none of which an output may overwrite).
  [[nodiscard]] std::vector<std::string> files() const {
    std::vector<std::string> read;
    if (!source.empty()) read.push_back(source);
    if (image) {
      read.push_back(image->yaml_path);
      read.push_back(image->image_path);
    }
    return read;
  }
};

// "wall", "box", "circle" or "polygon".
[[nodiscard]] const char* kindName(const Obstacle& obstacle);

}  // namespace agm::sim
