#include "agm/mapping/mapping_folder.hpp"
#include "agm/core/angle.hpp"

#include "agm/core/error.hpp"
#include "agm/io/agm_file.hpp"
#include "agm/io/atomic_file.hpp"
#include "agm/io/map_image.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>

namespace agm::mapping {
namespace {

namespace fs = std::filesystem;

// 'wanted' pixels per metre, or less so that a 'size' picture has at most kMaxPicturePixels.
double fittedScale(const Eigen::Vector2d& size, double wanted, bool& fitted) {
  const double pixels = std::max(1.0, size.x() * wanted) * std::max(1.0, size.y() * wanted);
  if (pixels <= kMaxPicturePixels) return wanted;
  fitted = true;
  return 0.999 * std::sqrt(kMaxPicturePixels / (size.x() * size.y()));
}

std::string summaryJson(const MappingRun& run, const MapRequest& request, const BuiltMaps& maps,
                        const PictureScales& scales) {
  const GridConfig& config = maps.config;
  const InsertStats& stats = maps.stats;
  JsonWriter json;
  json.begin();
  json.field("source", run.source);
  json.field("tree", std::string(mapKindName(request.kind)));
  json.field("model", std::string(sensorModelName(request.model)));
  json.field("pose", std::string(poseSourceName(request.pose)));
  json.field("resolution_m", config.resolution);
  json.begin("extent").field("origin_x", config.origin.x()).field("origin_y", config.origin.y())
      .field("size_x", config.size.x()).field("size_y", config.size.y()).end();
  json.field("scans", maps.scans);
  json.field("beams", maps.beams);
  json.field("seconds", maps.end.seconds);
  json.begin("insert").field("beams_used", stats.beams_used).field("skipped_invalid", stats.skipped_invalid)
      .field("skipped_below_min", stats.skipped_below_min).field("skipped_no_return", stats.skipped_no_return)
      .field("no_return_cleared", stats.no_return_cleared).field("skipped_outside", stats.skipped_outside)
      .field("cells_updated", stats.cells_updated).field("cell_updates", stats.cell_updates)
      .field("leaves_split", static_cast<std::size_t>(stats.leaves_split))
      .field("leaves_merged", static_cast<std::size_t>(stats.leaves_merged)).end();
  json.begin("maps");
  for (const MapFigures& row : maps.rows) json.field(row.label, row);
  json.end();
  json.begin("pictures").field("map_png_pixels_per_metre", scales.map)
      .field("map_cells_png_pixels_per_metre", scales.cells)
      .flag("scaled_down_to_fit", scales.fitted).end();
  if (maps.pose_error) {
    json.begin("pose_error").field("rms_position_m", maps.pose_error->position_m)
        .field("rms_heading_deg", maps.pose_error->heading_deg);
    if (maps.truth_agreement) json.field("truth_map_agreement", *maps.truth_agreement);
    json.end();
  }
  if (maps.graph) {
    json.begin("pose_graph").field("keyframes", maps.graph->keyframes).field("loops", maps.graph->loops)
        .field("seconds", maps.graph->seconds).end();
  }
  if (maps.against_reference) {
    json.begin("reference").field("source", run.reference_source).field("pairs", maps.against_reference->pairs)
        .field("rms_position_m", maps.against_reference->rms_position)
        .field("rms_heading_deg", degrees(maps.against_reference->rms_heading))
        .field("odometry_rms_position_m", maps.odometry_against_reference->rms_position)
        .field("odometry_rms_heading_deg", degrees(maps.odometry_against_reference->rms_heading)).end();
  }
  json.end();
  return json.str();
}

// The tree's file and pictures into 'files'.
template <int N>
void writeTree(const AdaptiveGrid<N>& tree, const BuiltMaps& maps, const fs::path& dir, bool max_likelihood,
               io::AtomicFileSet& files, MappedFolder& folder) {
  const Eigen::Vector2d size = tree.config().size;
  PictureScales& scales = folder.scales;
  scales.map = fittedScale(size, 1.0 / tree.resolution(), scales.fitted);
  scales.cells = fittedScale(size, std::max(40.0, 1.0 / maps.config.resolution), scales.fitted);
  const std::string map_agm = (dir / "map.agm").string();
  const std::string bytes = io::encodeMap(tree, max_likelihood ? io::SaveMode::MaxLikelihood : io::SaveMode::Lossless);
  files.write(map_agm, bytes);
  folder.file_bytes = bytes.size();
  io::RenderOptions plain;
  plain.pixels_per_metre = scales.map;
  const std::string map_png = (dir / "map.png").string();
  files.write(map_png, io::encodePng(io::renderMap(tree, plain), map_png));
  io::RenderOptions cells;
  cells.draw_cells = true;
  cells.pixels_per_metre = scales.cells;
  const std::string cells_png = (dir / "map_cells.png").string();
  files.write(cells_png, io::encodePng(io::renderMap(tree, cells), cells_png));
  folder.written = {"map.agm", "map.png", "map_cells.png"};
  if (maps.uniform) {
    const std::string side = (dir / "side_by_side.png").string();
    files.write(side, io::encodePng(io::renderSideBySide(*maps.uniform, tree, cells), side));
    folder.written.emplace_back("side_by_side.png");
  }
}

}  // namespace

MappedFolder mapToFolder(const MappingRun& run, const MapRequest& request, const std::string& out_dir,
                         bool max_likelihood, const MappingProgress& progress) {
  (void)mapConfig(run, request);  // A map that cannot be made fails before the folder is.
  io::checkOutputFolder(out_dir);  // Before its files' names are checked inside it.
  const fs::path dir(out_dir);
  std::vector<std::string> inputs{run.source, run.reference_source};
  inputs.insert(inputs.end(), run.read_files.begin(), run.read_files.end());
  for (const char* name :
       {"map.agm", "map.png", "map_cells.png", "side_by_side.png", "summary.json", "poses.csv", "table1.txt"}) {
    io::checkWritableOutput((dir / name).string(), inputs);
  }
  // Declared first, destroyed last: a failure removes the temporaries, then the folders made.
  io::OutputFolder made(out_dir);
  io::AtomicFileSet files;
  std::ostream& poses = files.add((dir / "poses.csv").string());
  const bool tracked = isTracked(request.pose);
  poses << "index,time,x,y,theta" << (run.truth_known ? ",true_x,true_y,true_theta" : "")
        << (tracked ? ",match_found,match_score,match_information,match_kept_directions" : "") << '\n';
  const PoseSink write_pose = [&](std::size_t index, const ScanRecord& record, const Pose2D& pose,
                                  const MatchResult* match) {
    poses << index << ',' << shortestNumber(record.time) << ',' << shortestNumber(pose.x) << ','
          << shortestNumber(pose.y) << ',' << shortestNumber(pose.theta);
    if (run.truth_known) {
      poses << ',' << shortestNumber(record.true_pose.x) << ',' << shortestNumber(record.true_pose.y) << ','
            << shortestNumber(record.true_pose.theta);
    }
    if (tracked && match) {
      // Where the tracker kept its prediction: not found (all of it), or the directions the scan
      // constrained less than MatchOptions::min_information (the least eigenvalue, in cells).
      poses << ',' << (match->found ? 1 : 0) << ',' << shortestNumber(match->score) << ','
            << shortestNumber(match->information[0]) << ',' << (match->found ? match->degenerate_directions : 3);
    }
    poses << '\n';
  };

  MappedFolder folder;
  folder.maps = buildMaps(run, request, progress, write_pose);
  const BuiltMaps& maps = folder.maps;
  switch (request.kind) {
    case MapKind::Tree9: writeTree(*maps.tree9, maps, dir, max_likelihood, files, folder); break;
    case MapKind::Tree4: writeTree(*maps.tree4, maps, dir, max_likelihood, files, folder); break;
    case MapKind::Uniform: writeTree(treeOf(*maps.uniform), maps, dir, max_likelihood, files, folder); break;
  }
  files.write((dir / "summary.json").string(), summaryJson(run, request, maps, folder.scales));
  folder.written.emplace_back("summary.json");
  folder.written.emplace_back("poses.csv");
  if (request.compare) {
    // Exactly as printed, so scripts/readme_table1.sh can put the run's own figures in the README.
    folder.table1 = formatTable1(kCliTable1Title, maps.rows);
    files.write((dir / "table1.txt").string(), folder.table1);
    folder.written.emplace_back("table1.txt");
  }
  files.commit();
  made.keep();
  return folder;
}

}  // namespace agm::mapping
