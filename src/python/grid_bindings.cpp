// The maps in Python: AdaptiveGrid9, AdaptiveGrid4 and UniformGrid, made from GridConfig's
// fields as keyword arguments, with the scan inserter and vectorised queries. One template
// binds all three, as one ScanInserter serves all three in C++.

#include "bindings.hpp"

#include "agm/core/grid_config.hpp"
#include "agm/core/leaf_info.hpp"
#include "agm/core/occupancy.hpp"
#include "agm/sensor/cast_ray.hpp"
#include "agm/sensor/laser_scan.hpp"

#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace agm::python {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The most cells to_numpy() draws: as many as a ROS export (io::kMaxRosPixels).
constexpr std::int64_t kMaxPictureCells = std::int64_t{1} << 28;

template <class Map>
constexpr bool kIsTree = !std::is_same_v<Map, UniformGrid>;

GridConfig makeConfig(const py::object& size, double resolution, const py::object& origin,
                      double robot_size, double clamp_min, double clamp_max, double free_threshold,
                      double occupied_threshold, bool allow_growth, int max_depth,
                      std::size_t max_nodes, double max_extent) {
  GridConfig config;
  const auto read2 = [](const py::object& object, const char* name) {
    if (!py::isinstance<py::sequence>(object) || py::len(object) != 2) {
      throw ValueError(std::string(name) + ": expected (x, y) in metres, got " +
                       std::string(py::repr(object)));
    }
    const py::sequence s = py::reinterpret_borrow<py::sequence>(object);
    return Eigen::Vector2d(s[0].cast<double>(), s[1].cast<double>());
  };
  config.size = read2(size, "size");
  config.origin = read2(origin, "origin");
  config.resolution = resolution;
  config.robot_size = robot_size;
  config.occupancy.clamp_min = clamp_min;
  config.occupancy.clamp_max = clamp_max;
  config.occupancy.free_threshold = free_threshold;
  config.occupancy.occupied_threshold = occupied_threshold;
  config.allow_growth = allow_growth;
  config.max_depth = max_depth;
  config.max_nodes = max_nodes;
  config.max_extent = max_extent;
  return config;  // The map's constructor validates it (agm.Error naming the field).
}

py::dict configDict(const GridConfig& c) {
  py::dict d;
  d["origin"] = py::make_tuple(c.origin.x(), c.origin.y());
  d["size"] = py::make_tuple(c.size.x(), c.size.y());
  d["resolution"] = c.resolution;
  d["robot_size"] = c.robot_size;
  d["clamp_min"] = c.occupancy.clamp_min;
  d["clamp_max"] = c.occupancy.clamp_max;
  d["free_threshold"] = c.occupancy.free_threshold;
  d["occupied_threshold"] = c.occupancy.occupied_threshold;
  d["allow_growth"] = c.allow_growth;
  d["max_depth"] = c.max_depth;
  d["max_nodes"] = c.max_nodes;
  d["max_extent"] = c.max_extent;
  return d;
}

// The scan of insert_scan's arguments: an agm.LaserScan, or the ranges and LaserScan's fields.
LaserScan scanArg(const py::object& ranges, const py::object& angle_min, const py::object& angle_increment,
                  const py::object& range_min, const py::object& range_max, const py::object& angles,
                  const py::object& mounting) {
  if (py::isinstance<LaserScan>(ranges)) {
    for (const auto& [name, value] : {std::pair{"angle_min", &angle_min}, {"angle_increment", &angle_increment},
                                      {"range_min", &range_min}, {"range_max", &range_max},
                                      {"angles", &angles}, {"mounting", &mounting}}) {
      if (!value->is_none()) {
        throw ValueError(std::string(name) + ": expected None when the scan is an agm.LaserScan (it has its own)");
      }
    }
    return ranges.cast<LaserScan>();
  }
  LaserScan scan;
  const auto r = rangesArg(ranges, "ranges");
  scan.ranges.assign(r.data(), r.data() + r.size());
  if (!angles.is_none()) {
    const auto a = rangesArg(angles, "angles");
    if (a.size() != r.size()) {
      throw ValueError("angles: expected one bearing per range (" + std::to_string(r.size()) + "), got " +
                       std::to_string(a.size()));
    }
    scan.angles.assign(a.data(), a.data() + a.size());
  } else if (angle_increment.is_none()) {
    throw ValueError("angle_increment: expected the bearing step in radians (or per-beam angles), got None");
  }
  if (range_max.is_none()) throw ValueError("range_max: expected the no-return range in metres, got None");
  scan.angle_min = angle_min.is_none() ? 0.0 : angle_min.cast<double>();
  scan.angle_increment = angle_increment.is_none() ? 0.0 : angle_increment.cast<double>();
  scan.range_min = range_min.is_none() ? 0.0 : range_min.cast<double>();
  scan.range_max = range_max.cast<double>();
  if (!mounting.is_none()) scan.mounting = poseArg(mounting, "mounting");
  return scan;
}

