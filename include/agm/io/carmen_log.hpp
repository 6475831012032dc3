#pragma once
// CARMEN robot logs (.log, .clf): the laser lines become ScanRecords; everything else is
// counted and skipped. readCarmenLog holds a log's records; CarmenLogFile streams them from
// the file, for mapping in memory that does not grow with the log.
//
// Two laser messages are read:
//   FLASER n r_1 ... r_n x y theta odom_x odom_y odom_theta ipc_timestamp ipc_hostname
//          logger_timestamp
//   ROBOTLASER1 laser_type start_angle fov angular_resolution maximum_range accuracy
//          remission_mode n r_1 ... r_n m e_1 ... e_m laser_x laser_y laser_theta
//          robot_x robot_y robot_theta tv rv forward_safety_dist side_safety_dist turn_axis
//          ipc_timestamp ipc_hostname logger_timestamp
// ODOM, NEFF (GMapping's particle count), PARAM, comment ('#...'), blank and any other
// lines are counted by type and skipped.

#include "agm/sensor/laser_scan.hpp"

#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

struct stat;

namespace agm::io {

// Which of a line's two timestamps becomes ScanRecord::time.
enum class CarmenTime {
  Logger,  // The last field: seconds since the logger started, i.e. since the run began.
  Ipc,     // The field before the host name: when the message was sent (often Unix time).
};

struct CarmenOptions {
  // FLASER lines carry no geometry. By the GMapping/CARMEN convention for SICK LMS scanners
  // the first beam is at -90 degrees (the robot's right), beams run counter-clockwise, and the
  // 180 degrees of view give a step of pi / n for an even n (180, 360: -90 ... +89 or +89.5
  // degrees) and pi / (n - 1) for an odd n (181, 361: -90 ... +90 degrees). These options
  // override that for FLASER lines only; ROBOTLASER1 lines state their own geometry.
  std::optional<double> angle_min;        // Bearing of the first beam, radians.
  std::optional<double> fov;              // Replaces pi in the step rule above, radians.
  std::optional<double> angle_increment;  // The step itself, radians; wins over 'fov'.
  // The no-return ceiling for every laser line. When empty it is detected per log (see
  // detectMaxRange); readings at or above it mean "no return".
  std::optional<double> max_range;
  // Readings below this are invalid (LaserScan::range_min). The default treats the 0 some
  // drivers write for a failed reading as invalid; the shortest real reading in the shared
  // logs is 0.12 m.
  double min_range = 0.01;
  CarmenTime time = CarmenTime::Logger;
};

// How many lines of each kind a log held.
struct CarmenLineCounts {
  std::size_t flaser = 0;
  std::size_t robotlaser1 = 0;
  std::size_t odom = 0;
  std::size_t neff = 0;
  std::size_t param = 0;
  std::size_t comment = 0;  // Lines whose first field starts with '#'.
  std::size_t blank = 0;    // Empty or whitespace-only lines.
  std::size_t other = 0;    // Any other message type; see CarmenLog::other_types.
  [[nodiscard]] std::size_t total() const {
    return flaser + robotlaser1 + odom + neff + param + comment + blank + other;
  }
};

struct CarmenLog {
  std::string path;                 // The file read (or the name given to parseCarmenLog).
  std::vector<ScanRecord> records;  // One per laser line, in file order (CarmenLogFile: none).
  std::size_t record_count = 0;     // The laser lines: records.size() when they are held.
  std::size_t readings = 0;         // The records' readings, all told.
  float shortest_reading = 0.0f;    // Over every record's readings.
  float longest_reading = 0.0f;
  Eigen::AlignedBox2d poses_box;    // The records' true_pose positions.
  // What detectMaxRange found, whether or not CarmenOptions::max_range overrode it.
  std::optional<double> detected_max_range;
  // The LaserScan::range_max given to FLASER records: the option, else the detected ceiling,
  // else just above the longest reading (then no reading counts as a no-return).
  double range_max = 0.0;
  std::size_t no_return_readings = 0;  // Readings >= their scan's range_max.
  CarmenLineCounts lines;
  std::map<std::string, std::size_t> other_types;  // Skipped message types and their counts.
  double first_time = 0.0;  // records.front().time.
  double last_time = 0.0;   // records.back().time.
  // The seconds the log covers, from its sane timestamps only: the sum, over the runs of
  // scans between insane steps (below), of each run's latest minus earliest time. Empty when
  // the timestamps stand still (below).
  std::optional<double> duration;
  // What looks wrong with the log, at most one line per kind, each naming the file (without
  // a "warning:" prefix); empty for a sane log. The kinds:
  //  - timestamps step back by more than kCarmenBackwardTolerance, or forward by more than
  //    kCarmenLargestStep (how often, and the first such step with its line and both times);
  //  - the timestamps stand still: more than half of the scans have the timestamp of the
  //    scan before them, or apart from the steps above they never advance; the log then gives
  //    no duration;
  //  - the poses look like raw odometry rather than corrected poses: the file is a .clf with
  //    no ODOM line, or kCarmenRawPoseShare of its FLASER lines carry the pose of the ODOM
  //    line before them.
  std::vector<std::string> warnings;
};

// Timestamps that step back by more than this many seconds are not sane. Smaller steps back
// are messages logged out of order: the Intel Research Lab log steps back 4 times, by 0.05 to
// 0.86 s.
inline constexpr double kCarmenBackwardTolerance = 1.0;
// Timestamps that step forward by more than this (an hour) are not sane.
inline constexpr double kCarmenLargestStep = 3600.0;
// A log with ODOM lines looks like raw odometry when at least this share of its FLASER lines
// (those after an ODOM line) carry the pose of the ODOM line before them, within 1 mm and
// 1 mrad. In a corrected log the FLASER pose is the SLAM estimate and differs.
inline constexpr double kCarmenRawPoseShare = 0.9;

// FLASER records get x y theta as true_pose, odom_x odom_y odom_theta as odometry_pose and
// an identity mounting: CARMEN writes the laser's pose there, and in GMapping-corrected logs
// both triples are the same corrected pose.
// Reads the CARMEN log at 'path'. Throws agm::Error if the file cannot be read, if it has no
// FLASER or ROBOTLASER1 line, or for a bad laser line; the message names the file, the
// 1-based line number, the field (e.g. "range 17 of 180" or "x") and what was expected
// (a number, a finite number, a positive integer beam count, as many fields as the counts
// in the line require, a ROBOTLASER1 maximum_range above min_range). Also throws for options
// that are not finite, an angle_increment that is not positive, or a max_range that is not
// above min_range.
[[nodiscard]] CarmenLog readCarmenLog(const std::string& path, const CarmenOptions& options = {});

// As readCarmenLog, for a log already in memory; 'name' stands for the file in messages.
[[nodiscard]] CarmenLog parseCarmenLog(std::string_view text, const std::string& name,
                                       const CarmenOptions& options = {});

// A CARMEN log read from its file without holding its records, so that memory does not grow
// with the log's length (the file is read in 1 MiB chunks). The constructor reads the file
// three times: its lines (what CarmenLog holds but the records), the readings near the
// longest for the no-return ceiling (detectMaxRange's rule), and the no-return count; it
// throws what readCarmenLog throws. forEachRecord() reads it again and hands over, in file
// order, the records readCarmenLog would hold; it throws when the file has changed since the
// constructor read it (another size, inode, modification time or number of laser lines).
class CarmenLogFile {
 public:
  explicit CarmenLogFile(std::string path, CarmenOptions options = {});

