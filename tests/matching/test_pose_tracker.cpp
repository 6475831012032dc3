#include "agm/matching/pose_tracker.hpp"
#include "agm/core/adaptive_grid.hpp"
#include "agm/sensor/scan_inserter.hpp"
#include "../sensor/synthetic_room.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace agm {
namespace {

TEST(RelativePose, ComposingTheRelativePoseGivesTheTarget) {
  const Pose2D a{1.0, -2.0, 0.7}, b{-0.5, 3.0, -2.9};
  const Pose2D back = a.compose(relativePose(a, b));
  EXPECT_NEAR(back.x, b.x, 1e-12);
  EXPECT_NEAR(back.y, b.y, 1e-12);
  EXPECT_NEAR(Pose2D::normalizeAngle(back.theta - b.theta), 0.0, 1e-12);
  const Pose2D zero = relativePose(b, b);
  EXPECT_NEAR(std::hypot(zero.x, zero.y), 0.0, 1e-12);
}

// The test office's extent at 5 cm cells.
GridConfig officeGrid() {
  GridConfig config;
  config.size = {12.0, 8.7};
  config.resolution = 0.05;
  return config;
}

// The rule's scans, by hand: 0.1 m steps with a 0.25 m threshold take every third scan (0.3 m
// apart), then turning in place by 0.1 rad a scan with a 0.25 rad threshold does too. Without
// a rule every scan is taken.
TEST(PoseTracker, MapUpdateRuleTakesTheFirstScanAndThenOnePerThreshold) {
  const test::Room room = test::officeRoom();
  AdaptiveGrid<9> map(officeGrid());
  ScanInserter<BeamModel> inserter(BeamModel(), InsertOptions{8.0});
  PoseTracker tracker(MatchOptions(), MapUpdateRule{0.25, 0.25}), every;
  std::vector<int> taken;
  for (int i = 0; i < 20; ++i) {
    const Pose2D truth = i < 10 ? Pose2D{3.0 + 0.1 * i, 4.0, 0.0} : Pose2D{3.9, 4.0, 0.1 * (i - 9)};
    const LaserScan scan = room.scan(truth, 360, 8.0);
    const Pose2D pose = tracker.track(map, scan, truth);
    if (tracker.mapUpdateDue()) {
      taken.push_back(i);
      (void)inserter.insertScan(map, pose, scan);
    }
    (void)every.track(map, scan, truth);
    EXPECT_TRUE(every.mapUpdateDue()) << i;
  }
  // At 9 the robot is 0.9 m along, 0.3 m past scan 6; turning starts at 10 (0.1 rad from 9's
  // heading, 0 from 9's pose, which was taken), so 12 (0.3 rad), 15, 18.
  EXPECT_EQ(taken, (std::vector<int>{0, 3, 6, 9, 12, 15, 18}));
}

// With a share of new space, a scan whose returns fall in cells the map holds unknown is taken
// whatever the thresholds (here never reached: the robot stands still). Against a map of the
// office from where the robot stands, a fifth of its returns fall in cells classed unknown (a
// face's cells that some of the map's scans hit and others passed are undecided: 73 of 360);
// against a map of only what lies within 2 m of it (beams cut there) nearly all do (349).
TEST(PoseTracker, ANewSpaceShareTakesAScanThatSeesUnmappedCells) {
  const test::Room room = test::officeRoom();
  const Pose2D at{5.5, 5.0, 0.3};
  AdaptiveGrid<9> whole(officeGrid()), near(officeGrid());
  // Scans from within 4 cm of it, so a wall's face is mapped a cell or two deep.
  for (const double dx : {-0.04, 0.0, 0.04}) {
    for (const double dy : {-0.04, 0.0, 0.04}) {
      const Pose2D from{at.x + dx, at.y + dy, at.theta};
      (void)ScanInserter<BeamModel>(BeamModel(), InsertOptions{8.0}).insertScan(whole, from, room.scan(from, 360, 8.0));
      (void)ScanInserter<BeamModel>(BeamModel(), InsertOptions{2.0}).insertScan(near, from, room.scan(from, 360, 2.0));
    }
  }
  auto secondTaken = [&](const AdaptiveGrid<9>& map, double share) {
    PoseTracker tracker(MatchOptions(), MapUpdateRule{100.0, 3.0, share});
    (void)tracker.track(map, room.scan(at, 360, 8.0), at);
    EXPECT_TRUE(tracker.mapUpdateDue()) << "the first scan";
    (void)tracker.track(map, room.scan(at, 360, 8.0), at);
    return tracker.mapUpdateDue();
  };
  EXPECT_FALSE(secondTaken(whole, 0.5)) << "most of what it sees is mapped";
  EXPECT_TRUE(secondTaken(near, 0.5)) << "its returns past 2 m are new";
  EXPECT_TRUE(secondTaken(whole, 0.1)) << "a fifth is more than a tenth";
  EXPECT_FALSE(secondTaken(near, 0.0)) << "no share: the thresholds alone";
  EXPECT_FALSE(secondTaken(near, 1.0)) << "not every return is new";
  EXPECT_THROW(PoseTracker(MatchOptions(), MapUpdateRule{0.4, 0.3, 1.5}), Error);
  EXPECT_THROW(PoseTracker(MatchOptions(), MapUpdateRule{0.4, 0.3, std::nan("")}), Error);
}

// A tour of the room with drifting odometry: mapping at the tracked poses keeps them on the
// truth, where the odometry strays.
TEST(PoseTracker, TrackedPosesStayOnTheTruthWhileOdometryDrifts) {
  const test::Room room = test::officeRoom();
  GridConfig config;
  config.size = {12.0, 8.7};
  config.origin = {-0.021, -0.043};
  config.resolution = 0.05;
  AdaptiveGrid<9> map(config);
  ScanInserter<BeamModel> inserter(BeamModel(), InsertOptions{8.0});
  PoseTracker tracker;
  std::mt19937 random(7);
  std::normal_distribution<double> step_noise(0.0, 0.01), turn_noise(0.0, 0.01);
  Pose2D truth{1.5, 1.6, 0.0}, odometry = truth;
  double pos_sq = 0.0, odo_sq = 0.0;
  const int steps = 150;
  for (int i = 0; i < steps; ++i) {
    if (i > 0) {
      const double s = i / static_cast<double>(steps - 1);
      const Pose2D next{1.5 + 9.0 * s, 1.6 + 5.0 * std::sin(s * 3.0) * s, 0.05 * i};
      const Pose2D increment = relativePose(truth, next);
      odometry = odometry.compose({increment.x + step_noise(random), increment.y + step_noise(random),
                                   increment.theta + turn_noise(random)});
      truth = next;
    }
    const LaserScan scan = room.scan(truth, 360, 8.0);
    const Pose2D pose = tracker.track(map, scan, odometry);
    (void)inserter.insertScan(map, pose, scan);
    pos_sq += std::pow(pose.x - truth.x, 2) + std::pow(pose.y - truth.y, 2);
    odo_sq += std::pow(odometry.x - truth.x, 2) + std::pow(odometry.y - truth.y, 2);
  }
  const double rms = std::sqrt(pos_sq / steps), odo_rms = std::sqrt(odo_sq / steps);
  std::printf("RMS position error: tracked %.4f m, odometry %.4f m\n", rms, odo_rms);
  EXPECT_LT(rms, 0.05);
  EXPECT_GT(odo_rms, 2 * rms);
  EXPECT_EQ(tracker.scans(), static_cast<std::size_t>(steps));
  EXPECT_EQ(tracker.matched(), static_cast<std::size_t>(steps - 1));  // All but the first.
}

// Odometry that stalls for four scans of a turn and then catches up at once (as mit-csail.clf's
// does): the catch-up is past the angular window, so only the constant-velocity prediction can
// be matched; the tracked heading must stay within 2 degrees of the truth (the catch-up alone is
// 28 degrees off; the rotation prior pulls the stalled scans' matches towards the stalled guess
// by about a degree).
TEST(PoseTracker, SurvivesOdometryThatStallsAndThenJumps) {
  const test::Room room = test::officeRoom();
  AdaptiveGrid<9> map(officeGrid());
  ScanInserter<BeamModel> inserter(BeamModel(), InsertOptions{8.0});
  PoseTracker tracker;
  const double turn = 0.12;  // Radians a scan, about 7 degrees.
  Pose2D odometry{5.0, 5.0, 0.0};
  double worst = 0.0;
  for (int i = 0; i < 30; ++i) {
    const Pose2D truth{5.0, 5.0, Pose2D::normalizeAngle(turn * i)};
    const bool stalled = i % 6 >= 1 && i % 6 <= 4;  // Scans 1-4 of every 6 repeat the last pose.
    if (!stalled) odometry = truth;
    const LaserScan scan = room.scan(truth, 360, 8.0);
    const Pose2D pose = tracker.track(map, scan, odometry);
    (void)inserter.insertScan(map, pose, scan);
    worst = std::max(worst, std::abs(Pose2D::normalizeAngle(pose.theta - truth.theta)));
  }
  EXPECT_LT(worst, 2.0 * 3.14159265358979323846 / 180.0);
}

// A map (5 cm cells, origin 0) of 'room' from dense scans (4000 beams, 8 m) every 0.25 m along
// y = 'y', heading east, from x = 0.5 m to the map's east edge: its walls whole.
AdaptiveGrid<9> mappedBeforehand(const test::Room& room, const Eigen::Vector2d& size, double y) {
  GridConfig config;
  config.size = size;
  config.resolution = 0.05;
  AdaptiveGrid<9> map(config);
  ScanInserter<BeamModel> inserter(BeamModel(), InsertOptions{8.0});
  for (double x = 0.5; x < size.x(); x += 0.25) (void)inserter.insertScan(map, {x, y, 0.0}, room.scan({x, y, 0.0}, 4000, 8.0));
  return map;
}

// Along a corridor whose ends the lidar does not see, the degeneracy check leaves the pose to
// the prediction. The map is the whole corridor, mapped beforehand from dense scans (so its
// walls are whole: a 400-beam scan's own hits along a far wall are a metre apart, and a map of
// such scans holds the pattern of its own hits, which the next scan fits). One odometry slip
// of 0.2 m backwards (the odometry is exact otherwise) goes into the tracked pose and so into
// the last increment; the constant-velocity prediction repeats it, and where both predictions
// fit about as well, taking the better score carries the pose back scan after scan. With the
// margin the slip stays what it was.
TEST(PoseTracker, ACorrectionIsNotRepeatedAsAVelocityAlongAnAisle) {
  test::Room corridor;
  corridor.walls = Eigen::AlignedBox2d(Eigen::Vector2d(0.0, 0.5), Eigen::Vector2d(40.0, 2.5));
  const AdaptiveGrid<9> map = mappedBeforehand(corridor, {40.0, 3.0}, 1.5);
  const auto run = [&](PoseTracker tracker) {
    double worst = 0.0;
    for (int i = 0; i < 200; ++i) {
      const Pose2D truth{10.0 + 0.05 * i, 1.5, 0.0};
      const Pose2D odometry{truth.x - (i >= 40 ? 0.2 : 0.0), truth.y, truth.theta};  // The slip.
      const Pose2D pose = tracker.track(map, corridor.scan(truth, 400, 8.0), odometry);
      if (i >= 40) worst = std::max(worst, std::hypot(pose.x - truth.x, pose.y - truth.y));
    }
    return worst;
  };
  EXPECT_LT(run(PoseTracker()), 0.25);
  // The trap is real: with no margin the same run is carried back 0.15 m a scan for at least
  // two more scans (0.6 m in all, when written).
  EXPECT_GT(run(PoseTracker(MatchOptions(), MapUpdateRule(), 0.0)), 0.45);
  EXPECT_THROW(PoseTracker(MatchOptions(), MapUpdateRule(), -0.1), Error);
  EXPECT_THROW(PoseTracker(MatchOptions(), MapUpdateRule(), std::nan("")), Error);
}

// A corridor 30 m long into a hall with three pillars, mapped beforehand, and odometry 3 %
// short. The lidar's synthetic returns lie on the crests of the map's walls, so every match in
// the corridor keeps the prediction and the tracked pose falls behind the robot as the odometry
// does (0.43 m by x = 22 m, about 0.6 m by the hall). The hall is then that far from where the
// scan puts it, past the 0.3 m window: without the widening the error stays; widened by the
// path driven so (0.3 m per square-root metre: 1.4 m after 23 m), the scans that see the hall
// take the pose back to it.
TEST(PoseTracker, AWindowWidenedAfterAKeptStretchTakesTheAislesDriftBack) {
  test::Room hall;
  hall.walls = Eigen::AlignedBox2d(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(40.0, 10.0));
  hall.boxes = {Eigen::AlignedBox2d(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(30.0, 1.0)),
                Eigen::AlignedBox2d(Eigen::Vector2d(0.0, 3.0), Eigen::Vector2d(30.0, 10.0)),
                Eigen::AlignedBox2d(Eigen::Vector2d(33.0, 5.0), Eigen::Vector2d(33.4, 5.4)),
                Eigen::AlignedBox2d(Eigen::Vector2d(35.0, 1.5), Eigen::Vector2d(35.4, 1.9)),
                Eigen::AlignedBox2d(Eigen::Vector2d(37.0, 7.0), Eigen::Vector2d(37.4, 7.4))};
  const AdaptiveGrid<9> map = mappedBeforehand(hall, {40.0, 10.0}, 2.0);
  // The largest error before the hall is in the lidar's reach, and the error at the last scan.
  const auto run = [&](PoseTracker tracker) {
    double before = 0.0, last = 0.0;
    for (int i = 0; i <= 280; ++i) {
      const Pose2D truth{5.0 + 0.1 * i, 2.0, 0.0};
      const Pose2D odometry{5.0 + 0.097 * i, 2.0, 0.0};
      const Pose2D pose = tracker.track(map, hall.scan(truth, 400, 8.0), odometry);
      last = std::hypot(pose.x - truth.x, pose.y - truth.y);
      if (truth.x < 22.0) before = std::max(before, last);
    }
    return std::make_pair(before, last);
  };
  const auto [widened_before, widened_last] = run(PoseTracker());
  EXPECT_GT(widened_before, 0.4);  // The drift is real: the corridor kept the odometry.
  EXPECT_LT(widened_last, 0.05);
  MatchOptions fixed;
  fixed.kept_window_growth = 0.0;
  const auto [fixed_before, fixed_last] = run(PoseTracker(fixed));
  EXPECT_GT(fixed_before, 0.4);
  EXPECT_GT(fixed_last, 0.5);
  MatchOptions bad;
  bad.kept_window_growth = -1.0;
  EXPECT_THROW(PoseTracker{bad}, Error);
  bad.kept_window_growth = 0.3;
  bad.max_linear_window = std::nan("");
  EXPECT_THROW(PoseTracker{bad}, Error);
}

}  // namespace
}  // namespace agm
