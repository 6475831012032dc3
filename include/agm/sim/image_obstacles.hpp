#pragma once
// Static geometry from a ROS map_server map: its occupied pixels traced into outlines
// (OpenCV contours simplified to polygons), so a 2000 x 2000 map becomes a few thousand
// edges rather than millions of boxes.

#include "agm/sim/world.hpp"

#include <string>

namespace agm::sim {

// Outlines follow the pixels to within this many pixels. Half a pixel keeps straight walls
// straight: OpenCV traces the corners of a hole diagonally, and with a whole pixel of slack
// approxPolyDP drops those corner points and tilts the sides instead.
inline constexpr double kOutlineTolerancePixels = 0.5;

// Reads the map at 'yaml_path' with agm::io::readRosMap, marks the pixels its trinary rule
// calls occupied (and, with 'unknown_is_occupied', those it calls unknown), and traces them
// (traceOutlines). Throws agm::Error as readRosMap does, when the image is neither a PGM nor a
// PNG, or when agm was built without agm::io.
[[nodiscard]] ImageObstacles loadImageObstacles(const std::string& yaml_path, bool unknown_is_occupied = false);

// Replaces 'image.outlines' with the contours of the occupied regions of 'image.occupied'
// (outer boundaries and holes alike), simplified to within 'tolerance_pixels'. A region of
// one pixel becomes that pixel's square.
void traceOutlines(ImageObstacles& image, double tolerance_pixels = kOutlineTolerancePixels);

}  // namespace agm::sim