// The grid's own inserter (buffers reused from call to call) for the default model and
// options, else a fresh one.
template <class Map, class Insert>
InsertStats withInserter(Grid<Map>& grid, double hit, double miss, double no_return_free_length,
                         Insert&& insert) {
  const bool defaults = hit == kDefaultHitProbability && miss == kDefaultMissProbability &&
                        no_return_free_length == grid.inserter.options().no_return_free_length;
  if (defaults) {
    const auto lock = grid.writing();
    return insert(grid.inserter);
  }
  InsertOptions options;
  options.no_return_free_length = no_return_free_length;
  ScanInserter<BeamModel> inserter(BeamModel(hit, miss), options);
  const auto lock = grid.writing();
  return insert(inserter);
}

// One structured record of leaves(), laid out as leafDtype() says.
struct LeafRecord {
  double centre[2];
  double size;
  double value;  // Log-odds; NaN when never observed.
  std::int32_t depth;
  std::uint8_t occupancy;
  std::uint8_t padding[3];
};

py::dtype leafDtype() {
  py::dict spec;
  spec["names"] = py::make_tuple("centre", "size", "value", "depth", "class");
  spec["formats"] = py::make_tuple("(2,)f8", "f8", "f8", "i4", "u1");
  spec["offsets"] = py::make_tuple(offsetof(LeafRecord, centre), offsetof(LeafRecord, size),
                                   offsetof(LeafRecord, value), offsetof(LeafRecord, depth),
                                   offsetof(LeafRecord, occupancy));
  spec["itemsize"] = sizeof(LeafRecord);
  return py::dtype::from_args(spec);
}

// The box argument of to_numpy() and leaves(): ((xmin, ymin), (xmax, ymax)) in metres.
std::optional<Eigen::AlignedBox2d> boxArg(const py::object& object) {
  if (object.is_none()) return std::nullopt;
  const char* expected = "((xmin, ymin), (xmax, ymax)) in metres with xmin < xmax and ymin < ymax";
  if (!py::isinstance<py::sequence>(object) || py::len(object) != 2) {
    throw ValueError(std::string("box: expected ") + expected + ", got " + std::string(py::repr(object)));
  }
  const py::sequence s = py::reinterpret_borrow<py::sequence>(object);
  const Eigen::Vector2d lo = pointArg(s[0], "box[0]"), hi = pointArg(s[1], "box[1]");
  if (!(lo.x() < hi.x() && lo.y() < hi.y())) {
    throw ValueError(std::string("box: expected ") + expected + ", got " + std::string(py::repr(object)));
  }
  return Eigen::AlignedBox2d(lo, hi);
}

// The ROS OccupancyGrid value of a cell: -1 never observed, else round(100 p).
std::int8_t rosValue(LogOdds value) {
  if (value.isUnknown()) return -1;
  return static_cast<std::int8_t>(std::lround(100.0 * value.probability()));
}

