#include "agm/io/map_video.hpp"

#include "agm/io/atomic_file.hpp"
#include "agm/io/map_image.hpp"
#include "io_test_util.hpp"

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include <filesystem>

namespace agm::io {
namespace {

using test::TempDir;

// A 10 m x 6 m map at 0.1 m whose left half is free and whose right half is unknown.
AdaptiveGrid<9> halfFreeMap() {
  GridConfig config;
  config.size = {10.0, 6.0};
  config.resolution = 0.1;
  AdaptiveGrid<9> map(config);
  for (std::int32_t y = 0; y < 60; ++y) {
    for (std::int32_t x = 0; x < 50; ++x) map.update(CellKey{x, y}, LogOddsDelta::fromProbability(0.1));
  }
  return map;
}

// Mean of a 3 x 3 patch round 'at' (Motion-JPEG is lossy: single pixels shift).
cv::Vec3d patchMean(const cv::Mat& image, cv::Point at) {
  cv::Vec3d sum(0, 0, 0);
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const cv::Vec3b p = image.at<cv::Vec3b>(at.y + dy, at.x + dx);
      for (int c = 0; c < 3; ++c) sum[c] += p[c];
    }
  }
  return sum / 9.0;
}

TEST(MapVideo, FramesReadBackWithTheMapTheTrailAndTheRobot) {
  const TempDir dir;
  const AdaptiveGrid<9> map = halfFreeMap();
  const std::string path = dir / "grow.avi";
  {
    MapVideo video(path, map.config(), 20.0, 10.0);  // 200 x 120 pixels.
    const std::vector<Eigen::Vector2d> trail{{1.0, 1.0}, {2.0, 1.0}, {2.0, 3.0}};
    for (int i = 0; i < 3; ++i) video.addFrame(map, trail, Pose2D{2.0, 3.0, 0.0}, 0.3);
    EXPECT_EQ(video.frames(), 3u);
    video.close();
  }
  cv::VideoCapture capture(path, cv::CAP_OPENCV_MJPEG);
  ASSERT_TRUE(capture.isOpened());
  EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_COUNT), 3.0);
  cv::Mat frame;
  ASSERT_TRUE(capture.read(frame));
  const cv::Mat picture = renderMap(map, RenderOptions{20.0, false, std::nullopt, nullptr});
  ASSERT_EQ(frame.size(), picture.size());
  // Row 0 is the map's maximum y: (x, y) m is pixel (20 x, 20 (6 - y)).
  const cv::Vec3d free = patchMean(frame, {50, 40});        // (2.5, 4.0): free, off the drawing.
  const cv::Vec3d unknown = patchMean(frame, {160, 60});    // (8.0, 3.0): unknown.
  const cv::Vec3d robot = patchMean(frame, {40, 60});       // (2.0, 3.0): the robot's disc.
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(free[c], kFreeGrey, 12.0);
    EXPECT_NEAR(unknown[c], kUnknownGrey, 12.0);
  }
  EXPECT_GT(robot[0], robot[2] + 60.0) << "the robot is drawn blue (BGR)";
  const cv::Vec3d trail = patchMean(frame, {30, 100});      // (1.5, 1.0): on the trail's first leg.
  EXPECT_GT(trail[2], trail[0] + 30.0) << "the trail is drawn red";
  EXPECT_TRUE(capture.read(frame));
  EXPECT_TRUE(capture.read(frame));
  EXPECT_FALSE(capture.read(frame));
}

TEST(MapVideo, FittedFramesKeepTheLongerSideWithin640Pixels) {
  GridConfig config;
  config.size = {200.0, 50.0};
  config.resolution = 0.05;
  const TempDir dir;
  MapVideo video(dir / "fit.avi", config);
  EXPECT_DOUBLE_EQ(video.pixelsPerMetre(), 640.0 / 200.0);
  config.size = {20.0, 10.0};
  MapVideo fine(dir / "fine.avi", config);
  EXPECT_DOUBLE_EQ(fine.pixelsPerMetre(), 20.0) << "never finer than a pixel a cell";
}

TEST(MapVideo, WrittenThroughAFileSetItAppearsOnlyOnCommit) {
  const TempDir dir;
  const AdaptiveGrid<9> map = halfFreeMap();
  const std::string path = dir / "explore.avi";
  AtomicFileSet files;
  {
    MapVideo video(files.addNamed(path), map.config(), 10.0);
    video.addFrame(map, {}, Pose2D{1.0, 1.0, 0.0}, 0.2);
    video.close();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  files.commit();
  ASSERT_TRUE(std::filesystem::exists(path));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 1u) << "no temporary is left beside it";
  cv::VideoCapture capture(path, cv::CAP_OPENCV_MJPEG);
  ASSERT_TRUE(capture.isOpened());
  EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_COUNT), 1.0);
}

TEST(MapVideo, ClosingWithoutAFrameIsAnError) {
  const TempDir dir;
  GridConfig config;
  config.size = {4.0, 4.0};
  config.resolution = 0.1;
  MapVideo video(dir / "empty.avi", config);
  EXPECT_THROW(video.close(), Error);
}

}  // namespace
}  // namespace agm::io
