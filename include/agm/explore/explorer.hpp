#pragma once
// agm::explore: the paper's map-building loop (its section 3.2) in the simulator. The robot
// maps every scan into a tree, picks the next frontier region of the map, plans to it on the
// tree (agm::planning), drives there with the simulator's waypoint follower, and replans when
// the map blocks its path or the follower reports it blocked, until no reachable frontier is
// left. The simulator knows nothing of the tree: this layer joins them.
//
// The order of the goals: the reachable frontier region nearest along a planned path. The
// regions are planned to in the order of their goals' straight-line distance, four at most,
// none farther in a straight line than the shortest path already found, and no more once four
// goals no path reaches have been met beside a plan; the shortest path wins (Yamauchi's
// nearest frontier, with the tree's A* instead of a search of every cell).
// The paper's order (explore its first 3 x 3 division's unknown squares one after another:
// the nearest frontier inside the robot's coarse square first) was this explorer's rule
// before; it drove 1.4x farther on office50 and 2.4x on the warehouse (bench/README.md,
// "Exploration", has the runs), so it was dropped. Goals already reached or given up are not
// chosen again, nor are frontier remnants (isRemnant: short borders with little unknown space
// near them that the robot has looked at from close by); when no goal is reachable with the
// planning margin, the nearest four are planned to with the bare radius, and failing that every
// goal no margin reached earlier in the run (ExploreOptions::retry_narrow_goals).

#include "agm/core/adaptive_grid.hpp"
#include "agm/planning/clearance.hpp"
#include "agm/planning/frontiers.hpp"
#include "agm/sensor/pose2d.hpp"
#include "agm/sim/world.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace agm::explore {

