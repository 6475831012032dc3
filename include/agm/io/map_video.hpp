#pragma once
// A video of a map as it grows: each frame the map's picture (renderMap) with the robot's path
// so far in red and the robot as a blue disc with a line for its heading, written by OpenCV's
// VideoWriter as Motion-JPEG in an AVI container (every player reads it), through OpenCV's FFmpeg
// backend: Debian 12's OpenCV 4.6 has an encoder of its own too, but it cuts a frame in 50 short
// (map_video.cpp).

#include "agm/core/adaptive_grid.hpp"
#include "agm/sensor/pose2d.hpp"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <vector>

namespace cv {
class VideoWriter;
}

namespace agm::io {

class MapVideo {
 public:
  // Frames of 'pixels_per_metre' (0: fitted so the longer side is at most 640 pixels; a side
  // of an odd number of pixels is padded by one, unknown grey, as the FFmpeg writer needs)
  // shown 'frames_per_second', written to 'path', which must end in .avi (opened by name; with
  // AtomicFileSet::addNamed, a temporary). Throws agm::Error naming 'path' for another ending,
  // and when OpenCV cannot open it.
  MapVideo(std::string path, const GridConfig& config, double pixels_per_metre = 0.0, double frames_per_second = 10.0);
  ~MapVideo();
  MapVideo(const MapVideo&) = delete;
  MapVideo& operator=(const MapVideo&) = delete;

  // Appends a frame: 'map' drawn over its a x b, 'trail' (metres) and 'robot' (its disc of
  // 'radius') on top.
  template <int N>
  void addFrame(const AdaptiveGrid<N>& map, const std::vector<Eigen::Vector2d>& trail, const Pose2D& robot, double radius);
  // Finishes the file. Called by the destructor too; throws agm::Error when no frame was added.
  void close();
  [[nodiscard]] std::size_t frames() const { return frames_; }
  [[nodiscard]] double pixelsPerMetre() const { return pixels_per_metre_; }

 private:
  void write(cv::Mat& frame, const std::vector<Eigen::Vector2d>& trail, const Pose2D& robot, double radius);
  void draw(cv::Mat& frame, const std::vector<Eigen::Vector2d>& trail, const Pose2D& robot, double radius) const;

  std::string path_;
  GridConfig config_;
  double pixels_per_metre_;
  double fps_;
  std::unique_ptr<cv::VideoWriter> writer_;
  std::size_t frames_ = 0;
};

}  // namespace agm::io
