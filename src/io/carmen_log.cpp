#include "agm/io/carmen_log.hpp"
#include "agm/core/angle.hpp"

#include "agm/core/error.hpp"
#include "agm/io/format.hpp"
#include "read_file.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cctype>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <system_error>

namespace agm::io {
namespace {

// No robot logs poses 1,000 km from its origin; past that a pose is a glitch (and 1e300 would
// only fail later, as a map no tree can hold, without a line number).
constexpr double kMaxPoseCoordinate = 1e6;

// The whole file as one string (a single read is much faster than getline on 10 MB logs),
// refusing FIFOs, devices and files over 1 GiB (read_file.hpp).
std::string readWholeFile(const std::string& path) { return detail::readRegularFile(path, "CARMEN log"); }

[[nodiscard]] bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Splits 'line' at runs of white space into 'fields' (reused to avoid allocations).
void split(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (i < n) {
    while (i < n && isSpace(line[i])) ++i;
    const std::size_t start = i;
    while (i < n && !isSpace(line[i])) ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
}

// Parses one laser line of a log; fail() builds the message every error shares.
class LineParser {
 public:
  LineParser(const std::string& name, const CarmenOptions& options)
      : name_(name), options_(options) {}

  void setLine(std::size_t number, const std::vector<std::string_view>* fields) {
    line_number_ = number;
    fields_ = fields;
  }

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw Error(name_ + ":" + std::to_string(line_number_) + ": " +
                std::string((*fields_)[0]) + " " + field + ": " + problem);
  }

  [[nodiscard]] std::string got(std::size_t index) const {
    return "got '" + std::string((*fields_)[index]) + "'";
  }

  // Fails unless the line has at least 'needed' fields, saying why that many are needed.
  void requireFields(std::size_t needed, const std::string& field, const std::string& why) const {
    if (fields_->size() < needed) {
      fail(field, "the line ends after " + std::to_string(fields_->size()) + " fields; " + why +
                      " needs at least " + std::to_string(needed));
    }
  }

  void requireExactly(std::size_t needed, const std::string& why) const {
    if (fields_->size() != needed) {
      fail("line", "has " + std::to_string(fields_->size()) + " fields; " + why +
                       " needs exactly " + std::to_string(needed));
    }
  }

  [[nodiscard]] double number(std::size_t index, const std::string& field) const {
    std::string_view text = (*fields_)[index];
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec == std::errc::result_out_of_range) {
      fail(field, "expected a finite number, " + got(index));
    }
    if (ec != std::errc() || end != text.data() + text.size()) {
      fail(field, "expected a number, " + got(index));
    }
    if (!std::isfinite(value)) fail(field, "expected a finite number, " + got(index));
    return value;
  }

  [[nodiscard]] float range(std::size_t index, const std::string& field) const {
    const double value = number(index, field);
    if (std::abs(value) > static_cast<double>(std::numeric_limits<float>::max())) {
      fail(field, "expected a finite number of metres, " + got(index));
    }
    return static_cast<float>(value);
  }

  // A count ('n' beams, 'm' remissions): a decimal integer in [minimum, 10^6].
  [[nodiscard]] std::size_t count(std::size_t index, const std::string& field,
                                  long minimum) const {
    const std::string_view text = (*fields_)[index];
    long value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    const std::string kind = minimum > 0 ? "a positive integer" : "a non-negative integer";
    if (ec != std::errc() || end != text.data() + text.size() || value < minimum ||
        value > 1'000'000) {
      fail(field, "expected " + kind + ", " + got(index));
    }
    return static_cast<std::size_t>(value);
  }

  [[nodiscard]] long integer(std::size_t index, const std::string& field) const {
    const std::string_view text = (*fields_)[index];
    long value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size()) {
      fail(field, "expected an integer, " + got(index));
    }
    return value;
  }

  static std::string ofN(const char* what, std::size_t i, std::size_t n) {
    return std::string(what) + " " + std::to_string(i + 1) + " of " + std::to_string(n);
  }

  void readRanges(std::size_t first, std::size_t n, std::vector<float>& ranges) const {
    ranges.resize(n);
    for (std::size_t i = 0; i < n; ++i) ranges[i] = range(first + i, ofN("range", i, n));
  }

  // A pose; positions past kMaxPoseCoordinate are refused here, with the line, rather than
  // later as a map too large for any tree.
  [[nodiscard]] Pose2D pose(std::size_t first, const char* x, const char* y,
                            const char* theta) const {
    const Pose2D p{number(first, x), number(first + 1, y), number(first + 2, theta)};
    if (std::abs(p.x) > kMaxPoseCoordinate) fail(x, "expected a position within 1e+06 m of the origin, " + got(first));
    if (std::abs(p.y) > kMaxPoseCoordinate) fail(y, "expected a position within 1e+06 m of the origin, " + got(first + 1));
    return p;
  }