struct ExploreOptions {
  double max_time = 3600.0;        // Simulated seconds before the run is stopped.
  double clearance_margin = 0.05;  // Kept beyond the robot's radius when planning, metres.
  double min_frontier = 0.5;       // Frontier regions shorter than this (metres) are ignored.
  double coverage_period = 10.0;   // Simulated seconds between coverage samples.
  // Seconds the robot stands and scans at the start (the first look round) and wherever it
  // finds no goal, before it concludes that no reachable frontier is left.
  double settle = 2.0;
  double dwell = 1.0;  // Seconds the robot stands and scans at each goal it reaches.
  std::size_t max_replans = 8;  // Replans on the way to one goal before it is given up.
  int retries = 2;  // Times the goals given up are tried again before the run stops.
  // The follower's sim::Trajectory::lookahead on the planned paths (metres; 0 heads straight
  // for each waypoint, as the world files' tours do): it keeps the robot on the planned line,
  // which holds the planner's clearance through doorways.
  double follow_lookahead = 0.25;
  // The follower's sim::Trajectory::turn_in_place on the planned paths (radians, in (0, pi]):
  // it turns on the spot until its heading is this close to the line before it drives on, so
  // it does not set off swinging towards a wall the path passes a few centimetres clear of.
  double follow_turn_in_place = 0.1;
  // The follower's sim::Trajectory::speed_gain and turn_gain on the planned paths (1/s, in
  // (0, 10000]). A planned path has a corner every few metres, and with the tours' gentle 1
  // and 2.5 the robot spends more time closing on each corner (the last half metre at a speed
  // of its distance a second) and turning there than driving: 3 and 5 start the braking
  // 0.17 m and 0.3 rad short, where the Turtlebot2's limits still stop it from full speed
  // (0.125 m, 0.28 rad), and took office50's exploration from 3112 s to 2431 s.
  double follow_speed_gain = 3.0;
  double follow_turn_gain = 5.0;
  // The follower's sim::Trajectory::corner_cut on the planned paths (metres, in [0, 1]): it
  // keeps moving through a corner on an arc at most this far inside it, instead of stopping
  // on it and turning on the spot (a planned path has a corner every few metres, and stopping
  // and turning there took 1,302 of Willow Garage's 3,134 s). 3 cm stays within the planning
  // margin's 5 cm (the follower strays at most 3.5 cm from the line in its tests). On three
  // noise draws of each of the six worlds, with the way ahead checked as the follower drives
  // it (ExploreLoop::wayAhead), it took the explorer's simulated time from 20,275 s to 17,815 s
  // in all (office50 -15%, the warehouse -21%, the house -14%, small_room -9%, Willow Garage
  // -9%, the maze -6%); the cut with the old check 19,080 s (2 cm: 18,950 s, 4 cm: 17,447 s but
  // 4.5 cm off the line in the test). 0 stops on every corner, as the explorer did before.
  double follow_corner_cut = 0.03;
  // Frontier remnants (isRemnant): a region shorter than remnant_length (metres) with less than
  // remnant_unknown_area (m^2) of unknown space within remnant_reach (metres) of its centroid,
  // once the robot has looked for a goal from within remnant_reach of it, is not chosen again: the
  // lidar has looked all round from close by, and what is still unknown there is what it cannot
  // see (cells inside an obstacle, a sliver the beams graze). Without the rule the robot went
  // back and forth between two such slivers in the TurtleBot3 house for 260 s after it had
  // mapped all of it. A remnant_length of 0 turns the rule off.
  double remnant_length = 1.5;
  double remnant_unknown_area = 0.25;
  double remnant_reach = 1.5;
  // A region shorter than remnant_length with no unknown cell within remnant_reach of its
  // centroid that has room for the robot (its centre clear of every known obstacle by the
  // planning radius: roomWithin) is not chosen either, looked at or not: what is unknown there
  // lies inside furniture or behind gaps the robot does not pass, and reaching it adds none of
  // the space the robot can reach. After its map was complete Willow Garage's explorer planned
  // 317 m more to short borders with 0.06 to 0.4 m^2 of unknown space near them; this rule,
  // when it was added (17af1e9), made it stop at 3208 s instead of 3815 s.
  bool remnant_without_room = true;
  // When no frontier is reachable with the margin, nor the nearest four with the bare radius,
  // plan with the bare radius to the goals no margin reached earlier in the run, and replan to
  // such a goal with it too. Doors a few centimetres wider than the robot need it
  // (docs/explore/apartment_doors_058.yaml); false is the explorer as it was before.
  bool retry_narrow_goals = true;
  // The fallback above goes through a narrow place only to a goal with at least this much
  // unknown space (m^2) within remnant_reach of it: a room behind a door, not the slivers a
  // map's last borders leave (the last seven such trips of Willow Garage's --seed 202 had 0.27
  // to 0.91 m^2). With remnant_unknown_area's 0.25 (the rule before 2026-12-25) Willow Garage's
  // three draws took 32 to 39 s longer and the apartment of docs/explore 404 s against 372 s;
  // 2 m^2 left one of that apartment's rooms unmapped, and so did 1 m^2 for the quadtree
  // (98.79 %); with 0.75 m^2 (2026-12-25, sixteenth session) all 34 runs tried (the 9-ary tree
  // on the six worlds' three draws and the eight of docs/explore, the quadtree on the six worlds,
  // office_legs and that apartment) map everything, the quadtree the apartment in 420 s and the
  // 9-ary tree in 357 s (372 s), and of the other 31 only Willow Garage's --seed 202 changes,
  // 2884 s -> 2899 s (bench/README.md, "Exploration").
  double narrow_goal_unknown_area = 0.75;
  // Within one choice of goal, answer "unreachable" without a search for the goals outside what
  // a failed search from the robot reached (PlanOptions::keep_reached): the same answers, fewer
  // nodes (Willow Garage 23.7 M -> 10.1 M with a reverse_probe of 3000; with 30,000 the probe
  // closes most such goals itself). false searches for every goal.
  bool rule_out_unreached_goals = true;
  // planning::PlanOptions::reverse_probe for every search the explorer runs (explorer.cpp says
  // how 30,000 was chosen on Willow Garage: 6.4 M nodes against 10.1 M with 3000, the same run).
  std::size_t reverse_probe = 30'000;
};

struct ExploreProgress {
  double sim_time = 0.0;
  double coverage = 0.0;
  std::size_t goals = 0;
  Pose2D pose;                                       // The robot's true pose.
  const std::vector<Eigen::Vector2d>* trail = nullptr;  // ExploreResult::trail so far.
};

struct ExploreResult {
  bool finished = false;        // Stopped because no reachable frontier was left.
  double coverage = 0.0;        // Share of the reachable free space the map calls free.
  std::size_t collisions = 0;   // Times the robot's disc came into contact with an obstacle.
  double path_length_m = 0.0;   // Driven, true path.
  double sim_time_s = 0.0;
  std::size_t goals = 0;        // Frontier goals chosen.
  std::size_t replans = 0;      // Plans made again on the way to a goal.
  std::size_t plans = 0;        // Searches run (goal choices, replans, escapes).
  std::size_t expanded = 0;     // Nodes those searches took from their open lists.
  // Goals of a choice found unreachable without a search: outside all that an earlier failed
  // search of the same choice reached (not counted in 'plans').
  std::size_t plans_ruled_out = 0;
  // Goals planned to with the bare radius because no frontier was reachable with the margin.
  std::size_t bare_radius_goals = 0;
  double wall_time_s = 0.0;
  std::size_t scans = 0;
  std::vector<std::pair<double, double>> coverage_over_time;  // (sim seconds, coverage).
  std::vector<Eigen::Vector2d> trail;  // The true path driven: a point every 0.1 m, and the last.
};

