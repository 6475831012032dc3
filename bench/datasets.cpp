#include "datasets.hpp"

#include "agm/io/carmen_log.hpp"
#include "agm/mapping/runs.hpp"
#include "agm/sim/world_file.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace agm::bench {

namespace {

std::size_t readingsOf(const std::vector<ScanRecord>& records) {
  std::size_t readings = 0;
  for (const ScanRecord& record : records) readings += record.scan.size();
  return readings;
}

}  // namespace

Dataset simulatedDataset(const std::string& path) {
  const sim::World world = sim::loadWorld(path);
  Dataset data;
  static_cast<mapping::MappingRun&>(data) = mapping::heldRun(mapping::simulatedRun(world, path));
  data.name = world.name;
  data.beams = readingsOf(data.records);
  return data;
}

Dataset carmenDataset(const std::string& name, const std::string& path) {
  Dataset data;
  static_cast<mapping::MappingRun&>(data) =
      mapping::logRun(io::readCarmenLog(path), path, mapping::BoxOf::PosesAndReturns, 0.5);
  data.name = name;
  data.beams = readingsOf(data.records);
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
