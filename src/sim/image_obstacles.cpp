#include "agm/sim/image_obstacles.hpp"

#include "agm/core/error.hpp"

#ifdef AGM_SIM_HAVE_IO
#include "agm/io/ros_map.hpp"
#endif

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace agm::sim {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

void traceOutlines(ImageObstacles& image, double tolerance_pixels) {
  image.outlines.clear();
  if (image.width <= 0 || image.height <= 0) return;
  // OpenCV traces a region through the centres of its border pixels, which would make every
  // obstacle half a pixel thinner than the image says (the pixels the contacts and the
  // reachable space are counted against), and a line one pixel wide a segment of no width that
  // a beam along it passes (Willow Garage's robot ran into such table legs it never saw). So
  // the mask is traced at twice the image's scale, where each pixel is a 2 x 2 block whose
  // border sub-pixels lie a quarter pixel inside its edges, and each traced point is moved onto
  // the pixel corner beside it: the outlines run along the pixels' edges.
  // OpenCV wants row 0 at the top, and a free border so regions touching the edge close.
  cv::Mat pixels(image.height + 2, image.width + 2, CV_8UC1, cv::Scalar(0));
  for (int row = 0; row < image.height; ++row) {
    for (int col = 0; col < image.width; ++col) {
      if (image.occupiedPixel(col, row)) pixels.at<std::uint8_t>(image.height - row, col + 1) = 255;
    }
  }
  cv::Mat mask;  // Pixel (c, r) of 'pixels' as the block (2c .. 2c + 1, 2r .. 2r + 1).
  cv::resize(pixels, mask, cv::Size(), 2.0, 2.0, cv::INTER_NEAREST);
  std::vector<std::vector<cv::Point>> contours;
  // Every contour, holes included: a ring of walls has its inside surface on the hole.
  cv::findContours(mask, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);

  const double res = image.resolution;
  // The corner of the 1-pixel-bordered mask at column 'c', row 'r' (from its top-left corner,
  // in pixels) in the map frame.
  const auto toMap = [&](int c, int r) {
    return Eigen::Vector2d(image.origin.x() + (c - 1) * res, image.origin.y() + (image.height + 1 - r) * res);
  };
  for (const std::vector<cv::Point>& contour : contours) {
    // A sub-pixel at 2k lies on the left (top) half of pixel k, whose edge there is corner k;
    // one at 2k + 1 on its right (bottom) half, beside corner k + 1.
    std::vector<cv::Point> corners;
    for (const cv::Point& p : contour) {
      const cv::Point corner((p.x + 1) / 2, (p.y + 1) / 2);
      if (corners.empty() || corners.back() != corner) corners.push_back(corner);
    }
    while (corners.size() > 1 && corners.back() == corners.front()) corners.pop_back();
    std::vector<cv::Point> simplified;
    cv::approxPolyDP(corners, simplified, tolerance_pixels, /*closed=*/true);
    std::vector<Eigen::Vector2d> outline;
    for (const cv::Point& p : simplified) outline.push_back(toMap(p.x, p.y));
    image.outlines.push_back(std::move(outline));
  }
}

ImageObstacles loadImageObstacles(const std::string& yaml_path, bool unknown_is_occupied) {
#ifdef AGM_SIM_HAVE_IO
  const io::RosMap map = io::readRosMap(yaml_path);
  const std::string ext = lowerExtension(map.image_path);
  if (ext != ".pgm" && ext != ".png") {
    throw Error(yaml_path + ": field 'image': expected a PGM or PNG image, got '" +
                map.image_path + "'");
  }
  ImageObstacles image;
  image.yaml_path = yaml_path;
  image.image_path = map.image_path;
  image.resolution = map.resolution;
  image.origin = {map.origin_x, map.origin_y};
  image.width = map.width();
  image.height = map.height();
  image.occupied.assign(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height), 0);
  for (int row = 0; row < image.height; ++row) {
    for (int col = 0; col < image.width; ++col) {
      const Occupancy pixel = map.classify(col, row);
      if (pixel == Occupancy::Occupied || (unknown_is_occupied && pixel == Occupancy::Unknown)) {
        image.occupied[static_cast<std::size_t>(row) * static_cast<std::size_t>(image.width) +
                       static_cast<std::size_t>(col)] = 1;
      }
    }
  }
  traceOutlines(image);
  return image;
#else
  (void)lowerExtension;
  (void)unknown_is_occupied;
  throw Error(yaml_path + ": image worlds need agm built with agm::io (AGM_BUILD_IO=ON)");
#endif
}

}  // namespace agm::sim