  // FLASER n r_1 ... r_n x y theta odom_x odom_y odom_theta ipc_timestamp host logger_timestamp
  [[nodiscard]] ScanRecord flaser() const {
    requireFields(2, "n (the beam count)", "a beam count");
    const std::size_t n = count(1, "n (the beam count)", 1);
    requireExactly(2 + n + 9, "n = " + std::to_string(n) +
                                  " (FLASER n, n ranges, x y theta odom_x odom_y odom_theta "
                                  "ipc_timestamp ipc_hostname logger_timestamp)");
    ScanRecord record;
    LaserScan& scan = record.scan;
    readRanges(2, n, scan.ranges);
    const std::size_t tail = 2 + n;
    record.true_pose = pose(tail, "x", "y", "theta");
    record.odometry_pose = pose(tail + 3, "odom_x", "odom_y", "odom_theta");
    const double ipc = number(tail + 6, "ipc_timestamp");
    const double logger = number(tail + 8, "logger_timestamp");
    record.time = options_.time == CarmenTime::Logger ? logger : ipc;

    // The step rule of CarmenOptions: pi / n for even n, pi / (n - 1) for odd n, so that
    // 181 and 361 beams reach +90 degrees and 180 and 360 stop one step short of it.
    const double fov = options_.fov.value_or(kPi);
    const std::size_t steps = (n % 2 == 1 && n > 1) ? n - 1 : n;
    scan.angle_min = options_.angle_min.value_or(-kPi / 2.0);
    scan.angle_increment =
        options_.angle_increment.value_or(fov / static_cast<double>(steps));
    scan.range_min = options_.min_range;
    return record;
  }

  // ROBOTLASER1: see the layout in carmen_log.hpp. The laser pose becomes the scan's
  // mounting relative to the robot pose, so true_pose.compose(mounting) is the laser pose.
  [[nodiscard]] ScanRecord robotlaser1(double& line_max_range) const {
    static constexpr std::array<const char*, 7> kConfig = {
        "laser_type", "start_angle", "fov", "angular_resolution", "maximum_range", "accuracy",
        "remission_mode"};
    requireFields(9, "n (the beam count)", "the laser configuration and beam count");
    (void)integer(1, kConfig[0]);
    const double start_angle = number(2, kConfig[1]);
    const double fov = number(3, kConfig[2]);
    const double resolution = number(4, kConfig[3]);
    line_max_range = number(5, kConfig[4]);
    // Below min_range every reading would be invalid or a no-return: a broken line, and a
    // maximum of 1e-310 m would make no-return rays too short to walk.
    if (!(line_max_range > 0.0) || !(line_max_range > options_.min_range)) {
      fail(kConfig[4], "expected a positive number of metres above min_range (" +
                           shortestNumber(options_.min_range) + "), " + got(5));
    }
    (void)number(6, kConfig[5]);
    (void)integer(7, kConfig[6]);
    const std::size_t n = count(8, "n (the beam count)", 1);
    const std::size_t remissions_at = 9 + n;
    requireFields(remissions_at + 1, "num_remissions",
                  "n = " + std::to_string(n) + " ranges followed by num_remissions");
    const std::size_t m = count(remissions_at, "num_remissions", 0);
    const std::size_t tail = remissions_at + 1 + m;
    requireExactly(tail + 14, "n = " + std::to_string(n) + " and num_remissions = " +
                                  std::to_string(m) +
                                  " (then laser x y theta, robot x y theta, tv rv "
                                  "forward_safety_dist side_safety_dist turn_axis "
                                  "ipc_timestamp ipc_hostname logger_timestamp)");
    ScanRecord record;
    LaserScan& scan = record.scan;
    readRanges(9, n, scan.ranges);
    for (std::size_t i = 0; i < m; ++i) (void)number(remissions_at + 1 + i, ofN("remission", i, m));
    const Pose2D laser = pose(tail, "laser_x", "laser_y", "laser_theta");
    const Pose2D robot = pose(tail + 3, "robot_x", "robot_y", "robot_theta");
    static constexpr std::array<const char*, 5> kMotion = {
        "tv", "rv", "forward_safety_dist", "side_safety_dist", "turn_axis"};
    for (std::size_t i = 0; i < kMotion.size(); ++i) (void)number(tail + 6 + i, kMotion[i]);
    const double ipc = number(tail + 11, "ipc_timestamp");
    const double logger = number(tail + 13, "logger_timestamp");
    record.time = options_.time == CarmenTime::Logger ? logger : ipc;

    // The log has one robot pose and no separate odometry, so both poses are the robot's.
    record.true_pose = robot;
    record.odometry_pose = robot;
    const double c = std::cos(robot.theta), s = std::sin(robot.theta);
    const double dx = laser.x - robot.x, dy = laser.y - robot.y;
    scan.mounting = {c * dx + s * dy, -s * dx + c * dy,
                     Pose2D::normalizeAngle(laser.theta - robot.theta)};
    scan.angle_min = start_angle;
    // Some writers leave the resolution at 0; the field of view then gives the step.
    scan.angle_increment =
        resolution > 0.0 ? resolution : (n > 1 ? fov / static_cast<double>(n - 1) : 0.0);
    scan.range_min = options_.min_range;
    return record;
  }

