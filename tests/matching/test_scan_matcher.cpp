#include "agm/matching/scan_matcher.hpp"
#include "agm/matching/pose_tracker.hpp"
#include "agm/core/adaptive_grid.hpp"
#include "agm/core/uniform_grid.hpp"
#include "agm/sensor/scan_inserter.hpp"
#include "../sensor/synthetic_room.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace agm {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

// The tests' office with a third, small box.
test::Room officeRoom() {
  test::Room room = test::officeRoom();
  room.boxes.emplace_back(Eigen::Vector2d(5.5, 1.2), Eigen::Vector2d(5.9, 2.0));
  return room;
}

GridConfig roomConfig(double resolution) {
  GridConfig config;
  config.origin = {0.0, 0.0};
  config.size = {12.0, 8.7};
  config.resolution = resolution;
  return config;
}

// A map built from noise-free scans at known poses along a tour of the room.
template <class Map>
Map mappedRoom(const test::Room& room, double resolution) {
  Map map(roomConfig(resolution));
  ScanInserter<BeamModel> inserter(BeamModel(), InsertOptions{8.0});
  for (int i = 0; i < 30; ++i) {
    const double s = i / 29.0;
    const Pose2D pose{1.5 + 9.0 * s, 1.6 + 5.0 * std::sin(s * 3.0) * s, 0.4 * i};
    (void)inserter.insertScan(map, pose, room.scan(pose, 400, 8.0));
  }
  return map;
}

// The test's own reference: every discrete candidate scored straight from the map's cells
// (no window, no pyramid), the cell of a point being the cell at the guess plus the offset,
// less the prior's penalty. A cell of probability p scores p, or its evidence max(0, 2p - 1).
template <class Map>
double referenceScore(const Map& map, const std::vector<Eigen::Vector2d>& points,
                      const Pose2D& guess, double theta, int dx, int dy, const MatchOptions& options) {
  const double unknown = options.unknown_value;
  const double c = std::cos(theta), s = std::sin(theta);
  double sum = 0.0;
  for (const auto& p : points) {
    const Eigen::Vector2d q(guess.x + c * p.x() - s * p.y(), guess.y + s * p.x() + c * p.y());
    const CellKey key = map.lattice().keyAt(q);
    const LogOdds v = map.logOdds(CellKey{key.x + dx, key.y + dy});
    const double probability = v.isUnknown() ? 0.0 : v.probability();
    const double value = options.value == MatchValue::Evidence ? std::max(0.0, 2.0 * probability - 1.0) : probability;
    sum += v.isUnknown() ? unknown : static_cast<double>(static_cast<float>(value));
  }
  const double res = map.resolution(), turn = theta - guess.theta;
  return sum / static_cast<double>(points.size()) -
         options.translation_penalty * res * res * (dx * dx + dy * dy) - options.rotation_penalty * turn * turn;
}

template <class Map>
void expectBranchAndBoundIsExhaustiveBest(const Map& map, const LaserScan& scan, const Pose2D& guess,
                                          const MatchOptions& options) {
  const auto points = scanPoints(scan, options.max_points);
  const MatchProblem problem(map, points, guess, options);
  const SearchBest bnb = problem.searchBranchAndBound();
  const SearchBest exhaustive = problem.searchExhaustive();
  // The reference's best, straight from the map.
  double reference = -1.0;
  for (int a = -problem.angles(); a <= problem.angles(); ++a) {
    for (int dx = -problem.linearCells(); dx <= problem.linearCells(); ++dx) {
      for (int dy = -problem.linearCells(); dy <= problem.linearCells(); ++dy) {
        reference = std::max(reference, referenceScore(map, points, guess,
                                                       guess.theta + a * problem.angularStep(),
                                                       dx, dy, options));
      }
    }
  }
  EXPECT_NEAR(exhaustive.score, reference, 1e-9);
  EXPECT_EQ(bnb.score, exhaustive.score);
  EXPECT_EQ(problem.score(bnb.angle, bnb.dx, bnb.dy), exhaustive.score);
  EXPECT_LT(bnb.candidates, exhaustive.candidates / 4) << "the bound pruned little";
}

