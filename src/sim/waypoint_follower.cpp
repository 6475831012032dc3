#include "agm/sim/waypoint_follower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace agm::sim {

WaypointFollower::WaypointFollower(const Trajectory& trajectory, const RobotConfig& robot)
    : trajectory_(trajectory),
      max_speed_(robot.max_speed),
      max_turn_rate_(robot.max_turn_rate),
      best_distance_(std::numeric_limits<double>::infinity()) {}

void WaypointFollower::advance(WaypointEvent::Kind kind, const Pose2D& pose, double time) {
  events_.push_back({current_, kind, time, pose});
  const bool stop = kind == WaypointEvent::Kind::Blocked && trajectory_.on_blocked == OnBlocked::Stop;
  current_ = stop ? trajectory_.waypoints.size() : current_ + 1;
  best_distance_ = std::numeric_limits<double>::infinity();
  best_time_ = time;
}

Eigen::Vector2d WaypointFollower::steeringTarget(const Eigen::Vector2d& position) {
  const Eigen::Vector2d& end = trajectory_.waypoints[current_];
  if (trajectory_.lookahead <= 0.0) return end;
  if (!segment_start_) segment_start_ = position;
  const Eigen::Vector2d start = current_ == 0 ? *segment_start_ : trajectory_.waypoints[current_ - 1];
  const Eigen::Vector2d along = end - start;
  const double length = along.norm();
  if (length < 1e-9) return end;
  const Eigen::Vector2d unit = along / length;
  const double at = std::clamp((position - start).dot(unit), 0.0, length);
  return start + std::min(at + trajectory_.lookahead, length) * unit;
}

VelocityCommand WaypointFollower::update(const Pose2D& pose, double time) {
  while (!finished()) {
    const Eigen::Vector2d to_goal = trajectory_.waypoints[current_] - pose.position();
    const double distance = to_goal.norm();
    if (distance <= trajectory_.tolerance) {
      advance(WaypointEvent::Kind::Reached, pose, time);
      continue;  // The next waypoint may already be within reach too.
    }
    if (distance < best_distance_ - kProgress || !std::isfinite(best_distance_)) {
      best_distance_ = distance;
      best_time_ = time;
    } else if (time - best_time_ > trajectory_.blocked_timeout) {
      advance(WaypointEvent::Kind::Blocked, pose, time);
      continue;
    }
    const Eigen::Vector2d to_target = steeringTarget(pose.position()) - pose.position();
    const double error = Pose2D::normalizeAngle(std::atan2(to_target.y(), to_target.x()) - pose.theta);
    VelocityCommand command;
    command.angular = std::clamp(trajectory_.turn_gain * error, -max_turn_rate_, max_turn_rate_);
    if (std::abs(error) < trajectory_.turn_in_place) {
      // Slow down as the heading error grows, so the robot does not swing wide of the line.
      command.linear = std::min(max_speed_, trajectory_.speed_gain * distance) * std::cos(error);
    }
    return command;
  }
  return {};
}

}  // namespace agm::sim
