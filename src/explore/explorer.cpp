#include "agm/explore/explorer.hpp"
#include "agm/core/angle.hpp"

#include "agm/planning/clearance.hpp"
#include "agm/planning/frontiers.hpp"
#include "agm/planning/plan_path.hpp"
#include "agm/sensor/beam_model.hpp"
#include "agm/sensor/scan_inserter.hpp"
#include "agm/sim/geometry.hpp"
#include "agm/sim/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

namespace agm::explore {

double obstacleDistance(const sim::World& world, const Eigen::Vector2d& p, double reach) {
  double best = reach;
  for (const sim::Obstacle& obstacle : world.obstacles) {
    const sim::Bounds b = sim::bounds(obstacle);
    if (p.x() < b.min.x() - best || p.y() < b.min.y() - best || p.x() > b.max.x() + best || p.y() > b.max.y() + best) {
      continue;
    }
    best = std::min(best, sim::distanceTo(obstacle, p));
  }
  if (world.image) best = std::min(best, sim::distanceTo(*world.image, p, best));
  return best;
}

ReachableSpace::ReachableSpace(const sim::World& world, double resolution, double radius) {
  const Eigen::Vector2d origin = world.map.origin;
  const auto cols = static_cast<std::int32_t>(std::floor(world.map.size.x() / resolution));
  const auto rows = static_cast<std::int32_t>(std::floor(world.map.size.y() / resolution));
  if (cols <= 0 || rows <= 0) return;
  auto centre = [&](std::int32_t x, std::int32_t y) {
    return Eigen::Vector2d(origin + resolution * Eigen::Vector2d(x + 0.5, y + 0.5));
  };
  const auto index = [&](std::int32_t x, std::int32_t y) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(x);
  };
  std::vector<std::uint8_t> state(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows), 0);  // 1 clear, 2 reached.
  for (std::int32_t y = 0; y < rows; ++y) {
    for (std::int32_t x = 0; x < cols; ++x) {
      const Eigen::Vector2d c = centre(x, y);
      if (world.map.contains(c, radius) && obstacleDistance(world, c, radius) >= radius) state[index(x, y)] = 1;
    }
  }
  const auto sx = static_cast<std::int32_t>(std::floor((world.robot.start.x - origin.x()) / resolution));
  const auto sy = static_cast<std::int32_t>(std::floor((world.robot.start.y - origin.y()) / resolution));
  if (sx < 0 || sy < 0 || sx >= cols || sy >= rows || state[index(sx, sy)] != 1) return;
  std::vector<std::pair<std::int32_t, std::int32_t>> stack{{sx, sy}};
  state[index(sx, sy)] = 2;
  while (!stack.empty()) {
    const auto [x, y] = stack.back();
    stack.pop_back();
    centres_.push_back(centre(x, y));
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const std::int32_t nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= cols || ny >= rows || state[index(nx, ny)] != 1) continue;
        state[index(nx, ny)] = 2;
        stack.emplace_back(nx, ny);
      }
    }
  }
}