TEST(ScanMatcher, BranchAndBoundFindsTheExhaustiveBestOnEveryMap) {
  const test::Room room = officeRoom();
  const auto tree9 = mappedRoom<AdaptiveGrid<9>>(room, 0.05);
  const auto tree4 = mappedRoom<AdaptiveGrid<4>>(room, 0.05);
  const auto flat = mappedRoom<UniformGrid>(room, 0.05);
  MatchOptions options;
  options.angular_window = 3.0 * kDegree;  // Keeps the reference search short.
  const Pose2D truths[] = {{4.1, 5.2, 0.7}, {9.3, 2.6, -2.0}, {2.0, 7.0, 3.0}};
  for (const MatchValue value : {MatchValue::Evidence, MatchValue::Probability}) {
    options.value = value;
    for (const Pose2D& truth : truths) {
      const LaserScan scan = room.scan(truth, 400, 8.0);
      const Pose2D guess{truth.x + 0.17, truth.y - 0.12, truth.theta + 1.5 * kDegree};
      expectBranchAndBoundIsExhaustiveBest(tree9, scan, guess, options);
      expectBranchAndBoundIsExhaustiveBest(tree4, scan, guess, options);
      expectBranchAndBoundIsExhaustiveBest(flat, scan, guess, options);
    }
  }
}

TEST(ScanMatcher, PyramidLevelsBoundTheCandidatesBelowThem) {
  const test::Room room = officeRoom();
  const auto map = mappedRoom<AdaptiveGrid<9>>(room, 0.05);
  const Pose2D guess{6.0, 4.0, 0.3};
  const MatchProblem problem(map, scanPoints(room.scan(guess, 200, 8.0)), guess, MatchOptions());
  for (int h = 1; h <= problem.height(); ++h) {
    for (int dx = -problem.linearCells(); dx <= problem.linearCells(); dx += 3) {
      for (int dy = -problem.linearCells(); dy <= problem.linearCells(); dy += 5) {
        const double bound = problem.score(0, dx, dy, h);
        for (int ox = 0; ox < (1 << h); ++ox) {
          for (int oy = 0; oy < (1 << h); ++oy) {
            if (dx + ox > problem.linearCells() || dy + oy > problem.linearCells()) continue;
            ASSERT_GE(bound, problem.score(0, dx + ox, dy + oy, 0));
          }
        }
      }
    }
  }
}

template <class Map>
void expectRecovers(const Map& map, const test::Room& room) {
  const Pose2D truths[] = {{4.1, 5.2, 0.7}, {9.3, 2.6, -2.0}, {2.0, 7.0, 3.0}, {6.6, 4.4, 1.4}};
  const Pose2D errors[] = {{0.2, -0.15, 6 * kDegree}, {-0.25, 0.1, -8 * kDegree},
                           {0.05, 0.28, 2 * kDegree}, {-0.1, -0.22, -4 * kDegree}};
  for (const Pose2D& truth : truths) {
    const LaserScan scan = room.scan(truth, 400, 8.0);
    for (const Pose2D& e : errors) {
      const Pose2D guess{truth.x + e.x, truth.y + e.y, truth.theta + e.theta};
      const MatchResult result = matchScan(map, scan, guess);
      ASSERT_TRUE(result.found);
      EXPECT_EQ(result.degenerate_directions, 0) << "the room constrains every direction";
      EXPECT_LT(std::hypot(result.pose.x - truth.x, result.pose.y - truth.y), map.resolution())
          << "truth (" << truth.x << ", " << truth.y << ") guess error (" << e.x << ", " << e.y << ")";
      EXPECT_LT(std::abs(Pose2D::normalizeAngle(result.pose.theta - truth.theta)), 0.5 * kDegree);
    }
  }
}

TEST(ScanMatcher, RecoversTheTruePoseFromAPerturbedGuess) {
  const test::Room room = officeRoom();
  expectRecovers(mappedRoom<AdaptiveGrid<9>>(room, 0.05), room);
  expectRecovers(mappedRoom<AdaptiveGrid<4>>(room, 0.05), room);
  expectRecovers(mappedRoom<UniformGrid>(room, 0.1), room);
}