template <class Map>
py::array_t<std::int8_t> toNumpy(const Grid<Map>& grid, const py::object& box_object) {
  const Map& map = grid.map;
  const GridConfig& config = map.config();
  const double res = map.resolution();
  // Key window [x0, x1) x [y0, y1) relative to the lattice origin.
  std::int64_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  if (const auto box = boxArg(box_object)) {
    const Eigen::Vector2d lo = (box->min() - config.origin) / res, hi = (box->max() - config.origin) / res;
    const double limit = 1e12;
    if (!(std::abs(lo.x()) < limit && std::abs(lo.y()) < limit && std::abs(hi.x()) < limit &&
          std::abs(hi.y()) < limit)) {
      throw ValueError("box: too far from the map's origin for its cells");
    }
    x0 = static_cast<std::int64_t>(std::floor(lo.x()));
    y0 = static_cast<std::int64_t>(std::floor(lo.y()));
    x1 = static_cast<std::int64_t>(std::ceil(hi.x()));
    y1 = static_cast<std::int64_t>(std::ceil(hi.y()));
  } else {
    x1 = static_cast<std::int64_t>(std::ceil(config.size.x() / res * (1.0 - 1e-12)));
    y1 = static_cast<std::int64_t>(std::ceil(config.size.y() / res * (1.0 - 1e-12)));
  }
  const std::int64_t width = x1 - x0, height = y1 - y0;
  if (width * height > kMaxPictureCells) {
    throw ValueError("box: " + std::to_string(width) + " x " + std::to_string(height) +
                     " cells, more than the " + std::to_string(kMaxPictureCells) + " cells to_numpy() draws");
  }
  py::array_t<std::int8_t> out({static_cast<py::ssize_t>(height), static_cast<py::ssize_t>(width)});
  std::int8_t* data = out.mutable_data();
  {
    py::gil_scoped_release release;
    const auto lock = grid.reading();
    std::fill(data, data + width * height, std::int8_t{-1});
    if constexpr (kIsTree<Map>) {
      const Eigen::AlignedBox2d window(config.origin + res * Eigen::Vector2d(double(x0) + 0.5, double(y0) + 0.5),
                                       config.origin + res * Eigen::Vector2d(double(x1) - 0.5, double(y1) - 0.5));
      map.forEachLeafIn(window, [&](const auto& leaf) {
        if (leaf.value.isUnknown()) return;
        const std::int8_t v = rosValue(leaf.value);
        const std::int64_t lx0 = std::max<std::int64_t>(leaf.min_key.x, x0);
        const std::int64_t ly0 = std::max<std::int64_t>(leaf.min_key.y, y0);
        const std::int64_t lx1 = std::min<std::int64_t>(leaf.min_key.x + leaf.cells, x1);
        const std::int64_t ly1 = std::min<std::int64_t>(leaf.min_key.y + leaf.cells, y1);
        for (std::int64_t y = ly0; y < ly1; ++y) {
          std::fill(data + (y - y0) * width + (lx0 - x0), data + (y - y0) * width + (lx1 - x0), v);
        }
      });
    } else {
      for (std::int64_t y = y0; y < y1; ++y) {
        for (std::int64_t x = x0; x < x1; ++x) {
          if (x < 0 || y < 0 || x >= map.width() || y >= map.height()) continue;
          data[(y - y0) * width + (x - x0)] =
              rosValue(map.logOddsContained(CellKey{static_cast<std::int32_t>(x), static_cast<std::int32_t>(y)}));
        }
      }
    }
  }
  return out;
}

template <class Map>
py::array leaves(const Grid<Map>& grid, const py::object& box_object) {
  std::vector<LeafRecord> records;
  const auto box = boxArg(box_object);
  {
    py::gil_scoped_release release;
    const auto lock = grid.reading();
    const Map& map = grid.map;
    const auto add = [&](const Eigen::AlignedBox2d& square, LogOdds value, int depth) {
      LeafRecord r{};
      r.centre[0] = square.center().x();
      r.centre[1] = square.center().y();
      r.size = square.sizes().x();
      r.value = value.isUnknown() ? kNaN : value.value();
      r.depth = depth;
      r.occupancy = static_cast<std::uint8_t>(map.rules().classify(value));
      records.push_back(r);
    };
    if constexpr (kIsTree<Map>) {
      const auto visit = [&](const auto& leaf) { add(leaf.bounds, leaf.value, leaf.depth()); };
      if (box) {
        map.forEachLeafIn(*box, visit);
      } else {
        map.forEachLeaf(visit);
      }
    } else {
      map.forEachCell([&](CellKey key, LogOdds value) {
        const Eigen::AlignedBox2d square = map.lattice().boxOf(key);
        if (!box || box->intersects(square)) add(square, value, 0);
      });
    }
  }
  py::array out(leafDtype(), std::vector<py::ssize_t>{static_cast<py::ssize_t>(records.size())});
  std::copy(records.begin(), records.end(), static_cast<LeafRecord*>(out.mutable_data()));
  return out;
}