 private:
  const std::string& name_;
  const CarmenOptions& options_;
  std::size_t line_number_ = 0;
  const std::vector<std::string_view>* fields_ = nullptr;
};

// The detection thresholds documented at detectMaxRange.
constexpr double kBand = 0.15;
constexpr double kPileTolerance = 0.001;
constexpr double kPileShare = 0.005;
constexpr double kBandShare = 0.002;
constexpr std::size_t kBandMinimum = 10;
constexpr double kKnownTolerance = 0.2;
constexpr std::array<double, 4> kKnownCeilings = {50.0, 51.1, 81.83, 81.91};
constexpr double kGapRatio = 0.8;
constexpr double kSliceShare = 0.005;
constexpr std::size_t kSliceMinimum = 5;

void checkOptions(const CarmenOptions& options, const std::string& name) {
  const auto bad = [&](const char* option, double value, const char* expected) {
    throw Error("reading CARMEN log '" + name + "': option " + option + " = " +
                shortestNumber(value) + "; expected " + expected);
  };
  if (options.angle_min && !std::isfinite(*options.angle_min)) {
    bad("angle_min", *options.angle_min, "a finite angle in radians");
  }
  if (options.fov && !(std::isfinite(*options.fov) && *options.fov > 0.0)) {
    bad("fov", *options.fov, "a positive angle in radians");
  }
  if (options.angle_increment &&
      !(std::isfinite(*options.angle_increment) && *options.angle_increment > 0.0)) {
    bad("angle_increment", *options.angle_increment, "a positive angle in radians");
  }
  if (options.max_range && !(std::isfinite(*options.max_range) && *options.max_range > 0.0 &&
                             *options.max_range > options.min_range)) {
    bad("max_range", *options.max_range, "a positive number of metres above min_range");
  }
  if (!std::isfinite(options.min_range)) bad("min_range", options.min_range, "a finite number");
}

// The x y theta of an ODOM line, or nothing if its first three values are not finite numbers.
// ODOM lines are otherwise skipped, so a malformed one is no error.
std::optional<Pose2D> odomPose(const std::vector<std::string_view>& fields) {
  if (fields.size() < 4) return std::nullopt;
  double values[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < 3; ++i) {
    std::string_view text = fields[i + 1];
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), values[i]);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(values[i])) return std::nullopt;
  }
  return Pose2D{values[0], values[1], values[2]};
}

// Whether two logged poses are the same within what a log's printed digits can hold.
bool samePose(const Pose2D& a, const Pose2D& b) {
  constexpr double kMetres = 1e-3, kRadians = 1e-3;
  return std::abs(a.x - b.x) <= kMetres && std::abs(a.y - b.y) <= kMetres &&
         std::abs(Pose2D::normalizeAngle(a.theta - b.theta)) <= kRadians;
}

bool endsWithClf(const std::string& name) {
  if (name.size() < 4) return false;
  std::string tail = name.substr(name.size() - 4);
  for (char& c : tail) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return tail == ".clf";
}

std::string times(std::size_t count) { return std::to_string(count) + (count == 1 ? " time" : " times"); }

