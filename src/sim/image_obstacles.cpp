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
  // OpenCV wants row 0 at the top, and a free border so regions touching the edge close.
  cv::Mat mask(image.height + 2, image.width + 2, CV_8UC1, cv::Scalar(0));
  for (int row = 0; row < image.height; ++row) {
    for (int col = 0; col < image.width; ++col) {
      if (image.occupiedPixel(col, row)) mask.at<std::uint8_t>(image.height - row, col + 1) = 255;
    }
  }
  std::vector<std::vector<cv::Point>> contours;
  // Every contour, holes included: a ring of walls has its inside surface on the hole.
  cv::findContours(mask, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);

  const double res = image.resolution;
  // Pixel centre (column 'c', row 'r' from the top of 'mask') in the map frame.
  const auto toMap = [&](double c, double r) {
    return Eigen::Vector2d(image.origin.x() + (c - 1 + 0.5) * res,
                           image.origin.y() + (image.height - r + 0.5) * res);
  };
  for (const std::vector<cv::Point>& contour : contours) {
    const cv::Rect box = cv::boundingRect(contour);
    std::vector<Eigen::Vector2d> outline;
    if (box.width == 1 && box.height == 1) {
      // One pixel: its four corners, since a point has no edges to hit.
      const Eigen::Vector2d centre = toMap(box.x, box.y);
      for (const auto& corner : {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(0.5, -0.5),
                                 Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(-0.5, 0.5)}) {
        outline.push_back(centre + res * corner);
      }
    } else {
      std::vector<cv::Point> simplified;
      cv::approxPolyDP(contour, simplified, tolerance_pixels, /*closed=*/true);
      for (const cv::Point& p : simplified) outline.push_back(toMap(p.x, p.y));
    }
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
