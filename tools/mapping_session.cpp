#include "mapping_session.hpp"

#include "agm/core/adaptive_grid.hpp"
#include "agm/core/error.hpp"
#include "agm/core/map_agreement.hpp"
#include "agm/core/uniform_grid.hpp"
#include "agm/io/agm_file.hpp"
#include "agm/io/atomic_file.hpp"
#include "agm/io/map_image.hpp"
#include "agm/io/format.hpp"
#include "agm/io/report.hpp"
#include "agm/matching/pose_tracker.hpp"
#include "agm/matching/trajectory_alignment.hpp"
#include "agm/sensor/beam_model.hpp"
#include "agm/sensor/paper_model.hpp"
#include "commands.hpp"
#include "progress_bar.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <ostream>

namespace agm::cli {
namespace {

namespace fs = std::filesystem;
using mapping::MapKind;

// Inserts every record into 'map', timing the insertion (and with --pose matched, the matching)
// alone. The poses mapped with go to 'poses' when it is given.
template <class Map, class Model>
double insertAll(Map& map, const MappingInput& input, const MappingOptions& options, const Model& model,
                 const InsertOptions& insert, const std::string& label, InsertStats& stats,
                 std::vector<Pose2D>* poses = nullptr) {
  ScanInserter<Model> inserter(model, insert);
  PoseTracker tracker;
  ProgressBar progress("mapping " + label, input.records.size());
  const bool odometry = options.pose == "odometry";
  const bool matched = options.pose == "matched";
  double seconds = 0.0;
  if (poses) poses->clear();
  for (std::size_t i = 0; i < input.records.size(); ++i) {
    const ScanRecord& record = input.records[i];
    const auto start = std::chrono::steady_clock::now();
    const Pose2D pose = matched    ? tracker.track(map, record.scan, record.odometry_pose)
                        : odometry ? record.odometry_pose
                                   : record.true_pose;
    stats += inserter.insertScan(map, pose, record.scan);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (poses) poses->push_back(pose);
    progress.update(i + 1);
  }
  return seconds;
}

// The RMS position and heading errors of 'poses' against the records' true poses.
struct PoseError {
  double position_m = 0.0;
  double heading_deg = 0.0;
};
PoseError poseError(const MappingInput& input, const std::vector<Pose2D>& poses) {
  double position = 0.0, heading = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Pose2D& truth = input.records[i].true_pose;
    position += std::pow(poses[i].x - truth.x, 2) + std::pow(poses[i].y - truth.y, 2);
    heading += std::pow(Pose2D::normalizeAngle(poses[i].theta - truth.theta), 2);
  }
  const double n = static_cast<double>(std::max<std::size_t>(poses.size(), 1));
  return {std::sqrt(position / n), std::sqrt(heading / n) * 180.0 / 3.14159265358979323846};
}

// OUT_DIR/poses.csv: one row per scan, index,time,x,y,theta (+ the truth when known).
void writePosesCsv(const std::string& path, const MappingInput& input, const std::vector<Pose2D>& poses) {
  std::string text = input.truth_known ? "index,time,x,y,theta,true_x,true_y,true_theta\n"
                                       : "index,time,x,y,theta\n";
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const ScanRecord& record = input.records[i];
    text += std::to_string(i) + "," + shortestNumber(record.time) + "," + shortestNumber(poses[i].x) +
            "," + shortestNumber(poses[i].y) + "," + shortestNumber(poses[i].theta);
    if (input.truth_known) {
      text += "," + shortestNumber(record.true_pose.x) + "," + shortestNumber(record.true_pose.y) +
              "," + shortestNumber(record.true_pose.theta);
    }
    text += "\n";
  }
  io::writeFileAtomically(path, text);
}

template <class Model>
struct Maps {
  std::optional<UniformGrid> uniform;
  std::optional<AdaptiveGrid<9>> tree9;
  std::optional<AdaptiveGrid<4>> tree4;
  std::vector<io::MapFigures> rows;  // Table 1's rows, in mapping::kMapKinds order.
  std::size_t chosen_row = 0;        // The row of options.kind.
  InsertStats stats;  // Of the chosen map.
  std::vector<Pose2D> poses;  // The chosen map's poses, one per record.
};

