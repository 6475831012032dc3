#pragma once
// What `agm map` and `agm log` share: scans in, maps built (the chosen one, and with --compare
// the others fed the same scans), outputs written, and the summary printed.

#include "agm/core/grid_config.hpp"
#include "agm/mapping/map_kind.hpp"
#include "agm/sensor/laser_scan.hpp"
#include "agm/sensor/scan_inserter.hpp"
#include "streams.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <utility>
#include <vector>

namespace agm::cli {

// The flags both mapping commands take.
struct MappingOptions {
  std::string out_dir;
  mapping::MapKind kind = mapping::MapKind::Tree9;  // --tree: 9, 4 or uniform.
  std::string model = "beam";    // "beam" or "paper".
  double resolution = 0.05;      // Metres; ignored with --robot-size.
  bool robot_size_rule = false;  // The paper's rule: cells stop at half the robot's size.
  std::string pose = "truth";    // "truth", "odometry" or "matched" (odometry, then scan matching).
  bool compare = false;
  bool max_likelihood = false;   // Save map.agm without log-odds.
  std::string no_return;         // "skip" or "free:METRES"; empty: the command's default.

  // Adds these flags to 'command'.
  void addTo(CLI::App& command);

  // Checks what can be checked before any work: the form of --no-return, and that OUT_DIR is
  // not a file. Throws agm::Error; creates nothing.
  void validate() const;
};

// What the mapping runs on.
struct MappingInput {
  std::string source;               // The world or log file.
  std::vector<ScanRecord> records;
  Eigen::Vector2d origin{0.0, 0.0};  // The map's a x b.
  Eigen::Vector2d size{0.0, 0.0};
  double robot_size = 0.42;
  double seconds = 0.0;             // Simulated (or logged) seconds; NaN when unknown.
  InsertOptions insert;             // The command's default no-return handling.
  bool truth_known = false;         // Whether records' true_pose is ground truth (simulation).
  // Reference poses for some records (e.g. a corrected log's, paired by identical ranges):
  // record index and pose, in the reference's own frame. The mapping poses are scored against
  // them after one rigid alignment.
  std::vector<std::pair<std::size_t, Pose2D>> reference;
  std::string reference_source;
};

// Parses --no-return: "skip" -> -1, "free:METRES" -> METRES. Throws agm::Error otherwise.
[[nodiscard]] double parseNoReturn(const std::string& text);

// Builds the maps, writes OUT_DIR/map.agm, map.png, map_cells.png, summary.json, poses.csv (and with
// --compare side_by_side.png and table1.txt, Table 1 as printed, titled io::kCliTable1Title),
// and prints the summary to 'streams.out' (warnings to 'streams.err'). Throws agm::Error on bad options or when an output cannot
// be written; files already written are complete. OUT_DIR is made only once the maps are
// built, so a run that fails before that leaves nothing.
void runMapping(const MappingInput& input, const MappingOptions& options, const Streams& streams);

}  // namespace agm::cli
