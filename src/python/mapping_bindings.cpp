// agm.map_world and agm.map_log: the library's mapping pipeline (agm::mapping), the one
// `agm map` and `agm log` run, returning the built maps as Python map objects and Table 1's
// rows, and with out_dir writing the CLI's output set.

#include "agm/io/carmen_log.hpp"
#include "agm/mapping/build_maps.hpp"
#include "agm/mapping/mapping_folder.hpp"
#include "agm/mapping/runs.hpp"
#include "agm/sensor/beam_model.hpp"
#include "agm/sim/world_file.hpp"
#include "bindings.hpp"

#include <pybind11/stl.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace agm::python {
namespace {

mapping::MapRequest requestOf(const std::string& tree, bool compare, const std::string& model, double resolution,
                              bool robot_size, const std::string& pose, const py::object& map_update,
                              const py::object& match_prior, const py::object& tracking_miss, bool point_refine,
                              std::size_t point_voxel_cap, double window_growth) {
  mapping::MapRequest request;
  const std::optional<mapping::MapKind> kind = mapping::parseMapKind(tree);
  if (!kind) throw ValueError("tree: expected '9', '4' or 'uniform', got '" + tree + "'");
  request.kind = *kind;
  request.compare = compare;
  if (model != "beam" && model != "paper") throw ValueError("model: expected 'beam' or 'paper', got '" + model + "'");
  request.model = model == "paper" ? mapping::SensorModelKind::Paper : mapping::SensorModelKind::Beam;
  if (!robot_size && !(resolution > 0.0 && std::isfinite(resolution))) {
    throw ValueError("resolution: expected a positive number of metres, got " + shortestNumber(resolution));
  }
  request.resolution = resolution;
  request.robot_size_rule = robot_size;
  const std::optional<mapping::PoseSource> source = mapping::parsePoseSource(pose);
  if (!source) throw ValueError("pose: expected 'truth', 'odometry', 'matched' or 'graph', got '" + pose + "'");
  request.pose = *source;
  request.tracking_map_update = mapUpdateArg(map_update);
  if (!match_prior.is_none()) {
    const auto prior = nonNegativePairArg(match_prior, "match_prior", "(per m^2, per rad^2)");
    request.tracking_match.translation_penalty = prior[0];
    request.tracking_match.rotation_penalty = prior[1];
  }
  if (tracking_miss.is_none()) {
    request.tracking_miss_probability.reset();
  } else {
    const double p = tracking_miss.cast<double>();
    if (!BeamModel::isMissProbability(p)) {
      throw ValueError("tracking_miss: expected a miss probability in (0, 0.5) or None, got " + shortestNumber(p));
    }
    request.tracking_miss_probability = p;
  }
  request.tracking_match.points.enabled = point_refine;
  request.tracking_match.points.max_voxel_points = point_voxel_cap;
  request.tracking_match.kept_window_growth = windowGrowthArg(window_growth);
  return request;
}

py::dict rowDict(const mapping::MapFigures& row) {
  py::dict d;
  d["label"] = row.label;
  d["memory_bytes"] = row.memory_bytes;
  d["file_bytes"] = row.file_bytes ? py::cast(*row.file_bytes) : py::none();
  d["ml_file_bytes"] = row.ml_file_bytes ? py::cast(*row.ml_file_bytes) : py::none();
  d["nodes"] = row.nodes ? py::cast(*row.nodes) : py::none();
  d["leaves"] = row.leaves ? py::cast(*row.leaves) : py::none();
  d["depth"] = row.depth ? py::cast(*row.depth) : py::none();
  d["build_seconds"] = row.build_seconds;
  d["agreement"] = row.agreement ? py::cast(*row.agreement) : py::none();
  return d;
}

template <class Map>
py::object gridObject(std::optional<Map>& map) {
  if (!map) return py::none();
  return py::cast(new Grid<Map>(std::move(*map)), py::return_value_policy::take_ownership);
}

// Builds (and with 'out_dir' writes) the maps of 'run' without the GIL, then hands them to Python.
py::dict mapRun(const mapping::MappingRun& run, const mapping::MapRequest& request, const py::object& out_dir) {
  mapping::BuiltMaps maps;
  std::vector<std::string> written;
  std::optional<std::string> folder;
  if (!out_dir.is_none()) folder = pathArg(out_dir);
  {
    py::gil_scoped_release release;
    if (folder) {
      mapping::MappedFolder result = mapping::mapToFolder(run, request, *folder, false);
      maps = std::move(result.maps);
      written = std::move(result.written);
    } else {
      maps = mapping::buildMaps(run, request);
    }
  }
  py::dict result;
  result["scans"] = maps.scans;
  result["beams"] = maps.beams;
  result["seconds"] = maps.end.seconds;
  result["resolution"] = maps.config.resolution;
  result["origin"] = py::make_tuple(maps.config.origin.x(), maps.config.origin.y());
  result["size"] = py::make_tuple(maps.config.size.x(), maps.config.size.y());
  py::list rows;
  for (const mapping::MapFigures& row : maps.rows) rows.append(rowDict(row));
  result["rows"] = rows;
  result["chosen_row"] = maps.chosen_row;
  result["warnings"] = maps.end.warnings;
  result["written"] = written;
  if (maps.pose_error) {
    py::dict error;
    error["rms_position_m"] = maps.pose_error->position_m;
    error["rms_heading_deg"] = maps.pose_error->heading_deg;
    error["truth_map_agreement"] = maps.truth_agreement ? py::cast(*maps.truth_agreement) : py::none();
    result["pose_error"] = error;
  } else {
    result["pose_error"] = py::none();
  }
  if (maps.graph) {
    py::dict graph;
    graph["keyframes"] = maps.graph->keyframes;
    graph["loops"] = maps.graph->loops;
    graph["seconds"] = maps.graph->seconds;
    result["pose_graph"] = graph;
  } else {
    result["pose_graph"] = py::none();
  }
  py::dict built;
  built["uniform"] = gridObject(maps.uniform);
  built["9"] = gridObject(maps.tree9);
  built["4"] = gridObject(maps.tree4);
  result["maps"] = built;
  return result;
}

// odometry=: a preset's name ('paper', 'default', 'none'), or None for the input's own.
std::optional<sim::OdometryNoise> odometryArg(const py::object& odometry) {
  if (odometry.is_none()) return std::nullopt;
  const std::string name = odometry.cast<std::string>();
  std::optional<sim::OdometryNoise> noise = sim::OdometryNoise::preset(name);
  if (!noise) {
    std::string names;
    for (const std::string_view preset : sim::OdometryNoise::kPresetNames) names += "'" + std::string(preset) + "', ";
    throw ValueError("odometry: expected " + names.substr(0, names.size() - 2) + " or None, got '" + name + "'");
  }
  return noise;
}

// seed=: a whole number that fits 64 bits, or None for the world's own.
std::optional<std::uint64_t> seedArg(const py::object& seed) {
  if (seed.is_none()) return std::nullopt;
  if (!py::isinstance<py::int_>(seed) || py::isinstance<py::bool_>(seed)) {
    throw TypeError("seed: expected an int or None, got " + std::string(py::str(py::type::of(seed).attr("__name__"))));
  }
  const unsigned long long value = PyLong_AsUnsignedLongLong(seed.ptr());
  if (PyErr_Occurred()) {
    PyErr_Clear();
    throw ValueError("seed: expected a whole number from 0 to " +
                     std::to_string(std::numeric_limits<std::uint64_t>::max()) + ", got " + std::string(py::str(seed)));
  }
  return static_cast<std::uint64_t>(value);
}

}  // namespace