template <int N>
io::MapFigures treeFigures(MapKind kind, AdaptiveGrid<N>& tree, double seconds) {
  tree.compact();
  io::MapFigures row;
  row.label = std::string(mapping::mapKindLabel(kind));
  row.memory_bytes = tree.memoryBytes();
  row.file_bytes = io::serializedSize(tree, io::SaveMode::Lossless);
  row.ml_file_bytes = io::serializedSize(tree, io::SaveMode::MaxLikelihood);
  row.nodes = tree.nodeCount();
  row.leaves = tree.leafCount();
  row.depth = tree.depth();
  row.build_seconds = seconds;
  return row;
}

// A tree holding exactly the flat grid's values, so a uniform run still saves a .agm file.
AdaptiveGrid<9> treeOf(const UniformGrid& grid) {
  GridConfig config = grid.config();
  AdaptiveGrid<9> tree(config);
  grid.forEachCell([&](CellKey key, LogOdds value) {
    if (!value.isUnknown()) tree.set(key, value);
  });
  tree.compact();
  return tree;
}

template <class Model>
void build(const MappingInput& input, const MappingOptions& options, const Model& model, Maps<Model>& maps,
           const GridConfig& config, const InsertOptions& insert) {
  // The chosen map's statistics and poses are the ones reported; with --compare every kind is
  // built, in Table 1's order (the flat grid first, so the trees' agreement with it is known).
  InsertStats ignored;
  auto stats_of = [&](MapKind kind) -> InsertStats& { return kind == options.kind ? maps.stats : ignored; };
  auto poses_of = [&](MapKind kind) { return kind == options.kind ? &maps.poses : nullptr; };
  for (const MapKind kind : mapping::kMapKinds) {
    if (kind != options.kind && !options.compare) continue;
    if (kind == options.kind) maps.chosen_row = maps.rows.size();
    const std::string name(mapping::mapKindName(kind));
    if (kind == MapKind::Uniform) {
      maps.uniform.emplace(config);
      io::MapFigures row;
      row.label = std::string(mapping::mapKindLabel(kind));
      row.build_seconds = insertAll(*maps.uniform, input, options, model, insert, "uniform", stats_of(kind), poses_of(kind));
      row.memory_bytes = maps.uniform->memoryBytes();
      row.file_bytes = io::serializedSize(*maps.uniform);
      maps.rows.push_back(row);
    } else if (kind == MapKind::Tree9) {
      maps.tree9.emplace(config);
      const double s = insertAll(*maps.tree9, input, options, model, insert, "N=9", stats_of(kind), poses_of(kind));
      maps.rows.push_back(treeFigures(kind, *maps.tree9, s));
      if (maps.uniform) maps.rows.back().agreement = agreementWithMap(*maps.uniform, *maps.tree9);
    } else {
      maps.tree4.emplace(config);
      const double s = insertAll(*maps.tree4, input, options, model, insert, "N=4", stats_of(kind), poses_of(kind));
      maps.rows.push_back(treeFigures(kind, *maps.tree4, s));
      if (maps.uniform) maps.rows.back().agreement = agreementWithMap(*maps.uniform, *maps.tree4);
    }
  }
}

// The scales the pictures were drawn at; below the wanted one when that would pass the limit.
struct PictureScales {
  double map = 0.0, cells = 0.0;  // Pixels per metre of map.png and map_cells.png.
  bool fitted = false;            // True when either was lowered to fit kMaxPicturePixels.
};

// The most pixels map.png, map_cells.png or one half of side_by_side.png may have: a map too
// large for its default scale (a 500 m world, a log with one glitched pose 400 m away) is drawn
// at the largest scale that fits instead of failing after map.agm is written.
constexpr double kMaxPicturePixels = double(std::int64_t{1} << 26);

// 'wanted' pixels per metre, or less so that a 'size' picture has at most kMaxPicturePixels.
double fittedScale(const Eigen::Vector2d& size, double wanted, bool& fitted) {
  const double pixels = std::max(1.0, size.x() * wanted) * std::max(1.0, size.y() * wanted);
  if (pixels <= kMaxPicturePixels) return wanted;
  fitted = true;
  return 0.999 * std::sqrt(kMaxPicturePixels / (size.x() * size.y()));
}

