// The plain types of the Python module: Occupancy, InsertStats, LaserScan and ScanRecord.

#include "bindings.hpp"

#include "agm/core/occupancy.hpp"
#include "agm/sensor/laser_scan.hpp"

#include <string>

namespace agm::python {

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

}  // namespace agm::python
