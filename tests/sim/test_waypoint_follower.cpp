#include "agm/sim/waypoint_follower.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <utility>
#include <vector>

namespace agm::sim {
namespace {

// Integrates a unicycle exactly as commanded (no physics, no limits of its own).
Pose2D integrate(const Pose2D& p, const VelocityCommand& c, double dt) {
  return {p.x + c.linear * std::cos(p.theta) * dt, p.y + c.linear * std::sin(p.theta) * dt,
          Pose2D::normalizeAngle(p.theta + c.angular * dt)};
}

TEST(WaypointFollower, VisitsASquareInOrderWithinTheLimits) {
  Trajectory trajectory;
  trajectory.waypoints = {{2, 0}, {2, 2}, {0, 2}, {0, 0}};
  RobotConfig robot;
  WaypointFollower follower(trajectory, robot);
  Pose2D pose{0, 0, 0};
  double t = 0.0;
  for (; t < 100.0 && !follower.finished(); t += 0.01) {
    const VelocityCommand c = follower.update(pose, t);
    ASSERT_LE(std::abs(c.linear), robot.max_speed + 1e-12);
    ASSERT_LE(std::abs(c.angular), robot.max_turn_rate + 1e-12);
    ASSERT_GE(c.linear, 0.0);  // It never backs up.
    pose = integrate(pose, c, 0.01);
  }
  ASSERT_TRUE(follower.finished());
  ASSERT_EQ(follower.events().size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(follower.events()[i].index, i);
    EXPECT_EQ(follower.events()[i].kind, WaypointEvent::Kind::Reached);
    EXPECT_LE((follower.events()[i].pose.position() - trajectory.waypoints[i]).norm(),
              trajectory.tolerance);
  }
  EXPECT_LE(pose.position().norm(), trajectory.tolerance + 0.01);
  // 8 m at 0.5 m/s is 16 s; turning and slowing down near each corner add a few.
  EXPECT_GT(t, 16.0);
  EXPECT_LT(t, 30.0);
  EXPECT_TRUE(follower.update(pose, t).linear == 0.0 && follower.update(pose, t).angular == 0.0);
}

TEST(WaypointFollower, DrivesStraightAtAWaypointAhead) {
  Trajectory trajectory;
  trajectory.waypoints = {{5, 0}};
  WaypointFollower follower(trajectory, RobotConfig{});
  const VelocityCommand c = follower.update({0, 0, 0}, 0.0);
  EXPECT_DOUBLE_EQ(c.linear, 0.5);
  EXPECT_DOUBLE_EQ(c.angular, 0.0);
  // Behind it, it turns on the spot first, the short way round.
  const VelocityCommand behind = follower.update({0, 0, kPi / 2 + 0.2}, 0.1);
  EXPECT_EQ(behind.linear, 0.0);
  EXPECT_LT(behind.angular, 0.0);
}

// The largest distance from the line x = 2 while y is past 1 m on the second leg of an L
// (0,0) -> (2,0) -> (2,3), driven with 'lookahead'.
double offsetOnSecondLeg(double lookahead) {
  Trajectory trajectory;
  trajectory.waypoints = {{2, 0}, {2, 3}};
  trajectory.lookahead = lookahead;
  RobotConfig robot;
  WaypointFollower follower(trajectory, robot);
  Pose2D pose{0, 0, 0};
  double worst = 0.0;
  for (double t = 0.0; t < 60.0 && !follower.finished(); t += 0.01) {
    const VelocityCommand c = follower.update(pose, t);
    EXPECT_LE(std::abs(c.linear), robot.max_speed + 1e-12);
    EXPECT_LE(std::abs(c.angular), robot.max_turn_rate + 1e-12);
    pose = integrate(pose, c, 0.01);
    if (follower.current() == 1 && pose.y > 1.0) worst = std::max(worst, std::abs(pose.x - 2.0));
  }
  EXPECT_TRUE(follower.finished());
  EXPECT_EQ(follower.events().size(), 2u);
  for (const WaypointEvent& e : follower.events()) EXPECT_EQ(e.kind, WaypointEvent::Kind::Reached);
  return worst;
}

TEST(WaypointFollower, ALookaheadHoldsTheLineAfterATurn) {
  // The corner is reached 5 cm short of (2, 0) (the tolerance), 5 cm off the new leg's line.
  // Heading straight for (2, 3), the robot sets off while still turning, swings across x = 2
  // and closes on it only as it arrives: over 1 cm off past y = 1 (1.2 cm). Steering for a
  // point 0.25 m ahead on the line from (2, 0) brings it within 5 mm in the first metre (4 mm).
  const double heading_for_the_waypoint = offsetOnSecondLeg(0.0);
  const double on_the_line = offsetOnSecondLeg(0.25);
  EXPECT_GT(heading_for_the_waypoint, 0.01) << heading_for_the_waypoint;
  EXPECT_LT(on_the_line, 0.005) << on_the_line;
}

// Setting off from (0, 0) facing +x for (0, 2), on the line with a 0.25 m lookahead and the
// given turn_in_place: the heading when the robot first moves forward, and the largest
// distance from the line x = 0 on the way.
std::pair<double, double> setOffFromATurn(double turn_in_place) {
  Trajectory trajectory;
  trajectory.waypoints = {{0, 2}};
  trajectory.lookahead = 0.25;
  trajectory.turn_in_place = turn_in_place;
  RobotConfig robot;
  WaypointFollower follower(trajectory, robot);
  Pose2D pose{0, 0, 0};
  double set_off_heading = -1.0, worst = 0.0;
  for (double t = 0.0; t < 60.0 && !follower.finished(); t += 0.01) {
    const VelocityCommand c = follower.update(pose, t);
    if (c.linear > 0.0 && set_off_heading < 0.0) set_off_heading = pose.theta;
    pose = integrate(pose, c, 0.01);
    worst = std::max(worst, std::abs(pose.x));
  }
  EXPECT_TRUE(follower.finished());
  return {set_off_heading, worst};
}

TEST(WaypointFollower, TurnsInPlaceUntilItsHeadingIsWithinTurnInPlace) {
  // The line is at pi/2. With the default 0.3 rad the robot sets off 0.3 rad short of it and
  // swings 3.3 cm off to the side before the lookahead brings it back; with 0.1 it sets off
  // within 0.1 rad and strays 1.2 cm.
  const auto [wide_heading, wide_offset] = setOffFromATurn(0.3);
  const auto [tight_heading, tight_offset] = setOffFromATurn(0.1);
  EXPECT_NEAR(wide_heading, kPi / 2 - 0.3, 0.02);
  EXPECT_NEAR(tight_heading, kPi / 2 - 0.1, 0.02);
  EXPECT_LT(tight_offset, 0.5 * wide_offset) << tight_offset << " against " << wide_offset;
  std::cout << "set off at " << wide_heading << " / " << tight_heading << " rad, off the line "
            << wide_offset << " / " << tight_offset << " m\n";
}

// Distance from 'p' to the polyline 'points'.
double distanceToPolyline(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& points) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Eigen::Vector2d along = points[i] - points[i - 1];
    const double u = std::clamp((p - points[i - 1]).dot(along) / along.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (points[i - 1] + u * along)).norm());
  }
  return best;
}

