// The exploration loop on the small room: it stops by itself, without collisions, with the
// reachable free space mapped; coverage is measured against the world's own geometry.
#include "agm/explore/explorer.hpp"

#include "agm/core/angle.hpp"
#include "agm/explore/explore_loop.hpp"
#include "agm/sim/world_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <vector>
#include <optional>
#include <string>
#include <tuple>

namespace agm::explore {
namespace {

// A left turn at (2, 0) onto the leg to (2, 2), the robot on its way to (2, 2) (next = 2).
TEST(ExploreLoop, TheWayAheadGoesAsTheFollowerDrivesNotStraightAcrossTheCorner) {
  const std::vector<Eigen::Vector2d> path{{0, 0}, {2, 0}, {2, 2}};
  // On the arc, 0.2 m short of the corner and 5 cm into the turn: onto the leg, then along it
  // (straight to (2, 2) would pass 0.2 m inside the corner, where the follower does not go).
  const std::vector<Eigen::Vector2d> on_arc = wayAhead(path, 2, {1.8, 0.05});
  ASSERT_EQ(on_arc.size(), 3u);
  EXPECT_TRUE(on_arc[1].isApprox(Eigen::Vector2d(2.0, 0.05)));
  EXPECT_TRUE(on_arc[2].isApprox(Eigen::Vector2d(2.0, 2.0)));
  // Short of the corner itself: through it.
  const std::vector<Eigen::Vector2d> before = wayAhead(path, 2, {1.8, -0.02});
  ASSERT_EQ(before.size(), 3u);
  EXPECT_TRUE(before[1].isApprox(Eigen::Vector2d(2.0, 0.0)));
  // On the leg: straight on.
  const std::vector<Eigen::Vector2d> on_leg = wayAhead(path, 2, {2.0, 1.0});
  ASSERT_EQ(on_leg.size(), 2u);
  EXPECT_TRUE(on_leg[1].isApprox(Eigen::Vector2d(2.0, 2.0)));
  EXPECT_TRUE(wayAhead(path, 3, {2.0, 2.0}).empty()) << "the path is done";
}

TEST(ReachableSpace, IsTheRoomInsideTheWallsLessTheFurniture) {
  const sim::World world = sim::loadWorld(AGM_SOURCE_DIR "/worlds/small_room.yaml");
  const ReachableSpace space(world, 0.05, 0.21);
  // The inside is 7.6 x 5.6 m; the disc's centre keeps 0.21 m from the walls: 7.18 x 5.18 m,
  // less the table, pillar and cabinet grown by the radius (roughly 4 m^2).
  const double area = static_cast<double>(space.centres().size()) * 0.05 * 0.05;
  EXPECT_GT(area, 7.18 * 5.18 - 6.0);
  EXPECT_LT(area, 7.18 * 5.18 - 2.0);
}

// The world's map extent at 5 cm.
GridConfig mapConfigOf(const sim::World& world) {
  GridConfig config;
  config.origin = world.map.origin;
  config.size = world.map.size;
  config.resolution = 0.05;
  return config;
}

TEST(Explore, AFollowLookaheadOrTurnInPlaceOutsideItsRangeIsRefusedByName) {
  const sim::World world = sim::loadWorld(AGM_SOURCE_DIR "/worlds/small_room.yaml");
  const GridConfig config = mapConfigOf(world);
  AdaptiveGrid<9> map(config);
  // Each value set into 'field' must be refused with a message that starts with 'refusal'.
  auto expectRefused = [&](double ExploreOptions::*field, std::initializer_list<double> values,
                           const std::string& refusal) {
    for (double value : values) {
      ExploreOptions options;
      options.*field = value;
      try {
        (void)explore(world, map, options);
        ADD_FAILURE() << value << " was taken";
      } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind(refusal, 0), 0u) << e.what();
      }
    }
  };
  expectRefused(&ExploreOptions::follow_lookahead, {-0.1, 1e30},
                "ExploreOptions::follow_lookahead: expected a distance in [0, 10000] m, got ");
  expectRefused(&ExploreOptions::follow_turn_in_place, {0.0, -1.0, 3.2},
                "ExploreOptions::follow_turn_in_place: expected an angle in (0, pi] radians, got ");
  expectRefused(&ExploreOptions::follow_speed_gain, {0.0, -1.0, 1e5},
                "ExploreOptions::follow_speed_gain: expected a gain in (0, 10000] 1/s, got ");
  expectRefused(&ExploreOptions::follow_turn_gain, {0.0, 2e4},
                "ExploreOptions::follow_turn_gain: expected a gain in (0, 10000] 1/s, got ");
  expectRefused(&ExploreOptions::follow_corner_cut, {-0.01, 1.5, std::numeric_limits<double>::quiet_NaN()},
                "ExploreOptions::follow_corner_cut: expected a distance in [0, 1] m, got ");
  expectRefused(&ExploreOptions::remnant_length, {-1.0, std::numeric_limits<double>::infinity()},
                "ExploreOptions::remnant_length: expected a finite number >= 0, got ");
  expectRefused(&ExploreOptions::remnant_unknown_area, {std::numeric_limits<double>::quiet_NaN()},
                "ExploreOptions::remnant_unknown_area: expected a finite number >= 0, got ");
  expectRefused(&ExploreOptions::remnant_reach, {11.0}, "ExploreOptions::remnant_reach: expected at most 10 m, got 11");
  expectRefused(&ExploreOptions::narrow_goal_unknown_area, {-0.5, std::numeric_limits<double>::infinity()},
                "ExploreOptions::narrow_goal_unknown_area: expected a finite number >= 0, got ");
  EXPECT_EQ(map.leafCount(), 1u) << "nothing was mapped";
}