// Fills log.duration and log.warnings (see CarmenLog). 'lines' holds each record's line
// number; 'after_odom' counts the FLASER lines with an ODOM line before them, 'equal_to_odom'
// those of them whose pose is that ODOM line's.
void checkSanity(CarmenLog& log, const std::vector<std::size_t>& lines, std::size_t after_odom,
                 std::size_t equal_to_odom) {
  const std::vector<ScanRecord>& records = log.records;
  struct Jump {
    std::size_t count = 0;
    std::size_t line = 0;
    double from = 0.0, to = 0.0;
  };
  Jump back, forward;
  std::size_t repeated = 0;  // Scans with the timestamp of the scan before them.
  double duration = 0.0, run_min = records.front().time, run_max = run_min;
  for (std::size_t i = 1; i < records.size(); ++i) {
    const double before = records[i - 1].time, now = records[i].time;
    if (now == before) ++repeated;
    Jump* jump = now < before - kCarmenBackwardTolerance ? &back
                 : now - before > kCarmenLargestStep     ? &forward
                                                         : nullptr;
    if (jump == nullptr) {
      run_min = std::min(run_min, now);
      run_max = std::max(run_max, now);
      continue;
    }
    if (jump->count++ == 0) *jump = {1, lines[i], before, now};
    duration += run_max - run_min;
    run_min = run_max = now;
  }
  duration += run_max - run_min;
  const std::string& name = log.path;
  auto describe = [&](const Jump& jump, const std::string& what) {
    log.warnings.push_back(name + ": timestamps " + what + " " + times(jump.count) + " (first at line " +
                           std::to_string(jump.line) + ": " + shortestNumber(jump.from) + " s -> " +
                           shortestNumber(jump.to) + " s); the duration leaves these steps out");
  };
  if (back.count > 0) describe(back, "step back by more than " + shortestNumber(kCarmenBackwardTolerance) + " s");
  if (forward.count > 0) describe(forward, "jump forward by more than an hour");
  // Timestamps that stand still for most scans carry no duration (the logger did not set
  // them, or printed them with too few digits).
  const std::size_t steps = records.size() - 1;
  if (steps > 0 && (duration == 0.0 || 2 * repeated > steps)) {
    const bool all_equal = repeated == steps;
    log.warnings.push_back(name + ": timestamps stand still: " +
                           (all_equal ? "all " + std::to_string(records.size()) + " scans have the timestamp " +
                                            shortestNumber(records.front().time) + " s"
                                      : std::to_string(repeated) + " of " + std::to_string(records.size()) +
                                            " scans have the timestamp of the scan before them") +
                           "; the log gives no duration");
  } else {
    log.duration = duration;
  }

  const bool clf_without_odom = endsWithClf(name) && log.lines.odom == 0 && log.lines.flaser > 0;
  const bool poses_are_odom =
      after_odom > 0 && static_cast<double>(equal_to_odom) >= kCarmenRawPoseShare * static_cast<double>(after_odom);
  if (clf_without_odom || poses_are_odom) {
    const std::string why =
        clf_without_odom ? "a .clf log with no ODOM line"
                         : std::to_string(equal_to_odom) + " of " + std::to_string(after_odom) +
                               " FLASER poses equal the ODOM pose before them";
    log.warnings.push_back(name + ": the poses look like raw odometry, not corrected poses (" + why +
                           "); the map smears where odometry drifts: map a corrected log (*-corrected.log, "
                           "*.gfs.log) instead");
  }
}

}  // namespace

std::optional<double> detectMaxRange(const std::vector<ScanRecord>& records) {
  float longest = -std::numeric_limits<float>::infinity();
  std::size_t total = 0;
  for (const ScanRecord& record : records) {
    for (const float r : record.scan.ranges) longest = std::max(longest, r);
    total += record.scan.ranges.size();
  }
  if (total == 0 || !(longest > 0.0f)) return std::nullopt;
  const double m = longest;

  // One pass over the band: 1 cm slices counted from the top, with the shortest reading in
  // each, the readings within 1 mm of M, and the longest reading outside the band.
  constexpr std::size_t kSlices = 16;
  std::array<std::size_t, kSlices> slice_count{};
  std::array<float, kSlices> slice_min{};
  slice_min.fill(longest);
  std::size_t band = 0, pile = 0;
  double below = -std::numeric_limits<double>::infinity();
  for (const ScanRecord& record : records) {
    for (const float r : record.scan.ranges) {
      const double depth = m - static_cast<double>(r);
      if (depth > kBand) {
        below = std::max(below, static_cast<double>(r));
        continue;
      }
      ++band;
      if (depth <= kPileTolerance) ++pile;
      const auto slice = std::min(kSlices - 1, static_cast<std::size_t>(depth / 0.01));
      ++slice_count[slice];
      slice_min[slice] = std::min(slice_min[slice], r);
    }
  }

  const double n = static_cast<double>(total);
  const bool piled = static_cast<double>(pile) >= std::max(static_cast<double>(kBandMinimum),
                                                           kPileShare * n);
  const bool sizeable = band >= kBandMinimum && static_cast<double>(band) >= kBandShare * n;
  const bool known = std::any_of(kKnownCeilings.begin(), kKnownCeilings.end(), [&](double c) {
    return std::abs(m - c) <= kKnownTolerance;
  });
  const bool apart = below < kGapRatio * m;
  if (!piled && !(sizeable && (known || apart))) return std::nullopt;
  // Every reading in the band (all readings the same, say) shows no ceiling apart from the
  // returns: taking it as one would make the whole log no-returns and map nothing. Only a
  // known ceiling value is taken so; the CLI then says that nothing would be mapped.
  if (below == -std::numeric_limits<double>::infinity() && !known) return std::nullopt;

  for (std::size_t k = kSlices; k-- > 0;) {
    if (slice_count[k] >= kSliceMinimum &&
        static_cast<double>(slice_count[k]) >= kSliceShare * static_cast<double>(band)) {
      return static_cast<double>(slice_min[k]);
    }
  }
  // No slice is dense (a sparse band next to a known ceiling): M itself is the ceiling.
  return m;
}