void bindMapping(py::module_& m) {
  m.def(
      "map_world",
      [](const py::object& world, const std::string& tree, bool compare, const std::string& model, double resolution,
         bool robot_size, const std::string& pose, const py::object& map_update,
         const py::object& match_prior, const py::object& tracking_miss, const py::object& odometry,
         const py::object& seed, const py::object& out_dir, bool point_refine, std::size_t point_voxel_cap,
         double window_growth) {
        const mapping::MapRequest request = requestOf(tree, compare, model, resolution, robot_size, pose, map_update,
                                                      match_prior, tracking_miss, point_refine, point_voxel_cap,
                                                      window_growth);
        const std::optional<sim::OdometryNoise> noise = odometryArg(odometry);
        const std::optional<std::uint64_t> world_seed = seedArg(seed);
        const std::string path = pathArg(world);
        mapping::MappingRun run;
        {
          py::gil_scoped_release release;
          sim::World loaded = sim::loadWorld(path);
          if (noise) loaded.odometry = *noise;
          if (world_seed) loaded.seed = *world_seed;
          run = mapping::simulatedRun(std::move(loaded), path);
        }
        return mapRun(run, request, out_dir);
      },
      py::arg("world"), py::arg("tree") = "9", py::arg("compare") = false, py::arg("model") = "beam",
      py::arg("resolution") = 0.05, py::arg("robot_size") = false, py::arg("pose") = "truth",
      py::arg("map_update") = defaultMapUpdateArg(), py::arg("match_prior") = py::none(), py::arg("tracking_miss") = kTrackingMissProbability,
      py::arg("odometry") = py::none(), py::arg("seed") = py::none(), py::arg("out_dir") = py::none(),
      py::arg("point_refine") = MatchOptions{}.points.enabled,
      py::arg("point_voxel_cap") = MatchOptions{}.points.max_voxel_points,
      py::arg("window_growth") = MatchOptions{}.kept_window_growth,
      "Simulates the world file and maps every scan as it is produced, as `agm map` does (no-returns "
      "cleared to the lidar's range_max). Returns a dict: scans, beams, seconds, resolution, origin, size, "
      "rows (Table 1's figures per map), chosen_row, pose_error, pose_graph, warnings, written, and maps {'uniform', "
      "'9', '4'}: the built maps (None for kinds not built; trees compacted). map_update (metres, degrees[, share]) "
      "is --map-update: with pose 'matched' or 'graph', match against a tracking map that takes a scan "
      "only after that much motion (or when that share of its points is in unknown cells; default "
      "(0.4, 15, 0.01), None: every scan); match_prior (per m^2, per rad^2) is --match-prior; tracking_miss (a miss "
      "probability in (0, 0.5), default 0.49, or None: against the map itself) is --tracking-miss; point_refine "
      "(default True) is --point-refine on|off; point_voxel_cap (default 0) is --point-voxel-cap; window_growth "
      "(default 0.3) is --match-window-growth; odometry "
      "('paper', 'default', 'none') is --odometry and seed (an int) --seed. With out_dir, also writes "
      "map.agm, the pictures, summary.json and poses.csv there, all or nothing.");
  m.def(
      "map_log",
      [](const py::object& log, double margin, const std::string& tree, bool compare, const std::string& model,
         double resolution, bool robot_size, const std::string& pose, const py::object& map_update,
         const py::object& match_prior, const py::object& tracking_miss, const py::object& odometry,
         std::uint64_t odometry_seed, const py::object& out_dir, bool point_refine, std::size_t point_voxel_cap,
         double window_growth) {
        const mapping::MapRequest request = requestOf(tree, compare, model, resolution, robot_size, pose, map_update,
                                                      match_prior, tracking_miss, point_refine, point_voxel_cap,
                                                      window_growth);
        if (!(margin >= 0.0 && std::isfinite(margin))) {
          throw ValueError("margin: expected a number of metres >= 0, got " + shortestNumber(margin));
        }
        const std::optional<sim::OdometryNoise> noise = odometryArg(odometry);
        const std::string path = pathArg(log);
        mapping::MappingRun run;
        {
          py::gil_scoped_release release;
          run = mapping::logRun(std::make_shared<const io::CarmenLogFile>(path), path, margin);
          if (noise) run = mapping::withSimulatedOdometry(std::move(run), *noise, sim::RobotConfig().wheel_base, odometry_seed);
        }
        return mapRun(run, request, out_dir);
      },
      py::arg("log"), py::arg("margin") = 10.0, py::arg("tree") = "9", py::arg("compare") = false,
      py::arg("model") = "beam", py::arg("resolution") = 0.05, py::arg("robot_size") = false,
      py::arg("pose") = "truth", py::arg("map_update") = defaultMapUpdateArg(), py::arg("match_prior") = py::none(),
      py::arg("tracking_miss") = kTrackingMissProbability, py::arg("odometry") = py::none(),
      py::arg("odometry_seed") = 1, py::arg("out_dir") = py::none(), py::arg("point_refine") = MatchOptions{}.points.enabled,
      py::arg("point_voxel_cap") = MatchOptions{}.points.max_voxel_points,
      py::arg("window_growth") = MatchOptions{}.kept_window_growth,
      "Maps a CARMEN log as `agm log` does (the poses' box plus 'margin' metres, no-returns skipped). "
      "odometry ('paper', 'default', 'none') is --odometry: the log's poses taken as the truth, the odometry "
      "simulated along them with odometry_seed, and pose_error reported. Returns the dict map_world returns.");
}

}  // namespace agm::python
