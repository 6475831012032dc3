#include "agm/io/map_video.hpp"

#include "agm/io/atomic_file.hpp"
#include "agm/io/map_image.hpp"
#include "io_test_util.hpp"

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <filesystem>
#include <random>
#include <vector>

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

// Debian 12's OpenCV (4.6) has a Motion-JPEG encoder of its own that drops the last four bytes
// of a frame's coded data whenever they fill its last 32-bit word exactly (opencv/opencv#24171,
// fixed in 4.9): about a frame in 50, by its content, ends short and its last blocks decode
// wrong, and libjpeg says "Corrupt JPEG data: premature end of data segment" on stderr (4 of
// the 300 frames of Willow Garage's explore.avi; 3 of these 200 with that encoder). Each frame
// here is a map of random cells, changed a little from frame to frame; every frame must decode
// without that complaint, and its last block (the bottom-right 16 x 16 pixels, the last coded)
// must read back as the picture drew it, up to the JPEG's loss.
TEST(MapVideo, EveryFrameDecodesWholeToItsLastBlock) {
  GridConfig config;
  config.size = {16.0, 12.0};
  config.resolution = 0.1;
  AdaptiveGrid<9> map(config);  // 160 x 120 cells, 320 x 240 pixels.
  std::mt19937 random(7);
  std::uniform_int_distribution<std::int32_t> cell_x(0, 159), cell_y(0, 119);
  std::uniform_real_distribution<double> probability(0.02, 0.98);
  auto scatter = [&](int cells) {
    for (int i = 0; i < cells; ++i) {
      map.update(CellKey{cell_x(random), cell_y(random)}, LogOddsDelta::fromProbability(probability(random)));
    }
  };
  scatter(40'000);
  const TempDir dir;
  const std::string path = dir / "noise.avi";
  const RenderOptions render{20.0, false, std::nullopt, nullptr};
  std::vector<cv::Mat> pictures;
  {
    MapVideo video(path, config, 20.0, 10.0);
    for (int frame = 0; frame < 200; ++frame) {
      scatter(300);
      pictures.push_back(renderMap(map, render));
      video.addFrame(map, {}, Pose2D{0.5, 11.5, 0.0}, 0.2);  // The robot top left, far from the last block.
    }
    video.close();
  }
  std::vector<cv::Mat> frames;
  std::string complaints;
  {
    // GoogleTest's capture of fd 2 itself, where libjpeg writes; ended however the block ends.
    struct StderrCapture {
      std::string& into;
      explicit StderrCapture(std::string& text) : into(text) { ::testing::internal::CaptureStderr(); }
      ~StderrCapture() { into = ::testing::internal::GetCapturedStderr(); }
    } capture_stderr(complaints);
    cv::VideoCapture capture(path, cv::CAP_OPENCV_MJPEG);
    for (cv::Mat frame; capture.read(frame);) frames.push_back(frame.clone());
  }
  EXPECT_EQ(complaints.find("Corrupt JPEG data"), std::string::npos) << complaints;
  ASSERT_EQ(frames.size(), pictures.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    ASSERT_EQ(frames[i].size(), pictures[i].size());
    const cv::Rect last(frames[i].cols - 16, frames[i].rows - 16, 16, 16);
    cv::Mat difference;
    cv::absdiff(frames[i](last), pictures[i](last), difference);
    const cv::Scalar mean = cv::mean(difference);
    EXPECT_LT((mean[0] + mean[1] + mean[2]) / 3.0, 12.0) << "frame " << i << "'s last block";
  }
}

// The FFmpeg writer takes even sides only (it would drop an odd last row or column): a picture
// of 201 x 121 pixels is written as 202 x 122, the map whole in its top left corner and the
// padding unknown grey.
TEST(MapVideo, AnOddSidedPictureIsPaddedNotCut) {
  GridConfig config;
  config.size = {10.05, 6.05};
  config.resolution = 0.05;
  AdaptiveGrid<9> map(config);
  // The last three columns and the bottom three rows occupied (a pixel a cell).
  for (std::int32_t y = 0; y < 121; ++y) {
    for (std::int32_t x = 0; x < 201; ++x) {
      if (x >= 198 || y <= 2) map.update(CellKey{x, y}, LogOddsDelta::fromProbability(0.9));
    }
  }
  const TempDir dir;
  const std::string path = dir / "odd.avi";
  {
    MapVideo video(path, config, 20.0, 10.0);
    video.addFrame(map, {}, Pose2D{1.0, 5.0, 0.0}, 0.2);
    video.close();
  }
  const cv::Mat picture = renderMap(map, RenderOptions{20.0, false, std::nullopt, nullptr});
  ASSERT_EQ(picture.size(), cv::Size(201, 121));
  cv::VideoCapture capture(path, cv::CAP_OPENCV_MJPEG);
  cv::Mat frame;
  ASSERT_TRUE(capture.read(frame));
  ASSERT_EQ(frame.size(), cv::Size(202, 122));
  // The occupied last column and bottom row of the map are there, dark; beyond them, grey.
  const cv::Vec3d last_column = patchMean(frame, {199, 60});
  const cv::Vec3d bottom_row = patchMean(frame, {100, 119});
  for (int c = 0; c < 3; ++c) {
    EXPECT_LT(last_column[c], 60.0) << "the map's last columns are kept";
    EXPECT_LT(bottom_row[c], 60.0) << "the map's bottom rows are kept";
  }
  const cv::Vec3b pad = frame.at<cv::Vec3b>(121, 10);
  EXPECT_NEAR(pad[0], kUnknownGrey, 40.0) << "the padding row is unknown grey";
}

TEST(MapVideo, ANameNotEndingInAviIsRefused) {
  GridConfig config;
  config.size = {4.0, 4.0};
  config.resolution = 0.1;
  const TempDir dir;
  test::expectContains(test::errorOf([&] { MapVideo video(dir / "grow.mp4", config); }),
                       {"grow.mp4", "expected a name ending in .avi"});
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
