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
#include <utility>

#include <sys/stat.h>
#include <unistd.h>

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
    return "got '" + shownValue((*fields_)[index]) + "'";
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
    constexpr long kMaxCount = 1'000'000;
    const std::string kind = std::string(minimum > 0 ? "a positive integer" : "a non-negative integer") +
                             " up to " + std::to_string(kMaxCount);
    if (ec != std::errc() || end != text.data() + text.size() || value < minimum || value > kMaxCount) {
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
    // The sweep's angles: a bearing within a turn, a field of view and a sweep of at most one
    // (a resolution of -1 rad or a field of view of 1e300 had been taken as they were).
    constexpr double kTurn = 2.0 * kPi + 1e-9;
    if (!(std::abs(start_angle) <= kTurn)) fail(kConfig[1], "expected a bearing within 2 pi of 0 radians, " + got(2));
    if (!(fov >= 0.0 && fov <= kTurn)) fail(kConfig[2], "expected a field of view in [0, 2 pi] radians, " + got(3));
    if (!(resolution >= 0.0 && resolution * static_cast<double>(n - 1) <= kTurn)) {
      fail(kConfig[3], "expected an angle >= 0 radians whose " + std::to_string(n - 1) +
                           " steps sweep at most 2 pi (0: the field of view over the beams), " + got(4));
    }
    if (n > 1 && resolution == 0.0 && fov == 0.0) {
      fail(kConfig[3], "expected a positive angle, or a positive fov to divide over the beams, " + got(4));
    }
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
  // Within a turn, as the CLI's --angle-min and --fov (1e300 was taken from Python).
  constexpr double kTurn = 2.0 * kPi;
  if (options.angle_min && !(std::abs(*options.angle_min) <= kTurn)) {
    bad("angle_min", *options.angle_min, "a finite angle in radians, within a turn of 0");
  }
  if (options.fov && !(*options.fov > 0.0 && *options.fov <= kTurn)) {
    bad("fov", *options.fov, "a positive angle in radians, at most a turn");
  }
  if (options.angle_increment && !(*options.angle_increment > 0.0 && *options.angle_increment <= kTurn)) {
    bad("angle_increment", *options.angle_increment, "a positive angle in radians, at most a turn");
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

// The lines of a log, from memory or from its file descriptor (read in chunks, so that memory
// holds one chunk and the longest line, not the file). A line is valid until the next call.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  LineReader(int fd, const std::string& name) : fd_(fd), name_(&name) {}
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;
  ~LineReader() {
    if (fd_ >= 0) ::close(fd_);
  }

  // The next line without its '\n' (the last may have none), or false at the end.
  bool next(std::string_view& line) {
    if (fd_ < 0) {
      if (pos_ >= text_.size()) return false;
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      line = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      return true;
    }
    while (true) {
      const std::size_t end = buffer_.find('\n', scanned_);
      if (end != std::string::npos) {
        line = std::string_view(buffer_).substr(pos_, end - pos_);
        pos_ = scanned_ = end + 1;
        return true;
      }
      scanned_ = buffer_.size();
      if (at_end_) {
        if (pos_ >= buffer_.size()) return false;
        line = std::string_view(buffer_).substr(pos_);
        pos_ = scanned_ = buffer_.size();
        return true;
      }
      fill();
    }
  }

 private:
  static constexpr std::size_t kChunk = std::size_t{1} << 20;

  // Drops the lines already handed out and appends the next chunk of the file.
  void fill() {
    buffer_.erase(0, pos_);
    scanned_ -= pos_;
    pos_ = 0;
    const std::size_t had = buffer_.size();
    buffer_.resize(had + kChunk);
    ssize_t n = 0;
    do {
      n = ::read(fd_, buffer_.data() + had, kChunk);
    } while (n < 0 && errno == EINTR);
    if (n < 0) throw Error("reading CARMEN log '" + *name_ + "' failed: " + std::strerror(errno));
    buffer_.resize(had + static_cast<std::size_t>(n));
    at_end_ = n == 0;
    read_ += static_cast<std::uint64_t>(n);
    if (read_ > detail::kMaxInputBytes) {
      throw Error("CARMEN log '" + *name_ + "' grew past " + std::to_string(detail::kMaxInputBytes) +
                  " bytes while it was read");
    }
  }

  std::string_view text_;
  int fd_ = -1;
  const std::string* name_ = nullptr;
  std::string buffer_;
  std::size_t pos_ = 0;      // Where the next line starts (in text_ or buffer_).
  std::size_t scanned_ = 0;  // buffer_ holds no '\n' between pos_ and here.
  bool at_end_ = false;
  std::uint64_t read_ = 0;
};

// Reads every line of 'lines': the laser lines become records, handed to
// on_record(ScanRecord&&, double line_max_range, std::size_t line, bool flaser) with range_max
// unset (line_max_range: a ROBOTLASER1 line's own maximum, -1 for FLASER); ODOM poses go to
// on_odom(const Pose2D&); the lines are counted by type in 'counts' and 'other_types'.
// Returns the number of lines.
template <class OnRecord, class OnOdom>
std::size_t readLines(LineReader& lines, LineParser& parser, CarmenLineCounts& counts,
                      std::map<std::string, std::size_t>& other_types, OnRecord&& on_record,
                      OnOdom&& on_odom) {
  std::vector<std::string_view> fields;
  fields.reserve(512);
  std::size_t line_number = 0;
  std::string_view line;
  while (lines.next(line)) {
    ++line_number;
    split(line, fields);
    if (fields.empty()) {
      ++counts.blank;
      continue;
    }
    const std::string_view type = fields[0];
    parser.setLine(line_number, &fields);
    if (type == "FLASER") {
      ++counts.flaser;
      on_record(parser.flaser(), -1.0, line_number, true);
    } else if (type == "ROBOTLASER1") {
      ++counts.robotlaser1;
      double max_range = 0.0;
      ScanRecord record = parser.robotlaser1(max_range);
      on_record(std::move(record), max_range, line_number, false);
    } else if (type.front() == '#') {
      ++counts.comment;
    } else if (type == "ODOM") {
      ++counts.odom;
      if (const std::optional<Pose2D> pose = odomPose(fields)) on_odom(*pose);
    } else if (type == "NEFF") {
      ++counts.neff;
    } else if (type == "PARAM") {
      ++counts.param;
    } else {
      ++counts.other;
      ++other_types[std::string(type)];
    }
  }
  return line_number;
}

// What a log's records show as they are read, one at a time: their readings, poses and
// timestamps, for CarmenLog's counts, box, duration and warnings.
class Survey {
 public:
  void odom(const Pose2D& pose) { last_odom_ = pose; }

  void record(const ScanRecord& record, std::size_t line, bool flaser) {
    for (const float r : record.scan.ranges) {
      shortest_ = std::min(shortest_, r);
      longest_ = std::max(longest_, r);
    }
    readings_ += record.scan.ranges.size();
    box_.extend(record.true_pose.position());
    if (flaser && last_odom_) {
      ++after_odom_;
      if (samePose(record.true_pose, *last_odom_)) ++equal_to_odom_;
    }
    const double now = record.time;
    if (count_++ == 0) {
      first_time_ = run_min_ = run_max_ = now;
    } else {
      const double before = last_time_;
      if (now == before) ++repeated_;
      Jump* jump = now < before - kCarmenBackwardTolerance ? &back_
                   : now - before > kCarmenLargestStep     ? &forward_
                                                           : nullptr;
      if (jump == nullptr) {
        run_min_ = std::min(run_min_, now);
        run_max_ = std::max(run_max_, now);
      } else {
        if (jump->count++ == 0) *jump = {1, line, before, now};
        duration_ += run_max_ - run_min_;
        run_min_ = run_max_ = now;
      }
    }
    last_time_ = now;
  }

  // Fills 'log''s counts, box, times, duration and warnings (see CarmenLog); 'log.lines' must
  // hold the line counts. Throws when there was no record in 'line_count' lines.
  void finish(CarmenLog& log, std::size_t line_count) const {
    if (count_ == 0) {
      throw Error(log.path + ": no FLASER or ROBOTLASER1 line in " + std::to_string(line_count) +
                  " lines; expected a CARMEN log with laser scans");
    }
    log.record_count = count_;
    log.readings = readings_;
    log.shortest_reading = readings_ > 0 ? shortest_ : 0.0f;
    log.longest_reading = readings_ > 0 ? longest_ : 0.0f;
    log.poses_box = box_;
    log.first_time = first_time_;
    log.last_time = last_time_;
    warn(log);
  }

 private:
  struct Jump {
    std::size_t count = 0;
    std::size_t line = 0;
    double from = 0.0, to = 0.0;
  };

  void warn(CarmenLog& log) const {
    const double duration = duration_ + (run_max_ - run_min_);
    const std::string& name = log.path;
    auto describe = [&](const Jump& jump, const std::string& what) {
      log.warnings.push_back(name + ": timestamps " + what + " " + times(jump.count) + " (first at line " +
                             std::to_string(jump.line) + ": " + shortestNumber(jump.from) + " s -> " +
                             shortestNumber(jump.to) + " s); the duration leaves these steps out");
    };
    if (back_.count > 0) describe(back_, "step back by more than " + shortestNumber(kCarmenBackwardTolerance) + " s");
    if (forward_.count > 0) describe(forward_, "jump forward by more than an hour");
    // Timestamps that stand still for most scans carry no duration (the logger did not set
    // them, or printed them with too few digits).
    const std::size_t steps = count_ - 1;
    if (steps > 0 && (duration == 0.0 || 2 * repeated_ > steps)) {
      // No duration either way; when no timestamp repeats, every step went back or jumped
      // forward, and the warnings above say so.
      if (repeated_ > 0) {
        const bool all_equal = repeated_ == steps;
        log.warnings.push_back(name + ": timestamps stand still: " +
                               (all_equal ? "all " + std::to_string(count_) + " scans have the timestamp " +
                                                shortestNumber(first_time_) + " s"
                                          : std::to_string(repeated_) + " of " + std::to_string(count_) +
                                                " scans have the timestamp of the scan before them") +
                               "; the log gives no duration");
      }
    } else {
      log.duration = duration;
    }

    const bool clf_without_odom = endsWithClf(name) && log.lines.odom == 0 && log.lines.flaser > 0;
    const bool poses_are_odom = after_odom_ > 0 && static_cast<double>(equal_to_odom_) >=
                                                       kCarmenRawPoseShare * static_cast<double>(after_odom_);
    if (clf_without_odom || poses_are_odom) {
      const std::string why =
          clf_without_odom ? "a .clf log with no ODOM line"
                           : std::to_string(equal_to_odom_) + " of " + std::to_string(after_odom_) +
                                 " FLASER poses equal the ODOM pose before them";
      log.warnings.push_back(name + ": the poses look like raw odometry, not corrected poses (" + why +
                             "); the map smears where odometry drifts: map a corrected log (*-corrected.log, "
                             "*.gfs.log) instead");
    }
  }

  std::size_t count_ = 0, readings_ = 0;
  float shortest_ = std::numeric_limits<float>::infinity();
  float longest_ = -std::numeric_limits<float>::infinity();
  Eigen::AlignedBox2d box_;
  std::optional<Pose2D> last_odom_;
  std::size_t after_odom_ = 0, equal_to_odom_ = 0;
  Jump back_, forward_;
  std::size_t repeated_ = 0;  // Scans with the timestamp of the scan before them.
  double first_time_ = 0.0, last_time_ = 0.0;
  double duration_ = 0.0, run_min_ = 0.0, run_max_ = 0.0;
};

// detectMaxRange's evidence, gathered once the longest reading M and the number of readings
// are known: one pass over the readings counts the band's 1 cm slices from the top, with the
// shortest reading in each, the readings within 1 mm of M, and the longest reading outside
// the band.
class CeilingEvidence {
 public:
  CeilingEvidence(float longest, std::size_t total) : m_(longest), total_(total) {
    slice_min_.fill(longest);
  }

  void add(float r) {
    const double depth = m_ - static_cast<double>(r);
    if (depth > kBand) {
      below_ = std::max(below_, static_cast<double>(r));
      return;
    }
    ++band_;
    if (depth <= kPileTolerance) ++pile_;
    const auto slice = std::min(kSlices - 1, static_cast<std::size_t>(depth / 0.01));
    ++slice_count_[slice];
    slice_min_[slice] = std::min(slice_min_[slice], r);
  }

  [[nodiscard]] std::optional<double> ceiling() const {
    if (total_ == 0 || !(m_ > 0.0)) return std::nullopt;
    const double n = static_cast<double>(total_);
    const bool piled = static_cast<double>(pile_) >= std::max(static_cast<double>(kBandMinimum), kPileShare * n);
    const bool sizeable = band_ >= kBandMinimum && static_cast<double>(band_) >= kBandShare * n;
    const bool known = std::any_of(kKnownCeilings.begin(), kKnownCeilings.end(), [&](double c) {
      return std::abs(m_ - c) <= kKnownTolerance;
    });
    const bool apart = below_ < kGapRatio * m_;
    if (!piled && !(sizeable && (known || apart))) return std::nullopt;
    // Every reading in the band (all readings the same, say) shows no ceiling apart from the
    // returns: taking it as one would make the whole log no-returns and map nothing. Only a
    // known ceiling value is taken so; the CLI then says that nothing would be mapped.
    if (below_ == -std::numeric_limits<double>::infinity() && !known) return std::nullopt;
    for (std::size_t k = kSlices; k-- > 0;) {
      if (slice_count_[k] >= kSliceMinimum &&
          static_cast<double>(slice_count_[k]) >= kSliceShare * static_cast<double>(band_)) {
        return static_cast<double>(slice_min_[k]);
      }
    }
    // No slice is dense (a sparse band next to a known ceiling): M itself is the ceiling.
    return m_;
  }

 private:
  static constexpr std::size_t kSlices = 16;
  double m_;  // The longest reading, M.
  std::size_t total_;
  std::array<std::size_t, kSlices> slice_count_{};
  std::array<float, kSlices> slice_min_{};
  std::size_t band_ = 0, pile_ = 0;
  double below_ = -std::numeric_limits<double>::infinity();
};

// Sets log.range_max from the option, the detected ceiling or (neither) just above the
// longest reading, so that without a ceiling every reading is a return.
void setRangeMax(CarmenLog& log, const CarmenOptions& options) {
  const double above_all = std::nextafter(static_cast<double>(std::max(0.0f, log.longest_reading)),
                                          std::numeric_limits<double>::infinity());
  log.range_max = options.max_range.value_or(log.detected_max_range.value_or(above_all));
}

// The range_max of a record whose line gave 'line_max_range' (readLines): the log's for FLASER
// records and for every record when the option is set; else a ROBOTLASER1 line's own
// maximum, lowered to the detected ceiling if that is shorter.
double recordRangeMax(double line_max_range, const CarmenLog& log, const CarmenOptions& options) {
  if (line_max_range < 0.0 || options.max_range) return log.range_max;
  return log.detected_max_range ? std::min(line_max_range, *log.detected_max_range) : line_max_range;
}

std::size_t noReturns(const LaserScan& scan) {
  std::size_t count = 0;
  for (const float r : scan.ranges) count += static_cast<double>(r) >= scan.range_max;
  return count;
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
  CeilingEvidence evidence(longest, total);
  for (const ScanRecord& record : records) {
    for (const float r : record.scan.ranges) evidence.add(r);
  }
  return evidence.ceiling();
}

CarmenLog parseCarmenLog(std::string_view text, const std::string& name,
                         const CarmenOptions& options) {
  checkOptions(options, name);
  CarmenLog log;
  log.path = name;
  LineParser parser(log.path, options);
  Survey survey;
  std::vector<double> line_max_range;
  LineReader lines(text);
  const std::size_t line_count = readLines(
      lines, parser, log.lines, log.other_types,
      [&](ScanRecord&& record, double max_range, std::size_t line, bool flaser) {
        survey.record(record, line, flaser);
        log.records.push_back(std::move(record));
        line_max_range.push_back(max_range);
      },
      [&](const Pose2D& pose) { survey.odom(pose); });
  survey.finish(log, line_count);
  // detectMaxRange's rule, from the survey's longest reading and count (no pass to find them).
  CeilingEvidence evidence(log.longest_reading, log.readings);
  for (const ScanRecord& record : log.records) {
    for (const float r : record.scan.ranges) evidence.add(r);
  }
  log.detected_max_range = evidence.ceiling();
  setRangeMax(log, options);
  for (std::size_t i = 0; i < log.records.size(); ++i) {
    LaserScan& scan = log.records[i].scan;
    scan.range_max = recordRangeMax(line_max_range[i], log, options);
    log.no_return_readings += noReturns(scan);
  }
  return log;
}

CarmenLog readCarmenLog(const std::string& path, const CarmenOptions& options) {
  return parseCarmenLog(readWholeFile(path), path, options);
}

CarmenLogFile::Stamp CarmenLogFile::stampOf(const struct stat& info) {
  return {static_cast<std::uint64_t>(info.st_size), static_cast<std::uint64_t>(info.st_ino),
          static_cast<std::int64_t>(info.st_mtim.tv_sec) * 1'000'000'000 + info.st_mtim.tv_nsec};
}

CarmenLogFile::CarmenLogFile(std::string path, CarmenOptions options) : options_(std::move(options)) {
  summary_.path = std::move(path);
  checkOptions(options_, summary_.path);
  struct stat info {};
  LineReader first(detail::openRegularFile(summary_.path, "CARMEN log", detail::kMaxInputBytes, true, info),
                   summary_.path);
  stamp_ = stampOf(info);

  // Pass 1: the lines, the records' readings, poses and timestamps.
  LineParser parser(summary_.path, options_);
  Survey survey;
  const std::size_t line_count = readLines(
      first, parser, summary_.lines, summary_.other_types,
      [&](ScanRecord&& record, double, std::size_t line, bool flaser) { survey.record(record, line, flaser); },
      [&](const Pose2D& pose) { survey.odom(pose); });
  survey.finish(summary_, line_count);

  // Pass 2: the readings near the longest, for the ceiling; pass 3: the no-returns under it.
  CarmenLineCounts counts;
  std::map<std::string, std::size_t> other_types;
  const auto ignore_odom = [](const Pose2D&) {};
  if (summary_.readings > 0 && summary_.longest_reading > 0.0f) {
    CeilingEvidence evidence(summary_.longest_reading, summary_.readings);
    LineReader lines(reopen(), summary_.path);
    (void)readLines(lines, parser, counts, other_types,
                    [&](ScanRecord&& record, double, std::size_t, bool) {
                      for (const float r : record.scan.ranges) evidence.add(r);
                    },
                    ignore_odom);
    summary_.detected_max_range = evidence.ceiling();
  }
  setRangeMax(summary_, options_);
  LineReader lines(reopen(), summary_.path);
  (void)readLines(lines, parser, counts, other_types,
                  [&](ScanRecord&& record, double max_range, std::size_t, bool) {
                    record.scan.range_max = recordRangeMax(max_range, summary_, options_);
                    summary_.no_return_readings += noReturns(record.scan);
                  },
                  ignore_odom);
}

int CarmenLogFile::reopen() const {
  struct stat info {};
  const int fd = detail::openRegularFile(summary_.path, "CARMEN log", detail::kMaxInputBytes, true, info);
  const Stamp now = stampOf(info);
  if (now.size != stamp_.size || now.inode != stamp_.inode || now.modified_ns != stamp_.modified_ns) {
    ::close(fd);
    throw Error("CARMEN log '" + summary_.path + "' changed while it was being mapped (" +
                std::to_string(stamp_.size) + " bytes when first read, " + std::to_string(now.size) +
                " now); expected the same file throughout");
  }
  return fd;
}

void CarmenLogFile::forEachRecord(const std::function<void(const ScanRecord&)>& sink) const {
  LineReader lines(reopen(), summary_.path);
  LineParser parser(summary_.path, options_);
  CarmenLineCounts counts;
  std::map<std::string, std::size_t> other_types;
  std::size_t handed = 0;
  (void)readLines(lines, parser, counts, other_types,
                  [&](ScanRecord&& record, double max_range, std::size_t, bool) {
                    record.scan.range_max = recordRangeMax(max_range, summary_, options_);
                    ++handed;
                    sink(record);
                  },
                  [](const Pose2D&) {});
  if (handed != summary_.record_count) {
    throw Error("CARMEN log '" + summary_.path + "' changed while it was being mapped: " +
                std::to_string(handed) + " laser lines now, " + std::to_string(summary_.record_count) +
                " when first read; expected the same file throughout");
  }
}

}  // namespace agm::io
