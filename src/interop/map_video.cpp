#include "agm/io/map_video.hpp"

#include "agm/core/error.hpp"
#include "agm/io/map_image.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <opencv2/videoio/registry.hpp>

#include <algorithm>
#include <cmath>

namespace agm::io {
namespace {

// The largest side of a fitted frame: rooms and the robot's path stay clear. FFmpeg's
// Motion-JPEG encoder makes about 60 kB of such a frame, so office50's 195 frames take 12 MB.
constexpr double kFittedSide = 640.0;

}  // namespace

MapVideo::MapVideo(std::string path, const GridConfig& config, double pixels_per_metre, double frames_per_second)
    : path_(std::move(path)), config_(config), pixels_per_metre_(pixels_per_metre), fps_(frames_per_second) {
  if (!(fps_ > 0.0) || !std::isfinite(fps_)) throw Error("video '" + path_ + "': frames per second must be positive");
  // FFmpeg picks the container by the name's ending: .avi, or it would write another.
  if (path_.size() < 4 || path_.compare(path_.size() - 4, 4, ".avi") != 0) {
    throw Error("video '" + path_ + "': expected a name ending in .avi (a Motion-JPEG AVI)");
  }
  if (pixels_per_metre_ == 0.0) {
    pixels_per_metre_ = std::min(1.0 / config.resolution, kFittedSide / std::max(config.size.x(), config.size.y()));
  }
  if (!(pixels_per_metre_ > 0.0) || !std::isfinite(pixels_per_metre_)) {
    throw Error("video '" + path_ + "': pixels per metre must be positive");
  }
}

MapVideo::~MapVideo() {
  if (writer_) writer_->release();
}

template <int N>
void MapVideo::addFrame(const AdaptiveGrid<N>& map, const std::vector<Eigen::Vector2d>& trail, const Pose2D& robot,
                        double radius) {
  RenderOptions options;
  options.pixels_per_metre = pixels_per_metre_;
  cv::Mat frame = renderMap(map, options);
  write(frame, trail, robot, radius);
}

void MapVideo::write(cv::Mat& frame, const std::vector<Eigen::Vector2d>& trail, const Pose2D& robot, double radius) {
  // The trail and the robot are drawn on the picture as renderMap made it; the padding below
  // comes after, so the drawing's scale is the map's.
  draw(frame, trail, robot, radius);
  // FFmpeg's writer takes frames of even sides only and would drop an odd last row or column
  // (a fitted Willow Garage is 640 x 519): pad with the unknown grey instead.
  if (frame.cols % 2 != 0 || frame.rows % 2 != 0) {
    cv::copyMakeBorder(frame, frame, 0, frame.rows % 2, 0, frame.cols % 2, cv::BORDER_CONSTANT,
                       cv::Scalar(kUnknownGrey, kUnknownGrey, kUnknownGrey));
  }
  if (!writer_) {
    // FFmpeg's Motion-JPEG encoder through OpenCV's FFmpeg backend, which picks the AVI
    // container by the name's ending (checked in the constructor; AtomicFileSet::addNamed keeps
    // it). OpenCV's own encoder only when that backend is missing (an OpenCV built without
    // FFmpeg): up to 4.8 it cuts short about one frame in 50 (opencv/opencv#24171;
    // tests/io/test_map_video.cpp).
    const int fourcc = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
    const bool ffmpeg = cv::videoio_registry::hasBackend(cv::CAP_FFMPEG);
    writer_ = std::make_unique<cv::VideoWriter>(path_, ffmpeg ? cv::CAP_FFMPEG : cv::CAP_OPENCV_MJPEG, fourcc, fps_,
                                                frame.size(), true);
    if (!writer_->isOpened()) {
      writer_.reset();
      throw Error("video '" + path_ + "': OpenCV (" + (ffmpeg ? "FFmpeg" : "its own Motion-JPEG writer") +
                  ") could not open it for Motion-JPEG frames of " + std::to_string(frame.cols) + " x " +
                  std::to_string(frame.rows) + " pixels");
    }
  }
  writer_->write(frame);
  ++frames_;
}

void MapVideo::draw(cv::Mat& frame, const std::vector<Eigen::Vector2d>& trail, const Pose2D& robot,
                    double radius) const {
  // North up, as renderMap draws: row 0 is the map's maximum y.
  const double sx = frame.cols / config_.size.x(), sy = frame.rows / config_.size.y();
  auto pixel = [&](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>(std::lround((p.x() - config_.origin.x()) * sx)),
                     static_cast<int>(std::lround((config_.origin.y() + config_.size.y() - p.y()) * sy)));
  };
  std::vector<cv::Point> line;
  line.reserve(trail.size());
  for (const Eigen::Vector2d& p : trail) line.push_back(pixel(p));
  if (line.size() >= 2) cv::polylines(frame, line, false, cv::Scalar(40, 40, 220), 2, cv::LINE_AA);
  const cv::Point at = pixel(robot.position());
  const int r = std::max(2, static_cast<int>(std::lround(radius * sx)));
  cv::circle(frame, at, r, cv::Scalar(200, 90, 20), cv::FILLED, cv::LINE_AA);
  const Eigen::Vector2d nose = robot.position() + 2.0 * radius * Eigen::Vector2d(std::cos(robot.theta), std::sin(robot.theta));
  cv::line(frame, at, pixel(nose), cv::Scalar(200, 90, 20), 1, cv::LINE_AA);
}

void MapVideo::close() {
  if (!writer_) throw Error("video '" + path_ + "': no frame was written");
  writer_->release();
  writer_.reset();
}

template void MapVideo::addFrame<9>(const AdaptiveGrid<9>&, const std::vector<Eigen::Vector2d>&, const Pose2D&, double);
template void MapVideo::addFrame<4>(const AdaptiveGrid<4>&, const std::vector<Eigen::Vector2d>&, const Pose2D&, double);

}  // namespace agm::io