  // What readCarmenLog returns, but with 'records' empty.
  [[nodiscard]] const CarmenLog& summary() const { return summary_; }
  void forEachRecord(const std::function<void(const ScanRecord&)>& sink) const;

 private:
  // Opens the file again and checks that it is the one the constructor read.
  [[nodiscard]] int reopen() const;

  // What identifies the file as first opened: its size, inode and modification time.
  struct Stamp {
    std::uint64_t size = 0;
    std::uint64_t inode = 0;
    std::int64_t modified_ns = 0;
  };
  static Stamp stampOf(const struct stat& info);

  CarmenLog summary_;
  CarmenOptions options_;
  Stamp stamp_;
};

// Finds a laser's "no return" ceiling from the readings of 'records', or nothing if the
// readings show none. SICK scanners report a missing echo as one fixed value (81.83 or
// 81.91 m, or 50.0 m where the logger clipped), and some logs smear it over ~10 cm
// (51.05-51.16 m in the Killian Court log). So: let M be the longest reading and the band
// the readings within 0.15 m of M. M is a ceiling if at least 0.5% of all readings sit
// within 1 mm of it, or if the band holds at least 0.2% of all readings (and at least 10)
// and M is within 0.2 m of a known ceiling (50.0, 51.1, 81.83, 81.91 m) or the longest
// reading outside the band is below 0.8 M. The value returned is the lower end of the band's
// dense part: the shortest reading in the lowest 1 cm slice of the band that holds at least
// 0.5% of the band's readings (and at least 5), so that the whole smear counts as no-return
// while a few real echoes just below it (49.86 m in the ACES log, 51.01 m at Killian Court)
// stay returns. If no slice is that dense, M itself is returned. When no reading lies below
// the band (e.g. every reading is the same), nothing is returned unless M is a known ceiling:
// a ceiling must have returns beneath it, or the log would map nothing.
[[nodiscard]] std::optional<double> detectMaxRange(const std::vector<ScanRecord>& records);

}  // namespace agm::io