// Applies 'query(map, point)' to every row of 'points' without the GIL.
template <class T, class Map, class Query>
py::array_t<T> bulk(const Grid<Map>& grid, const py::object& points_object, Query query) {
  const auto points = pointsArg(points_object, "points");
  const auto n = points.shape(0);
  py::array_t<T> out(n);
  T* data = out.mutable_data();
  const double* p = points.data();
  {
    py::gil_scoped_release release;
    const auto lock = grid.reading();
    for (py::ssize_t i = 0; i < n; ++i) data[i] = query(grid.map, Eigen::Vector2d(p[2 * i], p[2 * i + 1]));
  }
  return out;
}

template <class Map>
py::tuple castRays(const Grid<Map>& grid, const py::object& origins_object, const py::object& directions_object,
                   const py::object& max_range_object, bool unknown_is_occupied) {
  const auto origins = pointsArg(origins_object, "origins");
  const auto directions = pointsArg(directions_object, "directions");
  const auto n = origins.shape(0);
  if (directions.shape(0) != n) {
    throw ValueError("directions: expected one per origin (" + std::to_string(n) + " x 2), got shape " +
                     shapeString(directions));
  }
  // max_range: one number for every ray, or one per ray.
  std::vector<double> ranges;
  bool one_range = false;
  if (py::isinstance<py::array>(max_range_object) || py::isinstance<py::sequence>(max_range_object)) {
    const auto r = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(max_range_object);
    if (!r || r.ndim() != 1 || r.shape(0) != n) {
      throw ValueError("max_range: expected a number or " + std::to_string(n) + " numbers, got " +
                       std::string(py::repr(max_range_object)));
    }
    ranges.assign(r.data(), r.data() + n);
  } else {
    ranges.assign(static_cast<std::size_t>(n), max_range_object.cast<double>());
    one_range = true;
  }
  for (py::ssize_t i = 0; i < n; ++i) {
    const double r = ranges[static_cast<std::size_t>(i)];
    if (!(r >= 0.0) || !std::isfinite(r)) {
      throw ValueError("max_range: expected finite ranges >= 0 in metres, got " + shortestNumber(r) +
                       (!one_range ? " for ray " + std::to_string(i) : std::string()));
    }
  }
  py::array_t<double> distances(n);
  py::array_t<double> hits({static_cast<py::ssize_t>(n), py::ssize_t{2}});
  double* d = distances.mutable_data();
  double* h = hits.mutable_data();
  const double* o = origins.data();
  const double* v = directions.data();
  {
    py::gil_scoped_release release;
    const auto lock = grid.reading();
    CastOptions options;
    options.unknown_is_occupied = unknown_is_occupied;
    for (py::ssize_t i = 0; i < n; ++i) {
      const auto hit = castRay(grid.map, Eigen::Vector2d(o[2 * i], o[2 * i + 1]),
                               Eigen::Vector2d(v[2 * i], v[2 * i + 1]), ranges[static_cast<std::size_t>(i)], options);
      d[i] = hit ? hit->distance : std::numeric_limits<double>::infinity();
      h[2 * i] = hit ? hit->point.x() : kNaN;
      h[2 * i + 1] = hit ? hit->point.y() : kNaN;
    }
  }
  return py::make_tuple(distances, hits);
}