// Sub-cell accuracy needs walls that do not sit on cell boundaries: a hit on a boundary falls
// in the cell beyond it, whose centre is half a cell away, in the map and in the scan alike.
// So the lattice is shifted by a fraction of a cell against the room here.
TEST(ScanMatcher, RefinementReachesSubCellAccuracy) {
  const test::Room room = officeRoom();
  GridConfig config = roomConfig(0.1);
  config.origin = {-0.037, -0.061};
  AdaptiveGrid<9> map(config);
  ScanInserter<BeamModel> inserter(BeamModel(), InsertOptions{8.0});
  for (int i = 0; i < 30; ++i) {
    const double s = i / 29.0;
    const Pose2D pose{1.5 + 9.0 * s, 1.6 + 5.0 * std::sin(s * 3.0) * s, 0.4 * i};
    (void)inserter.insertScan(map, pose, room.scan(pose, 400, 8.0));
  }
  MatchOptions search_only;
  search_only.refine = false;
  double refined_sq = 0.0, search_sq = 0.0;
  int n = 0;
  for (int i = 0; i < 12; ++i) {
    const Pose2D truth{2.0 + 0.7 * i, 4.2 + 0.25 * (i % 5), 0.5 * i};
    const Pose2D guess{truth.x + 0.13, truth.y - 0.08, truth.theta + 3 * kDegree};
    const LaserScan scan = room.scan(truth, 400, 8.0);
    const MatchResult refined = matchScan(map, scan, guess);
    const MatchResult searched = matchScan(map, scan, guess, search_only);
    EXPECT_GT(refined.iterations, 0);
    refined_sq += std::pow(refined.pose.x - truth.x, 2) + std::pow(refined.pose.y - truth.y, 2);
    search_sq += std::pow(searched.pose.x - truth.x, 2) + std::pow(searched.pose.y - truth.y, 2);
    ++n;
  }
  std::printf("RMS position error at 0.1 m cells: search %.4f m, refined %.4f m\n",
              std::sqrt(search_sq / n), std::sqrt(refined_sq / n));
  EXPECT_LT(std::sqrt(refined_sq / n), 0.5 * map.resolution());
  EXPECT_LT(refined_sq, search_sq);
}

// A corridor 40 m long whose ends the 8 m lidar does not see, mapped from scans every 5 cm along
// it up to x = 25 m. Across the corridor and in heading the scan fixes the pose; along it only
// the map's own pattern does (where the mapped stretch ends, the last scans' hits), and that
// slope pulls an unconstrained match off the guess. With min_information the match keeps the
// guess along the corridor (its smallest eigenvalue is below the threshold, the others above).
TEST(ScanMatcher, AlongACorridorWhoseEndsAreNotSeenTheGuessIsKept) {
  test::Room corridor;
  corridor.walls = Eigen::AlignedBox2d(Eigen::Vector2d(0.3, 0.4), Eigen::Vector2d(40.3, 2.4));
  GridConfig config;
  config.origin = {-0.037, -0.061};  // Walls off the cell boundaries (see the test above).
  config.size = {40.7, 2.9};
  config.resolution = 0.05;
  AdaptiveGrid<9> map(config);
  ScanInserter<BeamModel> inserter(BeamModel(kDefaultHitProbability, 0.49), InsertOptions{8.0});
  for (int i = 0; i <= 200; ++i) {
    const Pose2D pose{15.0 + 0.05 * i, 1.4, 0.0};
    (void)inserter.insertScan(map, pose, corridor.scan(pose, 400, 8.0));
  }
  const Pose2D truth{25.05, 1.37, 0.05};
  const LaserScan scan = corridor.scan(truth, 400, 8.0);
  const Pose2D guesses[] = {{25.14, 1.43, 0.05 + 1.5 * kDegree}, {25.1, 1.31, 0.05 - 2.0 * kDegree},
                            {25.2, 1.40, 0.05}};
  MatchOptions unconstrained;
  unconstrained.min_information = 0.0;
  double slid = 0.0;
  for (const Pose2D& guess : guesses) {
    const MatchResult result = matchScan(map, scan, guess);
    ASSERT_TRUE(result.found);
    EXPECT_EQ(result.degenerate_directions, 1);
    EXPECT_LT(result.information[0], MatchOptions().min_information);
    EXPECT_GE(result.information[1], MatchOptions().min_information);
    EXPECT_NEAR(result.pose.x, guess.x, 0.005) << "along the corridor: the guess";
    // Across it: the truth, to the half cell by which both walls' cells are off their lines.
    EXPECT_NEAR(result.pose.y, truth.y, 0.5 * config.resolution) << "across it: the truth";
    EXPECT_NEAR(Pose2D::normalizeAngle(result.pose.theta - truth.theta), 0.0, 0.3 * kDegree);
    const MatchResult free_to_slide = matchScan(map, scan, guess, unconstrained);
    EXPECT_EQ(free_to_slide.degenerate_directions, 0);
    EXPECT_NEAR(free_to_slide.pose.y, result.pose.y, 0.005);
    slid = std::max(slid, std::abs(free_to_slide.pose.x - guess.x));
  }
  EXPECT_GT(slid, 0.03) << "without the threshold the match slides along the corridor";
}

