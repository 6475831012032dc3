#pragma once
// What `agm map` and `agm log` share: scans in, maps built (the chosen one, and with --compare
// the others fed the same scans), outputs written, and the summary printed.

#include "agm/mapping/build_maps.hpp"
#include "agm/mapping/map_kind.hpp"
#include "agm/mapping/mapping_run.hpp"
#include "streams.hpp"

#include <CLI/CLI.hpp>

#include <optional>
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
  std::string pose = "truth";    // "truth", "odometry", "matched" (odometry, then scan matching) or "graph".
  bool compare = false;
  bool max_likelihood = false;   // Save map.agm without log-odds.
  std::string no_return;         // "skip" or "free:METRES"; empty: the command's default.
  std::string map_update;        // "METRES,DEGREES[,SHARE]": the tracking map's update rule; empty: kDefaultMapUpdate.
  std::string match_prior;       // "PER_M2,PER_RAD2": the tracker's prior; empty: MatchOptions' default.
  std::string tracking_miss;     // "P" or "map": the tracking map's miss probability, or none of its own; empty: the default.
  std::string match_score;       // "evidence" or "probability": MatchOptions::value; empty: its default.
  std::string match_information; // "X" >= 0: MatchOptions::min_information; empty: its default.
  std::string point_refine;      // "on" or "off": MatchOptions::points.enabled; empty: its default.
  std::string point_voxel_cap;   // "N": MatchOptions::points.max_voxel_points; empty: its default (0).
  std::string window_growth;     // "X": MatchOptions::kept_window_growth; empty: its default (0.3).

  // Adds these flags to 'command'.
  void addTo(CLI::App& command);

  // Checks what can be checked before any work: the form of --no-return, and that OUT_DIR is
  // not a file. Throws agm::Error; creates nothing.
  void validate() const;

  // What these flags ask the library's pipeline for.
  [[nodiscard]] mapping::MapRequest request() const;
};

// Parses --no-return: "skip" -> -1, "free:METRES" -> METRES. Throws agm::Error otherwise.
[[nodiscard]] double parseNoReturn(const std::string& text);

// Parses --map-update: "METRES,DEGREES[,SHARE]" (all >= 0, finite, SHARE at most 1) -> the rule
// (angle in radians, SHARE its new_space, 0 when left out). Throws agm::Error otherwise.
[[nodiscard]] MapUpdateRule parseMapUpdate(const std::string& text);
// Parses --match-prior: "PER_M2,PER_RAD2" (both >= 0, finite) -> MatchOptions'
// (translation_penalty, rotation_penalty). Throws agm::Error otherwise.
[[nodiscard]] std::pair<double, double> parseMatchPrior(const std::string& text);
// Parses --tracking-miss: "P" with 0 < P < 0.5, or "map" (no tracking map of its own: nullopt).
// Throws agm::Error otherwise.
[[nodiscard]] std::optional<double> parseTrackingMiss(const std::string& text);
// The names --odometry takes (sim::OdometryNoise's presets), for CLI11's IsMember.
[[nodiscard]] std::vector<std::string> odometryPresetNames();
// Parses --match-score: "evidence" or "probability". Throws agm::Error otherwise.
[[nodiscard]] MatchValue parseMatchScore(const std::string& text);
// Parses --match-information: a finite number >= 0. Throws agm::Error otherwise.
[[nodiscard]] double parseMatchInformation(const std::string& text);
// Parses --point-refine: "on" or "off". Throws agm::Error otherwise.
[[nodiscard]] bool parsePointRefine(const std::string& text);
// Parses --point-voxel-cap: a whole number from 0 to 10^9, digits only. Throws agm::Error otherwise.
[[nodiscard]] std::size_t parsePointVoxelCap(const std::string& text);
// Parses --match-window-growth: a finite number >= 0 (metres per square-root metre).
[[nodiscard]] double parseWindowGrowth(const std::string& text);

// Maps 'run' into OUT_DIR with the library's pipeline (mapping::mapToFolder: the set of files is
// written all or nothing) and prints the summary to 'streams.out', the run's warnings to
// 'streams.err'. Throws agm::Error on bad options or when an output cannot be written.
void runMapping(const mapping::MappingRun& run, const MappingOptions& options, const Streams& streams);

}  // namespace agm::cli
