// NumPy and Python arguments into agm's types, checked first, so that a wrong shape or dtype
// is an error naming the argument and what was expected. Only float arrays are converted (to
// float64 points, float32 ranges), never integers or strings.

#include "bindings.hpp"

#include "agm/core/angle.hpp"

#include <array>
#include <cmath>
#include <string>
#include <utility>

namespace agm::python {

std::string shapeString(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t i = 0; i < array.ndim(); ++i) {
    if (i > 0) text += ", ";
    text += std::to_string(array.shape(i));
  }
  if (array.ndim() == 1) text += ",";
  return text + ")";
}

namespace {

// 'object' as an ndarray: itself when it is one, else numpy.asarray(object, dtype) (a list).
py::array asArray(const py::object& object, const char* name, const char* expected,
                  const py::dtype& dtype) {
  if (py::isinstance<py::array>(object)) return py::reinterpret_borrow<py::array>(object);
  try {
    return py::module_::import("numpy").attr("asarray")(object, dtype);
  } catch (py::error_already_set&) {
    throw TypeError(std::string(name) + ": expected " + expected + ", got " +
                    std::string(py::str(py::type::handle_of(object).attr("__name__"))));
  }
}

std::string dtypeName(const py::array& array) { return py::str(array.dtype()); }

}  // namespace

py::array_t<double, py::array::c_style | py::array::forcecast> pointsArg(const py::object& object, const char* name) {
  const char* expected = "an N x 2 float64 array";
  const py::array array = asArray(object, name, expected, py::dtype::of<double>());
  if (array.ndim() != 2 || array.shape(1) != 2) {
    throw ValueError(std::string(name) + ": expected " + expected + ", got shape " + shapeString(array));
  }
  if (array.dtype().kind() != 'f') {
    throw TypeError(std::string(name) + ": expected " + expected + ", got dtype " + dtypeName(array));
  }
  // A float64 C-contiguous array is used as it is; anything else is copied once.
  auto converted = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
  if (!converted) throw py::error_already_set();
  return converted;
}

std::vector<Eigen::Vector2d> pointListArg(const py::object& object, const char* name) {
  const auto points = pointsArg(object, name);
  std::vector<Eigen::Vector2d> list(static_cast<std::size_t>(points.shape(0)));
  for (std::size_t i = 0; i < list.size(); ++i) list[i] = {points.data()[2 * i], points.data()[2 * i + 1]};
  return list;
}

py::array_t<float, py::array::c_style | py::array::forcecast> rangesArg(const py::object& object, const char* name) {
  const char* expected = "a 1-D float32 array";
  const py::array array = asArray(object, name, expected, py::dtype::of<float>());
  if (array.ndim() != 1) {
    throw ValueError(std::string(name) + ": expected " + expected + ", got shape " + shapeString(array));
  }
  if (array.dtype().kind() != 'f') {
    throw TypeError(std::string(name) + ": expected " + expected + " (float64 is converted), got dtype " +
                    dtypeName(array));
  }
  auto converted = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(array);
  if (!converted) throw py::error_already_set();
  return converted;
}

namespace {

// The numbers of a sequence of 'count' numbers, or an error naming 'name'.
template <std::size_t Count>
std::array<double, Count> numbersArg(const py::object& object, const char* name, const char* expected) {
  std::array<double, Count> values{};
  bool ok = py::isinstance<py::sequence>(object) && !py::isinstance<py::str>(object) &&
            py::len(object) == Count;
  if (ok) {
    const py::sequence sequence = py::reinterpret_borrow<py::sequence>(object);
    for (std::size_t i = 0; i < Count && ok; ++i) {
      const py::object item = sequence[i];
      try {
        values[i] = item.cast<double>();
      } catch (py::cast_error&) {
        ok = false;
      }
    }
  }
  if (!ok) {
    throw ValueError(std::string(name) + ": expected " + expected + ", got " +
                     std::string(py::repr(object)));
  }
  for (const double v : values) {
    if (!std::isfinite(v)) {
      std::string text = "(";
      for (std::size_t i = 0; i < Count; ++i) text += (i ? ", " : "") + shortestNumber(values[i]);
      throw ValueError(std::string(name) + ": expected " + expected + ", got " + text + ")");
    }
  }
  return values;
}

}  // namespace

Pose2D poseArg(const py::object& object, const char* name) {
  const auto v = numbersArg<3>(object, name, "finite (x, y, theta)");
  return {v[0], v[1], v[2]};
}

std::array<double, 2> nonNegativePairArg(const py::object& object, const char* name, const char* form) {
  const auto v = numbersArg<2>(object, name, (std::string("finite ") + form).c_str());
  if (v[0] < 0.0 || v[1] < 0.0) throw ValueError(std::string(name) + ": expected " + form + ", both >= 0");
  return v;
}

MapUpdateRule mapUpdateArg(const py::object& object) {
  if (object.is_none()) return MapUpdateRule();
  if (py::isinstance<py::sequence>(object) && !py::isinstance<py::str>(object) && py::len(object) == 3) {
    const auto v = numbersArg<3>(object, "map_update", "finite (metres, degrees, share)");
    if (v[0] < 0.0 || v[1] < 0.0 || v[2] < 0.0 || v[2] > 1.0) {
      throw ValueError("map_update: expected (metres, degrees, share), all >= 0, share at most 1");
    }
    return MapUpdateRule{v[0], radians(v[1]), v[2]};
  }
  const auto v = nonNegativePairArg(object, "map_update", "(metres, degrees[, share])");
  return MapUpdateRule{v[0], radians(v[1])};
}

py::tuple defaultMapUpdateArg() {
  return py::make_tuple(kDefaultMapUpdate.distance, kDefaultMapUpdateDegrees, kDefaultMapUpdate.new_space);
}

double windowGrowthArg(double window_growth) {
  if (!(window_growth >= 0.0 && std::isfinite(window_growth))) {
    throw ValueError("window_growth: expected a number >= 0 (metres per square-root metre), got " +
                     shortestNumber(window_growth));
  }
  return window_growth;
}

Eigen::Vector2d pointArg(const py::object& object, const char* name) {
  const auto v = numbersArg<2>(object, name, "finite (x, y)");
  return {v[0], v[1]};
}

std::string pathArg(const py::object& object) {
  // os.fsencode: a str path in the file system's encoding, a bytes path as it is (py::str of a
  // bytes object would be its repr, "b'...'").
  const std::string path = py::bytes(py::module_::import("os").attr("fsencode")(object));
  if (path.find('\0') != std::string::npos) throw ValueError("path: expected no NUL character, got " + std::string(py::repr(object)));
  return path;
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

py::tuple poseTuple(const Pose2D& pose) { return py::make_tuple(pose.x, pose.y, pose.theta); }

}  // namespace agm::python
