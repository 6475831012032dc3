#pragma once
// A turn-then-drive controller that takes the robot through a list of waypoints within its
// speed limits, and says which waypoints it reached and which it could not. It steers for
// the waypoint, or with Trajectory::lookahead for a point ahead on the segment to it.

#include "agm/sensor/pose2d.hpp"
#include "agm/sim/world.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace agm::sim {

// Forward speed (m/s) and turn rate (rad/s, counter-clockwise) for a differential drive.
struct VelocityCommand {
  double linear = 0.0;
  double angular = 0.0;
};

struct WaypointEvent {
  enum class Kind : std::uint8_t { Reached, Blocked };
  std::size_t index = 0;  // Into Trajectory::waypoints.
  Kind kind = Kind::Reached;
  double time = 0.0;      // Seconds since the start of the run.
  Pose2D pose;            // True pose when it happened.
};

class WaypointFollower {
 public:
  // The controller: turn rate = Trajectory::turn_gain * heading error, and speed =
  // Trajectory::speed_gain * distance, both clipped to the robot's limits (with
  // Trajectory::corner_cut, the speed kept through the waypoint plus speed_gain * the distance
  // to where its turn begins).
  // Progress smaller than this does not reset the blocked timer.
  static constexpr double kProgress = 0.02;

  WaypointFollower(const Trajectory& trajectory, const RobotConfig& robot);

  // The command for the robot at 'pose' at 'time'. Records an event and moves on when the
  // current waypoint is reached or blocked; returns zero once finished().
  [[nodiscard]] VelocityCommand update(const Pose2D& pose, double time);

  // True when every waypoint is done, or a blocked one stopped the run (OnBlocked::Stop).
  [[nodiscard]] bool finished() const { return current_ >= trajectory_.waypoints.size(); }
  // Index of the waypoint being driven to.
  [[nodiscard]] std::size_t current() const { return current_; }
  [[nodiscard]] const std::vector<WaypointEvent>& events() const { return events_; }

 private:
  void advance(WaypointEvent::Kind kind, const Pose2D& pose, double time);
  // The point steered for: the current waypoint, or with a lookahead the point on its segment.
  [[nodiscard]] Eigen::Vector2d steeringTarget(const Eigen::Vector2d& position);
  // Where the segment to the current waypoint starts: the previous waypoint, or where the
  // robot stood at its first update.
  [[nodiscard]] Eigen::Vector2d segmentStart(const Eigen::Vector2d& position);
  // With Trajectory::corner_cut, how the current waypoint is passed: the speed kept through it
  // and the distance short of it where the turn onto the next segment begins (both 0 at the
  // last waypoint, or without corner_cut).
  struct Corner {
    double speed = 0.0;
    double turn_from = 0.0;
  };
  [[nodiscard]] Corner corner(const Eigen::Vector2d& position);
  // The same for waypoint 'index' reached from 'from', by its own arc alone.
  [[nodiscard]] Corner cornerAt(std::size_t index, const Eigen::Vector2d& from) const;

  Trajectory trajectory_;
  double max_speed_;
  double max_turn_rate_;
  std::size_t current_ = 0;
  double best_distance_;      // Closest the robot came to the current waypoint...
  double best_time_ = 0.0;    // ...and when, for the blocked timer.
  std::optional<Eigen::Vector2d> segment_start_;  // Where the first segment starts: set on the first update.
  double carried_speed_ = 0.0;  // The speed kept through the corner just passed, until the robot heads on.
  std::vector<WaypointEvent> events_;
};

}  // namespace agm::sim