// How a robot that reaches a command only within its acceleration limits (as DiffDriveRobot
// does) drives 'trajectory' from (0, 0) facing +x.
struct Drive {
  double time = 0.0;
  double past = 0.0;  // The farthest past a waypoint along the leg it arrived on, once reached.
  double slowest = std::numeric_limits<double>::infinity();  // Least speed from 1 m in to 1 m short of the end.
  double off_line = 0.0;  // The largest distance from the polyline (0, 0), waypoints...
};

Drive driveWithLimits(const Trajectory& trajectory) {
  const RobotConfig robot;
  WaypointFollower follower(trajectory, robot);
  const auto approach = [](double v, double target, double step) {
    return v + std::clamp(target - v, -step, step);
  };
  std::vector<Eigen::Vector2d> line{{0, 0}};
  line.insert(line.end(), trajectory.waypoints.begin(), trajectory.waypoints.end());
  const double dt = 0.01;
  Pose2D pose{0, 0, 0};
  VelocityCommand velocity;
  Drive drive;
  double& t = drive.time;
  for (; t < 100.0 && !follower.finished(); t += dt) {
    const VelocityCommand c = follower.update(pose, t);
    velocity.linear = approach(velocity.linear, c.linear, robot.max_accel * dt);
    velocity.angular = approach(velocity.angular, c.angular, robot.max_turn_accel * dt);
    pose = integrate(pose, velocity, dt);
    drive.off_line = std::max(drive.off_line, distanceToPolyline(pose.position(), line));
    if (pose.position().norm() > 1.0 && (pose.position() - line.back()).norm() > 1.0) {
      drive.slowest = std::min(drive.slowest, velocity.linear);
    }
    if (follower.current() > 0) {
      const std::size_t corner = follower.current() - 1;
      const Eigen::Vector2d leg = (line[corner + 1] - line[corner]).normalized();
      drive.past = std::max(drive.past, (pose.position() - line[corner + 1]).dot(leg));
    }
  }
  EXPECT_TRUE(follower.finished());
  EXPECT_EQ(follower.events().size(), trajectory.waypoints.size());
  for (const WaypointEvent& e : follower.events()) EXPECT_EQ(e.kind, WaypointEvent::Kind::Reached);
  return drive;
}

