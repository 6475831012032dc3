// Scan-to-map matching in Python: match_scan on any map, and PoseTracker (predict by odometry,
// match, return the pose to insert the scan at), as agm::matching does in C++.

#include "bindings.hpp"

#include "agm/matching/pose_tracker.hpp"
#include "agm/matching/scan_matcher.hpp"

#include <cmath>
#include <optional>
#include <string>

namespace agm::python {
namespace {

MatchOptions matchOptions(double linear_window, double angular_window, double translation_penalty,
                          double rotation_penalty, std::size_t max_points, bool refine, const std::string& score,
                          double min_information) {
  MatchOptions options;
  const std::optional<MatchValue> value = matchValueNamed(score);
  if (!value) throw ValueError("score: expected 'evidence' or 'probability', got '" + score + "'");
  if (!(min_information >= 0.0 && std::isfinite(min_information))) {
    throw ValueError("min_information: expected a number >= 0, got " + shortestNumber(min_information));
  }
  options.value = *value;
  options.min_information = min_information;
  options.linear_window = linear_window;
  options.angular_window = angular_window;
  options.translation_penalty = translation_penalty;
  options.rotation_penalty = rotation_penalty;
  options.max_points = max_points;
  options.refine = refine;
  // The keyword arguments are MatchOptions' fields by name.
  if (const std::string problem = matchOptionsProblem(options); !problem.empty()) throw ValueError(problem);
  return options;
}

py::dict resultDict(const MatchResult& r) {
  py::dict d;
  d["pose"] = poseTuple(r.pose);
  d["found"] = r.found;
  d["score"] = r.score;
  d["refined_score"] = r.refined_score;
  d["iterations"] = r.iterations;
  d["candidates"] = r.candidates;
  d["points"] = r.points;
  d["information"] = py::make_tuple(r.information[0], r.information[1], r.information[2]);
  d["degenerate_directions"] = r.degenerate_directions;
  return d;
}

// The keyword arguments of MatchOptions, with its defaults.
#define AGM_MATCH_ARGS                                                                               \
  py::arg("linear_window") = MatchOptions{}.linear_window,                                          \
      py::arg("angular_window") = MatchOptions{}.angular_window,                                    \
      py::arg("translation_penalty") = MatchOptions{}.translation_penalty,                          \
      py::arg("rotation_penalty") = MatchOptions{}.rotation_penalty,                                \
      py::arg("max_points") = MatchOptions{}.max_points, py::arg("refine") = MatchOptions{}.refine, \
      py::arg("score") = "evidence", py::arg("min_information") = MatchOptions{}.min_information

template <class Map>
void bindMatchScan(py::module_& m) {
  using G = Grid<Map>;
  classOf<Map>(m).def(
      "match_scan",
      [](const G& g, const LaserScan& scan, const py::object& guess_object, double linear_window,
         double angular_window, double translation_penalty, double rotation_penalty, std::size_t max_points,
         bool refine, const std::string& score, double min_information) {
        const Pose2D guess = poseArg(guess_object, "guess");
        const MatchOptions options = matchOptions(linear_window, angular_window, translation_penalty, rotation_penalty,
                                                  max_points, refine, score, min_information);
        MatchResult result;
        {
          py::gil_scoped_release release;
          const auto lock = g.reading();
          result = matchScan(g.map, scan, guess, options);
        }
        return resultDict(result);
      },
      py::arg("scan"), py::arg("guess"), py::kw_only(), AGM_MATCH_ARGS,
      "Matches an agm.LaserScan against the map around the robot pose 'guess' (x, y, theta): branch\n"
      "and bound over the window, then Gauss-Newton; directions the scan constrains less than\n"
      "min_information keep the guess. score: 'evidence' (a cell of probability p scores max(0, 2p - 1))\n"
      "or 'probability' (p). A dict: pose, found, score, refined_score, information (the eigenvalues),\n"
      "degenerate_directions, ...");
}

// PoseTracker::track for a map type, as an overload of the Python method.
template <class Map>
void addTrack(py::class_<PoseTracker>& cls) {
  cls.def(
      "track",
      [](PoseTracker& tracker, const Grid<Map>& g, const LaserScan& scan, const py::object& odometry_object) {
        const Pose2D odometry = poseArg(odometry_object, "odometry");
        Pose2D pose;
        {
          py::gil_scoped_release release;
          const auto lock = g.reading();
          pose = tracker.track(g.map, scan, odometry);
        }
        return poseTuple(pose);
      },
      py::arg("grid"), py::arg("scan"), py::arg("odometry"),
      "The pose to insert 'scan' at: the previous tracked pose moved by the odometry increment, then\n"
      "matched against 'grid' (the first scan: its odometry pose).");
}

}  // namespace

void bindMatching(py::module_& m) {
  bindMatchScan<AdaptiveGrid<9>>(m);
  bindMatchScan<AdaptiveGrid<4>>(m);
  bindMatchScan<UniformGrid>(m);
  py::class_<PoseTracker> tracker(m, "PoseTracker", "Positioning while mapping (agm::PoseTracker).");
  tracker.def(py::init([](double linear_window, double angular_window, double translation_penalty,
                          double rotation_penalty, std::size_t max_points, bool refine, const std::string& score,
                          double min_information, const py::object& map_update, double steady_margin,
                          bool point_refine, std::size_t point_voxel_cap, double window_growth) {
                if (!std::isfinite(steady_margin) || steady_margin < 0.0) {
                  throw ValueError("steady_margin: expected a finite score margin >= 0, got " + shortestNumber(steady_margin));
                }
                MatchOptions options = matchOptions(linear_window, angular_window, translation_penalty,
                                                    rotation_penalty, max_points, refine, score, min_information);
                options.points.enabled = point_refine;
                options.points.max_voxel_points = point_voxel_cap;
                options.kept_window_growth = windowGrowthArg(window_growth);
                return PoseTracker(options, mapUpdateArg(map_update), steady_margin);
              }),
              py::kw_only(), AGM_MATCH_ARGS, py::arg("map_update") = defaultMapUpdateArg(),
              py::arg("steady_margin") = kSteadyPredictionMargin, py::arg("point_refine") = MatchOptions{}.points.enabled,
              py::arg("point_voxel_cap") = MatchOptions{}.points.max_voxel_points,
              py::arg("window_growth") = MatchOptions{}.kept_window_growth,
              "map_update: (metres, degrees[, share]), by default (0.4, 15, 0.01), or None (every scan goes into\n"
              "the map tracked against): map_update_due then says which scans to insert into the map passed\n"
              "to track().\n"
              "Track against a map of your own inserted with miss_probability=agm.TRACKING_MISS_PROBABILITY\n"
              "(0.49): with the default 0.4 the walls a lidar grazes erode and the pose lags along aisles.\n"
              "steady_margin: how much better the match from the constant-velocity prediction must score than\n"
              "the odometry's to be taken (agm.STEADY_PREDICTION_MARGIN, 0.1).\n"
              "point_refine: after the grid match, fit the scan's points to the lines of the points of the\n"
              "scans tracked before it (default True; README.md, Positioning).\n"
              "point_voxel_cap: a voxel of those points takes only its first N returns, so later scans\n"
              "(tracked with their drift) no longer move it (default 0: every return).\n"
              "window_growth: after matches that kept a direction (an aisle), the search window widens to\n"
              "this many metres per square-root metre of the path so tracked, at most 2 m (default 0.3; 0: off).");
  addTrack<AdaptiveGrid<9>>(tracker);
  addTrack<AdaptiveGrid<4>>(tracker);
  addTrack<UniformGrid>(tracker);
  tracker.def_property_readonly("pose", [](const PoseTracker& t) { return poseTuple(t.pose()); });
  tracker.def_property_readonly("scans", &PoseTracker::scans);
  tracker.def_property_readonly("matched", &PoseTracker::matched);
  tracker.def_property_readonly("map_update_due", &PoseTracker::mapUpdateDue);
  tracker.def_property_readonly("last_match", [](const PoseTracker& t) { return resultDict(t.lastMatch()); });
  m.attr("TRACKING_MISS_PROBABILITY") = kTrackingMissProbability;
  m.attr("STEADY_PREDICTION_MARGIN") = kSteadyPredictionMargin;
}

}  // namespace agm::python
