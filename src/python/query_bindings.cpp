// The queries of the maps in Python: classes, log-odds and probabilities of N x 2 arrays of
// points (and of one point), rays, the map as a ROS OccupancyGrid array, and the leaves as a
// structured array. Bulk queries check and convert their input, then run without the GIL.

#include "bindings.hpp"

#include "agm/core/leaf_info.hpp"
#include "agm/core/occupancy.hpp"
#include "agm/sensor/cast_ray.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace agm::python {
namespace {

// The most cells to_numpy() draws: as many as a ROS export (io::kMaxRosPixels).
constexpr std::int64_t kMaxPictureCells = std::int64_t{1} << 28;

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
  // Each side first: the product of 2^34 and 2^30 cells wraps to 0 in 64 bits (and an overflow
  // later in the function let the compiler assume the product fits, whatever type this test used).
  if (width > kMaxPictureCells || height > kMaxPictureCells || width * height > kMaxPictureCells) {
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

// A ray's max_range: finite and >= 0 (ValueError otherwise; 'which' names the ray, or is empty).
bool isMaxRange(double range) { return range >= 0.0 && std::isfinite(range); }
// 'ray': the ray's index when each ray has its own range.
void requireMaxRange(double range, std::optional<py::ssize_t> ray = std::nullopt) {
  if (!isMaxRange(range)) {
    throw ValueError("max_range: expected finite ranges >= 0 in metres, got " + shortestNumber(range) +
                     (ray ? " for ray " + std::to_string(*ray) : std::string()));
  }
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
  if (one_range) {
    requireMaxRange(ranges.empty() ? 0.0 : ranges.front());
  } else {
    for (py::ssize_t i = 0; i < n; ++i) {
      if (!isMaxRange(ranges[static_cast<std::size_t>(i)])) requireMaxRange(ranges[static_cast<std::size_t>(i)], i);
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
void bindQueriesOf(py::module_& m) {
  using G = Grid<Map>;
  auto cls = classOf<Map>(m);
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
    requireMaxRange(max_range);
    CastOptions options;
    options.unknown_is_occupied = unknown_is_occupied;
    const auto hit = [&] {
      const auto lock = g.reading();
      return castRay(g.map, origin, direction, max_range, options);
    }();
    if (!hit) return py::none();
    return py::make_tuple(hit->distance, py::make_tuple(hit->point.x(), hit->point.y()));
  }, py::arg("origin"), py::arg("direction"), py::arg("max_range"), py::kw_only(),
     py::arg("unknown_is_occupied") = false, "(distance, (x, y)) of the first occupied cell, or None.");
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
}

}  // namespace

void bindQueries(py::module_& m) {
  bindQueriesOf<AdaptiveGrid<9>>(m);
  bindQueriesOf<AdaptiveGrid<4>>(m);
  bindQueriesOf<UniformGrid>(m);
}

}  // namespace agm::python