void writeSummaryJson(const std::string& path, const MappingInput& input, const MappingOptions& options,
                      const GridConfig& config, const InsertStats& stats, std::size_t beams,
                      const std::vector<io::MapFigures>& rows, const PictureScales& scales,
                      const std::optional<PoseError>& error,
                      const std::optional<double>& truth_agreement,
                      const std::optional<AlignedError>& against_reference,
                      const std::optional<AlignedError>& odometry_against_reference) {
  io::JsonWriter json;
  json.begin();
  json.field("source", input.source);
  json.field("tree", std::string(mapping::mapKindName(options.kind)));
  json.field("model", options.model);
  json.field("pose", options.pose);
  json.field("resolution_m", config.resolution);
  json.begin("extent").field("origin_x", config.origin.x()).field("origin_y", config.origin.y())
      .field("size_x", config.size.x()).field("size_y", config.size.y()).end();
  json.field("scans", input.records.size());
  json.field("beams", beams);
  json.field("seconds", input.seconds);
  json.begin("insert").field("beams_used", stats.beams_used).field("skipped_invalid", stats.skipped_invalid)
      .field("skipped_below_min", stats.skipped_below_min).field("skipped_no_return", stats.skipped_no_return)
      .field("no_return_cleared", stats.no_return_cleared).field("skipped_outside", stats.skipped_outside)
      .field("cells_updated", stats.cells_updated).field("cell_updates", stats.cell_updates)
      .field("leaves_split", static_cast<std::size_t>(stats.leaves_split))
      .field("leaves_merged", static_cast<std::size_t>(stats.leaves_merged)).end();
  json.begin("maps");
  for (const io::MapFigures& row : rows) json.field(row.label, row);
  json.end();
  json.begin("pictures").field("map_png_pixels_per_metre", scales.map)
      .field("map_cells_png_pixels_per_metre", scales.cells)
      .flag("scaled_down_to_fit", scales.fitted).end();
  if (error) {
    json.begin("pose_error").field("rms_position_m", error->position_m).field("rms_heading_deg", error->heading_deg);
    if (truth_agreement) json.field("truth_map_agreement", *truth_agreement);
    json.end();
  }
  if (against_reference) {
    constexpr double kDeg = 180.0 / 3.14159265358979323846;
    json.begin("reference").field("source", input.reference_source).field("pairs", against_reference->pairs)
        .field("rms_position_m", against_reference->rms_position)
        .field("rms_heading_deg", against_reference->rms_heading * kDeg)
        .field("odometry_rms_position_m", odometry_against_reference->rms_position)
        .field("odometry_rms_heading_deg", odometry_against_reference->rms_heading * kDeg).end();
  }
  json.end();
  io::writeFileAtomically(path, json.str());
}