// The time to drive the 2 m square of VisitsASquareInOrderWithinTheLimits with the given gains,
// and the farthest the robot ever comes past a corner.
std::pair<double, double> squareWithGains(double speed_gain, double turn_gain) {
  Trajectory trajectory;
  trajectory.waypoints = {{2, 0}, {2, 2}, {0, 2}, {0, 0}};
  trajectory.speed_gain = speed_gain;
  trajectory.turn_gain = turn_gain;
  const Drive drive = driveWithLimits(trajectory);
  return {drive.time, drive.past};
}

TEST(WaypointFollower, BriskerGainsReachTheCornersSoonerAndStillBrakeInTime) {
  // The tours' gains close the last half metre of each leg at a speed of the distance a
  // second: about 2.3 s from 0.5 m to the 5 cm tolerance, four times over. Speed gain 3 starts
  // braking 0.17 m short, farther than the 0.125 m the robot needs to stop from 0.5 m/s at
  // 1 m/s^2, so it still stops on the corner; past 2 max_accel / max_speed = 4 it cannot, and
  // runs past: speed gain 8 starts braking 6 cm short.
  const auto [gentle, gentle_past] = squareWithGains(1.0, 2.5);
  const auto [brisk, brisk_past] = squareWithGains(3.0, 5.0);
  const auto [too_brisk, too_brisk_past] = squareWithGains(8.0, 5.0);
  EXPECT_LT(brisk, gentle - 4.0) << brisk << " s against " << gentle << " s";
  EXPECT_GT(brisk, 16.0);  // 7.8 m (the legs less the tolerance) at 0.5 m/s is 15.6 s, and each corner stops.
  EXPECT_LT(gentle_past, 0.01) << gentle_past;
  EXPECT_LT(brisk_past, 0.01) << brisk_past;
  EXPECT_GT(too_brisk_past, 0.03) << too_brisk_past;
  std::cout << "square in " << gentle << " / " << brisk << " / " << too_brisk << " s, past a corner by "
            << gentle_past << " / " << brisk_past << " / " << too_brisk_past << " m\n";
}

// 'waypoints' driven with the explorer's follower settings and the given corner cut.
Drive withCut(std::vector<Eigen::Vector2d> waypoints, double corner_cut) {
  Trajectory trajectory;
  trajectory.waypoints = std::move(waypoints);
  trajectory.lookahead = 0.25;
  trajectory.turn_in_place = 0.1;
  trajectory.speed_gain = 3.0;
  trajectory.turn_gain = 5.0;
  trajectory.corner_cut = corner_cut;
  return driveWithLimits(trajectory);
}