template <class Map>
void bindGrid(py::module_& m, const char* doc) {
  using G = Grid<Map>;
  py::class_<G> cls(m, className<Map>(), doc);
  cls.def(py::init([](const py::object& size, double resolution, const py::object& origin, double robot_size,
                      double clamp_min, double clamp_max, double free_threshold, double occupied_threshold,
                      bool allow_growth, int max_depth, std::size_t max_nodes, double max_extent) {
            return new G(Map(makeConfig(size, resolution, origin, robot_size, clamp_min, clamp_max,
                                        free_threshold, occupied_threshold, allow_growth, max_depth,
                                        max_nodes, max_extent)));
          }),
          py::kw_only(), py::arg("size") = py::make_tuple(50.0, 50.0), py::arg("resolution") = 0.0,
          py::arg("origin") = py::make_tuple(0.0, 0.0), py::arg("robot_size") = 0.0,
          py::arg("clamp_min") = OccupancyParams{}.clamp_min, py::arg("clamp_max") = OccupancyParams{}.clamp_max,
          py::arg("free_threshold") = OccupancyParams{}.free_threshold,
          py::arg("occupied_threshold") = OccupancyParams{}.occupied_threshold,
          py::arg("allow_growth") = true, py::arg("max_depth") = 0,
          py::arg("max_nodes") = GridConfig{}.max_nodes, py::arg("max_extent") = GridConfig{}.max_extent,
          "A map from GridConfig's fields (metres; resolution 0 takes the paper's rule for robot_size).");

  cls.def_property_readonly("config", [](const G& g) { return configDict(g.map.config()); });
  cls.def_property_readonly("resolution", [](const G& g) { return g.map.resolution(); });
  cls.def_property_readonly("origin", [](const G& g) {
    return py::make_tuple(g.map.config().origin.x(), g.map.config().origin.y());
  });
  cls.def_property_readonly("size", [](const G& g) {
    return py::make_tuple(g.map.config().size.x(), g.map.config().size.y());
  });
  cls.def_property_readonly("bounds", [](const G& g) {
    const auto lock = g.reading();
    const Eigen::AlignedBox2d b = g.map.bounds();
    return py::make_tuple(py::make_tuple(b.min().x(), b.min().y()), py::make_tuple(b.max().x(), b.max().y()));
  }, "The square (tree: its root) or rectangle the map spans, ((xmin, ymin), (xmax, ymax)).");
  cls.def_property_readonly("memory_bytes", [](const G& g) {
    const auto lock = g.reading();
    return g.map.memoryBytes();
  });
  cls.def("clear", [](G& g) {
    const auto lock = g.writing();
    g.map.clear();
  });

  cls.def(
      "insert_scan",
      [](G& g, const py::object& pose_object, const py::object& ranges, const py::object& angle_min,
         const py::object& angle_increment, const py::object& range_min, const py::object& range_max,
         const py::object& angles, const py::object& mounting, double no_return_free_length, double hit_probability,
         double miss_probability) {
        const Pose2D pose = poseArg(pose_object, "pose");
        const LaserScan scan = scanArg(ranges, angle_min, angle_increment, range_min, range_max, angles, mounting);
        py::gil_scoped_release release;
        return withInserter(g, hit_probability, miss_probability, no_return_free_length,
                            [&](ScanInserter<BeamModel>& inserter) { return inserter.insertScan(g.map, pose, scan); });
      },
      py::arg("pose"), py::arg("ranges"), py::kw_only(), py::arg("angle_min") = py::none(),
      py::arg("angle_increment") = py::none(), py::arg("range_min") = py::none(),
      py::arg("range_max") = py::none(), py::arg("angles") = py::none(), py::arg("mounting") = py::none(),
      py::arg("no_return_free_length") = -1.0, py::arg("hit_probability") = kDefaultHitProbability,
      py::arg("miss_probability") = kDefaultMissProbability,
      "Inserts one scan taken at pose (x, y, theta): 'ranges' is a 1-D float32 array (float64 is\n"
      "converted) with sensor_msgs/LaserScan's fields as keywords, or an agm.LaserScan.\n"
      "Each cell changes once per scan, a hit beats a miss (the beam model). Returns InsertStats.");
  cls.def(
      "insert_point_cloud",
      [](G& g, const py::object& origin_object, const py::object& points_object, double hit_probability,
         double miss_probability) {
        const Eigen::Vector2d origin = pointArg(origin_object, "origin");
        const auto points = pointsArg(points_object, "points");
        std::vector<Eigen::Vector2d> cloud(static_cast<std::size_t>(points.shape(0)));
        for (std::size_t i = 0; i < cloud.size(); ++i) cloud[i] = {points.data()[2 * i], points.data()[2 * i + 1]};
        py::gil_scoped_release release;
        return withInserter(g, hit_probability, miss_probability, g.inserter.options().no_return_free_length,
                            [&](ScanInserter<BeamModel>& inserter) { return inserter.insertPointCloud(g.map, origin, cloud); });
      },
      py::arg("origin"), py::arg("points"), py::kw_only(), py::arg("hit_probability") = kDefaultHitProbability,
      py::arg("miss_probability") = kDefaultMissProbability,
      "Each row of the N x 2 'points' is a beam end with a hit seen from 'origin'; one update per cell.");
  cls.def(
      "insert_ray",
      [](G& g, const py::object& origin_object, const py::object& end_object, bool hit) {
        const Eigen::Vector2d origin = pointArg(origin_object, "origin"), end = pointArg(end_object, "end");
        py::gil_scoped_release release;
        const auto lock = g.writing();
        return g.inserter.insertRay(g.map, origin, end, hit);
      },
      py::arg("origin"), py::arg("end"), py::arg("hit") = true);

  cls.def("occupancy", [](const G& g, const py::object& points) {
    return bulk<std::uint8_t>(g, points, [](const Map& map, const Eigen::Vector2d& p) {
      return static_cast<std::uint8_t>(map.occupancy(p));
    });
  }, py::arg("points"), "The class of each row of an N x 2 array: 0 unknown, 1 free, 2 occupied (uint8).");
  cls.def("log_odds", [](const G& g, const py::object& points) {
    return bulk<double>(g, points, [](const Map& map, const Eigen::Vector2d& p) {
      const LogOdds v = map.logOdds(p);
      return v.isUnknown() ? kNaN : v.value();
    });
  }, py::arg("points"), "The log-odds at each row of an N x 2 array; NaN where never observed.");
  cls.def("probability", [](const G& g, const py::object& points) {
    return bulk<double>(g, points, [](const Map& map, const Eigen::Vector2d& p) { return map.probability(p); });
  }, py::arg("points"), "The occupancy probability at each row of an N x 2 array; 0.5 where unknown.");
  // The scalar forms, as in C++ (one point a call, with the GIL held).
  cls.def("occupancy_at", [](const G& g, double x, double y) {
    const auto lock = g.reading();
    return static_cast<int>(g.map.occupancy(Eigen::Vector2d(x, y)));
  }, py::arg("x"), py::arg("y"), "The class at one point: 0 unknown, 1 free, 2 occupied.");
  cls.def("log_odds_at", [](const G& g, double x, double y) {
    const auto lock = g.reading();
    const LogOdds v = g.map.logOdds(Eigen::Vector2d(x, y));
    return v.isUnknown() ? kNaN : v.value();
  }, py::arg("x"), py::arg("y"), "The log-odds at one point; NaN where never observed.");
  cls.def("probability_at", [](const G& g, double x, double y) {
    const auto lock = g.reading();
    return g.map.probability(Eigen::Vector2d(x, y));
  }, py::arg("x"), py::arg("y"));
  cls.def("cast_ray", [](const G& g, const py::object& origin_object, const py::object& direction_object,
                         double max_range, bool unknown_is_occupied) -> py::object {
    const Eigen::Vector2d origin = pointArg(origin_object, "origin");
    const Eigen::Vector2d direction = pointArg(direction_object, "direction");
    CastOptions options;
    options.unknown_is_occupied = unknown_is_occupied;
    const auto lock = g.reading();
    const auto hit = castRay(g.map, origin, direction, max_range, options);
    if (!hit) return py::none();
    return py::make_tuple(hit->distance, py::make_tuple(hit->point.x(), hit->point.y()));
  }, py::arg("origin"), py::arg("direction"), py::arg("max_range"), py::kw_only(),
     py::arg("unknown_is_occupied") = false, "(distance, (x, y)) of the first occupied cell, or None.");
  cls.def("set", [](G& g, const py::object& points_object, const py::object& values_object) {
    const auto points = pointsArg(points_object, "points");
    const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values_object);
    if (!values || values.ndim() != 1 || values.shape(0) != points.shape(0)) {
      throw ValueError("values: expected " + std::to_string(points.shape(0)) +
                       " log-odds (a 1-D float array, NaN for unknown), got " + std::string(py::repr(values_object)));
    }
    const double* p = points.data();
    const double* v = values.data();
    py::gil_scoped_release release;
    const auto lock = g.writing();
    for (py::ssize_t i = 0; i < points.shape(0); ++i) {
      const Eigen::Vector2d point(p[2 * i], p[2 * i + 1]);
      const LogOdds value = std::isnan(v[i]) ? LogOdds::unknown() : LogOdds::fromValue(v[i]);
      g.map.set(g.map.lattice().keyAt(point), value);
    }
  }, py::arg("points"), py::arg("values"),
     "Sets the finest cell of each point to a log-odds value (rounded to agm's 1/1024 steps; NaN: unknown).");
  cls.def("cast_rays", &castRays<Map>, py::arg("origins"), py::arg("directions"), py::arg("max_range"),
          py::kw_only(), py::arg("unknown_is_occupied") = false,
          "The first occupied cell along each ray (rows of two N x 2 arrays; max_range a number or N):\n"
          "returns (distances, points), inf and NaN where a ray hits nothing.");
  cls.def("to_numpy", &toNumpy<Map>, py::arg("box") = py::none(),
          "The map as a ROS OccupancyGrid array (int8, -1 unknown, else round(100 p)), shape (rows, cols),\n"
          "row 0 at the minimum y, one entry a finest cell: over the map's origin .. origin + size, or\n"
          "over the cells that 'box' = ((xmin, ymin), (xmax, ymax)) overlaps.");
  cls.def("leaves", &leaves<Map>, py::arg("box") = py::none(),
          "The leaves (a uniform grid: its cells) as a structured array: centre (2 floats), size,\n"
          "value (log-odds, NaN never observed), depth, class (0 unknown, 1 free, 2 occupied).");

  if constexpr (kIsTree<Map>) {
    cls.def_property_readonly("depth", [](const G& g) {
      const auto lock = g.reading();
      return g.map.depth();
    });
    cls.def_property_readonly("leaf_count", [](const G& g) {
      const auto lock = g.reading();
      return g.map.leafCount();
    });
    cls.def_property_readonly("node_count", [](const G& g) {
      const auto lock = g.reading();
      return g.map.nodeCount();
    });
    cls.def("compact", [](G& g) {
      py::gil_scoped_release release;
      const auto lock = g.writing();
      g.map.compact();
    });
  } else {
    cls.def_property_readonly("width", [](const G& g) { return g.map.width(); });
    cls.def_property_readonly("height", [](const G& g) { return g.map.height(); });
    cls.def_property_readonly("cell_count", [](const G& g) { return g.map.cellCount(); });
  }
  cls.def("__repr__", [](const G& g) {
    const auto lock = g.reading();
    const GridConfig& c = g.map.config();
    return std::string("agm.") + className<Map>() + "(size=(" + shortestNumber(c.size.x()) + ", " +
           shortestNumber(c.size.y()) + "), resolution=" + shortestNumber(c.resolution) + ", origin=(" +
           shortestNumber(c.origin.x()) + ", " + shortestNumber(c.origin.y()) + "))";
  });
}

