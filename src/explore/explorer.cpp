#include "agm/explore/explorer.hpp"

#include "agm/core/angle.hpp"
#include "agm/core/error.hpp"
#include "agm/explore/explore_loop.hpp"
#include "agm/planning/clearance.hpp"
#include "agm/planning/frontiers.hpp"
#include "agm/planning/plan_path.hpp"
#include "agm/sensor/beam_model.hpp"
#include "agm/sensor/scan_inserter.hpp"
#include "agm/sim/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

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

std::string remnantOptionsProblem(const ExploreOptions& options) {
  const std::pair<const char*, double> fields[] = {{"remnant_length", options.remnant_length},
                                                   {"remnant_unknown_area", options.remnant_unknown_area},
                                                   {"remnant_reach", options.remnant_reach},
                                                   {"narrow_goal_unknown_area", options.narrow_goal_unknown_area}};
  if (std::string problem = firstRefused(fields, [](double v) { return v >= 0.0 && std::isfinite(v); },
                                         "a finite number >= 0");
      !problem.empty()) {
    return problem;
  }
  if (options.remnant_reach > 10.0) return "remnant_reach: expected at most 10 m, got " + shortestNumber(options.remnant_reach);
  return {};
}

namespace {

// Calls 'visit(key, centre)' for every finest cell of 'map' whose centre lies within 'reach' of
// 'centre', or, past 100 cells of reach, for every 'stride'-th one standing for stride^2 cells
// (the count stays under 201^2 lookups), until it returns false; returns the stride.
template <int N, typename Visit>
std::int64_t visitCellsWithin(const AdaptiveGrid<N>& map, const Eigen::Vector2d& centre, double reach,
                              const std::optional<Eigen::AlignedBox2d>& bounds, Visit&& visit) {
  const Lattice& lattice = map.lattice();
  const std::int64_t steps = static_cast<std::int64_t>(std::ceil(reach / map.resolution()));
  const std::int64_t stride = std::max<std::int64_t>(1, (steps + 99) / 100);
  const CellKey middle = lattice.keyAt(centre);
  for (std::int64_t i = -steps; i <= steps; i += stride) {
    for (std::int64_t j = -steps; j <= steps; j += stride) {
      const CellKey key{static_cast<std::int32_t>(middle.x + i), static_cast<std::int32_t>(middle.y + j)};
      const Eigen::Vector2d p = lattice.centreOf(key);
      if ((p - centre).norm() > reach || !map.contains(p) || (bounds && !bounds->contains(p))) continue;
      if (!visit(key, p)) return stride;
    }
  }
  return stride;
}

}  // namespace

template <int N>
double unknownAreaWithin(const AdaptiveGrid<N>& map, const Eigen::Vector2d& centre, double reach,
                         const std::optional<Eigen::AlignedBox2d>& bounds) {
  auto accessor = map.accessor();
  std::size_t unknown = 0;
  const std::int64_t stride = visitCellsWithin(map, centre, reach, bounds, [&](const CellKey& key, const Eigen::Vector2d&) {
    unknown += accessor.occupancy(key) == Occupancy::Unknown;
    return true;
  });
  const double sample = map.resolution() * static_cast<double>(stride);
  return static_cast<double>(unknown) * sample * sample;
}

template <int N>
bool roomWithin(const AdaptiveGrid<N>& map, const planning::Clearance<N>& clearance, const Eigen::Vector2d& centre,
                double reach, const std::optional<Eigen::AlignedBox2d>& bounds) {
  auto accessor = map.accessor();
  bool room = false;
  visitCellsWithin(map, centre, reach, bounds, [&](const CellKey& key, const Eigen::Vector2d& p) {
    room = accessor.occupancy(key) == Occupancy::Unknown && clearance.pointClear(p);
    return !room;
  });
  return room;
}