// ExploreLoop::pause: the robot brakes and stands for the pause, keeping its goal and path,
// and then drives the rest of the path to its end. Driven by hand: one straight 4 m path east
// from the start, paused once 2 s after setting off.
TEST(ExploreLoop, APauseStandsTheRobotAndThenDrivesTheRestOfThePath) {
  const sim::World world = sim::loadWorld(AGM_SOURCE_DIR "/worlds/small_room.yaml");
  ExploreOptions options;
  options.max_time = 60.0;
  ExploreLoop loop(world, options);
  const Eigen::Vector2d start(world.robot.start.x, world.robot.start.y);
  const Eigen::Vector2d end = start + Eigen::Vector2d(4.0, 0.0);
  int chosen = 0;
  std::optional<double> paused_at;
  std::vector<std::pair<double, Eigen::Vector2d>> seen;  // Time, true position.
  ExploreLoop::Hooks hooks;
  hooks.insert = [&](const ScanRecord& record) { seen.emplace_back(record.time, record.true_pose.position()); };
  hooks.coverage = [] { return 0.0; };
  hooks.choose = [&](const Eigen::Vector2d& at) {
    if (chosen++ > 0) return false;  // The one goal; then none is left.
    loop.setGoal(end);
    loop.drive({at, end});
    return true;
  };
  hooks.check = [](const Eigen::Vector2d&) {};
  hooks.guard = [&](const ScanRecord&) {
    if (!paused_at && !seen.empty() && seen.back().first >= 4.0) {
      paused_at = seen.back().first;
      loop.pause(1.5);
      EXPECT_TRUE(loop.paused());
      EXPECT_TRUE(loop.goal().has_value()) << "the goal is kept";
      EXPECT_EQ(loop.path().back(), end) << "and the path";
    }
    return false;
  };
  const ExploreResult result = loop.run(hooks, {});
  ASSERT_TRUE(paused_at.has_value());
  // Braking from at most 0.5 m/s at 1 m/s^2 takes 0.5 s and 0.125 m; from then to the end of
  // the pause the robot stands.
  std::optional<Eigen::Vector2d> at_pause, braked, before_resume;
  for (const auto& [time, position] : seen) {
    if (!at_pause && time >= *paused_at) at_pause = position;
    if (!braked && time >= *paused_at + 0.7) braked = position;
    if (time <= *paused_at + 1.4) before_resume = position;
  }
  ASSERT_TRUE(at_pause && braked && before_resume);
  EXPECT_GT(at_pause->x() - start.x(), 0.5) << "it was driving when paused";
  EXPECT_LE((*braked - *at_pause).norm(), 0.13);
  EXPECT_LE((*before_resume - *braked).norm(), 1e-3) << "it stood";
  EXPECT_LE((seen.back().second - end).norm(), world.trajectory.tolerance + 0.05) << "it drove on to the end";
  EXPECT_TRUE(result.finished);
}

