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
  carried_speed_ = 0.0;  // A corner passed (Reached) sets it again.
  const bool stop = kind == WaypointEvent::Kind::Blocked && trajectory_.on_blocked == OnBlocked::Stop;
  current_ = stop ? trajectory_.waypoints.size() : current_ + 1;
  best_distance_ = std::numeric_limits<double>::infinity();
  best_time_ = time;
}

Eigen::Vector2d WaypointFollower::segmentStart(const Eigen::Vector2d& position) {
  if (!segment_start_) segment_start_ = position;
  return current_ == 0 ? *segment_start_ : trajectory_.waypoints[current_ - 1];
}

WaypointFollower::Corner WaypointFollower::cornerAt(std::size_t index, const Eigen::Vector2d& from) const {
  if (trajectory_.corner_cut <= 0.0 || index + 1 >= trajectory_.waypoints.size()) return {};
  const Eigen::Vector2d& at = trajectory_.waypoints[index];
  const Eigen::Vector2d in = at - from;
  const Eigen::Vector2d out = trajectory_.waypoints[index + 1] - at;
  const double in_length = in.norm(), out_length = out.norm();
  if (in_length < 1e-9 || out_length < 1e-9) return {};
  const double turn = std::acos(std::clamp(in.dot(out) / (in_length * out_length), -1.0, 1.0));
  if (turn < 1e-6) return {max_speed_, 0.0};
  // An arc of radius r tangent to both segments starts r tan(turn / 2) short of the corner and
  // passes r (1 / cos(turn / 2) - 1) inside it; the widest arc within corner_cut, no longer
  // than half of either segment allows. The robot is sent round it at a share of its top turn
  // rate: the rest is for the turn's own acceleration and for closing on the next line.
  constexpr double kTurnRateShare = 0.75;
  const double half = turn / 2.0;
  if (std::cos(half) < 1e-6) return {};
  const double widest = trajectory_.corner_cut / (1.0 / std::cos(half) - 1.0);
  const double radius = std::min(widest, 0.5 * std::min(in_length, out_length) / std::tan(half));
  return {std::min(max_speed_, kTurnRateShare * max_turn_rate_ * radius), radius * std::tan(half)};
}

WaypointFollower::Corner WaypointFollower::corner(const Eigen::Vector2d& position) {
  if (trajectory_.corner_cut <= 0.0) return {};
  Corner pass = cornerAt(current_, segmentStart(position));
  if (pass.speed > 0.0) {
    // No faster than the approach to the next waypoint allows where the next leg begins, so a
    // slight bend before a short leg to a sharp corner is not taken at full speed (it swung
    // 7.6 cm wide of the sharp corner 0.1 m on).
    const Corner next = cornerAt(current_ + 1, trajectory_.waypoints[current_]);
    const double leg = (trajectory_.waypoints[current_ + 1] - trajectory_.waypoints[current_]).norm();
    const double run_up = std::max(0.0, leg - pass.turn_from - next.turn_from);
    pass.speed = std::min(pass.speed, next.speed + trajectory_.speed_gain * run_up);
  }
  return pass;
}

Eigen::Vector2d WaypointFollower::steeringTarget(const Eigen::Vector2d& position) {
  const Eigen::Vector2d& end = trajectory_.waypoints[current_];
  if (trajectory_.lookahead <= 0.0) return end;
  const Eigen::Vector2d start = segmentStart(position);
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
    const Corner pass = corner(pose.position());
    if (distance <= std::max(trajectory_.tolerance, pass.turn_from)) {
      advance(WaypointEvent::Kind::Reached, pose, time);
      carried_speed_ = pass.speed;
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
      const double approach = pass.speed + trajectory_.speed_gain * (distance - pass.turn_from);
      command.linear = std::min(max_speed_, approach) * std::cos(error);
      carried_speed_ = 0.0;
    } else if (carried_speed_ > 0.0 && std::abs(error) < kPi / 2) {
      command.linear = carried_speed_;  // Round the corner just passed, turning as it drives.
    }
    return command;
  }
  return {};
}

}  // namespace agm::sim