template <class Model>
void runWith(const MappingInput& input, const MappingOptions& options, const Model& model, const Streams& streams) {
  std::ostream& out = streams.out;
  GridConfig config;
  config.origin = input.origin;
  config.size = input.size;
  config.robot_size = input.robot_size;
  config.resolution = options.robot_size_rule ? config.resolvedResolution(mapping::splitSide(options.kind))
                                              : options.resolution;
  config.validate();
  InsertOptions insert = input.insert;
  if (!options.no_return.empty()) insert.no_return_free_length = parseNoReturn(options.no_return);

  Maps<Model> maps;
  build(input, options, model, maps, config, insert);
  std::size_t beams = 0;
  for (const ScanRecord& record : input.records) beams += record.scan.size();
  prepareOutputDir(options.out_dir);

  // Outputs: the chosen map's file and pictures.
  const fs::path dir(options.out_dir);
  const io::SaveMode mode = options.max_likelihood ? io::SaveMode::MaxLikelihood : io::SaveMode::Lossless;
  std::size_t file_bytes = 0;
  PictureScales scales;
  auto write_tree = [&](const auto& tree) {
    const Eigen::Vector2d size = tree.config().size;
    scales.map = fittedScale(size, 1.0 / tree.resolution(), scales.fitted);
    scales.cells = fittedScale(size, std::max(40.0, 1.0 / config.resolution), scales.fitted);
    io::saveMap(tree, (dir / "map.agm").string(), mode);
    file_bytes = static_cast<std::size_t>(io::serializedSize(tree, mode));
    io::RenderOptions plain;
    plain.pixels_per_metre = scales.map;
    io::writePng(io::renderMap(tree, plain), (dir / "map.png").string());
    io::RenderOptions cells;
    cells.draw_cells = true;
    cells.pixels_per_metre = scales.cells;
    io::writePng(io::renderMap(tree, cells), (dir / "map_cells.png").string());
    if (maps.uniform) {
      io::writePng(io::renderSideBySide(*maps.uniform, tree, cells), (dir / "side_by_side.png").string());
    }
  };
  switch (options.kind) {
    case MapKind::Tree9: write_tree(*maps.tree9); break;
    case MapKind::Tree4: write_tree(*maps.tree4); break;
    case MapKind::Uniform: write_tree(treeOf(*maps.uniform)); break;
  }
  // The poses against the truth, and the map against the map built from the true poses.
  std::optional<PoseError> error;
  std::optional<double> truth_agreement;
  if (input.truth_known) {
    error = poseError(input, maps.poses);
    if (options.pose != "truth") {
      UniformGrid truth_map(config);
      MappingOptions truth_options = options;
      truth_options.pose = "truth";
      InsertStats unused;
      (void)insertAll(truth_map, input, truth_options, model, insert, "truth", unused);
      switch (options.kind) {
        case MapKind::Tree9: truth_agreement = agreementWithMap(truth_map, *maps.tree9); break;
        case MapKind::Tree4: truth_agreement = agreementWithMap(truth_map, *maps.tree4); break;
        case MapKind::Uniform: truth_agreement = agreementWithMap(truth_map, *maps.uniform); break;
      }
    }
  }
  // The poses against a reference in its own frame, after one rigid alignment.
  std::optional<AlignedError> against_reference, odometry_against_reference;
  if (!input.reference.empty()) {
    std::vector<Pose2D> mapped, odometry, reference;
    for (const auto& [index, pose] : input.reference) {
      mapped.push_back(maps.poses.at(index));
      odometry.push_back(input.records.at(index).odometry_pose);
      reference.push_back(pose);
    }
    against_reference = alignedError(mapped, reference);
    odometry_against_reference = alignedError(odometry, reference);
  }
  writePosesCsv((dir / "poses.csv").string(), input, maps.poses);
  writeSummaryJson((dir / "summary.json").string(), input, options, config, maps.stats, beams, maps.rows, scales, error,
                   truth_agreement, against_reference, odometry_against_reference);
  if (scales.fitted) {
    streams.err << "agm: warning: the map is too large for its pictures at their default scale; map.png is drawn at "
              << shortestNumber(scales.map) << " and map_cells.png at " << shortestNumber(scales.cells)
              << " pixels a metre (summary.json, \"pictures\")\n";
  }

  const io::MapFigures* chosen = maps.chosen_row < maps.rows.size() ? &maps.rows[maps.chosen_row] : nullptr;
  using io::formatFixed;
  out << "agm: " << input.source << "\n";
  out << "  scans " << input.records.size() << ", beams " << beams << " (" << maps.stats.beams_used << " used), "
      << (std::isfinite(input.seconds) ? formatFixed(input.seconds, 1) + " s of data" : "duration unknown") << "\n";
  out << "  map " << formatFixed(config.size.x(), 2) << " x " << formatFixed(config.size.y(), 2) << " m at "
      << formatFixed(config.resolution, 4) << " m cells, tree " << mapping::mapKindName(options.kind) << ", model " << options.model
      << ", poses " << options.pose << "\n";
  if (chosen != nullptr) {
    // A flat grid has cells, not nodes; its map.agm is the tree of the same values.
    const std::string counts = chosen->nodes ? "nodes " + std::to_string(*chosen->nodes) + ", leaves " +
                                                   std::to_string(chosen->leaves.value_or(0))
                                             : "cells " + std::to_string(maps.uniform->cellCount());
    out << "  mapping time " << formatFixed(chosen->build_seconds, 3) << " s, " << counts << ", in-memory "
        << io::formatBytes(chosen->memory_bytes) << ", file " << io::formatBytes(file_bytes) << " ("
        << (options.max_likelihood ? "max-likelihood" : "lossless") << (chosen->nodes ? "" : ", as a tree") << ")\n";
  }
  if (error) {
    out << "  pose error (RMS against the truth): position " << formatFixed(error->position_m, 4) << " m, heading "
        << formatFixed(error->heading_deg, 3) << " deg"
        << (truth_agreement ? ", agreement with the truth-pose map " + formatFixed(100.0 * *truth_agreement, 2) + " %"
                            : std::string())
        << "\n";
  }
  if (against_reference) {
    out << "  against " << input.reference_source << " (" << against_reference->pairs
        << " scans paired, one rigid alignment): RMS position " << formatFixed(against_reference->rms_position, 4)
        << " m, heading " << formatFixed(against_reference->rms_heading * 180.0 / 3.14159265358979323846, 3)
        << " deg; the log's odometry " << formatFixed(odometry_against_reference->rms_position, 4) << " m\n";
  }
  // Table 1 goes to table1.txt exactly as printed, so scripts/readme_table1.sh can put the
  // run's own figures into the README.
  const std::string table =
      options.compare ? io::formatTable1(io::kCliTable1Title, maps.rows) : std::string();
  if (options.compare) io::writeFileAtomically((dir / "table1.txt").string(), table);
  out << "  wrote " << (dir / "map.agm").string() << ", map.png, map_cells.png, "
      << (maps.uniform ? "side_by_side.png, " : "") << "summary.json, poses.csv" << (options.compare ? ", table1.txt" : "")
      << "\n";
  if (options.compare) out << "\n" << table;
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
                  ->check(finiteNumber(false))
                  ->capture_default_str();
  command.add_flag("--robot-size", robot_size_rule,
                   "Cells stop splitting at half the robot's size (the paper's rule) instead of --resolution")
      ->excludes(res);
  command.add_option("--pose", pose,
                     "Poses to map with: truth, odometry, or matched (odometry increment, then scan-to-map matching)")
      ->check(CLI::IsMember({"truth", "odometry", "matched"}))
      ->capture_default_str();
  command.add_flag("--compare", compare, "Also map with the uniform grid and the other tree; print Table 1");
  command.add_flag("--ml", max_likelihood, "Save map.agm max-likelihood (classes only, smallest file)");
  command.add_option("--no-return", no_return, "No-return readings: skip, or free:METRES to clear that far")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            try {
              (void)parseNoReturn(text);
              return {};
            } catch (const Error& e) {
              const std::string message = e.what(), prefix = "--no-return: ";
              return message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
            }
          },
          "skip|free:METRES"));
}

