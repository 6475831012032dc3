#pragma once
// Static geometry from a ROS map_server map: its occupied pixels traced into outlines
// (OpenCV contours simplified to polygons), so a 2000 x 2000 map becomes a few thousand
// edges rather than millions of boxes.

#include "agm/sim/world.hpp"

#include <string>

namespace agm::sim {

// Outlines follow the pixels' edges to within this many pixels. 0: exactly, only points on a
// straight run merged, so the lidar, the robot's body and the contacts all meet the image's
// own pixels (a staircase wall at an angle keeps its steps). Willow Garage's map has 29,708
// corners so (17,707 traced through the pixels' centres), and its tour simulates in 5.8 s of
// CPU against 4.2 s.
inline constexpr double kOutlineTolerancePixels = 0.0;

// Reads the map at 'yaml_path' with agm::io::readRosMap, marks the pixels its trinary rule
// calls occupied (and, with 'unknown_is_occupied', those it calls unknown), and traces them
// (traceOutlines). Throws agm::Error as readRosMap does, when the image is neither a PGM nor a
// PNG, or when agm was built without agm::io.
[[nodiscard]] ImageObstacles loadImageObstacles(const std::string& yaml_path, bool unknown_is_occupied = false);

// Replaces 'image.outlines' with the contours of the occupied regions of 'image.occupied'
// (outer boundaries and holes alike) along the pixels' edges, simplified to within
// 'tolerance_pixels' (at most half a pixel keeps every region some width): a region of one
// pixel becomes that pixel's square, a line one pixel wide a strip of that width.
void traceOutlines(ImageObstacles& image, double tolerance_pixels = kOutlineTolerancePixels);

}  // namespace agm::sim