template <int N>
bool isRemnant(const AdaptiveGrid<N>& map, const planning::FrontierRegion& region,
               const std::vector<Eigen::Vector2d>& chosen_from, const ExploreOptions& options,
               const std::optional<Eigen::AlignedBox2d>& bounds) {
  if (!(region.length_m < options.remnant_length)) return false;
  const bool looked = std::any_of(chosen_from.begin(), chosen_from.end(), [&](const Eigen::Vector2d& p) {
    return (p - region.centroid).norm() <= options.remnant_reach;
  });
  return looked && unknownAreaWithin(map, region.centroid, options.remnant_reach, bounds) < options.remnant_unknown_area;
}

template <int N>
ExploreResult explore(const sim::World& world, AdaptiveGrid<N>& map, const ExploreOptions& options,
                      const std::function<void(const ExploreProgress&)>& progress) {
  if (const std::string problem = remnantOptionsProblem(options); !problem.empty()) {
    throw Error("ExploreOptions::" + problem);
  }
  const double radius = world.robot.diameter / 2.0;
  const double plan_radius = radius + options.clearance_margin;
  const ReachableSpace reachable(world, map.resolution(), radius);
  // The world's extent. The map reaches past it (its root is a power of the branching), and
  // where no wall bounds the world the beams leave it, so the map's unknown space beyond the
  // extent borders free space for ever. None of it is there to map (the reachable space ends
  // at the extent, and the flat baseline's grid is the extent): the explorer's frontiers and
  // its counts of unknown space stop there. Before they did, Willow Garage's explorer drove
  // round the world's edge after such borders: 2988 s and 1131 m, against 2373 s and 876 m.
  const std::optional<Eigen::AlignedBox2d> extent = Eigen::AlignedBox2d(world.map.origin, world.map.max());
  // The two clearances the explorer tests against: the robot's bare radius, and its planning
  // margin. Each reads the map as it is when asked.
  const planning::Clearance<N> bare(map, planning::ClearanceOptions{radius, false});
  const planning::Clearance<N> margin(map, planning::ClearanceOptions{plan_radius, false});
  ExploreLoop loop(world, options);
  ExploreResult& result = loop.result();
  InsertOptions insert;
  insert.no_return_free_length = world.lidar.range_max;
  ScanInserter<BeamModel> inserter(BeamModel(), insert);
  std::size_t goal_replans = 0;  // Replans on the way to the current goal.
  int goal_pauses = 0;           // Stands on the way to it for an obstacle the map had not taken.
  // Whether the current goal was planned to through a narrow place with the bare radius, by
  // chooseGoal's last fallback: its replans may then use the bare radius too.
  bool goal_through_narrow = false;

  // Nine in ten of the nodes the explorer's searches expanded went to goals it could not reach
  // (Willow Garage: 409 such searches, 34 M of 38 M nodes), each search exhausting all the robot
  // reaches; such a goal mostly lies in a pocket seen through a gap too narrow for the robot,
  // which a search from the goal's side closes at the pocket's cost (PlanOptions::reverse_probe;
  // with 3000 the unreachable goals cost 2.3 M nodes, and a search 2,990 in all against 13,819;
  // 1000 left 11 M on pockets it did not close). A larger budget costs reachable goals more (the
  // probe then runs until it meets the robot) and closes larger pockets, such as a wing seen
  // through a door too narrow for the margin: with the choices' ruling out below, Willow
  // Garage's own draw took 10.1 M nodes with 3000, 7.4 M with 10,000, 6.4 M with 30,000 and
  // 6.6 M with 100,000; office50's 0.85 M became 1.11 M with 30,000, against the nearest-frontier
  // baseline's 85.7 M. Every simulated figure of all the worlds' runs was the same with each.
  //
  // Within one choice of goal (the map does not change during it) a search from the robot that
  // found its goal unreachable has searched all the robot reaches with those options; its nodes
  // are kept, and every later goal of the choice whose node is a wholly clear square outside them
  // is unreachable without a search. Willow Garage's choices had run 1,035 failed searches of
  // 18 k nodes each against 353 found paths of 3.9 k; with this, 268 of them were ruled out and
  // its nodes went from 23.7 M to 10.1 M (with a probe of 3000), every decision the same (the
  // answers are the searches' own, up to reverse_probe's rare ties, and no figure of the run
  // moved). With the larger probe few goals are left to rule out (aws_bookstore 13 -> 0).
  struct Reached {
    Eigen::Vector2d from;
    double radius = 0.0;
    bool unknown_blocks = false;
    std::unordered_set<planning::Square, planning::SquareHash> squares;
  };
  std::vector<Reached> reached;  // This choice's, one a start and clearance; cleared when it ends.
  bool choosing = false;
  auto reachedBy = [&](const Eigen::Vector2d& from, const planning::PlanOptions& plan) -> const Reached* {
    for (const Reached& r : reached) {
      if (r.from == from && r.radius == plan.radius && r.unknown_blocks == plan.unknown_blocks) return &r;
    }
    return nullptr;
  };
  auto search = [&](const Eigen::Vector2d& from, const Eigen::Vector2d& to, planning::PlanOptions plan) {
    plan.reverse_probe = options.reverse_probe;
    const Reached* known = reachedBy(from, plan);
    // Only the first failed search from a start and clearance hands its nodes back: a later one
    // would reach the same part of the graph.
    plan.keep_reached = choosing && options.rule_out_unreached_goals && !known;
    if (known) {
      const std::optional<planning::Square> node = planning::clearNodeAt(map, to, plan);
      if (node && known->squares.count(*node) == 0) {
        planning::PlanResult outside;
        outside.status = planning::PlanStatus::Unreachable;
        outside.message = "no collision-free path: the goal lies outside all the start reaches";
        ++result.plans_ruled_out;
        return outside;
      }
    }
    planning::PlanResult found = planning::planPath(map, from, to, plan);
    ++result.plans;
    result.expanded += found.expanded;
    if (!found.reached.empty()) {
      reached.push_back(Reached{from, plan.radius, plan.unknown_blocks, {found.reached.begin(), found.reached.end()}});
    }
    found.reached.clear();
    return found;
  };
  // Plans from 'from' to 'to' with the full margin; a goal beyond a doorway too narrow for it
  // with a thinner one (radius + 2 cm).
  auto planWithMargin = [&](const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
    planning::PlanOptions plan;
    plan.radius = plan_radius;
    planning::PlanResult result_plan = search(from, to, plan);
    if (result_plan.status == planning::PlanStatus::Unreachable && options.clearance_margin > 0.02) {
      planning::PlanOptions thin = plan;
      thin.radius = radius + 0.02;
      planning::PlanResult squeezed = search(from, to, thin);
      if (squeezed.ok()) return squeezed;
    }
    return result_plan;
  };
  // Backs out of a start the margin does not clear, then plans (see planTo); nullopt when no
  // point within 0.3 m of 'from' will do.
  auto planFromEscape = [&](const Eigen::Vector2d& from, const planning::Clearance<N>& escape_clear,
                            const auto& plan_from) -> std::optional<planning::PlanResult> {
    const bool from_clear = bare.pointClear(from);
    for (const double step : {0.05, 0.1, 0.15, 0.2, 0.3}) {
      for (int k = 0; k < 16; ++k) {
        const double a = k * (2.0 * kPi / 16.0);
        const Eigen::Vector2d escape = from + step * Eigen::Vector2d(std::cos(a), std::sin(a));
        if (!map.contains(escape) || map.occupancy(escape) != Occupancy::Free || !escape_clear.pointClear(escape)) continue;
        if (from_clear && !bare.segmentClear(from, escape)) continue;
        planning::PlanResult escaped = plan_from(escape);
        if (escaped.status == planning::PlanStatus::StartBlocked) continue;
        if (escaped.ok()) escaped.waypoints.insert(escaped.waypoints.begin(), from);
        return escaped;
      }
    }
    return std::nullopt;
  };
  // A robot that has drifted within the margin of a wall (the follower does not track its path
  // exactly, and walls appear as the map fills in) first backs out to the nearest point within
  // 0.3 m that the margin clears and plans on from there with the margin: a plan from where it
  // stands would need the bare radius all the way, and such a path grazes every wall it passes
  // with nothing to spare for the follower's error or for an obstacle the map has not yet taken
  // (Willow Garage's two contacts were both on such paths). Failing that, it plans with its bare
  // radius, from where it stands or from the nearest point within 0.3 m clear for it.
  // Plans with the bare radius, from where the robot stands or, when that is not clear for it,
  // from the nearest point within 0.3 m that is.
  auto planBare = [&](const Eigen::Vector2d& from, const Eigen::Vector2d& to, bool unknown_blocks = false) {
    planning::PlanOptions plan;
    plan.radius = radius;
    plan.unknown_blocks = unknown_blocks;
    planning::PlanResult result_plan = search(from, to, plan);
    if (result_plan.status != planning::PlanStatus::StartBlocked) return result_plan;
    if (auto escaped = planFromEscape(from, bare, [&](const Eigen::Vector2d& e) { return search(e, to, plan); })) {
      return *escaped;
    }
    return result_plan;
  };
  auto planTo = [&](const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
    planning::PlanResult result_plan = planWithMargin(from, to);
    if (result_plan.status != planning::PlanStatus::StartBlocked) return result_plan;
    if (auto escaped = planFromEscape(from, margin, [&](const Eigen::Vector2d& e) { return planWithMargin(e, to); })) {
      return *escaped;
    }
    return planBare(from, to);
  };
  // Drives the plan. Waypoints closer than 0.3 m to the last one kept are dropped where the
  // straight leg past them is clear for the bare radius (the follower slows down at every
  // waypoint, and smoothing leaves a few close together round each corner).
  auto drive = [&](const planning::PlanResult& plan) {
    std::vector<Eigen::Vector2d> path(1, plan.waypoints.front());
    for (std::size_t i = 1; i < plan.waypoints.size(); ++i) {
      const bool last = i + 1 == plan.waypoints.size();
      if (!last && (plan.waypoints[i] - path.back()).norm() < 0.3 &&
          bare.segmentClear(path.back(), plan.waypoints[i + 1])) {
        continue;
      }
      path.push_back(plan.waypoints[i]);
    }
    loop.drive(std::move(path));
  };
  // Where the robot stood when it looked for a goal (whether or not it found one; its lidar
  // scanned all round there), a point per 5 cm moved.
  std::vector<Eigen::Vector2d> chosen_from;
  // Goals no margin reached (Unreachable), one per 0.5 m, for the last fallback of chooseGoal,
  // and the goals that fallback has chosen (each is chosen once).
  std::vector<Eigen::Vector2d> narrow_goals;
  std::vector<Eigen::Vector2d> narrow_chosen;
  auto within = [](const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& p, double distance) {
    return std::any_of(points.begin(), points.end(), [&](const Eigen::Vector2d& q) { return (q - p).norm() < distance; });
  };
  auto rememberNarrow = [&](const Eigen::Vector2d& goal) {
    if (!within(narrow_goals, goal, 0.5) && !within(narrow_chosen, goal, 0.5)) narrow_goals.push_back(goal);
  };
  // Chooses and plans to the next goal; false when no reachable frontier is left. A frontier
  // region's goal is findFrontiers' (near its centroid: going to the middle of a border shows
  // more of what lies behind it than going to its nearest end, 2.2x less driving on the
  // warehouse); once that is spent, the nearest of its border pieces' that is not, so a long
  // region (the border of all that is unseen) is not given up with one goal. The regions are
  // planned to nearest in a straight line first, until kPlannedGoals plans are found or the
  // next goal is farther in a straight line than the shortest path found (no path to it can be
  // shorter); the shortest path wins. Frontier remnants (isRemnant) are passed over.
  auto chooseGoal = [&](const Eigen::Vector2d& from) {
    constexpr int kPlannedGoals = 4;
    choosing = true;
    struct ChoiceEnds {
      bool& choosing;
      std::vector<Reached>& reached;
      ~ChoiceEnds() {
        choosing = false;
        reached.clear();
      }
    } choice_ends{choosing, reached};
    if (chosen_from.empty() || (chosen_from.back() - from).norm() >= 0.05) chosen_from.push_back(from);
    planning::FrontierOptions frontier;
    frontier.radius = plan_radius;
    frontier.min_length = options.min_frontier;
    const Eigen::Vector2d inset = Eigen::Vector2d::Constant(plan_radius);
    frontier.goal_bounds = Eigen::AlignedBox2d(world.map.origin + inset, world.map.max() - inset);
    frontier.unknown_bounds = extent;
    const auto regions = planning::findFrontiers(map, frontier);
    // Beams leave the world's extent where no wall bounds it: what lies out there is not the
    // world to map, and the robot is not sent past its edge.
    auto usable = [&](const Eigen::Vector2d& p) { return world.map.contains(p, plan_radius) && !loop.isSpent(p); };
    std::vector<std::pair<double, Eigen::Vector2d>> choices;  // Straight-line distance, goal.
    for (const planning::FrontierRegion& region : regions) {
      if (isRemnant(map, region, chosen_from, options, extent)) continue;
      if (options.remnant_without_room && region.length_m < options.remnant_length &&
          !roomWithin(map, margin, region.centroid, options.remnant_reach, extent)) {
        continue;
      }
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
          if (map.occupancy(p) == Occupancy::Free && margin.pointClear(p)) consider(p);
        }
      }
      if (best) choices.emplace_back(best_distance, *best);
    }
    std::sort(choices.begin(), choices.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::optional<planning::PlanResult> best_plan;
    Eigen::Vector2d best_goal = Eigen::Vector2d::Zero();
    int planned = 0;
    // The nearest candidates no margin reached (kPlannedGoals at most): the bare radius is tried
    // on them below. A goal no path reaches costs a search of all the robot can reach (unless
    // the reverse probe closes its pocket first), so once a plan is in hand, kPlannedGoals such
    // goals also end the choice. A room seen through glass or a gap holds many small regions at
    // once: Willow Garage's explorer once searched 54 of them in one choice, and 19.7 M of its
    // 25.8 M nodes went to such searches before this limit, 6.7 M of 11.1 M with it.
    std::vector<Eigen::Vector2d> unreachable;
    for (const auto& [distance, candidate] : choices) {
      if (planned >= kPlannedGoals || (best_plan && distance >= best_plan->length)) break;
      if (best_plan && unreachable.size() >= kPlannedGoals) break;
      planning::PlanResult plan = planTo(from, candidate);
      if (plan.status == planning::PlanStatus::StartBlocked) return false;  // Stand; look again.
      if (!plan.ok()) {
        loop.spend(candidate);
        if (plan.status == planning::PlanStatus::Unreachable) {
          rememberNarrow(candidate);
          if (unreachable.size() < kPlannedGoals) unreachable.push_back(candidate);
        }
        continue;
      }
      ++planned;
      if (!best_plan || plan.length < best_plan->length) {
        best_plan = std::move(plan);
        best_goal = candidate;
      }
    }
    // No candidate reachable with a margin: the map may have closed the way the robot came in
    // by (a doorway now mapped narrower than radius + 2 cm), and without this the robot would
    // conclude that nothing is left (Willow Garage stopped at 93% coverage). The bare radius,
    // which the path checks use too, gets it out.
    if (!best_plan) {
      planning::PlanOptions plan;
      plan.radius = radius;
      for (const Eigen::Vector2d& candidate : unreachable) {
        planning::PlanResult bare_plan = search(from, candidate, plan);
        if (bare_plan.ok()) {
          best_plan = std::move(bare_plan);
          best_goal = candidate;
          ++result.bare_radius_goals;
          break;
        }
      }
    }
    // Still nothing: the goals no margin reached earlier in the run (narrow_goals) are planned
    // to with the bare radius, nearest first, eight a call, each chosen at most once. A door
    // only a few centimetres wider than the robot, seen from the side, comes out with thick
    // edges in the map (the range noise runs along the wall), so the margin never fits, and the
    // goals behind it are given up one by one while others are reachable; the fallback above
    // then sees only the four nearest the robot (docs/explore/apartment_doors_058.yaml: 93%
    // coverage without this, 100% with it).
    bool through_narrow = false;
    if (!best_plan && options.retry_narrow_goals) {
      // Passed over: a goal no frontier borders any more (the map has filled it in since), and
      // one with less unknown space near it than ExploreOptions::narrow_goal_unknown_area,
      // which is not worth a trip through a narrow place.
      auto worthIt = [&](const Eigen::Vector2d& g) {
        const bool bordered = std::any_of(regions.begin(), regions.end(), [&](const planning::FrontierRegion& region) {
          return std::any_of(region.pieces.begin(), region.pieces.end(),
                             [&](const planning::FrontierPiece& piece) { return (piece.midpoint() - g).norm() < 1.0; });
        });
        return bordered && unknownAreaWithin(map, g, options.remnant_reach, extent) >= options.narrow_goal_unknown_area;
      };
      std::vector<std::pair<double, Eigen::Vector2d>> narrow;  // Straight-line distance, goal.
      for (const Eigen::Vector2d& g : narrow_goals) {
        if (worthIt(g)) narrow.emplace_back((g - from).norm(), g);
      }
      narrow_goals.clear();
      std::sort(narrow.begin(), narrow.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      std::size_t tried = 0;
      for (const auto& [distance, candidate] : narrow) {
        if (best_plan || tried == 2 * static_cast<std::size_t>(kPlannedGoals)) {
          narrow_goals.push_back(candidate);  // Not tried this time.
          continue;
        }
        ++tried;
        planning::PlanResult through = planBare(from, candidate, true);
        if (through.ok()) {
          best_plan = std::move(through);
          best_goal = candidate;
          ++result.bare_radius_goals;
          through_narrow = true;
          narrow_chosen.push_back(candidate);
        }
      }
    }
    if (!best_plan) return false;
    goal_through_narrow = through_narrow;
    loop.setGoal(best_goal);
    goal_replans = 0;
    goal_pauses = 0;
    ++result.goals;
    drive(*best_plan);
    return true;
  };

  // Whether 'way' (a polyline) is clear for the bare radius.
  auto wayClear = [&](const std::vector<Eigen::Vector2d>& way) {
    for (std::size_t i = 1; i < way.size(); ++i) {
      if (!bare.segmentClear(way[i - 1], way[i])) return false;
    }
    return true;
  };
  // Replan when the map now blocks the rest of the path, or the goal stopped being free.
  auto check = [&](const Eigen::Vector2d& at) {
    const std::vector<Eigen::Vector2d>& path = loop.path();
    const Eigen::Vector2d goal = *loop.goal();
    const std::size_t next = loop.nextPoint();
    // The leg being driven is checked from the robot only when the robot itself is clear (it
    // may have drifted close to a wall, or be backing out of one); the legs after it always.
    bool clear = map.occupancy(goal) == Occupancy::Free;
    if (clear && next < path.size() && bare.pointClear(at)) clear = wayClear(loop.wayAhead(at));
    for (std::size_t i = next + 1; clear && i < path.size(); ++i) clear = bare.segmentClear(path[i - 1], path[i]);
    if (clear) return;
    ++result.replans;
    if (++goal_replans > options.max_replans) {  // The map keeps moving the way: give it up.
      loop.nextGoal(at, true);
      return;
    }
    planning::PlanResult plan = planTo(at, goal);
    if (!plan.ok() && goal_through_narrow) {
      planning::PlanResult through = planBare(at, goal);
      if (through.ok()) plan = std::move(through);
    }
    if (plan.ok()) {
      drive(plan);
    } else if (plan.status != planning::PlanStatus::StartBlocked) {
      if (plan.status == planning::PlanStatus::Unreachable) rememberNarrow(goal);
      loop.nextGoal(at, true);
    }
  };
  // The way just ahead (its next 0.6 m: ExploreLoop::wayAhead), checked every scan: an
  // obstacle the map takes late (a small one, seen only from close up) is then avoided while
  // there is still room to brake and turn. When the scan's returns reach into that way but the
  // map does not block it yet (one return in a cell clamped free leaves it free; it takes about
  // three scans), the robot stands a moment so the map can take the obstacle before the path
  // is checked again, at most twice a goal.
  auto guard = [&](const ScanRecord& record) {
    const Eigen::Vector2d at = record.true_pose.position();
    std::vector<Eigen::Vector2d> ahead = loop.wayAhead(at);
    if (ahead.empty() || !bare.pointClear(at)) return false;
    double left = 0.6;
    for (std::size_t i = 1; i < ahead.size(); ++i) {
      const Eigen::Vector2d to = ahead[i] - ahead[i - 1];
      const double length = to.norm();
      if (length >= left) {
        ahead[i] = ahead[i - 1] + to * (left / length);
        ahead.resize(i + 1);
        break;
      }
      left -= length;
    }
    if (!wayClear(ahead)) return true;
    if (goal_pauses < 2) {
      for (const Eigen::Vector2d& p : scanPoints(record.scan)) {
        const Eigen::Vector2d point = record.true_pose.transform(p);
        for (std::size_t i = 1; i < ahead.size(); ++i) {
          if (planning::pointSegmentDistance(point, ahead[i - 1], ahead[i]) < radius + 0.01) {
            ++goal_pauses;
            loop.pause(0.4);
            return false;
          }
        }
      }
    }
    return false;
  };
  ExploreLoop::Hooks hooks;
  hooks.guard = guard;
  hooks.insert = [&](const ScanRecord& record) { inserter.insertScan(map, record.true_pose, record.scan); };
  hooks.coverage = [&] { return reachable.coverage(map); };
  hooks.choose = chooseGoal;
  hooks.check = check;
  return loop.run(hooks, progress);
}

