// The maps in Python: AdaptiveGrid9, AdaptiveGrid4 and UniformGrid, made from GridConfig's
// fields as keyword arguments, and their updates (scans, point clouds, rays, set). One template
// binds all three, as one ScanInserter serves all three in C++; query_bindings.cpp adds the
// queries.

#include "bindings.hpp"

#include "agm/core/grid_config.hpp"
#include "agm/sensor/laser_scan.hpp"
#include "agm/sensor/paper_model.hpp"

#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace agm::python {
namespace {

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
    const Eigen::AlignedBox2d b = [&g] {
      const auto lock = g.reading();
      return g.map.bounds();
    }();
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
         double miss_probability, const std::string& model, double paper_epsilon) {
        const Pose2D pose = poseArg(pose_object, "pose");
        const LaserScan scan = scanArg(ranges, angle_min, angle_increment, range_min, range_max, angles, mounting);
        if (model == "paper") {
          InsertOptions options;
          options.no_return_free_length = no_return_free_length;
          ScanInserter<PaperModel> inserter(PaperModel(paper_epsilon), options);
          py::gil_scoped_release release;
          const auto lock = g.writing();
          return inserter.insertScan(g.map, pose, scan);
        }
        if (model != "beam") throw ValueError("model: expected 'beam' or 'paper', got '" + model + "'");
        py::gil_scoped_release release;
        return withInserter(g, hit_probability, miss_probability, no_return_free_length,
                            [&](ScanInserter<BeamModel>& inserter) { return inserter.insertScan(g.map, pose, scan); });
      },
      py::arg("pose"), py::arg("ranges"), py::kw_only(), py::arg("angle_min") = py::none(),
      py::arg("angle_increment") = py::none(), py::arg("range_min") = py::none(),
      py::arg("range_max") = py::none(), py::arg("angles") = py::none(), py::arg("mounting") = py::none(),
      py::arg("no_return_free_length") = -1.0, py::arg("hit_probability") = kDefaultHitProbability,
      py::arg("miss_probability") = kDefaultMissProbability, py::arg("model") = "beam",
      py::arg("paper_epsilon") = 0.02,
      "Inserts one scan taken at pose (x, y, theta): 'ranges' is a 1-D float32 array (float64 is\n"
      "converted) with sensor_msgs/LaserScan's fields as keywords, or an agm.LaserScan.\n"
      "Each cell changes once per scan. model 'beam' (BeamModel: hit_probability, miss_probability;\n"
      "a hit beats a miss) or 'paper' (PaperModel, the paper's section 3.4: paper_epsilon).\n"
      "Returns InsertStats.");
  cls.def(
      "insert_point_cloud",
      [](G& g, const py::object& origin_object, const py::object& points_object, double hit_probability,
         double miss_probability) {
        const Eigen::Vector2d origin = pointArg(origin_object, "origin");
        const std::vector<Eigen::Vector2d> cloud = pointListArg(points_object, "points");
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
    // Every row checked before any is written, so that a bad row leaves the values as they were
    // (a tree grows to hold the points first, as set() would; growing changes no value).
    std::vector<CellKey> keys(static_cast<std::size_t>(points.shape(0)));
    for (py::ssize_t i = 0; i < points.shape(0); ++i) {
      const Eigen::Vector2d point(p[2 * i], p[2 * i + 1]);
      const auto key = g.map.lattice().tryKeyAt(point);
      // A flat grid's tryGrowToContain is contains().
      if (!key || !g.map.tryGrowToContain(*key)) {
        throw ValueError("points: row " + std::to_string(i) + ", " + Lattice::toString(point) +
                         ", is not a point the map holds or can grow to (it spans " +
                         Lattice::toString(g.map.bounds().min()) + " .. " + Lattice::toString(g.map.bounds().max()) +
                         "); nothing was set");
      }
      keys[static_cast<std::size_t>(i)] = *key;
    }
    for (py::ssize_t i = 0; i < points.shape(0); ++i) {
      const LogOdds value = std::isnan(v[i]) ? LogOdds::unknown() : LogOdds::fromValue(v[i]);
      g.map.set(keys[static_cast<std::size_t>(i)], value);
    }
  }, py::arg("points"), py::arg("values"),
     "Sets the finest cell of each point to a log-odds value (rounded to agm's 1/1024 steps, saturated at +-8191 of them; NaN: unknown).");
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

}  // namespace

void bindGrids(py::module_& m) {
  bindGrid<AdaptiveGrid<9>>(m, "The paper's 9-ary tree (agm::AdaptiveGrid<9>).");
  bindGrid<AdaptiveGrid<4>>(m, "A quadtree (agm::AdaptiveGrid<4>).");
  bindGrid<UniformGrid>(m, "A flat array of finest cells (agm::UniformGrid), the baseline.");
}

}  // namespace agm::python