// A 'width' x 'height' m map of 5 cm cells, each set to 'value' of its centre.
template <typename Value>
AdaptiveGrid<9> paintedMap(double width, double height, Value&& value) {
  GridConfig config;
  config.size = {width, height};
  config.resolution = 0.05;
  AdaptiveGrid<9> map(config);
  for (double x = 0.025; x < width; x += 0.05) {
    for (double y = 0.025; y < height; y += 0.05) map.set(map.lattice().keyAt({x, y}), value(x, y));
  }
  return map;
}

// A map of 8 x 4 m, all free but for a sliver of 2 x 6 unknown cells round (2, 2) (what the
// beams graze but never settle), and a wall at x = 6 with a doorway of 0.6 m onto 2 x 4 m of
// unknown space.
TEST(Explore, ARemnantIsAShortBorderWithLittleUnknownBehindItWhereTheRobotHasLooked) {
  const AdaptiveGrid<9> map = paintedMap(8.0, 4.0, [](double x, double y) {
    const bool beyond = x > 6.05;
    const bool wall = x > 5.95 && x < 6.05 && !(y > 1.7 && y < 2.3);
    const bool sliver = x > 1.95 && x < 2.05 && y > 1.85 && y < 2.15;
    if (beyond || sliver) return LogOdds::unknown();
    return wall ? LogOdds::fromProbability(0.97) : LogOdds::fromProbability(0.12);
  });
  EXPECT_NEAR(unknownAreaWithin(map, {2.0, 2.0}, 1.5), 12 * 0.05 * 0.05, 1e-12);
  // Behind the doorway: the half of the disc past x = 6.05 (the disc's centre at 6.0).
  const double half_disc = 0.5 * kPi * 1.5 * 1.5;
  EXPECT_NEAR(unknownAreaWithin(map, {6.0, 2.0}, 1.5), half_disc - 1.5 * 2 * 0.05, 0.1);

  {
    // Past 100 cells of reach it samples every other cell: a 4 m square of unknown in a free
    // map of 12 m, all of it within 5.5 m (110 cells) of the query.
    const AdaptiveGrid<9> square = paintedMap(12.0, 12.0, [](double x, double y) {
      const bool inside = x > 4.0 && x < 8.0 && y > 4.0 && y < 8.0;
      return inside ? LogOdds::unknown() : LogOdds::fromProbability(0.12);
    });
    EXPECT_NEAR(unknownAreaWithin(square, {6.0, 6.0}, 5.5), 16.0, 0.1);
    EXPECT_NEAR(unknownAreaWithin(square, {6.0, 6.0}, 5.0), 16.0, 1e-9) << "every cell, at 100 cells";
  }

  planning::FrontierOptions frontier;
  const auto regions = planning::findFrontiers(map, frontier);
  const planning::FrontierRegion* sliver = nullptr;
  const planning::FrontierRegion* doorway = nullptr;
  for (const planning::FrontierRegion& r : regions) {
    if ((r.centroid - Eigen::Vector2d(2.0, 2.0)).norm() < 0.3) sliver = &r;
    if ((r.centroid - Eigen::Vector2d(6.0, 2.0)).norm() < 0.3) doorway = &r;
  }
  ASSERT_NE(sliver, nullptr);
  ASSERT_NE(doorway, nullptr);
  EXPECT_LT(sliver->length_m, 1.5);
  EXPECT_LT(doorway->length_m, 1.5);

  const ExploreOptions options;
  const std::vector<Eigen::Vector2d> far{{4.0, 0.5}};          // 2.5 m from both.
  const std::vector<Eigen::Vector2d> near{{3.2, 2.0}, {5.0, 2.0}};  // 1.2 m and 1.0 m.
  EXPECT_FALSE(isRemnant(map, *sliver, {}, options)) << "the robot has not looked from close by";
  EXPECT_FALSE(isRemnant(map, *sliver, far, options));
  EXPECT_TRUE(isRemnant(map, *sliver, near, options));
  EXPECT_FALSE(isRemnant(map, *doorway, near, options)) << "a doorway onto unknown space is no remnant";
  // A world that ends at x = 6: the unknown space behind the doorway is beyond it, so none is
  // counted, and the doorway is a remnant once looked at.
  const Eigen::AlignedBox2d world(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(6.0, 4.0));
  EXPECT_EQ(unknownAreaWithin(map, {6.0, 2.0}, 1.5, world), 0.0);
  EXPECT_NEAR(unknownAreaWithin(map, {2.0, 2.0}, 1.5, world), 12 * 0.05 * 0.05, 1e-12) << "the sliver is inside";
  EXPECT_TRUE(isRemnant(map, *doorway, near, options, world));
  EXPECT_FALSE(isRemnant(map, *doorway, far, options, world)) << "not looked at from close by";
  ExploreOptions off;
  off.remnant_length = 0.0;
  EXPECT_FALSE(isRemnant(map, *sliver, near, off));
  ExploreOptions shorter;
  shorter.remnant_length = 0.9 * sliver->length_m;
  EXPECT_FALSE(isRemnant(map, *sliver, near, shorter));
}

