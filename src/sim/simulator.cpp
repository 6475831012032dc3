#include "agm/sim/simulator.hpp"

#include "agm/core/error.hpp"
#include "agm/sim/limits.hpp"

#include <array>
#include <cmath>
#include <string>
#include <utility>

namespace agm::sim {
namespace {

// Streams of deriveSeed(): each noise source its own, so one source's draws never shift another's.
constexpr std::uint64_t kLidarStream = 0;
constexpr std::uint64_t kOdometryStream = 1;

// The bounds of limits.hpp for a World built in code (the world reader checks them with the
// file and line): each value handed to Box2D must be one it accepts.
void checkLimits(const World& world) {
  const auto fail = [&world](const std::string& field, double value, const std::string& expected) {
    // Beam counts print whole ("10000000", not "1e+07"); other values in their shortest form.
    const std::string text = value == std::floor(value) && std::abs(value) < 1e15
                                 ? std::to_string(static_cast<long long>(value))
                                 : shortestNumber(value);
    throw Error("simulator: " + (world.source.empty() ? std::string() : world.source + ": ") +
                field + " " + text + ": expected " + expected);
  };
  const auto range = [](double lo, double hi, const char* unit) {
    return "a value in [" + shortestNumber(lo) + ", " + shortestNumber(hi) + "] " + unit;
  };
  const RobotConfig& robot = world.robot;
  const LidarConfig& lidar = world.lidar;
  if (!(robot.diameter >= limits::kMinFeature && robot.diameter <= 2.0 * limits::kMaxCoordinate)) {
    fail("robot.diameter", robot.diameter, range(limits::kMinFeature, 2.0 * limits::kMaxCoordinate, "m"));
  }
  if (!robot.start.isFinite() || std::abs(robot.start.x) > limits::kMaxCoordinate ||
      std::abs(robot.start.y) > limits::kMaxCoordinate) {
    fail("robot.start.x", robot.start.x, "a finite position within 10 km of (0, 0)");
  }
  if (!(lidar.beams >= 1 && lidar.beams <= limits::kMaxBeams)) {
    fail("lidar.beams", lidar.beams, range(1, limits::kMaxBeams, "beams"));
  }
  if (!(lidar.range_max >= limits::kMinFeature && lidar.range_max <= limits::kMaxRange)) {
    fail("lidar.range_max", lidar.range_max, range(limits::kMinFeature, limits::kMaxRange, "m"));
  }
  if (!(lidar.mounting.isFinite() && lidar.mounting.position().norm() <= limits::kMaxMountingOffset)) {
    fail("lidar.mounting.x", lidar.mounting.x, "a finite offset within 10 m of the robot's centre");
  }
  if (!std::isfinite(lidar.angle_min) || !std::isfinite(lidar.fov)) {
    fail("lidar.angle_min", lidar.angle_min, "a finite angle and field of view");
  }
  if (!(lidar.range_noise >= 0.0 && lidar.range_noise <= limits::kMaxRangeNoise)) {
    fail("lidar.range_noise", lidar.range_noise, range(0, limits::kMaxRangeNoise, "m"));
  }
  if (!(lidar.bearing_noise >= 0.0 && lidar.bearing_noise <= limits::kMaxBearingNoise)) {
    fail("lidar.bearing_noise", lidar.bearing_noise, "a sigma in [0, pi] radians");
  }
  const OdometryNoise& odometry = world.odometry;
  const std::array<std::pair<const char*, double>, 3> sigmas = {
      {{"odometry.sigma_along", odometry.sigma_along}, {"odometry.sigma_across", odometry.sigma_across},
       {"odometry.sigma_theta", odometry.sigma_theta}}};
  for (const auto& [field, sigma] : sigmas) {
    if (!(sigma >= 0.0 && sigma <= limits::kMaxOdometrySigma)) {
      fail(field, sigma, range(0, limits::kMaxOdometrySigma, "per square-root metre"));
    }
  }
  if (!(odometry.scale >= 0.0 && odometry.scale <= limits::kMaxOdometryScale)) {
    fail("odometry.scale", odometry.scale, range(0, limits::kMaxOdometryScale, "(1: the paper's Q)"));
  }
  if (!(lidar.rate >= limits::kMinLidarRate && lidar.rate <= limits::kMaxLidarRate)) {
    fail("lidar.rate", lidar.rate, range(limits::kMinLidarRate, limits::kMaxLidarRate, "Hz"));
  }
  if (!(world.physics_rate > 0.0 && world.physics_rate <= limits::kMaxPhysicsRate)) {
    fail("physics_rate", world.physics_rate, range(0, limits::kMaxPhysicsRate, "Hz"));
  }
  if (!(robot.max_speed > 0.0 && robot.max_speed / world.physics_rate <= limits::kMaxStepTranslation)) {
    fail("robot.max_speed", robot.max_speed, "a positive speed of at most 2 m a physics step");
  }
  if (!(robot.max_turn_rate > 0.0 &&
        robot.max_turn_rate / world.physics_rate <= limits::kMaxStepRotation)) {
    fail("robot.max_turn_rate", robot.max_turn_rate, "a positive rate of at most pi / 2 a physics step");
  }
  if (!(robot.max_accel > 0.0 && std::isfinite(robot.max_accel) && robot.max_turn_accel > 0.0 &&
        std::isfinite(robot.max_turn_accel))) {
    fail("robot.max_accel", robot.max_accel, "positive finite accelerations");
  }
  if (!(world.trajectory.blocked_timeout > 0.0 &&
        world.trajectory.blocked_timeout <= limits::kMaxBlockedTimeout)) {
    fail("trajectory.blocked_timeout", world.trajectory.blocked_timeout,
         range(0, limits::kMaxBlockedTimeout, "s"));
  }
  if (!(world.trajectory.lookahead >= 0.0 && world.trajectory.lookahead <= limits::kMaxLookahead)) {
    fail("trajectory.lookahead", world.trajectory.lookahead, range(0, limits::kMaxLookahead, "m"));
  }
  if (!(world.trajectory.turn_in_place > 0.0 && world.trajectory.turn_in_place <= limits::kMaxTurnInPlace)) {
    fail("trajectory.turn_in_place", world.trajectory.turn_in_place, "an angle in (0, pi] radians");
  }
  for (const auto& [name, gain] : {std::pair{"trajectory.speed_gain", world.trajectory.speed_gain},
                                   std::pair{"trajectory.turn_gain", world.trajectory.turn_gain}}) {
    if (!limits::isFollowerGain(gain)) {
      fail(name, gain, "a gain in (0, " + shortestNumber(limits::kMaxFollowerGain) + "] 1/s");
    }
  }
}

const World& checked(const World& world) {
  checkLimits(world);
  return world;
}

long stepsPerScan(const World& world) {
  const double ratio = world.physics_rate / world.lidar.rate;
  const long steps = std::lround(ratio);
  if (!(world.physics_rate > 0.0) || !(world.lidar.rate > 0.0) || steps < 1 ||
      std::abs(ratio - static_cast<double>(steps)) > 1e-9 * ratio) {
    throw Error("simulator: physics_rate " + shortestNumber(world.physics_rate) +
                " Hz must be a positive multiple of the lidar rate " +
                shortestNumber(world.lidar.rate) + " Hz");
  }
  return steps;
}

}  // namespace

bool RunSummary::completed() const {
  for (const WaypointEvent& event : events) {
    if (event.kind == WaypointEvent::Kind::Blocked) return false;
  }
  return events.size() == waypoints;
}

Simulator::Simulator(World world)
    : world_(std::move(world)),
      physics_(checked(world_)),
      robot_(physics_.world(), world_.robot),
      lidar_(world_.lidar),
      // Box2D keeps the start in floats; odometry starts where the body really is.
      odometry_(world_.odometry, world_.robot.wheel_base, robot_.pose(),
                deriveSeed(world_.seed, kOdometryStream)),
      follower_(world_.trajectory, world_.robot),
      lidar_rng_(deriveSeed(world_.seed, kLidarStream)),
      lidar_noise_(world_.lidar.range_noise > 0.0 || world_.lidar.bearing_noise > 0.0),
      steps_per_scan_(stepsPerScan(world_)),
      dt_(1.0 / world_.physics_rate) {}

double Simulator::time() const { return static_cast<double>(step_) * dt_; }

ScanRecord Simulator::record() {
  ScanRecord r;
  r.time = time();
  r.true_pose = robot_.pose();
  r.odometry_pose = odometry_.update(r.true_pose);
  r.scan = lidar_.scan(physics_.world(), r.true_pose, robot_.body(), lidar_noise_ ? &lidar_rng_ : nullptr);
  ++scans_;
  return r;
}

void Simulator::step() {
  const Pose2D before = robot_.pose();
  const VelocityCommand command = follower_.update(before, time());
  robot_.drive(command, dt_);
  physics_.world().Step(static_cast<float>(dt_), kVelocityIterations, kPositionIterations);
  ++step_;
  distance_ += (robot_.pose().position() - before.position()).norm();
}

std::optional<ScanRecord> Simulator::next() {
  if (done_) return std::nullopt;
  if (scans_ == 0) return record();
  do {
    // Once the tour is over the follower commands zero and the robot brakes.
    const bool tour_over = follower_.finished();
    step();
    if (step_ % steps_per_scan_ == 0) {
      done_ = tour_over && !keep_running_;
      return record();
    }
  } while (true);
}

void Simulator::setWaypoints(std::vector<Eigen::Vector2d> waypoints) {
  past_events_.insert(past_events_.end(), follower_.events().begin(), follower_.events().end());
  Trajectory tour = world_.trajectory;
  tour.waypoints = std::move(waypoints);
  follower_ = WaypointFollower(tour, world_.robot);
  done_ = false;
}

std::vector<WaypointEvent> Simulator::allEvents() const {
  std::vector<WaypointEvent> all = past_events_;
  all.insert(all.end(), follower_.events().begin(), follower_.events().end());
  return all;
}

RunSummary Simulator::run(const std::function<void(const ScanRecord&)>& on_scan) {
  while (std::optional<ScanRecord> r = next()) on_scan(*r);
  RunSummary summary;
  summary.scans = scans_;
  summary.duration = time();
  summary.distance = distance_;
  summary.events = events();
  summary.waypoints = world_.trajectory.waypoints.size();
  return summary;
}

}  // namespace agm::sim
