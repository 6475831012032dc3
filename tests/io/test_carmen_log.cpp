// Tests for agm/io/carmen_log.hpp. The shared logs are checked against datasets/SOURCES.md
// (line counts, beam counts, pose bounding boxes, no-return values and counts, worked out
// independently of agm by check_datasets.py); the rest uses small logs written here.

#include "agm/io/carmen_log.hpp"

#include "io_test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace agm::io {
namespace {

using test::errorOf;
using test::expectContains;
using test::sharedPath;
using test::TempDir;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

struct Box {
  double x0, x1, y0, y1;
};

struct SharedLog {
  const char* path;  // Relative to the datasets folder.
  CarmenLineCounts lines;
  std::size_t beams;
  Box box;
  double ceiling;
  double ceiling_tolerance;
  std::size_t no_returns_min;  // A range, for Killian Court's smeared ceiling only.
  std::size_t no_returns_max;
  double first_time;
  double last_time;
};

CarmenLineCounts lines(std::size_t flaser, std::size_t odom, std::size_t neff, std::size_t param,
                       std::size_t comment) {
  CarmenLineCounts counts;
  counts.flaser = flaser;
  counts.odom = odom;
  counts.neff = neff;
  counts.param = param;
  counts.comment = comment;
  return counts;
}

// From SOURCES.md. Killian Court: 4,684 readings are >= 50 m, and the ceiling smear is
// 51.05-51.16 m, so a few dozen long real echoes below it (50.7-51.01 m) stay returns.
// Freiburg campus has two ceilings, 81.83 (x2,704) and 81.91 (x184,330); both are no-return.
// Times are the logger timestamps (the last field); Killian Court's are broken (2^32).
const std::vector<SharedLog> kSharedLogs = {
    {"intel_research_lab/intel.gfs.log", lines(910, 14541, 910, 0, 0), 180,
     {-9.23, 16.55, -22.13, 3.90}, 81.83, 1e-4, 4172, 4172, 32.9068, 2683.77},
    {"freiburg_079/freiburg-079-corrected.log", lines(4791, 9725, 4791, 187, 2), 360,
     {-23.66, 12.36, -7.50, 7.29}, 81.91, 1e-4, 36004, 36004, 0.227623, 1061.5},
    {"mit_csail/csail.corrected.log", lines(406, 2394, 406, 0, 0), 361,
     {-6.45, 36.67, -15.78, 41.91}, 81.91, 1e-4, 3907, 3907, 1.13486e+09, 1.13487e+09},
    {"mit_csail/mit-csail.clf", lines(1988, 0, 0, 0, 3), 361, {555.30, 606.61, -35.44, 7.75},
     81.91, 1e-4, 23711, 23711, 0.086295, 424.077432},
    {"aces3_austin/aces-corrected.log", lines(440, 7814, 440, 4, 2), 180,
     {-21.06, 23.88, -39.98, 0.22}, 50.0, 1e-4, 620, 620, 21.0199, 1339.08},
    {"freiburg_campus/freiburg-campus-corrected.log", lines(2008, 17691, 2008, 245, 5), 360,
     {-11.94, 204.51, -147.41, 32.81}, 81.83, 1e-4, 187034, 187034, 0.0, 0.0},
    {"mit_killian_court/infinite-corridor-corrected.log", lines(1941, 18191, 1941, 0, 0), 180,
     {-210.65, 21.03, -64.53, 133.21}, 51.1, 0.1, 4600, 4684, -0.445999, 4.29497e+09},
};

TEST(CarmenShared, EveryLogMatchesSources) {
  for (const SharedLog& expected : kSharedLogs) {
    SCOPED_TRACE(expected.path);
    const CarmenLog log = readCarmenLog(sharedPath(expected.path));
    EXPECT_EQ(log.lines.flaser, expected.lines.flaser);
    EXPECT_EQ(log.lines.robotlaser1, 0u);
    EXPECT_EQ(log.lines.odom, expected.lines.odom);
    EXPECT_EQ(log.lines.neff, expected.lines.neff);
    EXPECT_EQ(log.lines.param, expected.lines.param);
    EXPECT_EQ(log.lines.comment, expected.lines.comment);
    EXPECT_EQ(log.lines.blank, 0u);
    EXPECT_EQ(log.lines.other, 0u);
    ASSERT_EQ(log.records.size(), expected.lines.flaser);

    Box box{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    std::size_t wrong_beams = 0, pose_differs_from_odometry = 0;
    for (const ScanRecord& record : log.records) {
      wrong_beams += record.scan.size() != expected.beams ? 1 : 0;
      box = {std::min(box.x0, record.true_pose.x), std::max(box.x1, record.true_pose.x),
             std::min(box.y0, record.true_pose.y), std::max(box.y1, record.true_pose.y)};
      // SOURCES.md: in all of these logs the pose and odometry triples are identical.
      pose_differs_from_odometry += (record.true_pose.x != record.odometry_pose.x ||
                                     record.true_pose.y != record.odometry_pose.y ||
                                     record.true_pose.theta != record.odometry_pose.theta)
                                        ? 1
                                        : 0;
    }
    EXPECT_EQ(wrong_beams, 0u);
    EXPECT_EQ(pose_differs_from_odometry, 0u);
    // SOURCES.md rounds to centimetres.
    EXPECT_NEAR(box.x0, expected.box.x0, 0.006);
    EXPECT_NEAR(box.x1, expected.box.x1, 0.006);
    EXPECT_NEAR(box.y0, expected.box.y0, 0.006);
    EXPECT_NEAR(box.y1, expected.box.y1, 0.006);

    ASSERT_TRUE(log.detected_max_range.has_value());
    EXPECT_NEAR(*log.detected_max_range, expected.ceiling, expected.ceiling_tolerance);
    EXPECT_DOUBLE_EQ(log.range_max, *log.detected_max_range);
    EXPECT_DOUBLE_EQ(log.records.front().scan.range_max, log.range_max);
    EXPECT_GE(log.no_return_readings, expected.no_returns_min);
    EXPECT_LE(log.no_return_readings, expected.no_returns_max);

    EXPECT_NEAR(log.first_time, expected.first_time, 1e-6 * std::abs(expected.first_time) + 1e-9);
    EXPECT_NEAR(log.last_time, expected.last_time, 1e-6 * std::abs(expected.last_time) + 1e-9);
  }
}

TEST(CarmenShared, FlaserGeometryFollowsTheSourcesConvention) {
  // 180 beams: 1 degree steps from -90 to +89 degrees.
  const CarmenLog intel = readCarmenLog(sharedPath("intel_research_lab/intel.gfs.log"));
  const LaserScan& s180 = intel.records.front().scan;
  EXPECT_DOUBLE_EQ(s180.angle_min, -90 * kDeg);
  EXPECT_NEAR(s180.angle_increment, 1 * kDeg, 1e-15);
  EXPECT_NEAR(s180.angle(179), 89 * kDeg, 1e-12);
  // 361 beams: 0.5 degree steps from -90 to +90 degrees.
  const CarmenLog csail = readCarmenLog(sharedPath("mit_csail/csail.corrected.log"));
  const LaserScan& s361 = csail.records.front().scan;
  EXPECT_NEAR(s361.angle_increment, 0.5 * kDeg, 1e-15);
  EXPECT_NEAR(s361.angle(0), -90 * kDeg, 1e-12);
  EXPECT_NEAR(s361.angle(180), 0.0, 1e-12);
  EXPECT_NEAR(s361.angle(360), 90 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(s361.range_min, CarmenOptions{}.min_range);
  EXPECT_EQ(s361.mounting.x, 0.0);
  EXPECT_EQ(s361.mounting.theta, 0.0);
}

TEST(CarmenShared, RawCsailTimesAndFirstScan) {
  CarmenOptions options;
  options.time = CarmenTime::Ipc;
  const CarmenLog log = readCarmenLog(sharedPath("mit_csail/mit-csail.clf"), options);
  // SOURCES.md: absolute ipc times 1134864629.9-1134865053.9 (424 s).
  EXPECT_NEAR(log.first_time, 1134864629.895182, 1e-6);
  EXPECT_NEAR(log.last_time, 1134865053.892206, 1e-6);
  const ScanRecord& first = log.records.front();
  EXPECT_DOUBLE_EQ(first.true_pose.x, 576.536523);
  EXPECT_DOUBLE_EQ(first.true_pose.y, 0.106594);
  EXPECT_DOUBLE_EQ(first.true_pose.theta, -2.255213);
}

// A FLASER line with 'n' beams whose ranges come from 'range(i)'.
template <typename Range>
std::string flaser(std::size_t n, Range range, double x = 1.0, double y = 2.0, double t = 10.0) {
  std::ostringstream line;
  line.precision(10);
  line << "FLASER " << n;
  for (std::size_t i = 0; i < n; ++i) line << ' ' << range(i);
  line << ' ' << x << ' ' << y << " 0.5 " << x + 0.25 << ' ' << y - 0.25 << " 0.75 " << t + 100
       << " host " << t << '\n';
  return line.str();
}

std::string flaser(std::size_t n) {
  return flaser(n, [](std::size_t i) { return 1.0 + 0.01 * static_cast<double>(i); });
}

TEST(CarmenParse, FlaserFieldsAndGeometry) {
  const CarmenLog log = parseCarmenLog(flaser(3) + flaser(4), "mem");
  ASSERT_EQ(log.records.size(), 2u);
  const ScanRecord& odd = log.records[0];
  EXPECT_DOUBLE_EQ(odd.time, 10.0);  // logger_timestamp.
  EXPECT_DOUBLE_EQ(odd.true_pose.x, 1.0);
  EXPECT_DOUBLE_EQ(odd.true_pose.y, 2.0);
  EXPECT_DOUBLE_EQ(odd.true_pose.theta, 0.5);
  EXPECT_DOUBLE_EQ(odd.odometry_pose.x, 1.25);
  EXPECT_DOUBLE_EQ(odd.odometry_pose.y, 1.75);
  EXPECT_DOUBLE_EQ(odd.odometry_pose.theta, 0.75);
  EXPECT_EQ(odd.scan.ranges, (std::vector<float>{1.0f, 1.01f, 1.02f}));
  // Odd n spans -90..+90 degrees in n - 1 steps; even n takes pi / n steps.
  EXPECT_DOUBLE_EQ(odd.scan.angle_min, -kPi / 2);
  EXPECT_DOUBLE_EQ(odd.scan.angle_increment, kPi / 2);
  EXPECT_DOUBLE_EQ(log.records[1].scan.angle_increment, kPi / 4);
}

TEST(CarmenParse, GeometryOptions) {
  CarmenOptions options;
  options.angle_min = -2.0;
  options.fov = 4.0;
  const CarmenLog by_fov = parseCarmenLog(flaser(5) + flaser(4), "mem", options);
  EXPECT_DOUBLE_EQ(by_fov.records[0].scan.angle_min, -2.0);
  EXPECT_DOUBLE_EQ(by_fov.records[0].scan.angle_increment, 1.0);  // 4 / (5 - 1).
  EXPECT_DOUBLE_EQ(by_fov.records[1].scan.angle_increment, 1.0);  // 4 / 4.
  options.angle_increment = 0.125;
  const CarmenLog by_step = parseCarmenLog(flaser(5), "mem", options);
  EXPECT_DOUBLE_EQ(by_step.records[0].scan.angle_increment, 0.125);
  options.time = CarmenTime::Ipc;
  EXPECT_DOUBLE_EQ(parseCarmenLog(flaser(5), "mem", options).records[0].time, 110.0);
}

TEST(CarmenParse, BadOptionsAreRejected) {
  CarmenOptions options;
  options.max_range = -1.0;
  expectContains(errorOf([&] { (void)parseCarmenLog(flaser(3), "mem", options); }),
                 {"mem", "max_range", "positive"});
  options = {};
  options.fov = std::numeric_limits<double>::quiet_NaN();
  expectContains(errorOf([&] { (void)parseCarmenLog(flaser(3), "mem", options); }), {"fov"});
  // Angles past a turn (taken until a probe of Python's read_carmen_log gave 1e300).
  options = {};
  options.fov = 1e300;
  expectContains(errorOf([&] { (void)parseCarmenLog(flaser(3), "mem", options); }),
                 {"option fov = 1e", "at most a turn"});
  options = {};
  options.angle_min = -7.0;
  expectContains(errorOf([&] { (void)parseCarmenLog(flaser(3), "mem", options); }),
                 {"option angle_min = -7", "within a turn of 0"});
  options = {};
  options.angle_min = -kPi;
  options.fov = 2.0 * kPi;
  EXPECT_NO_THROW((void)parseCarmenLog(flaser(3), "mem", options));
}

TEST(CarmenParse, SkippedLinesAreCountedByType) {
  const std::string text =
      "# a comment\n"
      "## another\n"
      "PARAM robot_frontlaser_offset 0.0 nohost 0\n"
      "\n"
      "   \t \n" +
      flaser(3) +
      "ODOM 1 2 3 0 0 0 1.0 host 1.0\n"
      "NEFF 30\n"
      "RLASER 1 2.0 0 0 0 0 0 0 1 host 1\n"
      "TRUEPOS 1 2 3 1 2 3 1 host 1\n"
      "RLASER whatever\n" +
      flaser(3);
  const CarmenLog log = parseCarmenLog(text, "mem");
  EXPECT_EQ(log.lines.flaser, 2u);
  EXPECT_EQ(log.lines.comment, 2u);
  EXPECT_EQ(log.lines.param, 1u);
  EXPECT_EQ(log.lines.blank, 2u);
  EXPECT_EQ(log.lines.odom, 1u);
  EXPECT_EQ(log.lines.neff, 1u);
  EXPECT_EQ(log.lines.other, 3u);
  EXPECT_EQ(log.lines.total(), 12u);
  EXPECT_EQ(log.other_types, (std::map<std::string, std::size_t>{{"RLASER", 2}, {"TRUEPOS", 1}}));
}

TEST(CarmenParse, WindowsLineEndingsAndNoFinalNewline) {
  std::string text = flaser(3);
  text.insert(text.size() - 1, "\r");
  text += flaser(3);
  text.pop_back();
  const CarmenLog log = parseCarmenLog(text, "mem");
  ASSERT_EQ(log.records.size(), 2u);
  EXPECT_DOUBLE_EQ(log.records[0].time, 10.0);
  EXPECT_DOUBLE_EQ(log.records[1].time, 10.0);
}

// ROBOTLASER1 with a laser 0.3 m ahead of the robot and turned by 0.1 rad; robot at
// (2, 1) facing +y, so the laser sits at (2, 1.3) facing pi/2 + 0.1.
std::string robotlaser1() {
  return "ROBOTLASER1 0 -1.5 3.0 0.75 20.0 0.01 0 5 1 2 3 4 20 2 0.5 0.6 "
         "2 1.3 1.6707963267948966 2 1 1.5707963267948966 0.1 0.2 1 0.5 0.3 "
         "1234.5 host 12.5\n";
}

TEST(CarmenParse, Robotlaser1CarriesItsOwnGeometry) {
  const CarmenLog log = parseCarmenLog("# log\n" + robotlaser1(), "mem");
  EXPECT_EQ(log.lines.robotlaser1, 1u);
  ASSERT_EQ(log.records.size(), 1u);
  const ScanRecord& record = log.records[0];
  EXPECT_EQ(record.scan.ranges, (std::vector<float>{1, 2, 3, 4, 20}));
  EXPECT_DOUBLE_EQ(record.scan.angle_min, -1.5);
  EXPECT_DOUBLE_EQ(record.scan.angle_increment, 0.75);
  EXPECT_DOUBLE_EQ(record.time, 12.5);
  EXPECT_DOUBLE_EQ(record.true_pose.x, 2.0);
  EXPECT_DOUBLE_EQ(record.true_pose.y, 1.0);
  EXPECT_DOUBLE_EQ(record.odometry_pose.theta, kPi / 2);
  // The laser pose relative to the robot: 0.3 m straight ahead, turned 0.1 rad.
  EXPECT_NEAR(record.scan.mounting.x, 0.3, 1e-12);
  EXPECT_NEAR(record.scan.mounting.y, 0.0, 1e-12);
  EXPECT_NEAR(record.scan.mounting.theta, 0.1, 1e-12);
  const Pose2D laser = record.true_pose.compose(record.scan.mounting);
  EXPECT_NEAR(laser.x, 2.0, 1e-12);
  EXPECT_NEAR(laser.y, 1.3, 1e-12);
  // One scan of five readings has no ceiling to detect, so the line's maximum_range is used
  // and the 20 m reading counts as no return.
  EXPECT_FALSE(log.detected_max_range.has_value());
  EXPECT_DOUBLE_EQ(record.scan.range_max, 20.0);
  EXPECT_EQ(log.no_return_readings, 1u);
}

// ---- Sanity of timestamps and poses ------------------------------------------------------

// Which warnings each shared log deserves. Durations are SOURCES.md's last minus first logger
// timestamp where those are sane; the repeat counts (scans with the timestamp of the scan before
// them) were counted with awk. csail.corrected.log prints its timestamps to 6 significant
// digits (1.13486e+09, then 1.13487e+09), so they stand still but for one 10,000 s jump.
struct SaneExpectation {
  const char* path;
  std::vector<std::string> warnings;  // A part of each warning, in order.
  std::optional<double> duration;
};

TEST(CarmenSanity, SharedLogsWarnOnlyWhereTheyShould) {
  const std::vector<SaneExpectation> expected = {
      {"intel_research_lab/intel.gfs.log", {}, 2683.77 - 32.9068},
      {"freiburg_079/freiburg-079-corrected.log", {}, 1061.5 - 0.227623},
      {"aces3_austin/aces-corrected.log", {}, 1339.08 - 21.0199},
      {"mit_csail/mit-csail.clf",
       {"the poses look like raw odometry, not corrected poses (a .clf log with no ODOM line)"},
       424.077432 - 0.086295},
      {"freiburg_campus/freiburg-campus-corrected.log",
       {"timestamps stand still: all 2008 scans have the timestamp 0 s; the log gives no duration"}, std::nullopt},
      {"mit_killian_court/infinite-corridor-corrected.log",
       {"timestamps jump forward by more than an hour 1 time (first at line 63: -1.82 s -> 4294970000 s)",
        "timestamps stand still: 1936 of 1941 scans have the timestamp of the scan before them"},
       std::nullopt},
      {"mit_csail/csail.corrected.log",
       {"timestamps jump forward by more than an hour 1 time (first at line 2838: 1134860000 s -> 1134870000 s)",
        "timestamps stand still: 404 of 406 scans"},
       std::nullopt},
  };
  for (const SaneExpectation& log_expected : expected) {
    SCOPED_TRACE(log_expected.path);
    const std::string path = sharedPath(log_expected.path);
    const CarmenLog log = readCarmenLog(path);
    ASSERT_EQ(log.warnings.size(), log_expected.warnings.size());
    for (std::size_t i = 0; i < log.warnings.size(); ++i) {
      EXPECT_EQ(log.warnings[i].rfind(path + ": ", 0), 0u) << log.warnings[i];
      EXPECT_NE(log.warnings[i].find(log_expected.warnings[i]), std::string::npos) << log.warnings[i];
      EXPECT_EQ(log.warnings[i].find('\n'), std::string::npos);
    }
    ASSERT_EQ(log.duration.has_value(), log_expected.duration.has_value());
    if (log.duration) {
      EXPECT_NEAR(*log.duration, *log_expected.duration, 1e-6);
    }
  }
}

std::string flaserAt(double x, double t) {
  return flaser(2, [](std::size_t) { return 1.0; }, x, 2.0, t);
}

TEST(CarmenSanity, StepsBackBeyondASecondSplitTheDuration) {
  // 10, 20, then back 5 s to 15 (not sane), back 0.5 s to 14.5 (within the tolerance), 30:
  // runs [10, 20] and [14.5, 30], 10 + 15.5 = 25.5 s.
  const CarmenLog log =
      parseCarmenLog(flaserAt(1, 10) + flaserAt(2, 20) + flaserAt(3, 15) + flaserAt(4, 14.5) + flaserAt(5, 30), "m");
  ASSERT_EQ(log.warnings.size(), 1u);
  EXPECT_EQ(log.warnings[0],
            "m: timestamps step back by more than 1 s 1 time (first at line 3: 20 s -> 15 s); the duration leaves "
            "these steps out");
  ASSERT_TRUE(log.duration.has_value());
  EXPECT_DOUBLE_EQ(*log.duration, 25.5);
  EXPECT_DOUBLE_EQ(log.last_time - log.first_time, 20.0);  // What a naive duration would say.
}

TEST(CarmenSanity, JumpsOfMoreThanAnHourAreCountedAndLeftOut) {
  // Two jumps of 4999 s: runs [0, 1], [5000, 5001], [10000, 10002], 1 + 1 + 2 = 4 s. A step of
  // exactly 3600 s is sane.
  const CarmenLog log = parseCarmenLog(flaserAt(1, 0) + flaserAt(2, 1) + flaserAt(3, 5000) + flaserAt(4, 5001) +
                                           flaserAt(5, 10000) + flaserAt(6, 10002),
                                       "m");
  ASSERT_EQ(log.warnings.size(), 1u);
  EXPECT_EQ(log.warnings[0],
            "m: timestamps jump forward by more than an hour 2 times (first at line 3: 1 s -> 5000 s); the duration "
            "leaves these steps out");
  EXPECT_DOUBLE_EQ(log.duration.value_or(-1), 4.0);
  const CarmenLog hour = parseCarmenLog(flaserAt(1, 0) + flaserAt(2, 3600), "m");
  EXPECT_TRUE(hour.warnings.empty());
  EXPECT_DOUBLE_EQ(hour.duration.value_or(-1), 3600.0);
}

TEST(CarmenSanity, TimestampsThatStandStillGiveNoDuration) {
  const CarmenLog zero = parseCarmenLog(flaserAt(1, 0) + flaserAt(2, 0) + flaserAt(3, 0), "m");
  ASSERT_EQ(zero.warnings.size(), 1u);
  EXPECT_EQ(zero.warnings[0],
            "m: timestamps stand still: all 3 scans have the timestamp 0 s; the log gives no duration");
  EXPECT_FALSE(zero.duration.has_value());
  // 3 of 5 scans repeat the one before (more than half of the 4 steps): no duration either.
  const CarmenLog mostly =
      parseCarmenLog(flaserAt(1, 7) + flaserAt(2, 7) + flaserAt(3, 7) + flaserAt(4, 7) + flaserAt(5, 8), "m");
  ASSERT_EQ(mostly.warnings.size(), 1u);
  EXPECT_EQ(mostly.warnings[0],
            "m: timestamps stand still: 3 of 5 scans have the timestamp of the scan before them; the log gives no "
            "duration");
  EXPECT_FALSE(mostly.duration.has_value());
  // Half of the steps repeating is still a log with a duration; one scan is no warning.
  const CarmenLog half = parseCarmenLog(flaserAt(1, 7) + flaserAt(2, 7) + flaserAt(3, 9), "m");
  EXPECT_TRUE(half.warnings.empty());
  EXPECT_DOUBLE_EQ(half.duration.value_or(-1), 2.0);
  const CarmenLog single = parseCarmenLog(flaserAt(1, 7), "m");
  EXPECT_TRUE(single.warnings.empty());
  EXPECT_DOUBLE_EQ(single.duration.value_or(-1), 0.0);
  // Every step back (a log written in reverse): the steps back are the one warning, not a
  // stand-still of "0 of 3 scans".
  const CarmenLog reversed = parseCarmenLog(flaserAt(1, 30) + flaserAt(2, 20) + flaserAt(3, 10), "m");
  ASSERT_EQ(reversed.warnings.size(), 1u);
  EXPECT_NE(reversed.warnings[0].find("m: timestamps step back by more than"), std::string::npos) << reversed.warnings[0];
  EXPECT_FALSE(reversed.duration.has_value());
}

TEST(CarmenSanity, RawOdometryPosesAreNamed) {
  const std::string scans = flaserAt(1, 1) + flaserAt(2, 2);
  // A .clf (any case) without ODOM lines; the same lines in a .log are fine.
  const CarmenLog clf = parseCarmenLog(scans, "run.CLF");
  ASSERT_EQ(clf.warnings.size(), 1u);
  EXPECT_EQ(clf.warnings[0].rfind("run.CLF: the poses look like raw odometry, not corrected poses (a .clf log with "
                                  "no ODOM line); ",
                                  0),
            0u)
      << clf.warnings[0];
  EXPECT_TRUE(parseCarmenLog(scans, "run.log").warnings.empty());
  // FLASER poses (x, 2.0, 0.5) equal to the ODOM line before them, within 1 mm and 1 mrad.
  const auto odom = [](double x, double y, double theta) {
    std::ostringstream line;
    line << "ODOM " << x << ' ' << y << ' ' << theta << " 0 0 0 5 host 5\n";
    return line.str();
  };
  const CarmenLog raw =
      parseCarmenLog(odom(1.0005, 2.0, 0.5) + flaserAt(1, 1) + odom(2, 2.0, 0.5009) + flaserAt(2, 2), "raw.log");
  ASSERT_EQ(raw.warnings.size(), 1u);
  EXPECT_NE(raw.warnings[0].find("(2 of 2 FLASER poses equal the ODOM pose before them)"), std::string::npos)
      << raw.warnings[0];
  // Corrected: the FLASER pose is not the ODOM pose (off by 2 mm, or 0.1 m), or only half are.
  EXPECT_TRUE(parseCarmenLog(odom(1.002, 2.0, 0.5) + flaserAt(1, 1) + odom(2, 2.1, 0.5) + flaserAt(2, 2), "c.log")
                  .warnings.empty());
  EXPECT_TRUE(parseCarmenLog(odom(1, 2.0, 0.5) + flaserAt(1, 1) + odom(2, 2.1, 0.5) + flaserAt(2, 2), "c.clf")
                  .warnings.empty());
  // A malformed ODOM line is skipped, not an error, and gives no pose.
  const CarmenLog bad = parseCarmenLog("ODOM x y z 0 0 0 5 host 5\n" + scans, "b.log");
  EXPECT_EQ(bad.lines.odom, 1u);
  EXPECT_TRUE(bad.warnings.empty());
}

TEST(CarmenDetect, NoCeilingInSpreadReadings) {
  std::string text;
  for (int k = 0; k < 50; ++k) {
    text += flaser(180, [k](std::size_t i) {
      return 0.5 + 0.001 * static_cast<double>(i * 50 + static_cast<std::size_t>(k));
    });
  }
  const CarmenLog log = parseCarmenLog(text, "mem");
  EXPECT_FALSE(log.detected_max_range.has_value());
  EXPECT_EQ(log.no_return_readings, 0u);
  float longest = 0.0f;
  for (const ScanRecord& record : log.records) {
    for (const float r : record.scan.ranges) longest = std::max(longest, r);
  }
  EXPECT_GT(log.range_max, static_cast<double>(longest));
}

TEST(CarmenDetect, PileAtAnUnusualValueIsACeiling) {
  // A 30 m scanner in the open: real echoes reach 29.8-29.95 m (a few in each 1 cm slice
  // below the ceiling), and every tenth reading is 30.0, a value on no list of ceilings.
  std::string text;
  for (int k = 0; k < 50; ++k) {
    text += flaser(100, [k](std::size_t i) {
      return i % 10 == 0 ? 30.0 : (29.95 - 0.003 * k) * static_cast<double>(i) / 99.0;
    });
  }
  const CarmenLog log = parseCarmenLog(text, "mem");
  ASSERT_TRUE(log.detected_max_range.has_value());
  EXPECT_DOUBLE_EQ(*log.detected_max_range, 30.0);
  EXPECT_EQ(log.no_return_readings, 500u);
}

TEST(CarmenDetect, SmearedCeilingStartsAtItsDenseSlice) {
  // Like Killian Court: no-returns spread over 51.05-51.16 m, one real echo at 51.01 m and
  // long returns up to 50.9 m.
  std::string text;
  for (int k = 0; k < 20; ++k) {
    text += flaser(100, [k](std::size_t i) {
      if (i < 5) return 51.05 + 0.02 * static_cast<double>(i) + 0.001 * k;  // Up to 51.149.
      if (i == 5 && k == 0) return 51.01;
      return 0.5 + 0.5 * static_cast<double>(i);  // Up to 50 m.
    });
  }
  const CarmenLog log = parseCarmenLog(text, "mem");
  ASSERT_TRUE(log.detected_max_range.has_value());
  EXPECT_NEAR(*log.detected_max_range, 51.05, 1e-5);
  EXPECT_EQ(log.no_return_readings, 100u);
}

TEST(CarmenDetect, OptionOverridesTheDetectedCeiling) {
  CarmenOptions options;
  options.max_range = 40.0;
  const CarmenLog log =
      readCarmenLog(sharedPath("aces3_austin/aces-corrected.log"), options);
  ASSERT_TRUE(log.detected_max_range.has_value());
  EXPECT_DOUBLE_EQ(*log.detected_max_range, static_cast<double>(50.0f));
  EXPECT_DOUBLE_EQ(log.range_max, 40.0);
  EXPECT_DOUBLE_EQ(log.records.back().scan.range_max, 40.0);
  EXPECT_GT(log.no_return_readings, 620u);
}

// Issue 14, item 6: a log whose readings are all the same was taken as all no-returns and
// mapped nothing. Without returns beneath it a pile is no ceiling, unless it sits at a value
// SICK scanners use for "no echo" (then the CLI refuses the log, test_cli.cpp).
TEST(CarmenDetect, IdenticalReadingsAreReturnsUnlessAtAKnownCeiling) {
  std::string text;
  for (int k = 0; k < 20; ++k) text += flaser(180, [](std::size_t) { return 5.0; });
  const CarmenLog log = parseCarmenLog(text, "mem");
  EXPECT_FALSE(log.detected_max_range.has_value());
  EXPECT_EQ(log.no_return_readings, 0u);
  EXPECT_GT(log.range_max, 5.0);
  text.clear();
  for (int k = 0; k < 20; ++k) text += flaser(180, [](std::size_t) { return 81.83; });
  const CarmenLog sick = parseCarmenLog(text, "mem");
  ASSERT_TRUE(sick.detected_max_range.has_value());
  EXPECT_FLOAT_EQ(static_cast<float>(*sick.detected_max_range), 81.83f);
  EXPECT_EQ(sick.no_return_readings, 3600u);
}

TEST(CarmenDetect, EmptyRecordsHaveNoCeiling) {
  EXPECT_FALSE(detectMaxRange({}).has_value());
}

// Error cases: each names the file, the 1-based line, the field and what was expected.
class CarmenErrors : public ::testing::Test {
 protected:
  // readCarmenLog's message, which CarmenLogFile (the streaming reader) must give too.
  std::string errorFor(const std::string& text) {
    const std::string path = dir.write("bad.log", text);
    const std::string held = errorOf([&] { (void)readCarmenLog(path); });
    EXPECT_EQ(errorOf([&] { const CarmenLogFile streamed(path); }), held);
    return held;
  }
  std::string file() const { return dir / "bad.log"; }
  TempDir dir;
};

TEST_F(CarmenErrors, MissingFile) {
  const std::string path = dir / "absent.log";
  expectContains(errorOf([&] { (void)readCarmenLog(path); }),
                 {"CARMEN log '" + path + "' does not exist"});
}

TEST_F(CarmenErrors, NoLaserLines) {
  expectContains(errorFor("# only a comment\nODOM 1 2 3 0 0 0 1 host 1\n"),
                 {file(), "no FLASER or ROBOTLASER1 line in 2 lines"});
  expectContains(errorFor(""), {file(), "no FLASER or ROBOTLASER1 line in 0 lines"});
}

TEST_F(CarmenErrors, NonNumericRangeNamesTheBeam) {
  std::string bad = flaser(180);
  // Replace range 17 (the 19th field) with a word.
  std::size_t at = 0;
  for (int i = 0; i < 18; ++i) at = bad.find(' ', at) + 1;
  bad.replace(at, bad.find(' ', at) - at, "abc");
  expectContains(errorFor("# header\n" + flaser(180) + bad),
                 {file() + ":3: FLASER range 17 of 180: expected a number, got 'abc'"});
}

TEST_F(CarmenErrors, ShortAndLongLines) {
  std::string shorter = flaser(10);
  shorter.erase(shorter.rfind(" host"));  // Drops ipc_hostname and logger_timestamp.
  expectContains(errorFor(flaser(10) + shorter + "\n"),
                 {file() + ":2: FLASER line: has 19 fields; n = 10", "needs exactly 21"});
  std::string longer = flaser(10);
  longer.insert(longer.size() - 1, " 7");
  expectContains(errorFor(longer), {file() + ":1: FLASER line: has 22 fields", "exactly 21"});
  expectContains(errorFor("FLASER\n"), {file() + ":1: FLASER n (the beam count)", "ends after 1"});
}

TEST_F(CarmenErrors, BeamCountMustBeAPositiveInteger) {
  for (const std::string n : {"0", "-3", "abc", "1.5", "3x"}) {
    SCOPED_TRACE(n);
    expectContains(errorFor("\n\nFLASER " + n + " 1 2 3 0 0 0 0 0 0 1 host 1\n"),
                   {file() + ":3: FLASER n (the beam count): expected a positive integer up to 1000000, got '" +
                    n + "'"});
  }
}

TEST_F(CarmenErrors, NonFiniteAndNonNumericPoseFields) {
  expectContains(errorFor("FLASER 2 1 2 nan 0 0 0 0 0 1 host 1\n"),
                 {file() + ":1: FLASER x: expected a finite number, got 'nan'"});
  expectContains(errorFor("FLASER 2 1 2 0 0 0 0 0 inf 1 host 1\n"),
                 {file() + ":1: FLASER odom_theta: expected a finite number, got 'inf'"});
  expectContains(errorFor("FLASER 2 1 2 0 1e999 0 0 0 0 1 host 1\n"),
                 {":1: FLASER y: expected a finite number, got '1e999'"});
  expectContains(errorFor("FLASER 2 1 inf 0 0 0 0 0 0 1 host 1\n"),
                 {":1: FLASER range 2 of 2: expected a finite number"});
  expectContains(errorFor("FLASER 2 1 2 0 0 0 0 0 0 noon host 1\n"),
                 {":1: FLASER ipc_timestamp: expected a number, got 'noon'"});
  expectContains(errorFor("FLASER 2 1 2 0 0 0 0 0 0 1 host -\n"),
                 {":1: FLASER logger_timestamp: expected a number, got '-'"});
}

// The sweep's angles are checked against a turn: a start bearing, a field of view and the
// resolution's n - 1 steps (the line's 5 beams: 4 steps).
TEST_F(CarmenErrors, Robotlaser1SweepMustFitATurn) {
  const std::string head = "ROBOTLASER1 0 -1.5 3.0 0.75 ";
  auto with = [&](const std::string& angles) {
    std::string line = robotlaser1();
    line.replace(0, head.size(), "ROBOTLASER1 0 " + angles + " ");
    return errorFor(line);
  };
  expectContains(with("-1.5 1e300 0.75"), {":1: ROBOTLASER1 fov: expected a field of view in [0, 2 pi] radians, got '1e300'"});
  expectContains(with("-1.5 3.0 -1"), {":1: ROBOTLASER1 angular_resolution: expected an angle >= 0 radians whose 4 steps "
                                       "sweep at most 2 pi (0: the field of view over the beams), got '-1'"});
  expectContains(with("-1.5 3.0 2"), {"whose 4 steps sweep at most 2 pi", "got '2'"});
  expectContains(with("100 3.0 0.75"), {":1: ROBOTLASER1 start_angle: expected a bearing within 2 pi of 0 radians, got '100'"});
  expectContains(with("-1.5 0 0"), {":1: ROBOTLASER1 angular_resolution: expected a positive angle, or a positive fov"});
  // A resolution of 0 takes the field of view over the beams, as before.
  std::string zero = robotlaser1();
  zero.replace(0, head.size(), "ROBOTLASER1 0 -1.5 3.0 0 ");
  const CarmenLog log = parseCarmenLog(zero, "mem");
  ASSERT_EQ(log.records.size(), 1u);
  EXPECT_DOUBLE_EQ(log.records[0].scan.angle_increment, 0.75);
}

TEST_F(CarmenErrors, Robotlaser1Fields) {
  std::string line = robotlaser1();
  // num_remissions (field 15: after the 9 leading fields and 5 ranges) becomes "two".
  const std::string good_counts = " 20 2 0.5";
  line.replace(line.find(good_counts), good_counts.size(), " 20 two 0.5");
  expectContains(errorFor(robotlaser1() + line),
                 {file() + ":2: ROBOTLASER1 num_remissions: expected a non-negative integer up to 1000000, "
                           "got 'two'"});
  expectContains(errorFor("ROBOTLASER1 0 -1.5 3.0 0.75 20.0 0.01 0 5 1 2\n"),
                 {":1: ROBOTLASER1 num_remissions: the line ends after 11 fields"});
  std::string bad_angle = robotlaser1();
  bad_angle.replace(bad_angle.find("-1.5"), 4, "left");
  expectContains(errorFor(bad_angle),
                 {":1: ROBOTLASER1 start_angle: expected a number, got 'left'"});
  std::string bad_robot = robotlaser1();
  bad_robot.replace(bad_robot.find(" 2 1 1.57"), 9, " 2 up 1.57");
  expectContains(errorFor(bad_robot), {":1: ROBOTLASER1 robot_y: expected a number, got 'up'"});
}


// ---- CarmenLogFile: the same logs, streamed from the file ----------------------------------

void expectSameRecord(const ScanRecord& held, const ScanRecord& streamed, std::size_t index) {
  SCOPED_TRACE("record " + std::to_string(index));
  EXPECT_EQ(streamed.time, held.time);
  EXPECT_EQ(streamed.true_pose.position(), held.true_pose.position());
  EXPECT_EQ(streamed.true_pose.theta, held.true_pose.theta);
  EXPECT_EQ(streamed.odometry_pose.position(), held.odometry_pose.position());
  EXPECT_EQ(streamed.odometry_pose.theta, held.odometry_pose.theta);
  EXPECT_EQ(streamed.scan.ranges, held.scan.ranges);
  EXPECT_EQ(streamed.scan.angle_min, held.scan.angle_min);
  EXPECT_EQ(streamed.scan.angle_increment, held.scan.angle_increment);
  EXPECT_EQ(streamed.scan.range_min, held.scan.range_min);
  EXPECT_EQ(streamed.scan.range_max, held.scan.range_max);
  EXPECT_EQ(streamed.scan.mounting.position(), held.scan.mounting.position());
  EXPECT_EQ(streamed.scan.mounting.theta, held.scan.mounting.theta);
}

// Streams 'path' and expects readCarmenLog's log: every field of the summary, and the records.
void expectStreamedAsHeld(const std::string& path, const CarmenOptions& options = {}) {
  SCOPED_TRACE(path);
  const CarmenLog held = readCarmenLog(path, options);
  const CarmenLogFile file(path, options);
  const CarmenLog& streamed = file.summary();
  EXPECT_TRUE(streamed.records.empty());
  EXPECT_EQ(streamed.path, held.path);
  EXPECT_EQ(streamed.record_count, held.records.size());
  EXPECT_EQ(held.record_count, held.records.size());
  EXPECT_EQ(streamed.readings, held.readings);
  EXPECT_EQ(streamed.shortest_reading, held.shortest_reading);
  EXPECT_EQ(streamed.longest_reading, held.longest_reading);
  EXPECT_EQ(streamed.poses_box.min(), held.poses_box.min());
  EXPECT_EQ(streamed.poses_box.max(), held.poses_box.max());
  EXPECT_EQ(streamed.detected_max_range, held.detected_max_range);
  EXPECT_EQ(streamed.range_max, held.range_max);
  EXPECT_EQ(streamed.no_return_readings, held.no_return_readings);
  EXPECT_EQ(streamed.lines.flaser, held.lines.flaser);
  EXPECT_EQ(streamed.lines.robotlaser1, held.lines.robotlaser1);
  EXPECT_EQ(streamed.lines.odom, held.lines.odom);
  EXPECT_EQ(streamed.lines.total(), held.lines.total());
  EXPECT_EQ(streamed.other_types, held.other_types);
  EXPECT_EQ(streamed.first_time, held.first_time);
  EXPECT_EQ(streamed.last_time, held.last_time);
  EXPECT_EQ(streamed.duration, held.duration);
  EXPECT_EQ(streamed.warnings, held.warnings);
  std::size_t i = 0;
  file.forEachRecord([&](const ScanRecord& record) {
    if (i < held.records.size()) expectSameRecord(held.records[i], record, i);
    ++i;
  });
  EXPECT_EQ(i, held.records.size());
}

TEST(CarmenLogFile, StreamsTheSharedLogsAsReadCarmenLogHoldsThem) {
  expectStreamedAsHeld(sharedPath("intel_research_lab/intel.gfs.log"));
  expectStreamedAsHeld(sharedPath("mit_csail/mit-csail.clf"));  // Raw odometry: a warning.
  expectStreamedAsHeld(sharedPath("mit_csail/csail.corrected.log"));  // Timestamps stand still.
  expectStreamedAsHeld(sharedPath("aces3_austin/aces-corrected.log"));  // The 50 m ceiling.
  CarmenOptions options;
  options.max_range = 30.0;
  options.time = CarmenTime::Ipc;
  expectStreamedAsHeld(sharedPath("intel_research_lab/intel.gfs.log"), options);
}

TEST(CarmenLogFile, StreamsSmallLogsAsReadCarmenLogHoldsThem) {
  const TempDir dir;
  const auto spread = [](std::size_t i) { return 0.5 + 0.37 * static_cast<double>(i % 23); };
  const auto piled = [](std::size_t i) { return i % 4 == 0 ? 33.3 : 1.0 + 0.1 * static_cast<double>(i % 50); };
  std::string pile;
  for (int i = 0; i < 20; ++i) pile += flaser(200, piled, i, 0.5 * i, i);
  std::string crlf = flaser(3);
  crlf.insert(crlf.size() - 1, "\r");
  const std::vector<std::pair<std::string, std::string>> logs = {
      {"spread.log", flaser(180, spread) + flaser(181, spread, 3.0, -1.0, 11.0)},
      {"pile.log", pile},
      {"robotlaser.log", "# a comment\nPARAM x 1\n" + robotlaser1() + "ODOM 1 2 3 0 0 0 1 host 1\n" + flaser(4)},
      {"jumps.clf", flaserAt(1, 10) + flaserAt(2, 20) + flaserAt(3, 15) + flaserAt(4, 5000) + flaserAt(5, 5000)},
      {"odometry.log", "ODOM 1 2 0.5 0 0 0 1 host 1\n" + flaser(2, spread, 1.0, 2.0, 1.0) +
                           "ODOM 1 2 0.5 0 0 0 1 host 1\n" + flaser(2, spread, 1.0, 2.0, 2.0) + "RLASER 1 2\n"},
      {"crlf_no_final_newline.log", crlf + flaser(5).substr(0, flaser(5).size() - 1)},
  };
  for (const auto& [name, text] : logs) expectStreamedAsHeld(dir.write(name, text));
}

TEST(CarmenLogFile, LinesLongerThanAReadAndAcrossReadsAreWhole) {
  // The file is read a MiB at a time: a 150,000-beam line (1.4 MB) spans two or three reads,
  // and the short lines around it end at every offset within a read.
  const TempDir dir;
  std::string text;
  for (int i = 0; i < 1500; ++i) text += flaser(1 + static_cast<std::size_t>(i % 97));
  text += flaser(150'000, [](std::size_t i) { return 1.0 + 1e-6 * static_cast<double>(i); });
  for (int i = 0; i < 1500; ++i) text += flaser(1 + static_cast<std::size_t>(i % 89));
  ASSERT_GT(text.size(), std::size_t{2} << 20);
  text.pop_back();  // No newline at the end.
  const std::string path = dir.write("long.log", text);
  expectStreamedAsHeld(path);
  // Read again, the same records (and the longest whole).
  const CarmenLogFile file(path);
  std::size_t longest = 0, records = 0;
  file.forEachRecord([&](const ScanRecord& record) {
    longest = std::max(longest, record.scan.size());
    ++records;
  });
  EXPECT_EQ(longest, 150'000u);
  EXPECT_EQ(records, 3001u);
  EXPECT_EQ(file.summary().record_count, 3001u);
}

TEST(CarmenLogFile, SummaryHoldsTheReadingsAndThePosesBox) {
  // Hand values: readings 1, 2, 3 at (1, 2) and 0.5, 7 at (-3, 4).
  const TempDir dir;
  const std::string path = dir.write(
      "two.log", "FLASER 3 1 2 3 1 2 0 1 2 0 5 host 5\nFLASER 2 0.5 7 -3 4 0 -3 4 0 6 host 6\n");
  const CarmenLogFile file(path);
  const CarmenLog& log = file.summary();
  EXPECT_EQ(log.record_count, 2u);
  EXPECT_EQ(log.readings, 5u);
  EXPECT_EQ(log.shortest_reading, 0.5f);
  EXPECT_EQ(log.longest_reading, 7.0f);
  EXPECT_EQ(log.poses_box.min(), Eigen::Vector2d(-3.0, 2.0));
  EXPECT_EQ(log.poses_box.max(), Eigen::Vector2d(1.0, 4.0));
  EXPECT_DOUBLE_EQ(log.duration.value_or(-1.0), 1.0);
}

TEST(CarmenLogFile, AFileChangedAfterItWasReadIsRefused) {
  const TempDir dir;
  const std::string path = dir.write("run.log", flaser(3) + flaser(4));
  const CarmenLogFile file(path);
  (void)dir.write("run.log", flaser(3) + flaser(4) + flaser(5));
  expectContains(errorOf([&] { file.forEachRecord([](const ScanRecord&) {}); }),
                 {"CARMEN log '" + path + "' changed while it was being mapped", "expected the same file"});
  std::filesystem::remove(path);
  expectContains(errorOf([&] { file.forEachRecord([](const ScanRecord&) {}); }),
                 {"CARMEN log '" + path + "' does not exist"});
}

TEST(CarmenLogFile, RefusesWhatIsNotARegularFile) {
  const TempDir dir;
  expectContains(errorOf([&] { const CarmenLogFile file(dir.path().string()); }), {"is a folder; expected a file"});
  expectContains(errorOf([&] { const CarmenLogFile file("/dev/zero"); }),
                 {"'/dev/zero' is a character device; expected a regular file"});
}

}  // namespace
}  // namespace agm::io
