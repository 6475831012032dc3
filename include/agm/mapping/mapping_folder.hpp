#pragma once
// A mapping run's outputs, as `agm map` and `agm log` write them: OUT_DIR/map.agm (the requested
// map; a flat grid is saved as the tree of its values), map.png, map_cells.png, summary.json,
// poses.csv, and with a flat grid built side_by_side.png, with compare table1.txt. The set is
// written all or nothing: every file goes to a temporary (poses.csv's while the scans go in, so
// an unwritable folder fails before any mapping) and all are renamed into place at the end.

#include "agm/mapping/build_maps.hpp"
#include "agm/mapping/mapping_run.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace agm::mapping {

// The most pixels map.png, map_cells.png or one half of side_by_side.png may have: a map too
// large for its default scale (a 500 m world, a log with one glitched pose 400 m away) is drawn
// at the largest scale that fits instead.
inline constexpr double kMaxPicturePixels = double(std::int64_t{1} << 26);

// The scales the pictures were drawn at; below the default when that would pass the limit.
struct PictureScales {
  double map = 0.0, cells = 0.0;  // Pixels per metre of map.png and map_cells.png.
  bool fitted = false;            // True when either was lowered to fit kMaxPicturePixels.
};

struct MappedFolder {
  BuiltMaps maps;
  PictureScales scales;
  std::size_t file_bytes = 0;        // map.agm's.
  std::vector<std::string> written;  // The files' names, in the order above.
  std::string table1;                // Table 1 as written to table1.txt (with compare).
};

// Builds the maps 'request' asks for from 'run' and writes them to 'out_dir' (made when missing,
// and removed again if the run fails). 'max_likelihood' saves map.agm without log-odds. Throws
// agm::Error before any mapping when an output is a folder, a link, a device or the run's source,
// or the folder cannot be made or written; on any failure the folder keeps its old files.
[[nodiscard]] MappedFolder mapToFolder(const MappingRun& run, const MapRequest& request, const std::string& out_dir,
                                       bool max_likelihood, const MappingProgress& progress = {});

}  // namespace agm::mapping
