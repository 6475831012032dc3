// Loops that run entirely in C++, for bench/python_bench.py to time beside the same work
// driven from Python. Not part of the API: the names start with '_bench'.

#include "bindings.hpp"

#include "agm/sensor/laser_scan.hpp"

#include <pybind11/stl.h>

#include <ctime>
#include <string>
#include <vector>

namespace agm::python {
namespace {

// CPU seconds of this process (what Python's time.process_time() reads).
double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

template <class Map>
void bindFor(py::module_& m) {
  using G = Grid<Map>;
  m.def(
      "_bench_insert_log",
      [](G& g, const std::vector<ScanRecord>& records) {
        // The records are copied in first (by the argument conversion), outside the timing.
        py::gil_scoped_release release;
        const auto lock = g.writing();
        ScanInserter<BeamModel> inserter;
        const double start = cpuSeconds();
        for (const ScanRecord& r : records) inserter.insertScan(g.map, r.true_pose, r.scan);
        return cpuSeconds() - start;
      },
      py::arg("grid"), py::arg("records"),
      "Inserts every record's scan at its true pose in a C++ loop; returns the loop's CPU seconds.");
  m.def(
      "_bench_occupancy",
      [](const G& g, const py::object& points_object) {
        const std::vector<Eigen::Vector2d> copy = pointListArg(points_object, "points");
        py::gil_scoped_release release;
        const auto lock = g.reading();
        std::vector<std::uint8_t> out(copy.size());
        const double start = cpuSeconds();
        for (std::size_t i = 0; i < copy.size(); ++i) out[i] = static_cast<std::uint8_t>(g.map.occupancy(copy[i]));
        const double seconds = cpuSeconds() - start;
        std::size_t occupied = 0;
        for (const std::uint8_t v : out) occupied += v == static_cast<std::uint8_t>(Occupancy::Occupied);
        return std::make_pair(seconds, occupied);
      },
      py::arg("grid"), py::arg("points"),
      "map.occupancy(point) for every row in a C++ loop: (CPU seconds, occupied count).");
}

}  // namespace

void bindBench(py::module_& m) {
  bindFor<AdaptiveGrid<9>>(m);
  bindFor<AdaptiveGrid<4>>(m);
  bindFor<UniformGrid>(m);
}

}  // namespace agm::python