double parseNoReturn(const std::string& text) {
  if (text == "skip") return -1.0;
  if (text.rfind("free:", 0) == 0) {
    const std::string number = text.substr(5);
    char* end = nullptr;
    const double metres = std::strtod(number.c_str(), &end);
    if (!number.empty() && end == number.c_str() + number.size() && metres >= 0.0 && std::isfinite(metres)) {
      return metres;
    }
  }
  throw Error("--no-return: expected 'skip' or 'free:METRES' (METRES >= 0), got '" + text + "'");
}

void MappingOptions::validate() const {
  if (!no_return.empty()) (void)parseNoReturn(no_return);
  std::error_code error;
  if (fs::exists(out_dir, error) && !fs::is_directory(out_dir, error)) {
    throw Error("output folder '" + out_dir + "' is a file, expected a folder");
  }
}

void runMapping(const MappingInput& input, const MappingOptions& options, const Streams& streams) {
  if (input.records.empty()) throw Error(input.source + ": no scans to map");
  options.validate();
  // Before any mapping: no output may be a link, a device or the input itself.
  for (const char* name : {"map.agm", "map.png", "map_cells.png", "side_by_side.png", "summary.json"}) {
    requireOutputFile((fs::path(options.out_dir) / name).string(), {input.source});
  }
  if (options.model == "paper") {
    runWith(input, options, PaperModel(), streams);
  } else {
    runWith(input, options, BeamModel(), streams);
  }
}

}  // namespace agm::cli