template <int N>
ExploreResult explore(const sim::World& world, AdaptiveGrid<N>& map, const ExploreOptions& options,
                      const std::function<void(const ExploreProgress&)>& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double radius = world.robot.diameter / 2.0;
  const double plan_radius = radius + options.clearance_margin;
  const ReachableSpace reachable(world, map.resolution(), radius);
  sim::Simulator simulator(world);
  simulator.keepRunning(true);
  simulator.setWaypoints({});
  InsertOptions insert;
  insert.no_return_free_length = world.lidar.range_max;
  ScanInserter<BeamModel> inserter(BeamModel(), insert);

  ExploreResult result;
  std::vector<Eigen::Vector2d> path;  // The plan being driven, start first.
  std::optional<Eigen::Vector2d> goal;
  std::vector<Eigen::Vector2d> spent;  // Goals reached or given up.
  bool in_contact = false;
  double next_sample = 0.0;
  double next_check = 0.0;
  std::size_t blocked_seen = 0;
  std::size_t goal_replans = 0;
  int retries = 0;               // Times the given-up goals were tried again.  // Replans on the way to the current goal.
  double arrived_at = -1.0;  // When the robot stopped driving; negative while it drives.
  double idle_since = -1.0;  // When the robot began to find no goal; negative while it finds one.

  // Plans from 'from' to 'to'. A robot that has drifted within the clearance of a wall (the
  // follower does not track its path exactly) plans from the nearest clear point within 0.3 m,
  // which it first backs out to, and failing that with its bare radius.
  auto search = [&](const Eigen::Vector2d& from, const Eigen::Vector2d& to, const planning::PlanOptions& plan) {
    planning::PlanResult found = planning::planPath(map, from, to, plan);
    ++result.plans;
    result.expanded += found.expanded;
    return found;
  };
  auto planTo = [&](const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
    planning::PlanOptions plan;
    plan.radius = plan_radius;
    planning::PlanResult result_plan = search(from, to, plan);
    if (result_plan.status == planning::PlanStatus::Unreachable && options.clearance_margin > 0.02) {
      // A doorway narrower than the margin allows: through it with a thinner one.
      planning::PlanOptions thin = plan;
      thin.radius = radius + 0.02;
      planning::PlanResult squeezed = search(from, to, thin);
      if (squeezed.ok()) return squeezed;
    }
    if (result_plan.status != planning::PlanStatus::StartBlocked) return result_plan;
    plan.radius = radius;
    result_plan = search(from, to, plan);
    if (result_plan.status != planning::PlanStatus::StartBlocked) return result_plan;
    // Backing out to a point clear by the full margin first: a path planned with the bare
    // radius leaves the follower's tracking error no room, and the robot touched walls so.
    for (const double step : {0.05, 0.1, 0.15, 0.2, 0.3}) {
      for (int k = 0; k < 16; ++k) {
        const double a = k * (2.0 * kPi / 16.0);
        const Eigen::Vector2d escape = from + step * Eigen::Vector2d(std::cos(a), std::sin(a));
        if (!map.contains(escape) || map.occupancy(escape) != Occupancy::Free) continue;
        planning::PlanResult escaped = search(escape, to, plan);
        if (escaped.status == planning::PlanStatus::StartBlocked) continue;
        if (escaped.ok()) escaped.waypoints.insert(escaped.waypoints.begin(), from);
        return escaped;
      }
    }
    plan.radius = radius;
    return search(from, to, plan);
  };
  // Drives the plan. Waypoints closer than 0.3 m to the last one kept are dropped where the
  // straight leg past them is clear for the bare radius (the follower slows down at every
  // waypoint, and smoothing leaves a few close together round each corner).
  auto drive = [&](const planning::PlanResult& plan) {
    const planning::Clearance<N> bare(map, planning::ClearanceOptions{radius, false});
    path.assign(1, plan.waypoints.front());
    for (std::size_t i = 1; i < plan.waypoints.size(); ++i) {
      const bool last = i + 1 == plan.waypoints.size();
      if (!last && (plan.waypoints[i] - path.back()).norm() < 0.3 &&
          bare.segmentClear(path.back(), plan.waypoints[i + 1])) {
        continue;
      }
      path.push_back(plan.waypoints[i]);
    }
    simulator.setWaypoints(std::vector<Eigen::Vector2d>(path.begin() + 1, path.end()));
    blocked_seen = 0;
    arrived_at = -1.0;
    next_check = simulator.time() + 1.0;  // Let the robot set off before the path is checked.
  };
  // Chooses and plans to the next goal; false when no reachable frontier is left. A frontier
  // region's goal is findFrontiers' (near its centroid: going to the middle of a border shows
  // more of what lies behind it than going to its nearest end, 2.2x less driving on the
  // warehouse); once that is spent, the nearest of its border pieces' that is not, so a long
  // region (the border of all that is unseen) is not given up with one goal. The regions are planned to nearest in a
  // straight line first, until kPlannedGoals plans are found or the next goal is farther in a
  // straight line than the shortest path found (no path to it can be shorter); the shortest
  // path wins.
  auto chooseGoal = [&](const Eigen::Vector2d& from) {
    constexpr int kPlannedGoals = 4;
    planning::FrontierOptions frontier;
    frontier.radius = plan_radius;
    frontier.min_length = options.min_frontier;
    const Eigen::Vector2d inset = Eigen::Vector2d::Constant(plan_radius);
    frontier.goal_bounds = Eigen::AlignedBox2d(world.map.origin + inset, world.map.max() - inset);
    const auto regions = planning::findFrontiers(map, frontier);
    const planning::Clearance<N> clear(map, planning::ClearanceOptions{plan_radius, false});
    // Beams leave the world's extent where no wall bounds it: what lies out there is not the
    // world to map, and the robot is not sent past its edge.
    auto usable = [&](const Eigen::Vector2d& p) {
      if (!world.map.contains(p, plan_radius)) return false;
      for (const Eigen::Vector2d& s : spent) {
        if ((s - p).norm() < 0.5) return false;
      }
      return true;
    };
    std::vector<std::pair<double, Eigen::Vector2d>> choices;  // Straight-line distance, goal.
    for (const planning::FrontierRegion& region : regions) {
      std::optional<Eigen::Vector2d> best;
      double best_distance = std::numeric_limits<double>::infinity();
      auto consider = [&](const Eigen::Vector2d& p) {
        const double d = (p - from).norm();
        if (d < best_distance && usable(p)) {
          best = p;
          best_distance = d;
        }
      };
      if (region.has_goal) consider(region.goal.position());
      if (!best) {
        for (const planning::FrontierPiece& piece : region.pieces) {
          const Eigen::Vector2d p = piece.midpoint() + (plan_radius + map.resolution()) * piece.into_free;
          if (map.occupancy(p) == Occupancy::Free && clear.pointClear(p)) consider(p);
        }
      }
      if (best) choices.emplace_back(best_distance, *best);
    }
    std::sort(choices.begin(), choices.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::optional<planning::PlanResult> best_plan;
    Eigen::Vector2d best_goal = Eigen::Vector2d::Zero();
    int planned = 0;
    for (const auto& [distance, candidate] : choices) {
      if (planned >= kPlannedGoals || (best_plan && distance >= best_plan->length)) break;
      planning::PlanResult plan = planTo(from, candidate);
      if (plan.status == planning::PlanStatus::StartBlocked) return false;  // Stand; look again.
      if (!plan.ok()) {
        spent.push_back(candidate);
        continue;
      }
      ++planned;
      if (!best_plan || plan.length < best_plan->length) {
        best_plan = std::move(plan);
        best_goal = candidate;
      }
    }
    if (!best_plan) return false;
    goal = best_goal;
    goal_replans = 0;
    ++result.goals;
    drive(*best_plan);
    return true;
  };

  while (const std::optional<ScanRecord> record = simulator.next()) {
    ++result.scans;
    inserter.insertScan(map, record->true_pose, record->scan);
    const Eigen::Vector2d at = record->true_pose.position();
    if (result.trail.empty() || (at - result.trail.back()).norm() >= 0.1) result.trail.push_back(at);
    const bool contact = obstacleDistance(world, at, radius) < radius - 0.01;
    if (contact && !in_contact) ++result.collisions;
    in_contact = contact;
    if (record->time >= next_sample) {
      result.coverage_over_time.emplace_back(record->time, reachable.coverage(map));
      next_sample += options.coverage_period;
      if (progress) progress({record->time, result.coverage_over_time.back().second, result.goals, record->true_pose, &result.trail});
    }
    if (record->time >= options.max_time) break;
    const auto& events = simulator.tourEvents();
    bool blocked = false;
    for (std::size_t i = blocked_seen; i < events.size(); ++i) blocked = blocked || events[i].kind == sim::WaypointEvent::Kind::Blocked;
    blocked_seen = events.size();
    if (!simulator.driving() || blocked) {
      // At a goal the robot dwells a moment, so that what it sees from there is scanned often
      // enough to count as free.
      if (arrived_at < 0.0) arrived_at = record->time;
      if (!blocked && goal && record->time - arrived_at < options.dwell) continue;
      if (goal) spent.push_back(*goal);
      goal.reset();
      // The first look round, and a pause wherever no goal is left: the robot stands and
      // scans (its lidar sees all round), since one scan leaves the cells it crosses only
      // probably free; it stops when 'settle' seconds of standing still show no frontier.
      if (record->time < options.settle) continue;
      if (chooseGoal(at)) {
        idle_since = -1.0;
        continue;
      }
      if (idle_since < 0.0) idle_since = record->time;
      if (record->time - idle_since >= options.settle) {
        // Goals given up (blocked, too many replans) may be reachable now that more of the map
        // is known: try them again, a bounded number of times, before stopping.
        if (retries < options.retries && !spent.empty()) {
          ++retries;
          spent.clear();
          idle_since = -1.0;
          continue;
        }
        result.finished = true;
        break;
      }
      continue;
    }
    if (record->time < next_check) continue;
    next_check = record->time + 0.5;
    // Replan when the map now blocks the rest of the path, or the goal stopped being free.
    const planning::Clearance<N> clearance(map, planning::ClearanceOptions{radius, false});
    const std::size_t next = simulator.currentWaypoint() + 1;  // Into 'path'.
    // The leg being driven is checked from the robot only when the robot itself is clear (it
    // may have drifted close to a wall, or be backing out of one); the legs after it always.
    bool clear = map.occupancy(*goal) == Occupancy::Free;
    if (clear && next < path.size() && clearance.pointClear(at)) clear = clearance.segmentClear(at, path[next]);
    for (std::size_t i = next + 1; clear && i < path.size(); ++i) clear = clearance.segmentClear(path[i - 1], path[i]);
    if (clear) continue;
    ++result.replans;
    if (++goal_replans > options.max_replans) {  // The map keeps moving the way: give it up.
      spent.push_back(*goal);
      goal.reset();
      if (!chooseGoal(at)) simulator.setWaypoints({});
      continue;
    }
    const planning::PlanResult plan = planTo(at, *goal);
    if (plan.ok()) {
      drive(plan);
    } else if (plan.status != planning::PlanStatus::StartBlocked) {
      spent.push_back(*goal);
      goal.reset();
      if (!chooseGoal(at)) simulator.setWaypoints({});  // Stand; the next scan looks again.
    }
  }
  const Eigen::Vector2d last = simulator.truePose().position();
  if (result.trail.empty() || result.trail.back() != last) result.trail.push_back(last);
  result.sim_time_s = simulator.time();
  result.path_length_m = simulator.distance();
  result.coverage = reachable.coverage(map);
  result.coverage_over_time.emplace_back(result.sim_time_s, result.coverage);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

template ExploreResult explore<9>(const sim::World&, AdaptiveGrid<9>&, const ExploreOptions&,
                                  const std::function<void(const ExploreProgress&)>&);
template ExploreResult explore<4>(const sim::World&, AdaptiveGrid<4>&, const ExploreOptions&,
                                  const std::function<void(const ExploreProgress&)>&);

}  // namespace agm::explore