// A free map of 6 x 4 m with two cabinets open to the south, their insides unknown: one 0.4 m
// wide inside (x 1.8 .. 2.2, y 1.8 .. 2.2), where no cell is 0.26 m from its sides, one 1.0 m
// wide (x 3.5 .. 4.5, y 1.8 .. 2.4), whose middle is 0.5 m from its sides and 0.4 m from its back.
TEST(Explore, RoomWithinFindsUnknownCellsTheRobotsDiscFitsInto) {
  const AdaptiveGrid<9> map = paintedMap(6.0, 4.0, [](double x, double y) {
    auto inside = [](double v, double lo, double hi) { return v > lo && v < hi; };
    LogOdds value = LogOdds::fromProbability(0.12);
    for (const auto& [x0, x1, y1] : {std::tuple{1.8, 2.2, 2.2}, std::tuple{3.5, 4.5, 2.4}}) {
      if (!(inside(x, x0 - 0.05, x1 + 0.05) && inside(y, 1.8, y1 + 0.05))) continue;  // Not its shell.
      value = inside(x, x0, x1) && y < y1 ? LogOdds::unknown() : LogOdds::fromProbability(0.97);
    }
    return value;
  });
  const planning::Clearance<9> margin(map, planning::ClearanceOptions{0.26, false});
  EXPECT_FALSE(roomWithin(map, margin, {2.0, 1.8}, 1.5)) << "the narrow cabinet";
  EXPECT_TRUE(roomWithin(map, margin, {4.0, 1.8}, 1.5)) << "the wide one";
  EXPECT_TRUE(roomWithin(map, margin, {2.0, 1.8}, 2.1)) << "the wide one, 2 m away, within reach";
  const planning::Clearance<9> thin(map, planning::ClearanceOptions{0.15, false});
  EXPECT_TRUE(roomWithin(map, thin, {2.0, 1.8}, 1.5)) << "a disc of 0.15 m fits the narrow one's middle";
  // In a world that ends at x = 3.75, the wide cabinet's unknown cells with room for the margin
  // (centres 0.26 m from its side at x = 3.5: from x = 3.775) are beyond it; a disc of 0.15 m
  // still fits the cells left (x = 3.675 and 3.725).
  const Eigen::AlignedBox2d world(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(3.75, 4.0));
  EXPECT_FALSE(roomWithin(map, margin, {4.0, 1.8}, 1.5, world));
  EXPECT_TRUE(roomWithin(map, thin, {4.0, 1.8}, 1.5, world));
  EXPECT_TRUE(roomWithin(map, margin, {4.0, 1.8}, 1.5, Eigen::AlignedBox2d(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(3.8, 4.0))));
}

// Explores 'world' into 'map' for at most 600 s, expecting it to stop by itself with no
// contact and 99% coverage.
ExploreResult exploresFully(const sim::World& world, AdaptiveGrid<9>& map) {
  ExploreOptions options;
  options.max_time = 600.0;
  const ExploreResult result = explore(world, map, options);
  EXPECT_TRUE(result.finished);
  EXPECT_EQ(result.collisions, 0u);
  EXPECT_GE(result.coverage, 0.99);
  return result;
}

