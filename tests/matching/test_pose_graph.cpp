// Tests for agm/matching/pose_graph.hpp and loop_closure.hpp: the solver against poses worked
// out by hand and against the truth a drifted chain was made from; loop closure against the
// true poses of a tour that drifts.
#include "agm/core/error.hpp"
#include "agm/matching/loop_closure.hpp"
#include "agm/matching/pose_graph.hpp"
#include "agm/matching/pose_tracker.hpp"
#include "../sensor/synthetic_room.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace agm {
namespace {

void expectPose(const Pose2D& got, const Pose2D& want, double tolerance) {
  EXPECT_NEAR(got.x, want.x, tolerance);
  EXPECT_NEAR(got.y, want.y, tolerance);
  EXPECT_NEAR(Pose2D::normalizeAngle(got.theta - want.theta), 0.0, tolerance);
}

TEST(PoseGraph, OneEdgeMovesTheSecondNodeOntoTheMeasurementAndKeepsTheFirst) {
  PoseGraph graph;
  const Pose2D first{1.0, 2.0, 0.7};
  graph.addNode(first);
  graph.addNode(Pose2D{3.0, -1.0, -2.0});
  const Pose2D measured{0.5, -0.2, 0.3};
  graph.addEdge({0, 1, measured, PoseGraph::Information::Identity(), 0.0});
  EXPECT_GT(graph.cost(), 1.0);
  EXPECT_GT(graph.optimize(), 0);
  expectPose(graph.nodes()[0], first, 1e-9);
  // By hand: (1, 2) + R(0.7) (0.5, -0.2), heading 1.0.
  const double c = std::cos(0.7), s = std::sin(0.7);
  expectPose(graph.nodes()[1], Pose2D{1.0 + c * 0.5 + s * 0.2, 2.0 + s * 0.5 - c * 0.2, 1.0}, 1e-9);
  EXPECT_NEAR(graph.cost(), 0.0, 1e-15);
}

// A 40-node square of 10 m sides whose measured steps all turn 0.01 rad too far: chained, the
// last corner misses the start by metres. Two loop edges with the true relative poses bring
// the whole square back.
TEST(PoseGraph, LoopEdgesPullADriftedChainBackOntoTheTruth) {
  std::vector<Pose2D> truth;
  for (int i = 0; i < 40; ++i) {
    const int side = i / 10, k = i % 10;
    const double half_pi = 1.57079632679489661923;
    const Pose2D corners[4] = {{double(k), 0.0, 0.0}, {10.0, double(k), half_pi}, {10.0 - k, 10.0, 2 * half_pi},
                               {0.0, 10.0 - k, -half_pi}};
    truth.push_back(corners[side]);
  }
  PoseGraph graph;
  Pose2D chained = truth[0];
  graph.addNode(chained);
  const PoseGraph::Information information = PoseGraph::Information::Identity() * 100.0;
  for (std::size_t i = 1; i < truth.size(); ++i) {
    Pose2D step = relativePose(truth[i - 1], truth[i]);
    step.theta += 0.01;
    chained = chained.compose(step);
    graph.addNode(chained);
    graph.addEdge({i - 1, i, step, information, 0.0});
  }
  auto rms = [&] {
    double sum = 0.0;
    for (std::size_t i = 0; i < truth.size(); ++i) sum += (graph.nodes()[i].position() - truth[i].position()).squaredNorm();
    return std::sqrt(sum / static_cast<double>(truth.size()));
  };
  const double drifted = rms();
  EXPECT_GT(drifted, 1.0);
  EXPECT_NEAR(graph.cost(), 0.0, 1e-12);  // The chain alone agrees with every edge.
  EXPECT_EQ(graph.optimize(), 1);         // ... so one step, of zero, ends it.
  EXPECT_NEAR(rms(), drifted, 1e-9);
  graph.addEdge({39, 0, relativePose(truth[39], truth[0]), information, 0.0});
  graph.addEdge({35, 5, relativePose(truth[35], truth[5]), information, 0.0});
  (void)graph.optimize();
  EXPECT_LT(rms(), 0.05 * drifted);
  expectPose(graph.nodes()[0], truth[0], 1e-9);
}

TEST(PoseGraph, AHuberKernelBoundsTheDamageOfAWrongEdgeAndTheGateFindsIt) {
  // Five nodes on a line, 1 m apart; a wrong "loop" says node 4 is where node 0 is.
  auto line = [](double huber) {
    PoseGraph graph;
    graph.addNode(Pose2D{0.0, 0.0, 0.0});
    for (std::size_t i = 1; i < 5; ++i) {
      graph.addNode(Pose2D{double(i), 0.0, 0.0});
      graph.addEdge({i - 1, i, Pose2D{1.0, 0.0, 0.0}, PoseGraph::Information::Identity() * 100.0, 0.0});
    }
    graph.addEdge({0, 4, Pose2D{0.0, 0.0, 0.0}, PoseGraph::Information::Identity() * 100.0, huber});
    (void)graph.optimize(50);
    return graph;
  };
  const PoseGraph plain = line(0.0), robust = line(1.0);
  // Least squares, steps of s: 4 (s - 1)^2 + (4 s)^2 is least at s = 0.2, node 4 at 0.8 m.
  EXPECT_NEAR(plain.nodes()[4].x, 0.8, 1e-6);
  // The kernel pulls with at most 2 k sqrt(100) = 20 per metre of s's 4: 800 (s - 1) + 80 = 0
  // at s = 0.9, node 4 at 3.6 m.
  EXPECT_NEAR(robust.nodes()[4].x, 3.6, 1e-3);
  PoseGraph gated = robust;
  EXPECT_GT(gated.whitenedError(gated.edges().back()), 5.0);
  EXPECT_EQ(gated.removeEdgesIf([&](const PoseGraph::Edge& edge) { return gated.whitenedError(edge) > 5.0; }), 1u);
  EXPECT_EQ(gated.edges().size(), 4u);
}

TEST(PoseGraph, EdgesBetweenNodesThatDoNotExistAndPosesThatAreNotFiniteAreErrors) {
  PoseGraph graph;
  graph.addNode(Pose2D{});
  graph.addNode(Pose2D{1.0, 0.0, 0.0});
  EXPECT_THROW(graph.addEdge({0, 2, Pose2D{}, PoseGraph::Information::Identity(), 0.0}), Error);
  EXPECT_THROW(graph.addEdge({1, 1, Pose2D{}, PoseGraph::Information::Identity(), 0.0}), Error);
  EXPECT_THROW(graph.addEdge({0, 1, Pose2D{std::nan(""), 0.0, 0.0}, PoseGraph::Information::Identity(), 0.0}),
               Error);
  EXPECT_THROW(graph.addNode(Pose2D{0.0, HUGE_VAL, 0.0}), Error);
  EXPECT_TRUE(graph.edges().empty());
  LoopClosingTrajectory trajectory;
  EXPECT_THROW(trajectory.add(LaserScan(), Pose2D{0.0, 0.0, std::nan("")}), Error);
  EXPECT_EQ(trajectory.keyframes(), 0u);
}

// Two laps round the office room, scans from the true poses, the tracked poses turning 0.3
// degrees a metre too far: the second lap comes back to where the first was, and the loops
// closed there bring the poses back to the truth.
std::vector<Pose2D> officeLaps(int laps) {
  std::vector<Pose2D> poses;
  const Eigen::Vector2d corners[4] = {{2.0, 1.5}, {10.0, 1.5}, {10.0, 6.8}, {2.0, 6.8}};
  for (int lap = 0; lap < laps; ++lap) {
    for (int side = 0; side < 4; ++side) {
      const Eigen::Vector2d a = corners[side], b = corners[(side + 1) % 4];
      const double heading = std::atan2(b.y() - a.y(), b.x() - a.x());
      const int steps = static_cast<int>((b - a).norm() / 0.1);
      for (int k = 0; k < steps; ++k) {
        const Eigen::Vector2d at = a + (b - a) * (double(k) / steps);
        poses.push_back(Pose2D{at.x(), at.y(), heading});
      }
    }
  }
  return poses;
}

TEST(LoopClosingTrajectory, ClosingTheLoopsOfASecondLapUndoesTheDrift) {
  const test::Room room = test::officeRoom();
  const std::vector<Pose2D> truth = officeLaps(2);
  std::vector<Pose2D> tracked{truth.front()};
  for (std::size_t i = 1; i < truth.size(); ++i) {
    Pose2D step = relativePose(truth[i - 1], truth[i]);
    step.theta += radians(0.3) * std::hypot(step.x, step.y) + 1e-4;
    tracked.push_back(tracked.back().compose(step));
  }
  LoopClosingTrajectory trajectory;
  for (std::size_t i = 0; i < truth.size(); ++i) trajectory.add(room.scan(truth[i], 360, 8.0), tracked[i]);
  const std::vector<Pose2D> corrected = trajectory.correctedPoses();
  ASSERT_EQ(corrected.size(), truth.size());
  double tracked_sq = 0.0, corrected_sq = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    tracked_sq += (tracked[i].position() - truth[i].position()).squaredNorm();
    corrected_sq += (corrected[i].position() - truth[i].position()).squaredNorm();
  }
  const double n = static_cast<double>(truth.size());
  const double tracked_rms = std::sqrt(tracked_sq / n), corrected_rms = std::sqrt(corrected_sq / n);
  std::printf("RMS position: tracked %.3f m, loops closed %.3f m (%zu keyframes, %zu loops)\n", tracked_rms,
              corrected_rms, trajectory.keyframes(), trajectory.loops());
  EXPECT_GT(tracked_rms, 0.2);
  EXPECT_GT(trajectory.loops(), 5u);
  EXPECT_LT(corrected_rms, 0.25 * tracked_rms);
  expectPose(corrected.front(), truth.front(), 1e-9);
}

