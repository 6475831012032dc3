// planPath on the tree against the flat-grid A* reference (bench/flat_astar.hpp) on generated
// maps: the same queries succeed, the tree's paths never collide (every segment checked by the
// reference's own clearance test) and are at most 3% longer, and the search expands fewer nodes.
#include "agm/planning/plan_path.hpp"

#include "agm/core/angle.hpp"

#include "flat_astar.hpp"
#include "planning_maps.hpp"
#include "sanitized_build.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <set>
#include <unordered_set>
#include <vector>

namespace agm::planning {
namespace {

constexpr double kRadius = 0.27;  // Off the lattice's distances, so no test sits on a tie.

// One query's flat-grid answer, computed once and checked against both trees.
struct FlatQuery {
  Eigen::Vector2d start, goal;
  bool start_ok = false, goal_ok = false;
  bench::FlatPlanResult expected;
};

// Twelve random queries on 'maps', answered by the flat reference.
std::vector<FlatQuery> flatQueries(const bench::FlatPlanner& flat, const test::PlanningMaps& maps,
                                   unsigned seed) {
  std::mt19937 rng(seed * 7919u);
  std::uniform_real_distribution<double> u(0.3, 19.7);
  std::vector<FlatQuery> queries(12);
  for (FlatQuery& query : queries) {
    query.start = Eigen::Vector2d(u(rng), u(rng));
    query.goal = Eigen::Vector2d(u(rng), u(rng));
    query.expected = flat.plan(query.start, query.goal);
    query.start_ok = flat.pointClear(query.start) && maps.flat.occupancy(query.start) == Occupancy::Free;
    query.goal_ok = flat.pointClear(query.goal) && maps.flat.occupancy(query.goal) == Occupancy::Free;
  }
  return queries;
}

template <int N>
void compareWithFlat(const AdaptiveGrid<N>& tree, const bench::FlatPlanner& flat,
                     const std::vector<FlatQuery>& queries, unsigned seed, bool unknown_blocks,
                     std::size_t& tree_expanded, std::size_t& flat_expanded, int& found,
                     double& worst) {
  PlanOptions options;
  options.radius = kRadius;
  options.unknown_blocks = unknown_blocks;
  for (std::size_t query = 0; query < queries.size(); ++query) {
    const auto& [start, goal, start_ok, goal_ok, expected] = queries[query];
    const PlanResult got = planPath(tree, start, goal, options);
    if (!start_ok) {
      EXPECT_EQ(got.status, PlanStatus::StartBlocked) << got.message;
      continue;
    }
    if (!goal_ok) {
      EXPECT_EQ(got.status, PlanStatus::GoalBlocked) << got.message;
      continue;
    }
    ASSERT_EQ(got.ok(), expected.found) << "seed " << seed << " query " << query << ": " << got.message;
    if (!got.ok()) {
      EXPECT_EQ(got.status, PlanStatus::Unreachable);
      continue;
    }
    ++found;
    ASSERT_GE(got.waypoints.size(), 2u);
    EXPECT_EQ(got.waypoints.front(), start);
    EXPECT_EQ(got.waypoints.back(), goal);
    for (std::size_t i = 1; i < got.waypoints.size(); ++i) {
      EXPECT_TRUE(flat.segmentClear(got.waypoints[i - 1], got.waypoints[i]))
          << "seed " << seed << " query " << query << " segment " << i;
    }
    for (std::size_t i = 1; i < got.raw.size(); ++i) {
      EXPECT_TRUE(flat.segmentClear(got.raw[i - 1], got.raw[i])) << "raw segment " << i;
    }
    EXPECT_LE(got.length, expected.length * 1.03 + 1e-9)
        << "seed " << seed << " query " << query << " from " << start.transpose() << " to " << goal.transpose();
    EXPECT_NEAR(got.length, pathLength(got.waypoints), 1e-9);
    if (expected.length > 0.0) worst = std::max(worst, got.length / expected.length);
    tree_expanded += got.expanded;
    flat_expanded += expected.expanded;
  }
}

TEST(PlanPath, MatchesTheFlatReferenceOnGeneratedMaps) {
  for (bool unknown_blocks : {false, true}) {
    std::size_t tree9 = 0, tree4 = 0, flat9 = 0, flat4 = 0;
    int found9 = 0, found4 = 0;
    double worst = 0.0;
    const unsigned seeds = test::kSanitizedBuild ? 2 : 8;
    for (unsigned seed = 1; seed <= seeds; ++seed) {
      const test::PlanningMaps maps = test::generatedMap(seed);
      const bench::FlatPlanner flat(maps.flat, kRadius, unknown_blocks);
      const std::vector<FlatQuery> queries = flatQueries(flat, maps, seed);
      compareWithFlat(maps.tree9, flat, queries, seed, unknown_blocks, tree9, flat9, found9, worst);
      compareWithFlat(maps.tree4, flat, queries, seed, unknown_blocks, tree4, flat4, found4, worst);
    }
    EXPECT_GT(found9, static_cast<int>(4 * seeds));
    EXPECT_EQ(found9, found4);
    // "Several times fewer": at least 3x on these maps.
    EXPECT_LT(3 * tree9, flat9) << tree9 << " against " << flat9;
    EXPECT_LT(3 * tree4, flat4) << tree4 << " against " << flat4;
    std::cout << "unknown_blocks " << unknown_blocks << ": expanded N=9 " << tree9 << ", N=4 " << tree4
              << ", flat " << flat9 << " over " << found9 << " paths; longest tree/flat length ratio "
              << worst << "\n";
  }
}

// Generated map 1 with a closed room, walls round [2, 4] x [2, 4] m, free inside (the point
// (3, 3)), and free round (6.5, 6.5) outside it; not yet committed.
test::PlanningMaps mapWithAClosedRoom() {
  test::PlanningMaps maps = test::generatedMap(1);
  maps.fill(20, 20, 40, 21, Occupancy::Occupied);
  maps.fill(20, 39, 40, 40, Occupancy::Occupied);
  maps.fill(20, 20, 21, 40, Occupancy::Occupied);
  maps.fill(39, 20, 40, 40, Occupancy::Occupied);
  maps.fill(22, 22, 38, 38, Occupancy::Free);
  maps.fill(60, 60, 70, 70, Occupancy::Free);
  return maps;
}

TEST(PlanPath, NamesWhyThereIsNoPath) {
  test::PlanningMaps maps = mapWithAClosedRoom();
  maps.fill(100, 100, 110, 110, Occupancy::Occupied);
  maps.fill(150, 150, 160, 160, Occupancy::Unknown);
  maps.commit();
  PlanOptions options;
  options.radius = kRadius;
  const Eigen::Vector2d inside(3.0, 3.0), outside(6.5, 6.5);
  EXPECT_EQ(planPath(maps.tree9, inside, outside, options).status, PlanStatus::Unreachable);
  EXPECT_EQ(planPath(maps.tree9, Eigen::Vector2d(10.5, 10.5), outside, options).status, PlanStatus::StartBlocked);
  EXPECT_EQ(planPath(maps.tree9, outside, Eigen::Vector2d(10.5, 10.5), options).status, PlanStatus::GoalBlocked);
  const PlanResult unknown = planPath(maps.tree9, outside, Eigen::Vector2d(15.5, 15.5), options);
  EXPECT_EQ(unknown.status, PlanStatus::GoalBlocked);
  EXPECT_NE(unknown.message.find("unknown"), std::string::npos) << unknown.message;
  // Next to a wall: the point is free but the robot's disc reaches the wall.
  EXPECT_EQ(planPath(maps.tree9, outside, Eigen::Vector2d(2.35, 3.0), options).status, PlanStatus::GoalBlocked);
  const PlanResult far = planPath(maps.tree9, outside, Eigen::Vector2d(-30.0, 5.0), options);
  EXPECT_EQ(far.status, PlanStatus::OutsideMap);
  EXPECT_FALSE(far.message.empty());
  const PlanResult same = planPath(maps.tree9, outside, outside, options);
  ASSERT_TRUE(same.ok());
  EXPECT_DOUBLE_EQ(same.length, 0.0);
}

// PlanOptions::reverse_probe: a goal in a closed room is found unreachable by a search from its
// side, at the room's cost; a reachable goal gets the very path it gets without the probe, the
// probe's nodes counted on top.
TEST(PlanPath, AReverseProbeClosesAnEnclosedGoalAtThePocketsCost) {
  test::PlanningMaps maps = mapWithAClosedRoom();
  maps.commit();
  PlanOptions plain;
  plain.radius = kRadius;
  PlanOptions probed = plain;
  probed.reverse_probe = 1000;
  const Eigen::Vector2d inside(3.0, 3.0), outside(6.5, 6.5);

  const PlanResult full = planPath(maps.tree9, outside, inside, plain);
  const PlanResult closed = planPath(maps.tree9, outside, inside, probed);
  ASSERT_EQ(full.status, PlanStatus::Unreachable);
  ASSERT_EQ(closed.status, PlanStatus::Unreachable);
  // The room's inside, 1.3 m square for the robot's centre, is a handful of nodes; everything
  // the start reaches is most of the 20 m floor.
  EXPECT_LT(closed.expanded, 100u);
  EXPECT_GT(full.expanded, 10 * closed.expanded);
  EXPECT_NE(closed.message.find("goal's side closes"), std::string::npos) << closed.message;
  EXPECT_NE(closed.message.find("(6.5, 6.5)"), std::string::npos) << closed.message;

  // From inside the room the probe (from the goal's side, outside) cannot close within its
  // budget; the forward search then closes the room itself.
  const PlanResult from_inside = planPath(maps.tree9, inside, outside, probed);
  EXPECT_EQ(from_inside.status, PlanStatus::Unreachable);
  EXPECT_EQ(from_inside.expanded, probed.reverse_probe + planPath(maps.tree9, inside, outside, plain).expanded);

  // Reachable goals: the same waypoints; the probe's nodes (at most its budget) on top.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.5, 19.5);
  int compared = 0;
  for (int i = 0; i < 40 && compared < 6; ++i) {
    const Eigen::Vector2d a(u(rng), u(rng)), b(u(rng), u(rng));
    const PlanResult without = planPath(maps.tree9, a, b, plain);
    if (!without.ok() || without.expanded == 0) continue;  // 0: both in one clear square.
    const PlanResult with = planPath(maps.tree9, a, b, probed);
    ASSERT_TRUE(with.ok()) << with.message;
    EXPECT_EQ(with.waypoints, without.waypoints);
    EXPECT_GT(with.expanded, without.expanded);
    EXPECT_LE(with.expanded, without.expanded + probed.reverse_probe);
    ++compared;
  }
  EXPECT_EQ(compared, 6);

  // The probe searches the other way, where a clear square's position is the border it is
  // entered by: on 200 random pairs of both trees (reachable, blocked, enclosed) it answers
  // exactly as the search without it, and never past the caller's max_expansions.
  std::uniform_real_distribution<double> anywhere(0.2, 19.8);
  int unreachable = 0;
  const int pairs = test::kSanitizedBuild ? 80 : 200;  // 800 plans took most of 29 s under the sanitizers.
  for (int i = 0; i < pairs; ++i) {
    const Eigen::Vector2d a = i % 4 == 0 ? inside : Eigen::Vector2d(anywhere(rng), anywhere(rng));
    const Eigen::Vector2d b(anywhere(rng), anywhere(rng));
    const PlanResult without9 = planPath(maps.tree9, a, b, plain), with9 = planPath(maps.tree9, a, b, probed);
    const PlanResult without4 = planPath(maps.tree4, a, b, plain), with4 = planPath(maps.tree4, a, b, probed);
    ASSERT_EQ(with9.status, without9.status) << i;
    ASSERT_EQ(with4.status, without4.status) << i;
    unreachable += without9.status == PlanStatus::Unreachable;
  }
  EXPECT_GT(unreachable, pairs / 10);  // The pairs really include goals the start cannot reach.
  PlanOptions capped = probed;
  capped.max_expansions = 50;
  EXPECT_LE(planPath(maps.tree9, outside, Eigen::Vector2d(17.0, 17.0), capped).expanded, 50u + 50u);
}

// planPathToNearest against one planPath a goal: it reaches a goal whenever one of them is
// reachable, the nearest by the search's own measure (the searched path before smoothing: within
// 3% of the shortest such path of the single plans, the slack Lazy Theta*'s dependence on the
// order nodes are reached in needs), on a path that never collides and is no longer than that,
// at a cost below that of planning to every goal. (By the smoothed lengths another goal can be
// nearer: on these maps by up to 11% on a path of a metre.)
TEST(PlanPathToNearest, ReachesTheNearestGoalOfThoseOnePlanAGoalReaches) {
  std::size_t nearest_expanded = 0, each_expanded = 0;
  int found = 0, none = 0;
  const unsigned seeds = test::kSanitizedBuild ? 2u : 6u;
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    const test::PlanningMaps maps = test::generatedMap(seed);
    const bench::FlatPlanner flat(maps.flat, kRadius, false);
    PlanOptions options;
    options.radius = kRadius;
    std::mt19937 rng(seed * 104729u);
    std::uniform_real_distribution<double> u(0.3, 19.7);
    std::uniform_int_distribution<int> count(2, 8);
    const auto check = [&](const auto& tree, int query) {
      const Eigen::Vector2d start(u(rng), u(rng));
      if (planPath(tree, start, start, options).status == PlanStatus::StartBlocked) return;
      std::vector<Eigen::Vector2d> goals(static_cast<std::size_t>(count(rng)));
      for (Eigen::Vector2d& goal : goals) goal = Eigen::Vector2d(u(rng), u(rng));
      double shortest = std::numeric_limits<double>::infinity();  // Of the searched paths.
      for (const Eigen::Vector2d& goal : goals) {
        const PlanResult one = planPath(tree, start, goal, options);
        if (one.ok()) shortest = std::min(shortest, pathLength(one.raw));
        each_expanded += one.expanded;
      }
      const PlanResult got = planPathToNearest(tree, start, goals, options);
      nearest_expanded += got.expanded;
      if (!std::isfinite(shortest)) {
        EXPECT_NE(got.status, PlanStatus::Found) << "seed " << seed << " query " << query;
        ++none;
        return;
      }
      ASSERT_TRUE(got.ok()) << "seed " << seed << " query " << query << ": " << got.message;
      ++found;
      ASSERT_LT(got.goal, goals.size());
      EXPECT_EQ(got.waypoints.front(), start);
      EXPECT_EQ(got.waypoints.back(), goals[got.goal]);
      for (std::size_t i = 1; i < got.waypoints.size(); ++i) {
        EXPECT_TRUE(flat.segmentClear(got.waypoints[i - 1], got.waypoints[i])) << "segment " << i;
      }
      EXPECT_LE(pathLength(got.raw), shortest * 1.03 + 1e-9) << "seed " << seed << " query " << query;
      EXPECT_LE(got.length, pathLength(got.raw) + 1e-9);
    };
    for (int query = 0; query < 10; ++query) {
      check(maps.tree9, query);
      check(maps.tree4, query);
    }
  }
  EXPECT_GT(found, 5 * static_cast<int>(seeds));  // 6 seeds: 41 here.
  EXPECT_GT(none, 0);  // Some queries have no reachable goal at all.
  EXPECT_LT(2 * nearest_expanded, each_expanded) << nearest_expanded << " against " << each_expanded;
}

TEST(PlanPathToNearest, PassesOverGoalsNoPathReachesAndSaysWhyWhenNoneIs) {
  test::PlanningMaps maps = mapWithAClosedRoom();
  maps.commit();
  PlanOptions options;
  options.radius = kRadius;
  const Eigen::Vector2d inside(3.0, 3.0), also_inside(3.4, 2.6), outside(6.5, 6.5), far(17.0, 17.0);
  const Eigen::Vector2d off_map(-30.0, 5.0), by_a_wall(2.35, 3.0);
  // The room is nearer in a straight line, but only the far goal is reachable.
  const PlanResult got = planPathToNearest(maps.tree9, outside, {inside, off_map, by_a_wall, far, also_inside}, options);
  ASSERT_TRUE(got.ok()) << got.message;
  EXPECT_EQ(got.goal, 3u);
  EXPECT_EQ(got.waypoints.back(), far);
  // The same path as planning to it alone, up to the order the search reached nodes in (the
  // goals in the room pull the search their way first).
  const PlanResult alone = planPath(maps.tree9, outside, far, options);
  EXPECT_NEAR(got.length, alone.length, 0.03 * alone.length);

  const PlanResult shut = planPathToNearest(maps.tree9, outside, {inside, also_inside}, options);
  EXPECT_EQ(shut.status, PlanStatus::Unreachable);
  EXPECT_NE(shut.message.find("any of 2 goals"), std::string::npos) << shut.message;
  const PlanResult blocked = planPathToNearest(maps.tree9, outside, {off_map, by_a_wall}, options);
  EXPECT_EQ(blocked.status, PlanStatus::GoalBlocked);
  EXPECT_NE(blocked.message.find("(2.35, 3)"), std::string::npos) << blocked.message;
  EXPECT_EQ(planPathToNearest(maps.tree9, outside, {off_map, off_map}, options).status, PlanStatus::OutsideMap);
  EXPECT_EQ(planPathToNearest(maps.tree9, off_map, {far, outside}, options).status, PlanStatus::OutsideMap);
  EXPECT_EQ(planPathToNearest(maps.tree9, by_a_wall, {far, outside}, options).status, PlanStatus::StartBlocked);
  const PlanResult nothing = planPathToNearest(maps.tree9, outside, {}, options);
  EXPECT_EQ(nothing.status, PlanStatus::Unreachable);
  EXPECT_FALSE(nothing.message.empty());
  // A goal where the start stands: reached at once, wherever it comes in the list.
  const PlanResult here = planPathToNearest(maps.tree4, outside, {far, outside}, options);
  ASSERT_TRUE(here.ok());
  EXPECT_EQ(here.goal, 1u);
  EXPECT_DOUBLE_EQ(here.length, 0.0);
}

// With one goal twice, planPathToNearest runs its search for several goals, which collapse to one
// node: the very search of planPath (nodes, waypoints), on 60 random pairs of both trees.
TEST(PlanPathToNearest, WithOneGoalTwiceIsPlanPath) {
  test::PlanningMaps maps = mapWithAClosedRoom();
  maps.commit();
  PlanOptions options;
  options.radius = kRadius;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.2, 19.8);
  int found = 0;
  for (int i = 0; i < 60; ++i) {
    const Eigen::Vector2d a(u(rng), u(rng)), b(u(rng), u(rng));
    const PlanResult one = i % 2 ? planPath(maps.tree9, a, b, options) : planPath(maps.tree4, a, b, options);
    const PlanResult twice =
        i % 2 ? planPathToNearest(maps.tree9, a, {b, b}, options) : planPathToNearest(maps.tree4, a, {b, b}, options);
    ASSERT_EQ(twice.status, one.status) << i;
    EXPECT_EQ(twice.waypoints, one.waypoints) << i;
    EXPECT_EQ(twice.expanded, one.expanded) << i;
    EXPECT_EQ(twice.goal, 0u) << i;
    found += one.ok();
  }
  EXPECT_GT(found, 20);
}

