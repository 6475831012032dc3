// libFuzzer target: the CARMEN log reader (parseCarmenLog, with the per-log no-return
// detection) on arbitrary text. It must return a log or throw agm::Error, and every record
// it returns must be one insertScan takes without an error: the first records are inserted
// into a small tree, with no-return readings cleared as free space as `agm log
// --no-return free:5` does. The streaming reader (CarmenLogFile, on the input written to a
// file) must fail with the same message or give the same summary and records.
#include "fuzz_util.hpp"

#include "agm/core/adaptive_grid.hpp"
#include "agm/core/error.hpp"
#include "agm/io/carmen_log.hpp"
#include "agm/sensor/scan_inserter.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string path = agm::fuzz::writeScratch("fuzz.log", text);
  agm::io::CarmenLog log;
  std::string held_error, streamed_error;
  try {
    log = agm::io::parseCarmenLog(text, path);
  } catch (const agm::Error& e) {
    held_error = e.what();
  }
  std::optional<agm::io::CarmenLogFile> file;
  try {
    file.emplace(path);
  } catch (const agm::Error& e) {
    streamed_error = e.what();
  }
  agm::fuzz::require(held_error == streamed_error, "CarmenLogFile fails as parseCarmenLog does");
  if (!held_error.empty()) return 0;
  agm::fuzz::require(!log.records.empty(), "a parsed log has records");
  const agm::io::CarmenLog& summary = file->summary();
  agm::fuzz::require(summary.record_count == log.records.size() && summary.readings == log.readings &&
                         summary.detected_max_range == log.detected_max_range &&
                         summary.range_max == log.range_max &&
                         summary.no_return_readings == log.no_return_readings &&
                         summary.warnings == log.warnings && summary.lines.total() == log.lines.total(),
                     "CarmenLogFile's summary is parseCarmenLog's");
  std::size_t streamed = 0;
  file->forEachRecord([&](const agm::ScanRecord& record) {
    const agm::ScanRecord& held = log.records[std::min(streamed, log.records.size() - 1)];
    agm::fuzz::require(streamed < log.records.size() && record.scan.ranges == held.scan.ranges &&
                           record.scan.range_max == held.scan.range_max && record.time == held.time &&
                           record.true_pose.position() == held.true_pose.position(),
                       "CarmenLogFile's records are parseCarmenLog's");
    ++streamed;
  });
  agm::fuzz::require(streamed == log.records.size(), "CarmenLogFile hands over every record");
  agm::GridConfig config;
  config.origin = {-4.0, -4.0};
  config.size = {8.1, 8.1};
  config.resolution = 0.1;
  config.max_extent = 30.0;  // Keeps each input fast; the budget below is never reached.
  agm::AdaptiveGrid<9> map(config);
  agm::ScanInserter<> inserter(agm::BeamModel(), agm::InsertOptions{5.0});
  const std::size_t count = std::min<std::size_t>(log.records.size(), 16);
  for (std::size_t i = 0; i < count; ++i) {
    const agm::ScanRecord& record = log.records[i];
    const agm::LaserScan& scan = record.scan;
    agm::fuzz::require(record.true_pose.isFinite() && record.odometry_pose.isFinite() &&
                           scan.mounting.isFinite(),
                       "poses are finite");
    agm::fuzz::require(std::isfinite(scan.angle_min) && std::isfinite(scan.angle_increment),
                       "scan angles are finite");
    agm::fuzz::require(scan.range_min >= 0.0 && scan.range_max > 0.0 &&
                           std::isfinite(scan.range_max),
                       "range limits are sane");
    agm::fuzz::require(!scan.ranges.empty(), "a scan has beams");
    try {
      (void)inserter.insertScan(map, record.true_pose, scan);
    } catch (const agm::Error& e) {
      std::fprintf(stderr, "insertScan: %s\n", e.what());
      agm::fuzz::require(false, "insertScan takes every record the reader returns");
    }
  }
  return 0;
}