// A world file without a trajectory is the explorer's to map.
TEST(Explore, MapsAWorldWithoutATour) {
  std::ifstream file(AGM_SOURCE_DIR "/worlds/small_room.yaml");
  const std::string room((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const std::size_t tour = room.find("trajectory:");
  ASSERT_NE(tour, std::string::npos);
  const sim::World world = sim::parseWorld(room.substr(0, tour), "no_tour.yaml");
  ASSERT_TRUE(world.trajectory.waypoints.empty());
  AdaptiveGrid<9> map(mapConfigOf(world));
  (void)exploresFully(world, map);
}

// Two rooms of 3.8 x 3.6 m joined by a gap of 0.52 m in the wall at x = 4, the robot (0.42 m)
// in the west one, a lidar without noise. A path with the planning margin (radius + 5 cm) or the
// thinner one (radius + 2 cm) does not fit through the gap as the map holds it; the explorer
// then plans with the bare radius, goes through, and maps the east room too (without that
// fallback it stops at 61% coverage, having mapped what it sees through the gap).
TEST(Explore, PassesAGapOnlyItsBareRadiusClears) {
  const sim::World world = sim::parseWorld(
      "name: gap\n"
      "map:\n"
      "  size: [8, 4]\n"
      "obstacles:\n"
      "  - type: wall\n"
      "    points: [[0.1, 0.1], [7.9, 0.1], [7.9, 3.9], [0.1, 3.9], [0.1, 0.1]]\n"
      "    thickness: 0.2\n"
      "  - type: box\n"
      "    centre: [4.0, 0.97]\n"
      "    size: [0.1, 1.54]\n"
      "  - type: box\n"
      "    centre: [4.0, 3.03]\n"
      "    size: [0.1, 1.54]\n"
      "robot:\n"
      "  start: [1.5, 2.0, 0.0]\n"
      "lidar:\n"
      "  range_noise: 0\n"
      "  bearing_noise: 0\n"
      "seed: 1\n"
      , "gap.yaml");
  AdaptiveGrid<9> map(mapConfigOf(world));
  const ExploreResult result = exploresFully(world, map);
  EXPECT_EQ(map.occupancy(Eigen::Vector2d(6.0, 2.0)), Occupancy::Free) << "the east room is mapped";
  EXPECT_GE(result.bare_radius_goals, 1u) << "through the gap with the bare radius";
}

// The flat of docs/explore/apartment_doors_058.yaml: five rooms off a corridor, doors 0.58 m
// clear (0.7 m between the wall ends, the walls 0.12 m thick), which the robot first sees from
// the side along the corridor; the lidar has its usual 2 cm of range noise. The doors' edges
// come out thick in the map, so no margin plans through them, and the goals in the rooms are
// given up while the corridor still has others; once nothing else is left,
// ExploreOptions::retry_narrow_goals plans to them with the bare radius. Without it the
// explorer stops with three rooms unmapped (93% coverage).
TEST(Explore, GoesBackToGoalsBehindDoorsOnlyItsBareRadiusClears) {
  const sim::World world = sim::loadWorld(AGM_SOURCE_DIR "/docs/explore/apartment_doors_058.yaml");
  ExploreOptions without;
  without.max_time = 600.0;
  without.retry_narrow_goals = false;
  AdaptiveGrid<9> stopped(mapConfigOf(world));
  const ExploreResult before = explore(world, stopped, without);
  EXPECT_TRUE(before.finished);
  EXPECT_LT(before.coverage, 0.99) << "without the retry a room stays unmapped";
  EXPECT_NE(stopped.occupancy(Eigen::Vector2d(0.6, 0.8)), Occupancy::Free) << "the south-west room";
  AdaptiveGrid<9> map(mapConfigOf(world));
  const ExploreResult result = exploresFully(world, map);
  EXPECT_EQ(map.occupancy(Eigen::Vector2d(0.6, 0.8)), Occupancy::Free) << "the south-west room is mapped";
  // Both runs plan some goals with the bare radius (the nearest-four fallback, too), so their
  // counts say nothing of which fallback mapped the room (29 without the retry, 26 with it,
  // since the corner cut); the room does.
  EXPECT_GE(result.bare_radius_goals, 1u);
}

// ExploreOptions::rule_out_unreached_goals: the goals a choice rules out without a search get the
// answer their searches would have given, so the run is the same to the last figure, on fewer
// nodes. On the TurtleBot3 house, whose rooms the robot sees through doors before it has mapped
// the way in, four goals are ruled out with a reverse probe of 3000 nodes (the default's larger
// probe closes those pockets itself).
TEST(Explore, RulingOutGoalsOutsideWhatAFailedSearchReachedChangesNoDecision) {
  const sim::World world = sim::loadWorld(AGM_SOURCE_DIR "/worlds/turtlebot3_house.yaml");
  ExploreOptions options;
  options.max_time = 600.0;
  options.reverse_probe = 3000;
  ExploreOptions searching = options;
  searching.rule_out_unreached_goals = false;
  AdaptiveGrid<9> ruled(mapConfigOf(world)), searched(mapConfigOf(world));
  const ExploreResult with = explore(world, ruled, options);
  const ExploreResult without = explore(world, searched, searching);
  EXPECT_GT(with.plans_ruled_out, 0u);
  EXPECT_EQ(without.plans_ruled_out, 0u);
  EXPECT_EQ(with.plans + with.plans_ruled_out, without.plans) << "one search saved for each goal ruled out";
  EXPECT_LT(with.expanded, without.expanded);
  EXPECT_EQ(with.sim_time_s, without.sim_time_s);
  EXPECT_EQ(with.path_length_m, without.path_length_m);
  EXPECT_EQ(with.goals, without.goals);
  EXPECT_EQ(with.replans, without.replans);
  EXPECT_EQ(with.coverage, without.coverage);
  EXPECT_EQ(with.trail, without.trail);
}

TEST(Explore, MapsTheSmallRoomByItselfWithoutCollisions) {
  const sim::World world = sim::loadWorld(AGM_SOURCE_DIR "/worlds/small_room.yaml");
  const GridConfig config = mapConfigOf(world);
  for (int n : {9, 4}) {
    ExploreOptions options;
    options.max_time = 600.0;
    ExploreResult result;
    std::size_t calls = 0;
    double last_time = -1.0;
    auto progress = [&](const ExploreProgress& p) {
      ++calls;
      EXPECT_GT(p.sim_time, last_time);
      last_time = p.sim_time;
      ASSERT_NE(p.trail, nullptr);
      ASSERT_FALSE(p.trail->empty());
      EXPECT_LE((p.trail->back() - p.pose.position()).norm(), 0.1 + 1e-9) << "the trail reaches the robot";
    };
    if (n == 9) {
      AdaptiveGrid<9> map(config);
      result = explore(world, map, options, progress);
    } else {
      AdaptiveGrid<4> map(config);
      result = explore(world, map, options, progress);
    }
    EXPECT_EQ(calls + 1, result.coverage_over_time.size()) << "a call at every coverage sample but the last";
    // The trail: from the start, a point every 0.1 m or more, as long as the path driven (a
    // polyline through points of the path is at most as long, and misses at most the pieces
    // between samples).
    ASSERT_GE(result.trail.size(), 2u);
    EXPECT_NEAR(result.trail.front().x(), world.robot.start.x, 1e-6);
    EXPECT_NEAR(result.trail.front().y(), world.robot.start.y, 1e-6);
    double trail_length = 0.0;
    for (std::size_t i = 1; i < result.trail.size(); ++i) {
      const double step = (result.trail[i] - result.trail[i - 1]).norm();
      if (i + 1 < result.trail.size()) {
        EXPECT_GE(step, 0.1);
      }
      trail_length += step;
    }
    EXPECT_LE(trail_length, result.path_length_m + 1e-6);
    EXPECT_GE(trail_length, 0.95 * result.path_length_m);
    EXPECT_GT(result.plans, 0u);
    EXPECT_GT(result.expanded, 0u);
    std::cout << "N=" << n << ": coverage " << result.coverage << ", collisions " << result.collisions
              << ", path " << result.path_length_m << " m, " << result.sim_time_s << " s simulated, "
              << result.goals << " goals, " << result.replans << " replans, " << result.wall_time_s
              << " s wall\n";
    EXPECT_TRUE(result.finished) << "N=" << n;
    EXPECT_EQ(result.collisions, 0u);
    EXPECT_GE(result.coverage, 0.99);
    EXPECT_GT(result.goals, 0u);
    ASSERT_GE(result.coverage_over_time.size(), 2u);
    EXPECT_LE(result.coverage_over_time.front().second, result.coverage_over_time.back().second);
  }
}

}  // namespace
}  // namespace agm::explore