// The office's two laps with the drift of the test above: the RMS, over the loop edges kept, of
// each edge's measured motion against the true motion between its keyframes' poses.
double loopEdgeError(const LoopClosureOptions& options, std::size_t& loops) {
  const test::Room room = test::officeRoom();
  const std::vector<Pose2D> truth = officeLaps(2);
  LoopClosingTrajectory trajectory(options);
  Pose2D tracked = truth.front();
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (i > 0) {
      Pose2D step = relativePose(truth[i - 1], truth[i]);
      step.theta += radians(0.3) * std::hypot(step.x, step.y) + 1e-4;
      tracked = tracked.compose(step);
    }
    trajectory.add(room.scan(truth[i], 360, 8.0), tracked);
  }
  double sq = 0.0;
  loops = 0;
  for (const PoseGraph::Edge& edge : trajectory.graph().edges()) {
    if (edge.to == edge.from + 1) continue;  // A motion edge.
    const Pose2D want = relativePose(truth[trajectory.keyframeScan(edge.from)], truth[trajectory.keyframeScan(edge.to)]);
    sq += std::pow(edge.measured.x - want.x, 2) + std::pow(edge.measured.y - want.y, 2);
    ++loops;
  }
  return loops > 0 ? std::sqrt(sq / static_cast<double>(loops)) : 0.0;
}

