#include "datasets.hpp"

#include "agm/io/carmen_log.hpp"
#include "agm/sim/simulator.hpp"
#include "agm/sim/world_file.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace agm::bench {

GridConfig Dataset::config(double resolution, int k) const {
  GridConfig config;
  // The origin snapped to the cell size, so cells line up with OctoMap's (whose keys count
  // from 0) and every map compared shares one lattice.
  const double cell = resolution > 0.0 ? resolution : GridConfig::forRobot(origin, size, robot_size, k).resolution;
  config.origin = (origin / cell).array().floor().matrix() * cell;
  config.size = size;
  config.robot_size = robot_size;
  config.resolution = resolution > 0.0 ? resolution : config.resolvedResolution(k);
  return config;
}

Dataset simulatedDataset(const std::string& path) {
  const sim::World world = sim::loadWorld(path);
  Dataset data;
  data.name = world.name;
  data.origin = world.map.origin;
  data.size = world.map.size;
  data.robot_size = world.robot.diameter;
  data.options.no_return_free_length = world.lidar.range_max;
  sim::Simulator simulator(world);
  const sim::RunSummary summary = simulator.run([&](const ScanRecord& record) {
    data.beams += record.scan.size();
    data.records.push_back(record);
  });
  data.simulated_seconds = summary.duration;
  return data;
}

Dataset carmenDataset(const std::string& name, const std::string& path) {
  const io::CarmenLog log = io::readCarmenLog(path);
  Dataset data;
  data.name = name;
  data.records = log.records;
  // The box of every pose and every return's end, plus a cell or two: what a map of the log
  // must hold, so the flat grid and the trees cover the same area and no tree grows.
  Eigen::AlignedBox2d box;
  for (const ScanRecord& record : data.records) {
    data.beams += record.scan.size();
    const Pose2D sensor = record.true_pose.compose(record.scan.mounting);
    box.extend(record.true_pose.position());
    for (std::size_t i = 0; i < record.scan.size(); ++i) {
      const double range = record.scan.ranges[i];
      if (!(range >= record.scan.range_min && range < record.scan.range_max)) continue;
      const double a = sensor.theta + record.scan.angle(i);
      box.extend(sensor.position() + range * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
  }
  const double margin = 0.5;
  data.origin = box.min() - Eigen::Vector2d::Constant(margin);
  data.size = box.sizes() + Eigen::Vector2d::Constant(2 * margin);
  data.options.no_return_free_length = -1.0;
  if (!data.records.empty()) data.simulated_seconds = log.last_time - log.first_time;
  return data;
}

const Dataset& dataset(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<Dataset>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[name];
  if (!slot) {
    static const std::map<std::string, std::string> logs = {
        {"intel", "intel_research_lab/intel.gfs.log"},
        {"freiburg079", "freiburg_079/freiburg-079-corrected.log"},
        {"aces", "aces3_austin/aces-corrected.log"},
        {"campus", "freiburg_campus/freiburg-campus-corrected.log"},
    };
    if (const auto log = logs.find(name); log != logs.end()) {
      slot = std::make_unique<Dataset>(carmenDataset(name, AGM_SHARED_DIR "/datasets/" + log->second));
    } else {
      slot = std::make_unique<Dataset>(simulatedDataset(AGM_SOURCE_DIR "/worlds/" + name + ".yaml"));
    }
  }
  return *slot;
}

}  // namespace agm::bench