TEST(WaypointFollower, ACornerCutKeepsTheRobotMovingThroughBendsAndWithinTheCut) {
  // Bends of 14, 28 and 14 degrees, then a right angle. Stopping on every waypoint, the robot
  // stands still at each and turns there. With a 3 cm cut (the explorer's) it takes a
  // 28-degree bend on an arc of 0.98 m radius (r (1 / cos 14 deg - 1) = the cut) and a
  // 14-degree one on 3.97 m, both at full speed, and the right angle on one of 7.2 cm at
  // 8.1 cm/s (3/4 of 1.5 rad/s on it): it never stops between the ends, is sooner, and strays
  // from the line by little more than the cut (stopping, it strays too: it sets off from each
  // waypoint within turn_in_place of the next line and swings across it).
  const std::vector<Eigen::Vector2d> bends{{2, 0}, {4, 0.5}, {6, 0}, {8, 0}, {8, 2}};
  const Drive stopping = withCut(bends, 0.0);
  const Drive cutting = withCut(bends, 0.03);
  EXPECT_LT(stopping.slowest, 0.01) << stopping.slowest;
  EXPECT_GT(cutting.slowest, 0.05) << cutting.slowest;
  EXPECT_LT(cutting.time, stopping.time - 1.5) << cutting.time << " s against " << stopping.time << " s";
  EXPECT_LT(cutting.off_line, 0.04) << cutting.off_line;
  std::cout << "bends in " << stopping.time << " / " << cutting.time << " s, slowest " << stopping.slowest << " / "
            << cutting.slowest << " m/s, off the line " << stopping.off_line << " / " << cutting.off_line << " m\n";
}

TEST(WaypointFollower, ACornerCutSlowsForASharpCornerJustPastASlightBend) {
  // A 14-degree bend, then 0.1 m on, a corner of 76 degrees. Taken at the bend's own full
  // speed the robot would reach the sharp corner far too fast for its arc (7.6 cm off the line
  // there, past the planning margin); the bend's speed is held to what the approach to the
  // next corner allows, so it stays within the cut there too (1.0 cm).
  const std::vector<Eigen::Vector2d> hook{{2, 0}, {2.1, 0.025}, {2.1, 1.5}};
  const Drive stopping = withCut(hook, 0.0);
  const Drive cutting = withCut(hook, 0.03);
  EXPECT_LT(cutting.off_line, 0.04) << cutting.off_line;
  std::cout << "hook off the line " << stopping.off_line << " / " << cutting.off_line << " m, in " << stopping.time
            << " / " << cutting.time << " s\n";
}

TEST(WaypointFollower, BlockedWaypointIsReportedAndSkipped) {
  Trajectory trajectory;
  trajectory.waypoints = {{5, 0}, {0, 0}};
  trajectory.blocked_timeout = 3.0;
  WaypointFollower follower(trajectory, RobotConfig{});
  // The robot is stuck 2 m short: it makes no progress at all.
  const Pose2D stuck{3, 0, 0};
  double t = 0.0;
  while (follower.current() == 0 && t < 10.0) {
    (void)follower.update(stuck, t);
    t += 0.01;
  }
  ASSERT_EQ(follower.events().size(), 1u);
  EXPECT_EQ(follower.events()[0].index, 0u);
  EXPECT_EQ(follower.events()[0].kind, WaypointEvent::Kind::Blocked);
  EXPECT_NEAR(follower.events()[0].time, 3.0, 0.02);
  EXPECT_FALSE(follower.finished());
  EXPECT_EQ(follower.current(), 1u);
}

TEST(WaypointFollower, BlockedWaypointStopsTheRunWhenAskedTo) {
  Trajectory trajectory;
  trajectory.waypoints = {{5, 0}, {0, 0}};
  trajectory.blocked_timeout = 1.0;
  trajectory.on_blocked = OnBlocked::Stop;
  WaypointFollower follower(trajectory, RobotConfig{});
  for (double t = 0.0; t < 2.0; t += 0.01) (void)follower.update({3, 0, 0}, t);
  EXPECT_TRUE(follower.finished());
  ASSERT_EQ(follower.events().size(), 1u);
  EXPECT_EQ(follower.events()[0].kind, WaypointEvent::Kind::Blocked);
}

TEST(WaypointFollower, SlowProgressIsNotBlocked) {
  // Creeping 1 cm a second still beats 2 cm within the 10 s timeout.
  Trajectory trajectory;
  trajectory.waypoints = {{5, 0}};
  WaypointFollower follower(trajectory, RobotConfig{});
  for (double t = 0.0; t < 30.0; t += 0.01) (void)follower.update({0.01 * t, 0, 0}, t);
  EXPECT_TRUE(follower.events().empty());
}

}  // namespace
}  // namespace agm::sim