// A goal in the start's own node (a wholly clear square) is reached in a straight line unless
// the search (bounded by that line's length) reaches another goal, nearer in a straight line,
// by a shorter path. From starts on the tests' generated maps, the goal in the start's square at
// its far corner and three goals nearer in a straight line.
TEST(PlanPathToNearest, AGoalInTheStartsOwnSquareLosesOnlyToAShorterPath) {
  int own = 0, other = 0;
  double worst = 1.0;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const test::PlanningMaps maps = test::generatedMap(seed);
    const bench::FlatPlanner flat(maps.flat, kRadius, false);
    PlanOptions options;
    options.radius = kRadius;
    std::mt19937 rng(seed * 31u);
    std::uniform_real_distribution<double> u(0.3, 19.7), unit(0.0, 1.0);
    for (int query = 0; query < 400 && own + other < 60 * static_cast<int>(seed); ++query) {
      const Eigen::Vector2d start(u(rng), u(rng));
      const std::optional<Square> node = clearNodeAt(maps.tree9, start, options);
      if (!node || node->cells < 9) continue;
      const Eigen::AlignedBox2d box = maps.tree9.lattice().boxOf(node->min, node->cells);
      Eigen::Vector2d far_corner;
      for (int axis = 0; axis < 2; ++axis) {
        far_corner[axis] = start[axis] - box.min()[axis] > box.max()[axis] - start[axis] ? box.min()[axis] + 1e-3
                                                                                           : box.max()[axis] - 1e-3;
      }
      const double d = (far_corner - start).norm();
      std::vector<Eigen::Vector2d> goals{far_corner};
      for (int k = 0; k < 3; ++k) {
        const double a = 2.0 * kPi * unit(rng), r = (0.3 + 0.65 * unit(rng)) * d;
        goals.push_back(start + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
      }
      // Goals sharing a node are reached as the one nearest in a straight line (documented):
      // not what this compares.
      std::set<std::pair<std::int64_t, std::int64_t>> nodes;
      bool shared = false;
      for (const Eigen::Vector2d& goal : goals) {
        const std::optional<Square> clear = clearNodeAt(maps.tree9, goal, options);
        const Square square = clear ? *clear : Square{maps.tree9.lattice().keyAt(goal), 1};
        shared |= !nodes.emplace(square.min.x * 1000003LL + square.min.y, square.cells).second;
      }
      if (shared) continue;
      double shortest = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector2d& goal : goals) {
        const PlanResult one = planPath(maps.tree9, start, goal, options);
        if (one.ok()) shortest = std::min(shortest, pathLength(one.raw));
      }
      const PlanResult got = planPathToNearest(maps.tree9, start, goals, options);
      ASSERT_TRUE(got.ok()) << got.message;
      EXPECT_EQ(got.waypoints.back(), goals[got.goal]);
      // Never longer than the straight line to the goal in the start's square; against the
      // nearest by one search a goal, Lazy Theta*'s order shows on these short paths (it knows
      // an any-angle cost only once it takes the node, and a clear square's position is where
      // it was entered): 1.08x at worst here (1.67x before edges into a goal went straight).
      EXPECT_LE(got.length, d + 1e-9) << "seed " << seed << " query " << query;
      worst = std::max(worst, pathLength(got.raw) / shortest);
      for (std::size_t i = 1; i < got.waypoints.size(); ++i) {
        EXPECT_TRUE(flat.segmentClear(got.waypoints[i - 1], got.waypoints[i]));
      }
      if (got.goal == 0) {
        ++own;
        EXPECT_DOUBLE_EQ(got.length, d);
      } else {
        ++other;
        EXPECT_LT(pathLength(got.raw), d) << "only a path shorter than the straight line wins";
      }
    }
  }
  EXPECT_GT(own, 5);    // Nearer goals behind walls or outside the map lost to the straight line.
  EXPECT_GT(other, 5);  // Nearer goals with shorter paths won.
  EXPECT_LT(worst, 1.15);
  std::cout << own << " queries to the goal in the start's square, " << other
            << " to another; the longest against the nearest of one search a goal: " << worst << "x\n";
}

