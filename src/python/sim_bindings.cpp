// The simulator, the planner and the explorer in Python: load a world file, run it scan by
// scan or whole, plan paths and find frontiers on a tree, and let the robot explore a world.

#include "bindings.hpp"

#include "agm/explore/explorer.hpp"
#include "agm/planning/frontiers.hpp"
#include "agm/planning/plan_path.hpp"
#include "agm/sim/limits.hpp"
#include "agm/sim/simulator.hpp"
#include "agm/sim/world.hpp"
#include "agm/sim/world_file.hpp"

#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace agm::python {
namespace {

py::array_t<double> pointsArray(const std::vector<Eigen::Vector2d>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  double* d = out.mutable_data();
  for (std::size_t i = 0; i < points.size(); ++i) {
    d[2 * i] = points[i].x();
    d[2 * i + 1] = points[i].y();
  }
  return out;
}

py::tuple boxTuple(const Eigen::AlignedBox2d& b) {
  return py::make_tuple(py::make_tuple(b.min().x(), b.min().y()), py::make_tuple(b.max().x(), b.max().y()));
}

void bindWorld(py::module_& m) {
  py::class_<sim::World>(m, "World", "A simulated world (worlds/*.yaml): geometry, robot, lidar, tour.")
      .def_readonly("name", &sim::World::name)
      .def_readonly("source", &sim::World::source)
      .def_property_readonly("origin", [](const sim::World& w) { return py::make_tuple(w.map.origin.x(), w.map.origin.y()); })
      .def_property_readonly("size", [](const sim::World& w) { return py::make_tuple(w.map.size.x(), w.map.size.y()); })
      .def_property_readonly("start", [](const sim::World& w) { return poseTuple(w.robot.start); })
      .def_property_readonly("robot_diameter", [](const sim::World& w) { return w.robot.diameter; })
      .def_property_readonly("lidar_beams", [](const sim::World& w) { return w.lidar.beams; })
      .def_property_readonly("lidar_range_max", [](const sim::World& w) { return w.lidar.range_max; })
      .def_property_readonly("waypoints", [](const sim::World& w) { return pointsArray(w.trajectory.waypoints); })
      .def_readwrite("seed", &sim::World::seed);
  m.def(
      "load_world",
      [](const py::object& path) {
        const std::string file = pathArg(path);
        py::gil_scoped_release release;
        return sim::loadWorld(file);
      },
      py::arg("path"), "Reads a world file (agm.Error naming the file, line and field when it is wrong).");

  py::class_<sim::Simulator>(m, "Simulator", "Runs a World: Box2D physics, the robot on its tour, one scan at a time.")
      .def(py::init([](const sim::World& world) { return std::make_unique<sim::Simulator>(world); }), py::arg("world"))
      .def(
          "next",
          [](sim::Simulator& s) -> py::object {
            std::optional<ScanRecord> record;
            {
              py::gil_scoped_release release;
              record = s.next();
            }
            return record ? py::cast(std::move(*record)) : py::none();
          },
          "The next scan (an agm.ScanRecord), or None when the run is over.")
      .def(
          "run",
          [](sim::Simulator& s) {
            std::vector<ScanRecord> records;
            {
              py::gil_scoped_release release;
              s.run([&](const ScanRecord& r) { records.push_back(r); });
            }
            py::list out;
            for (ScanRecord& r : records) out.append(py::cast(std::move(r)));
            return out;
          },
          "Every remaining scan of the run, as a list of agm.ScanRecord.")
      .def_property_readonly("time", &sim::Simulator::time)
      .def_property_readonly("true_pose", [](const sim::Simulator& s) { return poseTuple(s.truePose()); })
      .def_property_readonly("finished", &sim::Simulator::finished)
      .def_property_readonly("distance", &sim::Simulator::distance);
}

planning::PlanOptions planOptions(double radius, bool unknown_blocks, bool smooth, std::size_t max_expansions) {
  planning::PlanOptions options;
  options.radius = radius;
  options.unknown_blocks = unknown_blocks;
  options.smooth = smooth;
  options.max_expansions = max_expansions;
  return options;
}

// Runs 'plan' under the grid's read lock with the GIL released.
template <class G, class Plan>
planning::PlanResult planReading(const G& g, const Plan& plan) {
  py::gil_scoped_release release;
  const auto lock = g.reading();
  return plan();
}

py::dict planDict(const planning::PlanResult& plan) {
  py::dict d;
  d["status"] = planning::toString(plan.status);
  d["ok"] = plan.ok();
  d["message"] = plan.message;
  d["waypoints"] = pointsArray(plan.waypoints);
  d["raw"] = pointsArray(plan.raw);
  d["length"] = plan.length;
  d["expanded"] = plan.expanded;
  return d;
}

template <int N>
void bindPlanning(py::module_& m) {
  using G = Grid<AdaptiveGrid<N>>;
  auto cls = classOf<AdaptiveGrid<N>>(m);
  cls.def(
      "plan_path",
      [](const G& g, const py::object& start_object, const py::object& goal_object, double radius,
         bool unknown_blocks, bool smooth, std::size_t max_expansions, std::size_t reverse_probe) {
        const Eigen::Vector2d start = pointArg(start_object, "start"), goal = pointArg(goal_object, "goal");
        planning::PlanOptions options = planOptions(radius, unknown_blocks, smooth, max_expansions);
        options.reverse_probe = reverse_probe;
        return planDict(planReading(g, [&] { return planning::planPath(g.map, start, goal, options); }));
      },
      py::arg("start"), py::arg("goal"), py::kw_only(), py::arg("radius") = planning::PlanOptions{}.radius,
      py::arg("unknown_blocks") = false, py::arg("smooth") = true,
      py::arg("max_expansions") = planning::PlanOptions{}.max_expansions,
      py::arg("reverse_probe") = planning::PlanOptions{}.reverse_probe,
      "A* on the tree's free leaves with 'radius' of clearance: a dict with status ('found', 'start\n"
      "blocked', 'goal blocked', 'unreachable', 'outside the map'), ok, message, waypoints (N x 2),\n"
      "raw, length and expanded. reverse_probe > 0 first searches from the goal's side for at\n"
      "most that many nodes, so a goal in a small enclosed pocket is unreachable at once.");
  cls.def(
      "plan_path_to_nearest",
      [](const G& g, const py::object& start_object, const py::object& goals_object, double radius,
         bool unknown_blocks, bool smooth, std::size_t max_expansions) {
        const Eigen::Vector2d start = pointArg(start_object, "start");
        const std::vector<Eigen::Vector2d> goals = pointListArg(goals_object, "goals");
        for (std::size_t i = 0; i < goals.size(); ++i) {
          if (!goals[i].allFinite()) throw ValueError("goals: row " + std::to_string(i) + " is not finite");
        }
        const planning::PlanOptions options = planOptions(radius, unknown_blocks, smooth, max_expansions);
        const planning::PlanResult plan =
            planReading(g, [&] { return planning::planPathToNearest(g.map, start, goals, options); });
        py::dict d = planDict(plan);
        d["goal"] = plan.ok() ? py::object(py::int_(plan.goal)) : py::object(py::none());
        return d;
      },
      py::arg("start"), py::arg("goals"), py::kw_only(), py::arg("radius") = planning::PlanOptions{}.radius,
      py::arg("unknown_blocks") = false, py::arg("smooth") = true,
      py::arg("max_expansions") = planning::PlanOptions{}.max_expansions,
      "One search to whichever of 'goals' (N x 2) is nearest by path: plan_path's dict plus goal,\n"
      "the row reached (None when no path reaches any). Goals outside the map or blocked are\n"
      "passed over; the status names why only when all of them are.");
  cls.def(
      "find_frontiers",
      [](const G& g, double radius, double min_length, const py::object& from, int goal_tries) {
        planning::FrontierOptions options;
        options.radius = radius;
        options.min_length = min_length;
        if (!from.is_none()) options.from = pointArg(from, "from_");
        options.goal_tries = goal_tries;
        std::vector<planning::FrontierRegion> regions;
        {
          py::gil_scoped_release release;
          const auto lock = g.reading();
          regions = planning::findFrontiers(g.map, options);
        }
        py::list out;
        for (const planning::FrontierRegion& r : regions) {
          py::dict d;
          d["length"] = r.length_m;
          d["cells"] = r.cells;
          d["centroid"] = py::make_tuple(r.centroid.x(), r.centroid.y());
          d["bounds"] = boxTuple(r.bounds);
          d["has_goal"] = r.has_goal;
          d["reachable"] = r.reachable;
          d["goal"] = r.has_goal ? py::object(poseTuple(r.goal)) : py::none();
          d["path_length"] = r.path_length_m;
          out.append(d);
        }
        return out;
      },
      py::kw_only(), py::arg("radius") = planning::FrontierOptions{}.radius, py::arg("min_length") = 0.0,
      py::arg("from_") = py::none(), py::arg("goal_tries") = planning::FrontierOptions{}.goal_tries,
      "The borders between free and unknown space, as dicts (length, cells, centroid, bounds, has_goal,\n"
      "reachable, goal, path_length); with from_, each goal is planned to from there.");
  m.def(
      "explore",
      [](const sim::World& world, G& g, double max_time, double min_frontier, double lookahead, double turn_in_place,
         double speed_gain, double turn_gain, double corner_cut, double remnant_length, double remnant_unknown_area,
         double remnant_reach, bool remnant_without_room, bool retry_narrow_goals, double narrow_goal_unknown_area,
         std::size_t reverse_probe, bool rule_out_unreached_goals) {
        explore::ExploreOptions options;
        options.retry_narrow_goals = retry_narrow_goals;
        options.narrow_goal_unknown_area = narrow_goal_unknown_area;
        options.reverse_probe = reverse_probe;
        options.rule_out_unreached_goals = rule_out_unreached_goals;
        options.remnant_without_room = remnant_without_room;
        options.max_time = max_time;
        options.min_frontier = min_frontier;
        if (!(lookahead >= 0.0 && lookahead <= sim::limits::kMaxLookahead)) {
          throw ValueError("lookahead: expected a distance in [0, " + shortestNumber(sim::limits::kMaxLookahead) +
                           "] m, got " + shortestNumber(lookahead));
        }
        options.follow_lookahead = lookahead;
        if (!(turn_in_place > 0.0 && turn_in_place <= sim::limits::kMaxTurnInPlace)) {
          throw ValueError("turn_in_place: expected an angle in (0, pi] radians, got " + shortestNumber(turn_in_place));
        }
        options.follow_turn_in_place = turn_in_place;
        for (const auto& [name, gain] : {std::pair{"speed_gain", speed_gain}, std::pair{"turn_gain", turn_gain}}) {
          if (!sim::limits::isFollowerGain(gain)) {
            throw ValueError(std::string(name) + ": expected a gain in (0, " + shortestNumber(sim::limits::kMaxFollowerGain) +
                             "] 1/s, got " + shortestNumber(gain));
          }
        }
        options.follow_speed_gain = speed_gain;
        options.follow_turn_gain = turn_gain;
        if (!(corner_cut >= 0.0 && corner_cut <= sim::limits::kMaxCornerCut)) {
          throw ValueError("corner_cut: expected a distance in [0, " + shortestNumber(sim::limits::kMaxCornerCut) +
                           "] m, got " + shortestNumber(corner_cut));
        }
        options.follow_corner_cut = corner_cut;
        options.remnant_length = remnant_length;
        options.remnant_unknown_area = remnant_unknown_area;
        options.remnant_reach = remnant_reach;
        if (const std::string problem = explore::remnantOptionsProblem(options); !problem.empty()) {
          throw ValueError(problem);
        }
        explore::ExploreResult result;
        {
          py::gil_scoped_release release;
          const auto lock = g.writing();
          result = explore::explore(world, g.map, options);
        }
        py::dict d;
        d["finished"] = result.finished;
        d["coverage"] = result.coverage;
        d["collisions"] = result.collisions;
        d["path_length"] = result.path_length_m;
        d["sim_time"] = result.sim_time_s;
        d["goals"] = result.goals;
        d["replans"] = result.replans;
        d["scans"] = result.scans;
        d["coverage_over_time"] = result.coverage_over_time;
        d["trail"] = pointsArray(result.trail);
        d["searches"] = result.plans;
        d["expanded"] = result.expanded;
        d["searches_ruled_out"] = result.plans_ruled_out;
        d["bare_radius_goals"] = result.bare_radius_goals;
        return d;
      },
      py::arg("world"), py::arg("grid"), py::kw_only(), py::arg("max_time") = explore::ExploreOptions{}.max_time,
      py::arg("min_frontier") = explore::ExploreOptions{}.min_frontier,
      py::arg("lookahead") = explore::ExploreOptions{}.follow_lookahead,
      py::arg("turn_in_place") = explore::ExploreOptions{}.follow_turn_in_place,
      py::arg("speed_gain") = explore::ExploreOptions{}.follow_speed_gain,
      py::arg("turn_gain") = explore::ExploreOptions{}.follow_turn_gain,
      py::arg("corner_cut") = explore::ExploreOptions{}.follow_corner_cut,
      py::arg("remnant_length") = explore::ExploreOptions{}.remnant_length,
      py::arg("remnant_unknown_area") = explore::ExploreOptions{}.remnant_unknown_area,
      py::arg("remnant_reach") = explore::ExploreOptions{}.remnant_reach,
      py::arg("remnant_without_room") = explore::ExploreOptions{}.remnant_without_room,
      py::arg("retry_narrow_goals") = explore::ExploreOptions{}.retry_narrow_goals,
      py::arg("narrow_goal_unknown_area") = explore::ExploreOptions{}.narrow_goal_unknown_area,
      py::arg("reverse_probe") = explore::ExploreOptions{}.reverse_probe,
      py::arg("rule_out_unreached_goals") = explore::ExploreOptions{}.rule_out_unreached_goals,
      "Lets the robot map 'world' by itself into 'grid' (frontier goals planned and driven on the tree).\n"
      "lookahead: the follower steers for the point this far (m) ahead on the path's segment (0: for each waypoint).\n"
      "turn_in_place: it turns on the spot while its heading is more than this (radians, at most pi) off.\n"
      "speed_gain, turn_gain: it drives at speed_gain x distance to the waypoint and turns at turn_gain x\n"
      "heading error (1/s), within the robot's limits.\n"
      "corner_cut: it keeps moving through the path's corners on arcs at most this far (m) inside them (0: stops).\n"
      "remnant_length, remnant_unknown_area, remnant_reach: a border shorter than remnant_length (m) with less\n"
      "than remnant_unknown_area (m^2) unknown within remnant_reach (m), once the robot looked for a goal from\n"
      "within remnant_reach of it, is not chosen again (remnant_length=0: off).\n"
      "remnant_without_room: nor is such a short border with no unknown cell within remnant_reach that\n"
      "has room for the robot (clear of every known obstacle by its planning radius).\n"
      "retry_narrow_goals: when nothing else is reachable, plan with the bare radius to the goals no margin\n"
      "reached earlier (doors a few cm wider than the robot), with at least narrow_goal_unknown_area (m^2)\n"
      "unknown within remnant_reach of them.\n"
      "reverse_probe: each search first searches this many nodes from the goal's side (0: off), so a goal\n"
      "in a pocket the robot cannot reach costs the pocket. rule_out_unreached_goals: within one choice of\n"
      "goal, goals outside what a failed search reached are unreachable without a search (same answers).\n"
      "Returns a dict: finished, coverage, collisions, path_length, sim_time, goals, replans, scans,\n"
      "coverage_over_time, trail (N x 2, the true path: a point every 0.1 m), searches, expanded,\n"
      "searches_ruled_out, bare_radius_goals (goals planned to with the bare radius, none being reachable\n"
      "with the margin).");
}

}  // namespace

void bindSim(py::module_& m) {
  bindWorld(m);
  bindPlanning<9>(m);
  bindPlanning<4>(m);
}

}  // namespace agm::python