using OptionalBox = std::optional<Eigen::AlignedBox2d>;
template double unknownAreaWithin<9>(const AdaptiveGrid<9>&, const Eigen::Vector2d&, double, const OptionalBox&);
template double unknownAreaWithin<4>(const AdaptiveGrid<4>&, const Eigen::Vector2d&, double, const OptionalBox&);
template bool roomWithin<9>(const AdaptiveGrid<9>&, const planning::Clearance<9>&, const Eigen::Vector2d&, double,
                            const OptionalBox&);
template bool roomWithin<4>(const AdaptiveGrid<4>&, const planning::Clearance<4>&, const Eigen::Vector2d&, double,
                            const OptionalBox&);
template bool isRemnant<9>(const AdaptiveGrid<9>&, const planning::FrontierRegion&, const std::vector<Eigen::Vector2d>&,
                           const ExploreOptions&, const OptionalBox&);
template bool isRemnant<4>(const AdaptiveGrid<4>&, const planning::FrontierRegion&, const std::vector<Eigen::Vector2d>&,
                           const ExploreOptions&, const OptionalBox&);
template ExploreResult explore<9>(const sim::World&, AdaptiveGrid<9>&, const ExploreOptions&,
                                  const std::function<void(const ExploreProgress&)>&);
template ExploreResult explore<4>(const sim::World&, AdaptiveGrid<4>&, const ExploreOptions&,
                                  const std::function<void(const ExploreProgress&)>&);

}  // namespace agm::explore
