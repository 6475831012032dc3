// Files in Python: .agm maps (save, load), ROS map_server maps (read into a tree, write one
// out) and CARMEN logs (read into ScanRecords). Every failure is agm.Error with agm's message,
// which names the file.

#include "bindings.hpp"

#include "agm/io/agm_file.hpp"
#include "agm/io/carmen_log.hpp"
#include "agm/io/map_image.hpp"
#include "agm/io/ros_export.hpp"
#include "agm/io/ros_map.hpp"

#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <variant>

namespace agm::python {
namespace {

io::SaveMode modeArg(const std::string& mode) {
  if (mode == "lossless") return io::SaveMode::Lossless;
  if (mode == "max_likelihood") return io::SaveMode::MaxLikelihood;
  throw ValueError("mode: expected 'lossless' or 'max_likelihood', got '" + mode + "'");
}

// The picture of a map as the CLI's 'render' draws it, written as a PNG.
template <class Map>
void renderPng(const Grid<Map>& g, const py::object& path, bool cells, double pixels_per_metre,
               const py::object& box) {
  const std::string file = pathArg(path);
  io::RenderOptions options;
  options.draw_cells = cells;
  options.pixels_per_metre = pixels_per_metre;
  if (!box.is_none()) {
    if (!py::isinstance<py::sequence>(box) || py::len(box) != 2) {
      throw ValueError("box: expected ((xmin, ymin), (xmax, ymax)) in metres, got " + std::string(py::repr(box)));
    }
    const py::sequence corners = py::reinterpret_borrow<py::sequence>(box);
    options.region = Eigen::AlignedBox2d(pointArg(corners[0], "box[0]"), pointArg(corners[1], "box[1]"));
  }
  py::gil_scoped_release release;
  const cv::Mat picture = [&] {
    const auto lock = g.reading();
    if constexpr (kIsTree<Map>) {
      return io::renderMap(g.map, options);
    } else {
      return io::renderUniform(g.map, options);
    }
  }();
  io::writePng(picture, file);
}

template <class Map>
void bindRender(py::module_& m) {
  classOf<Map>(m).def("render", &renderPng<Map>, py::arg("path"), py::kw_only(), py::arg("cells") = false,
                      py::arg("pixels_per_metre") = 0.0, py::arg("box") = py::none(),
                      "Writes the map as a PNG, as 'agm render' draws it: free white, occupied black, unknown\n"
                      "grey, north up; cells=True outlines the leaves; pixels_per_metre 0 is a pixel a cell.");
}

template <int N>
void bindTreeFiles(py::module_& m) {
  using G = Grid<AdaptiveGrid<N>>;
  auto cls = classOf<AdaptiveGrid<N>>(m);
  cls.def(
      "save",
      [](const G& g, const py::object& path, const std::string& mode) {
        const std::string file = pathArg(path);
        const io::SaveMode save_mode = modeArg(mode);
        py::gil_scoped_release release;
        const auto lock = g.reading();
        io::saveMap(g.map, file, save_mode);
      },
      py::arg("path"), py::arg("mode") = "lossless",
      "Writes the map as an .agm file (atomically: the file is complete or untouched).\n"
      "mode 'lossless' keeps every value; 'max_likelihood' only each leaf's class.");
  cls.def_static(
      "load",
      [](const py::object& path) {
        const std::string file = pathArg(path);
        py::gil_scoped_release release;
        return new G(io::loadMapAs<N>(file));
      },
      py::arg("path"), "Reads an .agm file of this branching factor (agm.Error naming the file otherwise).");
  cls.def(
      "write_ros_map",
      [](const G& g, const py::object& out_base) {
        const std::string base = pathArg(out_base);
        py::gil_scoped_release release;
        const auto lock = g.reading();
        io::writeRosMap(io::toRosMap(g.map), base);
      },
      py::arg("out_base"), "Writes OUT_BASE.pgm and OUT_BASE.yaml, a map_server map of the map's a x b.");
}

py::object loadAny(const py::object& path) {
  const std::string file = pathArg(path);
  io::AnyAdaptiveGrid grid = [&] {
    py::gil_scoped_release release;
    return io::loadMap(file);
  }();
  if (auto* g9 = std::get_if<AdaptiveGrid<9>>(&grid)) return py::cast(new Grid9(std::move(*g9)), py::return_value_policy::take_ownership);
  if (auto* g4 = std::get_if<AdaptiveGrid<4>>(&grid)) return py::cast(new Grid4(std::move(*g4)), py::return_value_policy::take_ownership);
  throw Error(file + ": an N = 16 map, which the Python module does not bind (only N = 9 and N = 4)");
}

py::dict carmenLogDict(io::CarmenLog&& log) {
  py::dict d;
  d["path"] = log.path;
  py::list records;
  for (ScanRecord& record : log.records) records.append(py::cast(std::move(record)));
  d["records"] = records;
  d["detected_max_range"] = log.detected_max_range ? py::cast(*log.detected_max_range) : py::none();
  d["range_max"] = log.range_max;
  d["no_return_readings"] = log.no_return_readings;
  d["first_time"] = log.first_time;
  d["last_time"] = log.last_time;
  d["duration"] = log.duration ? py::cast(*log.duration) : py::none();
  d["warnings"] = log.warnings;
  py::dict lines;
  lines["flaser"] = log.lines.flaser;
  lines["robotlaser1"] = log.lines.robotlaser1;
  lines["odom"] = log.lines.odom;
  lines["neff"] = log.lines.neff;
  lines["param"] = log.lines.param;
  lines["comment"] = log.lines.comment;
  lines["blank"] = log.lines.blank;
  lines["other"] = log.lines.other;
  d["lines"] = lines;
  return d;
}

}  // namespace

void bindIo(py::module_& m) {
  bindTreeFiles<9>(m);
  bindTreeFiles<4>(m);
  bindRender<AdaptiveGrid<9>>(m);
  bindRender<AdaptiveGrid<4>>(m);
  bindRender<UniformGrid>(m);
  classOf<UniformGrid>(m)
      .def(
          "save",
          [](const GridU& g, const py::object& path) {
            const std::string file = pathArg(path);
            py::gil_scoped_release release;
            const auto lock = g.reading();
            io::saveUniformGrid(g.map, file);
          },
          py::arg("path"), "Writes the grid as an AGMU file (every cell a float).")
      .def_static(
          "load",
          [](const py::object& path) {
            const std::string file = pathArg(path);
            py::gil_scoped_release release;
            return new GridU(io::loadUniformGrid(file));
          },
          py::arg("path"));

  m.def("load", &loadAny, py::arg("path"),
        "Reads an .agm file into an AdaptiveGrid9 or AdaptiveGrid4, whichever it holds.");

  m.def(
      "read_ros_map",
      [](const py::object& yaml, int branching, double clamp_min, double clamp_max, double free_threshold,
         double occupied_threshold) -> py::object {
        const std::string file = pathArg(yaml);
        OccupancyParams occupancy;
        occupancy.clamp_min = clamp_min;
        occupancy.clamp_max = clamp_max;
        occupancy.free_threshold = free_threshold;
        occupancy.occupied_threshold = occupied_threshold;
        if (branching != 9 && branching != 4) {
          throw ValueError("branching: expected 9 or 4, got " + std::to_string(branching));
        }
        std::unique_ptr<Grid9> g9;
        std::unique_ptr<Grid4> g4;
        {
          py::gil_scoped_release release;
          const io::RosMap ros = io::readRosMap(file);
          if (branching == 9) {
            g9 = std::make_unique<Grid9>(io::fromRosMap<9>(ros, occupancy));
          } else {
            g4 = std::make_unique<Grid4>(io::fromRosMap<4>(ros, occupancy));
          }
        }
        if (g9) return py::cast(std::move(g9));
        return py::cast(std::move(g4));
      },
      py::arg("yaml_path"), py::kw_only(), py::arg("branching") = 9,
      py::arg("clamp_min") = OccupancyParams{}.clamp_min, py::arg("clamp_max") = OccupancyParams{}.clamp_max,
      py::arg("free_threshold") = OccupancyParams{}.free_threshold,
      py::arg("occupied_threshold") = OccupancyParams{}.occupied_threshold,
      "Reads a ROS map_server map (YAML and image) into a tree: occupied pixels get the clamp\n"
      "maximum, free ones the clamp minimum, unknown ones stay unknown.");

  m.def(
      "read_carmen_log",
      [](const py::object& path, std::optional<double> angle_min, std::optional<double> fov,
         std::optional<double> angle_increment, std::optional<double> max_range, double min_range,
         const std::string& time) {
        io::CarmenOptions options;
        options.angle_min = angle_min;
        options.fov = fov;
        options.angle_increment = angle_increment;
        options.max_range = max_range;
        options.min_range = min_range;
        if (time == "logger") {
          options.time = io::CarmenTime::Logger;
        } else if (time == "ipc") {
          options.time = io::CarmenTime::Ipc;
        } else {
          throw ValueError("time: expected 'logger' or 'ipc', got '" + time + "'");
        }
        const std::string file = pathArg(path);
        std::optional<io::CarmenLog> log;
        {
          py::gil_scoped_release release;
          log.emplace(io::readCarmenLog(file, options));
        }
        return carmenLogDict(std::move(*log));
      },
      py::arg("path"), py::kw_only(), py::arg("angle_min") = py::none(), py::arg("fov") = py::none(),
      py::arg("angle_increment") = py::none(), py::arg("max_range") = py::none(),
      py::arg("min_range") = io::CarmenOptions{}.min_range, py::arg("time") = "logger",
      "Reads a CARMEN log (FLASER, ROBOTLASER1 lines): a dict with 'records' (agm.ScanRecord, in file\n"
      "order), 'range_max', 'detected_max_range', 'warnings', 'duration' and the path.");
}

}  // namespace agm::python