// PlanOptions::keep_reached and clearNodeAt: a failed search keeps the start's whole part of
// the graph, and a goal in a wholly clear square is reachable exactly when its square is in
// it, against a search to each of 150 random goals (60 under the sanitizers, where 600 searches
// took 18 s) from both sides of a closed room's wall.
constexpr int kReachedGoals = test::kSanitizedBuild ? 60 : 150;
template <int N>
void checkReachedAgainstSearches(const AdaptiveGrid<N>& tree, const Eigen::Vector2d& start,
                                 const Eigen::Vector2d& unreachable_goal, int& inside, int& outside) {
  PlanOptions options;
  options.radius = kRadius;
  options.keep_reached = true;
  const PlanResult failed = planPath(tree, start, unreachable_goal, options);
  ASSERT_EQ(failed.status, PlanStatus::Unreachable);
  ASSERT_FALSE(failed.reached.empty());
  const std::unordered_set<Square, SquareHash> reached(failed.reached.begin(), failed.reached.end());
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.2, 19.8);
  PlanOptions plain;
  plain.radius = kRadius;
  for (int i = 0; i < kReachedGoals; ++i) {
    const Eigen::Vector2d goal = i % 3 == 0 ? Eigen::Vector2d(2.3 + 1.4 * u(rng) / 20.0, 2.3 + 1.4 * u(rng) / 20.0)
                                            : Eigen::Vector2d(u(rng), u(rng));
    const std::optional<Square> node = clearNodeAt(tree, goal, plain);
    if (!node) continue;
    const PlanResult direct = planPath(tree, start, goal, plain);
    if (reached.count(*node) != 0) {
      EXPECT_TRUE(direct.ok()) << goal.transpose() << ": " << direct.message;
      ++inside;
    } else {
      EXPECT_EQ(direct.status, PlanStatus::Unreachable) << goal.transpose();
      ++outside;
    }
  }
  // A found path keeps nothing, nor a search that ran out of its budget.
  EXPECT_TRUE(planPath(tree, start, start, options).reached.empty());
  options.max_expansions = 5;
  EXPECT_TRUE(planPath(tree, start, unreachable_goal, options).reached.empty());
}