CarmenLog parseCarmenLog(std::string_view text, const std::string& name,
                         const CarmenOptions& options) {
  checkOptions(options, name);
  CarmenLog log;
  log.path = name;
  LineParser parser(log.path, options);
  std::vector<std::string_view> fields;
  fields.reserve(512);
  // ROBOTLASER1 lines state their own maximum range; -1 marks FLASER records.
  std::vector<double> line_max_range;
  // For the sanity checks: each record's line, the last ODOM pose, and how many FLASER lines
  // follow an ODOM line and carry its pose.
  std::vector<std::size_t> record_lines;
  std::optional<Pose2D> last_odom;
  std::size_t after_odom = 0, equal_to_odom = 0;

  std::size_t line_number = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;

    split(line, fields);
    if (fields.empty()) {
      ++log.lines.blank;
      continue;
    }
    const std::string_view type = fields[0];
    parser.setLine(line_number, &fields);
    if (type == "FLASER") {
      ++log.lines.flaser;
      log.records.push_back(parser.flaser());
      line_max_range.push_back(-1.0);
      record_lines.push_back(line_number);
      if (last_odom) {
        ++after_odom;
        if (samePose(log.records.back().true_pose, *last_odom)) ++equal_to_odom;
      }
    } else if (type == "ROBOTLASER1") {
      ++log.lines.robotlaser1;
      double max_range = 0.0;
      log.records.push_back(parser.robotlaser1(max_range));
      line_max_range.push_back(max_range);
      record_lines.push_back(line_number);
    } else if (type.front() == '#') {
      ++log.lines.comment;
    } else if (type == "ODOM") {
      ++log.lines.odom;
      if (const std::optional<Pose2D> pose = odomPose(fields)) last_odom = pose;
    } else if (type == "NEFF") {
      ++log.lines.neff;
    } else if (type == "PARAM") {
      ++log.lines.param;
    } else {
      ++log.lines.other;
      ++log.other_types[std::string(type)];
    }
  }
  if (log.records.empty()) {
    throw Error(name + ": no FLASER or ROBOTLASER1 line in " + std::to_string(line_number) +
                " lines; expected a CARMEN log with laser scans");
  }

  log.detected_max_range = detectMaxRange(log.records);
  float longest = 0.0f;
  for (const ScanRecord& record : log.records) {
    for (const float r : record.scan.ranges) longest = std::max(longest, r);
  }
  // Just above the longest reading, so that without a ceiling every reading is a return.
  const double above_all =
      std::nextafter(static_cast<double>(longest), std::numeric_limits<double>::infinity());
  log.range_max = options.max_range.value_or(log.detected_max_range.value_or(above_all));
  for (std::size_t i = 0; i < log.records.size(); ++i) {
    LaserScan& scan = log.records[i].scan;
    if (line_max_range[i] < 0.0 || options.max_range) {
      scan.range_max = log.range_max;
    } else {
      // A ROBOTLASER1 line's own maximum, lowered to the detected ceiling if that is shorter.
      scan.range_max = log.detected_max_range
                           ? std::min(line_max_range[i], *log.detected_max_range)
                           : line_max_range[i];
    }
    for (const float r : scan.ranges) {
      if (static_cast<double>(r) >= scan.range_max) ++log.no_return_readings;
    }
  }
  log.first_time = log.records.front().time;
  log.last_time = log.records.back().time;
  checkSanity(log, record_lines, after_odom, equal_to_odom);
  return log;
}

CarmenLog readCarmenLog(const std::string& path, const CarmenOptions& options) {
  return parseCarmenLog(readWholeFile(path), path, options);
}

}  // namespace agm::io
