#pragma once
// What the binding files share: the grid wrapper each Python map object holds, NumPy input
// checks that name the argument and what was expected, and the functions that add each
// file's bindings to the module.

#include "agm/core/adaptive_grid.hpp"
#include "agm/core/error.hpp"
#include "agm/core/uniform_grid.hpp"
#include "agm/matching/pose_tracker.hpp"
#include "agm/sensor/beam_model.hpp"
#include "agm/sensor/laser_scan.hpp"
#include "agm/sensor/pose2d.hpp"
#include "agm/sensor/scan_inserter.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <limits>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace agm::python {

namespace py = pybind11;

// A map as Python holds it: the map, the scan inserter whose buffers every insert_scan
// reuses (as a C++ caller keeping one ScanInserter does), and a lock. Inserts and bulk queries
// run without the GIL, so two Python threads may reach one map at once: updates take the lock
// exclusively, queries shared. A method that holds the lock never calls into Python.
template <class Map>
struct Grid {
  explicit Grid(Map m) : map(std::move(m)) {}
  Map map;
  ScanInserter<BeamModel> inserter;
  mutable std::shared_mutex mutex;

  // A caller holding the GIL waits for the lock without it: the thread that has the lock (an
  // insert, explore()) runs without the GIL, and the interpreter's other threads go on.
  [[nodiscard]] std::shared_lock<std::shared_mutex> reading() const {
    std::shared_lock lock(mutex, std::try_to_lock);
    if (!lock.owns_lock()) waitFor(lock);
    return lock;
  }
  [[nodiscard]] std::unique_lock<std::shared_mutex> writing() const {
    std::unique_lock lock(mutex, std::try_to_lock);
    if (!lock.owns_lock()) waitFor(lock);
    return lock;
  }

 private:
  template <class Lock>
  static void waitFor(Lock& lock) {
    if (PyGILState_Check()) {
      py::gil_scoped_release release;
      lock.lock();
    } else {
      lock.lock();
    }
  }
};

using Grid9 = Grid<AdaptiveGrid<9>>;
using Grid4 = Grid<AdaptiveGrid<4>>;
using GridU = Grid<UniformGrid>;

// The Python names of the map classes.
template <class Map>
constexpr const char* className();
template <>
constexpr const char* className<AdaptiveGrid<9>>() { return "AdaptiveGrid9"; }
template <>
constexpr const char* className<AdaptiveGrid<4>>() { return "AdaptiveGrid4"; }
template <>
constexpr const char* className<UniformGrid>() { return "UniformGrid"; }

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

template <class Map>
inline constexpr bool kIsTree = !std::is_same_v<Map, UniformGrid>;

// The class object a map type is bound as (by bindGrids), to add methods to it elsewhere.
template <class Map>
py::class_<Grid<Map>> classOf(py::module_& m) {
  return py::reinterpret_borrow<py::class_<Grid<Map>>>(m.attr(className<Map>()));
}

// Raised as Python's ValueError (module.cpp registers the translation): an argument of the
// right type but a wrong value or shape.
class ValueError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// Raised as TypeError: an array of the wrong dtype, an object that is not an array.
class TypeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "(3, 3)", as NumPy prints a shape.
std::string shapeString(const py::array& array);

// 'object' as a C-contiguous N x 2 float64 array (float32 is converted; a list is read as
// float64). Throws TypeError/ValueError: "points: expected an N x 2 float64 array, got shape
// (3, 3)".
py::array_t<double, py::array::c_style | py::array::forcecast> pointsArg(const py::object& object, const char* name);
// pointsArg's rows as points. Throws as pointsArg.
std::vector<Eigen::Vector2d> pointListArg(const py::object& object, const char* name);
// 'object' as a C-contiguous 1-D float32 array (float64 is converted). Throws as pointsArg.
py::array_t<float, py::array::c_style | py::array::forcecast> rangesArg(const py::object& object, const char* name);
// A pose (x, y, theta) from any sequence of three numbers; throws ValueError naming 'name'
// when it is not three finite numbers.
Pose2D poseArg(const py::object& object, const char* name);
// A tracking map's update rule from None (every scan) or (metres, degrees[, share]), all >= 0,
// share at most 1; throws ValueError naming 'map_update' otherwise.
MapUpdateRule mapUpdateArg(const py::object& object);
// kDefaultMapUpdate as mapUpdateArg takes it, (metres, degrees, share): map_update's default.
py::tuple defaultMapUpdateArg();
// MatchOptions::kept_window_growth from 'window_growth' (finite, >= 0); throws ValueError naming it
// otherwise.
double windowGrowthArg(double window_growth);
// Two numbers, both finite and >= 0 ('form' names them, e.g. "(metres, degrees)"); throws
// ValueError naming 'name' otherwise.
std::array<double, 2> nonNegativePairArg(const py::object& object, const char* name, const char* form);
// A point (x, y); same rules.
Eigen::Vector2d pointArg(const py::object& object, const char* name);
// A file path from a str, bytes or an os.PathLike (ValueError for one with a NUL character).
std::string pathArg(const py::object& object);

// The scan of insert_scan's (and LaserScan's) arguments: 'ranges' an agm.LaserScan (the other
// arguments None), or the readings with LaserScan's fields.
LaserScan scanArg(const py::object& ranges, const py::object& angle_min, const py::object& angle_increment,
                  const py::object& range_min, const py::object& range_max, const py::object& angles,
                  const py::object& mounting);

// The pose as a Python tuple (x, y, theta).
py::tuple poseTuple(const Pose2D& pose);

// Each file's part of the module.
void bindScanTypes(py::module_& m);
void bindGrids(py::module_& m);
void bindQueries(py::module_& m);
void bindMatching(py::module_& m);
void bindIo(py::module_& m);
void bindSim(py::module_& m);
void bindMapping(py::module_& m);
void bindBench(py::module_& m);

}  // namespace agm::python
