// NumPy and Python arguments into agm's types, checked first, so that a wrong shape or dtype
// is an error naming the argument and what was expected, never a silent conversion.

#include "bindings.hpp"

#include <cmath>
#include <string>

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

Eigen::Vector2d pointArg(const py::object& object, const char* name) {
  const auto v = numbersArg<2>(object, name, "finite (x, y)");
  return {v[0], v[1]};
}

std::string pathArg(const py::object& object) {
  return py::str(py::module_::import("os").attr("fspath")(object));
}

py::tuple poseTuple(const Pose2D& pose) { return py::make_tuple(pose.x, pose.y, pose.theta); }

}  // namespace agm::python