TEST(PlanPath, AFailedSearchKeepsAllTheStartReachesAndRulesOutGoalsOutsideIt) {
  test::PlanningMaps maps = mapWithAClosedRoom();
  maps.commit();
  const Eigen::Vector2d room(3.0, 3.0), floor(6.5, 6.5);
  int inside = 0, outside = 0;
  checkReachedAgainstSearches(maps.tree9, room, floor, inside, outside);
  checkReachedAgainstSearches(maps.tree9, floor, room, inside, outside);
  checkReachedAgainstSearches(maps.tree4, room, floor, inside, outside);
  checkReachedAgainstSearches(maps.tree4, floor, room, inside, outside);
  EXPECT_GT(inside, 2 * kReachedGoals / 3);
  EXPECT_GT(outside, 2 * kReachedGoals / 3);
  // The node of a point that is not free, or not clear of a wall, is none.
  PlanOptions plain;
  plain.radius = kRadius;
  EXPECT_FALSE(clearNodeAt(maps.tree9, Eigen::Vector2d(2.05, 3.0), plain));
  EXPECT_FALSE(clearNodeAt(maps.tree9, Eigen::Vector2d(2.35, 3.0), plain));
  EXPECT_FALSE(clearNodeAt(maps.tree9, Eigen::Vector2d(-30.0, 3.0), plain));
  // A reverse probe that closes the goal's pocket answers with the pocket, the goal's side: it
  // keeps nothing (a caller taking it for the start's side would rule out reachable goals).
  PlanOptions probed = plain;
  probed.reverse_probe = 1000;
  probed.keep_reached = true;
  const PlanResult closed = planPath(maps.tree9, floor, room, probed);
  ASSERT_EQ(closed.status, PlanStatus::Unreachable);
  EXPECT_NE(closed.message.find("goal's side closes"), std::string::npos) << closed.message;
  EXPECT_TRUE(closed.reached.empty());
}

}  // namespace
}  // namespace agm::planning
