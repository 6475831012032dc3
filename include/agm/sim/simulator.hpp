#pragma once
// The simulation of a World: Box2D physics at a fixed rate, the robot following its
// waypoints, and one ScanRecord (time, true pose, odometry pose, scan) at every lidar scan.
// The same World (seed included) gives the same stream of records, bit for bit. The robot
// steers by its true pose, since the tour is a script rather than a navigation test, so the
// seed changes only the noise in the odometry and the scans, never the path.

#include "agm/sensor/laser_scan.hpp"
#include "agm/sim/box2d_world.hpp"
#include "agm/sim/lidar.hpp"
#include "agm/sim/odometry.hpp"
#include "agm/sim/random.hpp"
#include "agm/sim/robot.hpp"
#include "agm/sim/waypoint_follower.hpp"
#include "agm/sim/world.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace agm::sim {

struct RunSummary {
  std::size_t scans = 0;
  double duration = 0.0;  // Simulated seconds.
  double distance = 0.0;  // Length of the true path, metres.
  std::vector<WaypointEvent> events;
  std::size_t waypoints = 0;  // How many the tour has.
  // True when every waypoint was reached.
  [[nodiscard]] bool completed() const;
};

class Simulator {
 public:
  // Box2D's recommended solver iterations a step.
  static constexpr int kVelocityIterations = 8;
  static constexpr int kPositionIterations = 3;

  // Throws agm::Error when 'world.physics_rate' is not a positive multiple of the lidar's rate,
  // or a value is past the bounds of limits.hpp (each value handed to Box2D is one it accepts).
  explicit Simulator(World world);

  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // Runs the physics until the next scan is due and returns it. The first call returns the
  // scan at time 0, before the robot moves; after the tour is over (every waypoint reached or
  // skipped, or a blocked one stopped it) the robot brakes until one last scan, and then
  // next() returns nothing.
  [[nodiscard]] std::optional<ScanRecord> next();

  // Calls 'on_scan' with every record of the rest of the run, in order.
  RunSummary run(const std::function<void(const ScanRecord&)>& on_scan);

  // Replaces the rest of the tour with 'waypoints' (the world's tolerance and blocked timeout
  // apply): an explorer steering the robot to the goals it chooses. Events and indices of the
  // new tour start again from 0 (events() keeps the earlier ones).
  void setWaypoints(std::vector<Eigen::Vector2d> waypoints);
  // With 'on', the run does not end when the tour is over: the robot stands and scans until
  // new waypoints come (the explorer ends the run itself).
  void keepRunning(bool on) { keep_running_ = on; }
  // True while the current tour has waypoints left.
  [[nodiscard]] bool driving() const { return !follower_.finished(); }
  // Index of the waypoint being driven to, in the current tour.
  [[nodiscard]] std::size_t currentWaypoint() const { return follower_.current(); }
  // The current tour's events (Reached, Blocked).
  [[nodiscard]] const std::vector<WaypointEvent>& tourEvents() const { return follower_.events(); }

  [[nodiscard]] const World& world() const { return world_; }
  [[nodiscard]] const PhysicsWorld& physics() const { return physics_; }
  [[nodiscard]] const Lidar& lidar() const { return lidar_; }
  [[nodiscard]] double time() const;
  [[nodiscard]] Pose2D truePose() const { return robot_.pose(); }
  [[nodiscard]] const std::vector<WaypointEvent>& events() const { return follower_.events(); }
  // Every tour's events, those replaced by setWaypoints() first.
  [[nodiscard]] std::vector<WaypointEvent> allEvents() const;
  [[nodiscard]] bool finished() const { return done_; }
  // Length of the true path so far, metres.
  [[nodiscard]] double distance() const { return distance_; }

 private:
  ScanRecord record();
  void step();

  World world_;
  PhysicsWorld physics_;
  DiffDriveRobot robot_;
  Lidar lidar_;
  Odometry odometry_;
  WaypointFollower follower_;
  Rng lidar_rng_;
  bool lidar_noise_;
  long steps_per_scan_;
  double dt_;
  long step_ = 0;
  std::size_t scans_ = 0;
  double distance_ = 0.0;
  bool done_ = false;
  bool keep_running_ = false;
  std::vector<WaypointEvent> past_events_;  // Of tours replaced by setWaypoints().
};

}  // namespace agm::sim