// Distance from 'p' to the nearest obstacle of 'world' (its shapes and its image's walls),
// looking no farther than 'reach' (returned when nothing is nearer).
[[nodiscard]] double obstacleDistance(const sim::World& world, const Eigen::Vector2d& p, double reach);

// Whether a disc of 'radius' at 'p' touches an obstacle of 'world', as the explorers' and the
// tours' contacts are counted: more than 1 cm deep (Box2D keeps bodies apart only to within
// its slop, so a disc that merely grazes a wall does not count).
[[nodiscard]] inline bool inContact(const sim::World& world, const Eigen::Vector2d& p, double radius) {
  return obstacleDistance(world, p, radius) < radius - 0.01;
}

// The world's free space a disc of 'radius' can reach from the robot's start, at 'resolution':
// the centres of the cells of the world's extent whose disc clears every obstacle, joined
// 8-connected from the start's cell. Coverage of a map is the share of these centres it calls
// free.
class ReachableSpace {
 public:
  ReachableSpace(const sim::World& world, double resolution, double radius);
  [[nodiscard]] const std::vector<Eigen::Vector2d>& centres() const { return centres_; }
  template <int N>
  [[nodiscard]] double coverage(const AdaptiveGrid<N>& map) const {
    if (centres_.empty()) return 0.0;
    auto accessor = map.accessor();
    std::size_t free = 0;
    for (const Eigen::Vector2d& c : centres_) free += accessor.occupancy(map.lattice().keyAt(c)) == Occupancy::Free;
    return static_cast<double>(free) / static_cast<double>(centres_.size());
  }

 private:
  std::vector<Eigen::Vector2d> centres_;
};

// The first of the remnant_ options and narrow_goal_unknown_area out of range, as
// "remnant_reach: expected at most 10 m, got 20" (each finite and >= 0; remnant_reach at most
// 10 m, since the rule counts the cells of a disc that wide for each short region); empty when
// they are all valid.
[[nodiscard]] std::string remnantOptionsProblem(const ExploreOptions& options);

// The unknown area (m^2) of 'map' within 'reach' of 'centre': its finest cells whose centres
// lie in the disc (sampled every few cells past a reach of 100 cells, so it costs at most
// 201^2 lookups), and in 'bounds' when given (a world's extent: beyond it is nothing to map).
template <int N>
[[nodiscard]] double unknownAreaWithin(const AdaptiveGrid<N>& map, const Eigen::Vector2d& centre, double reach,
                                       const std::optional<Eigen::AlignedBox2d>& bounds = std::nullopt);

// Whether some unknown finest cell of 'map' within 'reach' of 'centre' (sampled as
// unknownAreaWithin samples, in 'bounds' when given) has room for the robot: its centre clear
// by 'clearance' of every cell the map knows occupied.
template <int N>
[[nodiscard]] bool roomWithin(const AdaptiveGrid<N>& map, const planning::Clearance<N>& clearance,
                              const Eigen::Vector2d& centre, double reach,
                              const std::optional<Eigen::AlignedBox2d>& bounds = std::nullopt);

// Whether 'region' is a frontier remnant by options.remnant_length, remnant_unknown_area and
// remnant_reach (see ExploreOptions), given the places the robot has looked for goals from;
// the unknown space counted is in 'bounds' when given.
template <int N>
[[nodiscard]] bool isRemnant(const AdaptiveGrid<N>& map, const planning::FrontierRegion& region,
                             const std::vector<Eigen::Vector2d>& chosen_from, const ExploreOptions& options,
                             const std::optional<Eigen::AlignedBox2d>& bounds = std::nullopt);

// Explores 'world' (its trajectory is ignored) with a tree made from 'config', mapping the true
// poses' scans with the beam model. 'progress', when set, is called at every coverage sample.
// Throws agm::Error for a world the simulator refuses, options.follow_lookahead outside
// [0, 10000] m, options.follow_turn_in_place outside (0, pi], options.follow_speed_gain or
// follow_turn_gain outside (0, 10000] 1/s, or a remnant_ option or narrow_goal_unknown_area
// negative or not finite (or remnant_reach above 10 m).
template <int N>
ExploreResult explore(const sim::World& world, AdaptiveGrid<N>& map, const ExploreOptions& options = ExploreOptions(),
                      const std::function<void(const ExploreProgress&)>& progress = {});

}  // namespace agm::explore
