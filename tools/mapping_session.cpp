#include "mapping_session.hpp"
#include "agm/core/angle.hpp"

#include "agm/core/error.hpp"
#include "agm/io/format.hpp"
#include "agm/mapping/mapping_folder.hpp"
#include "agm/sensor/beam_model.hpp"
#include "agm/sim/world.hpp"
#include "commands.hpp"
#include "progress_bar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <ostream>
#include <tuple>
#include <utility>

namespace agm::cli {
namespace {

namespace fs = std::filesystem;
using mapping::MapKind;

// The summary `agm map` and `agm log` print.
void printSummary(const mapping::MappingRun& run, const MappingOptions& options, const mapping::MappedFolder& folder,
                  std::ostream& out) {
  using io::formatFixed;
  const mapping::BuiltMaps& maps = folder.maps;
  const GridConfig& config = maps.config;
  const mapping::MapFigures& chosen = maps.chosen();
  out << "agm: " << run.source << "\n";
  out << "  scans " << maps.scans << ", beams " << maps.beams << " (" << maps.stats.beams_used << " used), "
      << (std::isfinite(maps.end.seconds) ? formatFixed(maps.end.seconds, 1) + " s of data" : "duration unknown")
      << "\n";
  out << "  map " << formatFixed(config.size.x(), 2) << " x " << formatFixed(config.size.y(), 2) << " m at "
      << formatFixed(config.resolution, 4) << " m cells, tree " << mapping::mapKindName(options.kind) << ", model "
      << options.model << ", poses " << options.pose << "\n";
  // A flat grid has cells, not nodes; its map.agm is the tree of the same values.
  const std::string counts = chosen.nodes ? "nodes " + std::to_string(*chosen.nodes) + ", leaves " +
                                                std::to_string(chosen.leaves.value_or(0))
                                          : "cells " + std::to_string(maps.uniform->cellCount());
  out << "  mapping time " << formatFixed(chosen.build_seconds, 3) << " s, " << counts << ", in-memory "
      << io::formatBytes(chosen.memory_bytes) << ", file " << io::formatBytes(folder.file_bytes) << " ("
      << (options.max_likelihood ? "max-likelihood" : "lossless") << (chosen.nodes ? "" : ", as a tree") << ")\n";
  if (maps.pose_error) {
    out << "  pose error (RMS against the truth): position " << formatFixed(maps.pose_error->position_m, 4)
        << " m, heading " << formatFixed(maps.pose_error->heading_deg, 3) << " deg"
        << (maps.truth_agreement
                ? ", agreement with the truth-pose map " + formatFixed(100.0 * *maps.truth_agreement, 2) + " %"
                : std::string())
        << "\n";
  }
  if (maps.graph) {
    out << "  pose graph: " << maps.graph->keyframes << " keyframes, " << maps.graph->loops << " loop edges, "
        << formatFixed(maps.graph->seconds, 3) << " s (in the mapping time)\n";
  }
  if (maps.against_reference) {
    out << "  against " << run.reference_source << " (" << maps.against_reference->pairs
        << " scans paired, one rigid alignment): RMS position " << formatFixed(maps.against_reference->rms_position, 4)
        << " m, heading " << formatFixed(degrees(maps.against_reference->rms_heading), 3)
        << " deg; the log's odometry " << formatFixed(maps.odometry_against_reference->rms_position, 4) << " m\n";
  }
  out << "  wrote " << (fs::path(options.out_dir) / folder.written.front()).string();
  for (std::size_t i = 1; i < folder.written.size(); ++i) out << ", " << folder.written[i];
  out << "\n";
  if (options.compare) out << "\n" << folder.table1;
}

std::vector<std::string> poseNames() {
  std::vector<std::string> names;
  for (const mapping::PoseSource each : mapping::kPoseSources) names.emplace_back(mapping::poseSourceName(each));
  return names;
}

// Whether all of 'text' is one finite number >= 0, put in 'value'.
bool nonNegativeNumber(const std::string& text, double& value) {
  return parseFiniteNumber(text, value) && value >= 0.0;
}

// The comma-separated numbers of 'text', each finite and >= 0; empty if any is not.
std::vector<double> nonNegativeNumbers(const std::string& text) {
  std::vector<double> numbers = finiteNumbers(text);
  for (const double value : numbers) {
    if (value < 0.0) return {};
  }
  return numbers;
}

// 'text' as one finite number >= 0; throws agm::Error "FLAG: expected FORM, got 'TEXT'" otherwise.
double nonNegativeFlagValue(const std::string& text, const std::string& flag, const std::string& form) {
  double x = 0.0;
  if (!nonNegativeNumber(text, x)) throw Error(flag + ": expected " + form + ", got '" + text + "'");
  return x;
}

// "A,B" with both finite and >= 0; throws agm::Error naming 'flag' and 'form' otherwise.
std::pair<double, double> parseNumberPair(const std::string& text, const std::string& flag, const std::string& form) {
  const std::vector<double> numbers = nonNegativeNumbers(text);
  if (numbers.size() != 2) throw Error(flag + ": expected '" + form + "' (both >= 0), got '" + text + "'");
  return {numbers[0], numbers[1]};
}

// A CLI11 check that 'parse' accepts the text; its agm::Error's message, less 'prefix', if not.
template <class Parse>
CLI::Validator parsedBy(Parse parse, std::string prefix, const std::string& form) {
  return CLI::Validator(
      [parse, prefix](std::string& text) -> std::string {
        try {
          (void)parse(text);
          return {};
        } catch (const Error& e) {
          const std::string message = e.what();
          return message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
        }
      },
      form);
}

}  // namespace

void MappingOptions::addTo(CLI::App& command) {
  command.add_option("-o,--out", out_dir, "Output folder (made if missing)")->required();
  // The name is checked against the kinds' names, then only the kind is kept.
  std::vector<std::string> names;
  for (const MapKind each : {MapKind::Tree9, MapKind::Tree4, MapKind::Uniform}) {
    names.emplace_back(mapping::mapKindName(each));
  }
  command
      .add_option_function<std::string>(
          "--tree", [this](const std::string& name) { kind = mapping::parseMapKind(name).value_or(kind); },
          "Map type: 9 (the paper's 9-ary tree), 4 (quadtree) or uniform")
      ->check(CLI::IsMember(names))
      ->default_str(std::string(mapping::mapKindName(kind)));
  command.add_option("--model", model, "Inverse sensor model: beam (log-odds, default) or paper (section 3.4)")
      ->check(CLI::IsMember({"beam", "paper"}))
      ->capture_default_str();
  auto* res = command.add_option("--resolution", resolution, "Finest cell size, metres")
                  ->check(cellSize())
                  ->capture_default_str();
  command.add_flag("--robot-size", robot_size_rule,
                   "Cells stop splitting at half the robot's size (the paper's rule) instead of --resolution")
      ->excludes(res);
  command.add_option("--pose", pose,
                     "Poses to map with: truth, odometry, matched (odometry increment, then scan-to-map matching) "
                     "or graph (matched, then loops closed by a pose graph over keyframes; a pass of its own)")
      ->check(CLI::IsMember(poseNames()))
      ->capture_default_str();
  command.add_flag("--compare", compare, "Also map with the uniform grid and the other tree; print Table 1");
  command.add_flag("--ml", max_likelihood, "Save map.agm max-likelihood (classes only, smallest file)");
  // A text option whose form 'parse' checks, its error less the flag's name.
  auto addParsed = [&](const std::string& flag, std::string& text, const std::string& help, auto parse,
                       const std::string& form) {
    command.add_option(flag, text, help)->check(parsedBy(parse, flag + ": ", form));
  };
  addParsed("--no-return", no_return, "No-return readings: skip, or free:METRES to clear that far", parseNoReturn,
            "skip|free:METRES");
  addParsed("--map-update", map_update,
            "With --pose matched|graph: match against a tracking map that takes a scan only after "
            "METRES or DEGREES of motion since the last one it took, or (SHARE > 0) when at least that "
            "share of its points fall in cells the map holds unknown (default " +
                shortestNumber(kDefaultMapUpdate.distance) + "," + shortestNumber(kDefaultMapUpdateDegrees) + "," +
                shortestNumber(kDefaultMapUpdate.new_space) + "; 0,0: every scan)",
            parseMapUpdate, "METRES,DEGREES[,SHARE]");
  addParsed("--match-prior", match_prior,
            "With --pose matched|graph: the tracker's prior on its prediction, score lost per m^2 of "
            "offset and per rad^2 of turn (default " +
                shortestNumber(MatchOptions().translation_penalty) + "," +
                shortestNumber(MatchOptions().rotation_penalty) + ")",
            parseMatchPrior, "PER_M2,PER_RAD2");
  addParsed("--tracking-miss", tracking_miss,
            "With --pose matched|graph: match against a tracking map of its own, inserted with the beam "
            "model's miss probability P in (0, 0.5) (the maps keep theirs; nearer 0.5 keeps the walls the "
            "lidar grazes), or 'map': against the map itself (default " +
                shortestNumber(kTrackingMissProbability) + ")",
            parseTrackingMiss, "P|map");
  addParsed("--match-score", match_score,
            "With --pose matched|graph: what a scan point scores in a cell, evidence (max(0, 2p - 1) of "
            "its occupancy probability p: free scores as unknown) or probability (p) (default evidence)",
            parseMatchScore, "evidence|probability");
  addParsed("--match-information", match_information,
            "With --pose matched|graph: directions the scan constrains less than this keep the odometry's "
            "prediction (0: none; default " +
                shortestNumber(MatchOptions().min_information) + ")",
            parseMatchInformation, "X");
  addParsed("--point-refine", point_refine,
            "With --pose matched|graph: after the grid match, fit the scan's points to the lines of the "
            "points of the scans tracked before it (default on)",
            parsePointRefine, "on|off");
  addParsed("--point-voxel-cap", point_voxel_cap,
            "With --pose matched|graph and the point refinement: a voxel of the tracked points takes only "
            "its first N returns, so later scans (tracked with their drift) no longer move it (0: every "
            "return; default 0)",
            parsePointVoxelCap, "N");
  addParsed("--match-window-growth", window_growth,
            "With --pose matched|graph: after matches that kept a direction (an aisle), widen the search "
            "window to X metres per square-root metre of the path so tracked, at most " +
                shortestNumber(MatchOptions().max_linear_window) + " m (0: off; default " +
                shortestNumber(MatchOptions().kept_window_growth) + ")",
            parseWindowGrowth, "X");
}

double parseNoReturn(const std::string& text) {
  if (text == "skip") return -1.0;
  double metres = 0.0;
  if (text.rfind("free:", 0) == 0 && nonNegativeNumber(text.substr(5), metres)) return metres;
  throw Error("--no-return: expected 'skip' or 'free:METRES' (METRES >= 0), got '" + text + "'");
}

MapUpdateRule parseMapUpdate(const std::string& text) {
  // Two or three numbers: the third, the share of new space (MapUpdateRule::new_space), may be left out.
  const std::vector<double> numbers = nonNegativeNumbers(text);
  if (numbers.size() < 2 || numbers.size() > 3 || (numbers.size() == 3 && numbers[2] > 1.0)) {
    throw Error("--map-update: expected 'METRES,DEGREES[,SHARE]' (all >= 0, SHARE at most 1), got '" + text + "'");
  }
  return MapUpdateRule{numbers[0], radians(numbers[1]), numbers.size() == 3 ? numbers[2] : 0.0};
}

std::pair<double, double> parseMatchPrior(const std::string& text) {
  return parseNumberPair(text, "--match-prior", "PER_M2,PER_RAD2");
}

std::optional<double> parseTrackingMiss(const std::string& text) {
  if (text == "map") return std::nullopt;
  double p = 0.0;
  if (!nonNegativeNumber(text, p) || !BeamModel::isMissProbability(p)) {
    throw Error("--tracking-miss: expected a miss probability in (0, 0.5) or 'map', got '" + text + "'");
  }
  return p;
}

std::vector<std::string> odometryPresetNames() {
  return {sim::OdometryNoise::kPresetNames.begin(), sim::OdometryNoise::kPresetNames.end()};
}

MatchValue parseMatchScore(const std::string& text) {
  if (const std::optional<MatchValue> value = matchValueNamed(text)) return *value;
  throw Error("--match-score: expected 'evidence' or 'probability', got '" + text + "'");
}

double parseMatchInformation(const std::string& text) {
  return nonNegativeFlagValue(text, "--match-information", "a number >= 0");
}

bool parsePointRefine(const std::string& text) {
  if (text == "on" || text == "off") return text == "on";
  throw Error("--point-refine: expected 'on' or 'off', got '" + text + "'");
}

std::size_t parsePointVoxelCap(const std::string& text) {
  constexpr std::uint64_t kMost = 1'000'000'000;
  std::uint64_t value = 0;
  if (!wholeNumber(text, value) || value > kMost) {
    throw Error("--point-voxel-cap: expected a whole number from 0 to " + std::to_string(kMost) + ", got '" + text + "'");
  }
  return static_cast<std::size_t>(value);
}

double parseWindowGrowth(const std::string& text) {
  return nonNegativeFlagValue(text, "--match-window-growth", "a number >= 0 (metres per square-root metre)");
}

void MappingOptions::validate() const {
  if (!no_return.empty()) (void)parseNoReturn(no_return);
  if (!map_update.empty()) (void)parseMapUpdate(map_update);
  if (!match_prior.empty()) (void)parseMatchPrior(match_prior);
  if (!tracking_miss.empty()) (void)parseTrackingMiss(tracking_miss);
  if (!match_score.empty()) (void)parseMatchScore(match_score);
  if (!match_information.empty()) (void)parseMatchInformation(match_information);
  if (!point_refine.empty()) (void)parsePointRefine(point_refine);
  if (!point_voxel_cap.empty()) (void)parsePointVoxelCap(point_voxel_cap);
  if (!window_growth.empty()) (void)parseWindowGrowth(window_growth);
  std::error_code error;
  if (fs::exists(out_dir, error) && !fs::is_directory(out_dir, error)) {
    throw Error("output folder '" + out_dir + "' is a file, expected a folder");
  }
}

mapping::MapRequest MappingOptions::request() const {
  mapping::MapRequest request;
  request.kind = kind;
  request.compare = compare;
  request.model = model == "paper" ? mapping::SensorModelKind::Paper : mapping::SensorModelKind::Beam;
  request.resolution = resolution;
  request.robot_size_rule = robot_size_rule;
  request.pose = mapping::parsePoseSource(pose).value_or(mapping::PoseSource::Truth);
  if (!no_return.empty()) request.no_return_free_length = parseNoReturn(no_return);
  if (!map_update.empty()) request.tracking_map_update = parseMapUpdate(map_update);
  if (!match_prior.empty()) {
    std::tie(request.tracking_match.translation_penalty, request.tracking_match.rotation_penalty) =
        parseMatchPrior(match_prior);
  }
  if (!tracking_miss.empty()) request.tracking_miss_probability = parseTrackingMiss(tracking_miss);
  if (!match_score.empty()) request.tracking_match.value = parseMatchScore(match_score);
  if (!match_information.empty()) request.tracking_match.min_information = parseMatchInformation(match_information);
  if (!point_refine.empty()) request.tracking_match.points.enabled = parsePointRefine(point_refine);
  if (!point_voxel_cap.empty()) request.tracking_match.points.max_voxel_points = parsePointVoxelCap(point_voxel_cap);
  if (!window_growth.empty()) request.tracking_match.kept_window_growth = parseWindowGrowth(window_growth);
  return request;
}

void runMapping(const mapping::MappingRun& run, const MappingOptions& options, const Streams& streams) {
  options.validate();
  // Per mille of the insertions the pipeline expects (every pass; a simulation's is a guess).
  ProgressBar bar(run.produce ? "simulating and mapping" : "mapping", 1000);
  const mapping::MappedFolder folder = mapping::mapToFolder(
      run, options.request(), options.out_dir, options.max_likelihood, [&](std::size_t done, std::size_t expected) {
        if (expected > 0) bar.update(std::min<std::size_t>(1000, done * 1000 / expected));
      });
  bar.finish();
  for (const std::string& warning : folder.maps.end.warnings) streams.err << "agm: warning: " << warning << "\n";
  if (folder.scales.fitted) {
    streams.err << "agm: warning: the map is too large for its pictures at their default scale; map.png is drawn at "
                << shortestNumber(folder.scales.map) << " and map_cells.png at " << shortestNumber(folder.scales.cells)
                << " pixels a metre (summary.json, \"pictures\")\n";
  }
  printSummary(run, options, folder, streams.out);
}

}  // namespace agm::cli