void bindScanTypes(py::module_& m) {
  py::enum_<Occupancy>(m, "Occupancy")
      .value("UNKNOWN", Occupancy::Unknown)
      .value("FREE", Occupancy::Free)
      .value("OCCUPIED", Occupancy::Occupied);
  m.attr("UNKNOWN") = static_cast<int>(Occupancy::Unknown);
  m.attr("FREE") = static_cast<int>(Occupancy::Free);
  m.attr("OCCUPIED") = static_cast<int>(Occupancy::Occupied);

  py::class_<InsertStats>(m, "InsertStats", "What one insert did (agm::InsertStats).")
      .def_readonly("beams", &InsertStats::beams)
      .def_readonly("beams_used", &InsertStats::beams_used)
      .def_readonly("skipped_invalid", &InsertStats::skipped_invalid)
      .def_readonly("skipped_below_min", &InsertStats::skipped_below_min)
      .def_readonly("skipped_no_return", &InsertStats::skipped_no_return)
      .def_readonly("no_return_cleared", &InsertStats::no_return_cleared)
      .def_readonly("skipped_outside", &InsertStats::skipped_outside)
      .def_readonly("cells_updated", &InsertStats::cells_updated)
      .def_readonly("cell_updates", &InsertStats::cell_updates)
      .def_readonly("ray_steps", &InsertStats::ray_steps)
      .def_readonly("leaves_split", &InsertStats::leaves_split)
      .def_readonly("leaves_merged", &InsertStats::leaves_merged)
      .def("__repr__", [](const InsertStats& s) {
        return "InsertStats(beams=" + std::to_string(s.beams) + ", beams_used=" + std::to_string(s.beams_used) +
               ", cells_updated=" + std::to_string(s.cells_updated) + ")";
      });

  py::class_<LaserScan>(m, "LaserScan", "One sweep of a planar lidar, as sensor_msgs/LaserScan.")
      .def(py::init([](const py::object& ranges, double angle_min, double angle_increment, double range_min,
                       double range_max, const py::object& angles, const py::object& mounting) {
             return scanArg(ranges, py::float_(angle_min), py::float_(angle_increment), py::float_(range_min),
                            py::float_(range_max), angles, mounting);
           }),
           py::arg("ranges"), py::kw_only(), py::arg("angle_min") = 0.0, py::arg("angle_increment") = 0.0,
           py::arg("range_min") = 0.0, py::arg("range_max"), py::arg("angles") = py::none(),
           py::arg("mounting") = py::none())
      .def_readwrite("angle_min", &LaserScan::angle_min)
      .def_readwrite("angle_increment", &LaserScan::angle_increment)
      .def_readwrite("range_min", &LaserScan::range_min)
      .def_readwrite("range_max", &LaserScan::range_max)
      .def_property(
          "ranges", [](const LaserScan& s) { return py::array_t<float>(static_cast<py::ssize_t>(s.ranges.size()), s.ranges.data()); },
          [](LaserScan& s, const py::object& r) {
            const auto a = rangesArg(r, "ranges");
            s.ranges.assign(a.data(), a.data() + a.size());
          }, "A copy of the readings (float32).")
      .def_property(
          "angles", [](const LaserScan& s) { return py::array_t<float>(static_cast<py::ssize_t>(s.angles.size()), s.angles.data()); },
          [](LaserScan& s, const py::object& r) {
            const auto a = rangesArg(r, "angles");
            s.angles.assign(a.data(), a.data() + a.size());
          }, "Per-beam bearings (empty: angle_min + i * angle_increment).")
      .def_property(
          "mounting", [](const LaserScan& s) { return poseTuple(s.mounting); },
          [](LaserScan& s, const py::object& p) { s.mounting = poseArg(p, "mounting"); })
      .def("__len__", &LaserScan::size);

  py::class_<ScanRecord>(m, "ScanRecord", "One scan of a run or a log, with its poses.")
      .def_readonly("time", &ScanRecord::time)
      .def_property_readonly("true_pose", [](const ScanRecord& r) { return poseTuple(r.true_pose); })
      .def_property_readonly("odometry_pose", [](const ScanRecord& r) { return poseTuple(r.odometry_pose); })
      .def_readonly("scan", &ScanRecord::scan);
}

}  // namespace

void bindGrids(py::module_& m) {
  bindScanTypes(m);
  bindGrid<AdaptiveGrid<9>>(m, "The paper's 9-ary tree (agm::AdaptiveGrid<9>).");
  bindGrid<AdaptiveGrid<4>>(m, "A quadtree (agm::AdaptiveGrid<4>).");
  bindGrid<UniformGrid>(m, "A flat array of finest cells (agm::UniformGrid), the baseline.");
}

}  // namespace agm::python