TEST(ScanMatcher, AnEmptyMapOrScanLeavesTheGuess) {
  const AdaptiveGrid<9> map(roomConfig(0.05));
  const test::Room room = officeRoom();
  const Pose2D guess{5.0, 4.0, 0.2};
  const MatchResult result = matchScan(map, room.scan(guess, 100, 8.0), guess);
  EXPECT_FALSE(result.found);
  EXPECT_EQ(result.pose.x, guess.x);
  LaserScan empty;
  empty.range_max = 8.0;
  EXPECT_FALSE(matchScan(map, empty, guess).found);
  EXPECT_THROW((void)matchScan(map, empty, Pose2D{NAN, 0, 0}), Error);
}

// The message of the agm::Error 'call' throws ("" when it returns).
template <class Call>
std::string errorOf(Call&& call) {
  try {
    call();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// Options out of range, and windows the options make too large for memory, are errors naming
// them, before anything is allocated (a probe of hostile arguments: angular_window 1e6 or
// linear_window 300 took 3.5 GB and more); per-beam angles that are not one a range (read past
// their end before) are an error too.
TEST(ScanMatcher, OptionsOutOfRangeAndWindowsPastTheCapAreErrorsNamingThem) {
  const test::Room room = officeRoom();
  const auto map = mappedRoom<AdaptiveGrid<9>>(room, 0.05);
  const Pose2D truth{6.0, 4.0, 0.3};
  const LaserScan scan = room.scan(truth, 400, 8.0);
  const auto problemWith = [&](auto change) {
    MatchOptions options;
    change(options);
    return errorOf([&] { (void)matchScan(map, scan, truth, options); });
  };
  EXPECT_EQ(problemWith([](MatchOptions&) {}), "");
  EXPECT_EQ(problemWith([](MatchOptions& o) { o.linear_window = std::nan(""); }),
            "matchPoints: MatchOptions::linear_window: expected a finite number >= 0, got nan");
  EXPECT_EQ(problemWith([](MatchOptions& o) { o.angular_window = 1e6; }),
            "matchPoints: MatchOptions::angular_window: expected 0 to pi radians, got 1e+06");
  EXPECT_EQ(problemWith([](MatchOptions& o) { o.translation_penalty = -1.0; }),
            "matchPoints: MatchOptions::translation_penalty: expected a finite number >= 0, got -1");
  EXPECT_EQ(problemWith([](MatchOptions& o) { o.unknown_value = 2.0; }),
            "matchPoints: MatchOptions::unknown_value: expected a score in [0, 1], got 2");
  EXPECT_EQ(problemWith([](MatchOptions& o) { o.max_height = 40; }),
            "matchPoints: MatchOptions::max_height: expected -1 (automatic) to 8 levels, got 40");
  EXPECT_EQ(problemWith([](MatchOptions& o) { o.max_iterations = -2; }),
            "matchPoints: MatchOptions::max_iterations: expected 0 to 1000, got -2");
  // What the options ask of the map: at most 2048 cells of linear window each way (110 m at 5 cm
  // is 2200), at most 2^25 rotated returns (pi each way in steps of 1e-7 rad is 6.3e7 headings).
  EXPECT_EQ(problemWith([](MatchOptions& o) { o.linear_window = 110.0; }),
            "matchPoints: MatchOptions::linear_window: expected at most 2048 cells of the map (102.4 m at 0.05 m), got 110 m");
  const std::string fine = problemWith([](MatchOptions& o) { o.angular_window = kPi; o.angular_step = 1e-7; });
  EXPECT_EQ(fine.rfind("matchPoints: 62831853", 0), 0u) << fine;
  EXPECT_NE(fine.find("headings (an angular window of 3.14159"), std::string::npos) << fine;
  EXPECT_NE(fine.find("more than the 2^25 rotated returns a match holds"), std::string::npos) << fine;
  EXPECT_EQ(problemWith([](MatchOptions& o) { o.linear_window = 1.0; o.angular_window = kPi; }), "");
  // The tracker checks its options when it is made.
  MatchOptions bad;
  bad.angular_window = -0.1;
  EXPECT_EQ(errorOf([&] { PoseTracker tracker(bad); }),
            "PoseTracker: MatchOptions::angular_window: expected 0 to pi radians, got -0.1");
  // Angles that are not one a range.
  LaserScan mismatched = scan;
  mismatched.angles = {0.0f};
  EXPECT_EQ(errorOf([&] { (void)matchScan(map, mismatched, truth); }), "scanPoints: the scan has 400 ranges but 1 angles");
  PoseTracker tracker;
  EXPECT_EQ(errorOf([&] { (void)tracker.track(map, mismatched, truth); }), "scanPoints: the scan has 400 ranges but 1 angles");
}

}  // namespace
}  // namespace agm
