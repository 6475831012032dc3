#pragma once
// ROS map_server maps: a YAML file (image, resolution, origin, negate, occupied_thresh,
// free_thresh, mode) beside a PGM or PNG image.

#include "agm/core/occupancy.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>

namespace agm::io {

struct RosMap {
  std::string yaml_path;    // The YAML file this map was read from (empty if built in memory).
  std::string image_path;   // The image, resolved relative to the YAML's folder.
  double resolution = 0.05; // Metres per pixel.
  double origin_x = 0.0;    // Position of the lower-left pixel's lower-left corner, metres.
  double origin_y = 0.0;
  double origin_yaw = 0.0;  // Radians. agm only supports 0 and says so when it is not.
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  std::string mode = "trinary";  // "trinary", "scale" or "raw" (only trinary semantics are used).
  cv::Mat image;            // CV_8UC1, row 0 is the TOP row of the picture, as in the file.
  int maxval = 255;         // The sample value of white: a PGM's maxval (1 to 255), 255 for PNG.

  [[nodiscard]] int width() const { return image.cols; }
  [[nodiscard]] int height() const { return image.rows; }

  // map_server's trinary rule for the pixel at column 'col' and 'row_from_bottom' (row 0 is
  // the bottom row, i.e. the minimum y): p = (maxval - v) / maxval (or v / maxval when
  // negate; Netpbm: a sample's brightness is v / maxval),
  // occupied if p > occupied_thresh, free if p < free_thresh, unknown otherwise.
  // Precondition: 0 <= col < width() and 0 <= row_from_bottom < height(); it is not checked
  // (except by assert in debug builds) because it is called once per pixel.
  [[nodiscard]] Occupancy classify(int col, int row_from_bottom) const;
};

// The grey value map_saver writes for 'occupancy': 0 occupied, 254 free, 205 unknown. Under
// map_saver's own thresholds (occupied 0.65, free 0.196, negate 0) each value reads back as
// the state it was written for; 205 gives p = 50/255 = 0.19608, just above free_thresh.
[[nodiscard]] constexpr std::uint8_t mapSaverValue(Occupancy occupancy) {
  switch (occupancy) {
    case Occupancy::Occupied: return 0;
    case Occupancy::Free: return 254;
    default: return 205;
  }
}

// Reads 'yaml_path' and the image it names. Throws agm::Error naming the file, the field
// (and its line when yaml-cpp knows it) and what was expected, for a missing file, a missing
// or mistyped field, a non-positive resolution, thresholds outside [0, 1], or an image that
// is missing or cannot be decoded as an 8-bit grey PGM/PNG. A PGM's header (magic, width,
// height, maxval) is checked before decoding, so a wrong one is named, and one promising more
// pixels than the file holds is refused before the image is allocated.
// A relative 'image' is resolved against the YAML's folder. An absolute 'image' that does not
// exist is looked for by its file name beside the YAML, because maps saved on another machine
// (e.g. ROBOTIS' map_office_raw.yaml) name the author's absolute path.
// A non-zero origin yaw is rejected, since agm grids are axis-aligned.
[[nodiscard]] RosMap readRosMap(const std::string& yaml_path);

// Writes 'map' as map_saver does: 'out_base'.pgm (binary P5, maxval 255, every pixel
// replaced by mapSaverValue(map.classify(...)) so the trinary state survives whatever the
// input thresholds were) and 'out_base'.yaml (image by file name, resolution, origin, and
// negate 0, occupied_thresh 0.65, free_thresh 0.196, mode trinary). Each file is written
// to a temporary beside it and renamed into place, so a crash never leaves half a file; the
// PGM goes first so the YAML never names an image that is not there. Throws agm::Error if
// 'map.image' is not a non-empty CV_8UC1 or a file cannot be written.
void writeRosMap(const RosMap& map, const std::string& out_base);

}  // namespace agm::io