TEST(LoopClosingTrajectory, LoopEdgesRefinedOnThePointsMeasureTheMotionCloserThanTheGridMatch) {
  std::size_t refined_loops = 0, grid_loops = 0;
  const double refined = loopEdgeError(LoopClosureOptions(), refined_loops);
  LoopClosureOptions grid_only;
  grid_only.match.points.enabled = false;
  const double grid = loopEdgeError(grid_only, grid_loops);
  std::printf("loop edges' RMS error: refined on points %.4f m (%zu), grid match %.4f m (%zu)\n", refined,
              refined_loops, grid, grid_loops);
  ASSERT_GT(refined_loops, 5u);
  ASSERT_GT(grid_loops, 5u);
  EXPECT_LT(refined, 0.75 * grid);  // 3.4 mm against 5.7 mm when written.
  EXPECT_LT(refined, 0.005);
}

TEST(LoopClosingTrajectory, WithoutTheGatesSecondLookTheLoopsOfALargeDriftAreDropped) {
  // The two laps' drift, 0.3 degrees a metre, is many times the motion edges' sigmas: solved
  // with them alone, every loop edge is beyond the gate (the test above, with the second look,
  // keeps more than five).
  LoopClosureOptions options;
  options.gate_motion_scale = 1.0;
  std::size_t loops = 0;
  (void)loopEdgeError(options, loops);
  EXPECT_EQ(loops, 0u);
}

TEST(LoopClosingTrajectory, RefusesPointRefineOptionsOutOfRange) {
  LoopClosureOptions options;
  options.match.points.voxel = 0.0;
  try {
    LoopClosingTrajectory trajectory(options);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("match.points.voxel"), std::string::npos) << e.what();
  }
}

TEST(LoopClosingTrajectory, WithoutARevisitThePosesAreTheTrackedOnes) {
  const test::Room room = test::officeRoom();
  const std::vector<Pose2D> truth = officeLaps(1);
  LoopClosingTrajectory trajectory;
  std::vector<Pose2D> tracked;
  for (std::size_t i = 0; i < truth.size() / 2; ++i) {  // Half a lap: nothing seen twice.
    tracked.push_back(Pose2D{truth[i].x + 0.001 * i, truth[i].y, truth[i].theta + 0.0005 * i});
    trajectory.add(room.scan(truth[i], 360, 8.0), tracked.back());
  }
  EXPECT_EQ(trajectory.loops(), 0u);
  EXPECT_GT(trajectory.keyframes(), 10u);
  const std::vector<Pose2D> corrected = trajectory.correctedPoses();
  for (std::size_t i = 0; i < tracked.size(); ++i) expectPose(corrected[i], tracked[i], 1e-9);
}

}  // namespace
}  // namespace agm
