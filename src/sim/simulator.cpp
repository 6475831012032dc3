#include "agm/sim/simulator.hpp"

#include "agm/core/error.hpp"

#include <cmath>
#include <string>

namespace agm::sim {
namespace {

// Streams of deriveSeed(): each noise source its own, so one source's draws never shift another's.
constexpr std::uint64_t kLidarStream = 0;
constexpr std::uint64_t kOdometryStream = 1;

long stepsPerScan(const World& world) {
  const double ratio = world.physics_rate / world.lidar.rate;
  const long steps = std::lround(ratio);
  if (!(world.physics_rate > 0.0) || !(world.lidar.rate > 0.0) || steps < 1 ||
      std::abs(ratio - static_cast<double>(steps)) > 1e-9 * ratio) {
    throw Error("simulator: physics_rate " + std::to_string(world.physics_rate) +
                " Hz must be a positive multiple of the lidar rate " +
                std::to_string(world.lidar.rate) + " Hz");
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
      physics_(world_),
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
