// Tests for agm/mapping/build_maps.hpp: every map the pipeline builds is the map a plain loop of
// ScanInserter::insertScan builds from the same scans, its figures are the maps' own, the pose
// errors are the ones worked out from the records, and a streamed run maps as a held one.
#include "agm/mapping/build_maps.hpp"

#include "agm/core/error.hpp"
#include "agm/core/map_agreement.hpp"
#include "agm/io/agm_file.hpp"
#include "agm/mapping/runs.hpp"
#include "agm/matching/loop_closure.hpp"
#include "agm/matching/pose_tracker.hpp"
#include "agm/sensor/beam_model.hpp"
#include "agm/sensor/paper_model.hpp"
#include "agm/sim/world_file.hpp"
#include "sensor/synthetic_room.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace agm::mapping {
namespace {

// The tests' office walked along a loop clear of its boxes: 48 scans, odometry drifting away.
MappingRun officeRun() {
  const test::Room room = test::officeRoom();
  MappingRun run;
  run.source = "office";
  run.origin = Eigen::Vector2d(0.0, 0.0);
  run.size = Eigen::Vector2d(12.0, 8.7);
  run.insert.no_return_free_length = 8.0;
  run.truth_known = true;
  for (int i = 0; i < 48; ++i) {
    const double t = 2.0 * 3.14159265358979323846 * i / 48.0;
    ScanRecord record;
    record.time = 0.1 * i;
    record.true_pose = Pose2D{6.0 + 2.5 * std::cos(t), 5.0 + 0.6 * std::sin(t), t + 1.5};
    record.odometry_pose = Pose2D{record.true_pose.x + 0.004 * i, record.true_pose.y - 0.002 * i,
                                  record.true_pose.theta + 0.001 * i};
    record.scan = room.scan(record.true_pose, 180, 8.0);
    run.records.push_back(record);
  }
  return run;
}

// The reference: a plain loop over the records at 'pose' poses.
template <class Map, class Model>
InsertStats directLoop(Map& map, const MappingRun& run, const Model& model, bool odometry = false) {
  ScanInserter<Model> inserter(model, run.insert);
  InsertStats stats;
  for (const ScanRecord& record : run.records) {
    stats += inserter.insertScan(map, odometry ? record.odometry_pose : record.true_pose, record.scan);
  }
  return stats;
}

bool sameCells(const UniformGrid& a, const UniformGrid& b) {
  if (a.width() != b.width() || a.height() != b.height()) return false;
  // Bit for bit: an unknown cell is a NaN, which equals nothing, itself included.
  return std::memcmp(a.cells().data(), b.cells().data(), a.cells().size() * sizeof(float)) == 0;
}

TEST(BuildMaps, EveryKindIsThePlainLoopsMapAndTheRowsAreItsFigures) {
  const MappingRun run = officeRun();
  MapRequest request;
  request.kind = MapKind::Tree4;
  request.compare = true;
  request.resolution = 0.05;
  const BuiltMaps maps = buildMaps(run, request);

  GridConfig config;
  config.origin = run.origin;
  config.size = run.size;
  config.robot_size = run.robot_size;
  config.resolution = 0.05;
  UniformGrid uniform(config);
  AdaptiveGrid<9> tree9(config);
  AdaptiveGrid<4> tree4(config);
  (void)directLoop(uniform, run, BeamModel());
  (void)directLoop(tree9, run, BeamModel());
  const InsertStats stats4 = directLoop(tree4, run, BeamModel());
  tree9.compact();
  tree4.compact();

  ASSERT_TRUE(maps.uniform && maps.tree9 && maps.tree4);
  EXPECT_TRUE(sameCells(*maps.uniform, uniform));
  EXPECT_TRUE(io::encodeMap(*maps.tree9) == io::encodeMap(tree9));
  EXPECT_TRUE(io::encodeMap(*maps.tree4) == io::encodeMap(tree4));

  // Rows in Table 1's order; the chosen one is the quadtree's, whose statistics are reported.
  ASSERT_EQ(maps.rows.size(), 3u);
  EXPECT_EQ(maps.rows[0].label, "uniform grid");
  EXPECT_EQ(maps.rows[1].label, "adaptive N=9");
  EXPECT_EQ(maps.rows[2].label, "quadtree N=4");
  EXPECT_EQ(maps.chosen_row, 2u);
  EXPECT_EQ(maps.stats.beams_used, stats4.beams_used);
  EXPECT_EQ(maps.stats.cell_updates, stats4.cell_updates);
  EXPECT_EQ(maps.rows[0].memory_bytes, uniform.memoryBytes());
  EXPECT_EQ(*maps.rows[0].file_bytes, io::serializedSize(uniform));
  EXPECT_EQ(*maps.rows[1].nodes, tree9.nodeCount());
  EXPECT_EQ(*maps.rows[2].leaves, tree4.leafCount());
  EXPECT_EQ(*maps.rows[2].file_bytes, io::serializedSize(tree4, io::SaveMode::Lossless));
  EXPECT_EQ(*maps.rows[2].ml_file_bytes, io::serializedSize(tree4, io::SaveMode::MaxLikelihood));
  EXPECT_DOUBLE_EQ(*maps.rows[1].agreement, agreementWithMap(uniform, tree9));
  EXPECT_FALSE(maps.rows[0].agreement);
  EXPECT_EQ(maps.scans, 48u);
  EXPECT_EQ(maps.beams, 48u * 180u);
  // Mapped at the truth: no pose error, no truth map to compare with.
  ASSERT_TRUE(maps.pose_error);
  EXPECT_EQ(maps.pose_error->position_m, 0.0);
  EXPECT_FALSE(maps.truth_agreement);
}

TEST(BuildMaps, OnlyTheRequestedKindWithoutCompare) {
  MapRequest request;
  request.kind = MapKind::Uniform;
  request.model = SensorModelKind::Paper;
  const MappingRun run = officeRun();
  const BuiltMaps maps = buildMaps(run, request);
  EXPECT_TRUE(maps.uniform);
  EXPECT_FALSE(maps.tree9);
  EXPECT_FALSE(maps.tree4);
  ASSERT_EQ(maps.rows.size(), 1u);
  EXPECT_EQ(maps.chosen().label, "uniform grid");
  UniformGrid paper(maps.config);
  (void)directLoop(paper, run, PaperModel());
  EXPECT_TRUE(sameCells(*maps.uniform, paper));
}

TEST(BuildMaps, OdometryPosesAreScoredAgainstTheTruthByHand) {
  const MappingRun run = officeRun();
  MapRequest request;
  request.kind = MapKind::Tree9;
  request.pose = PoseSource::Odometry;
  std::vector<std::size_t> indices;
  const BuiltMaps maps =
      buildMaps(run, request, {}, [&](std::size_t index, const ScanRecord& record, const Pose2D& pose,
                                      const MatchResult* match) {
        indices.push_back(index);
        EXPECT_EQ(pose.x, record.odometry_pose.x);
        EXPECT_EQ(match, nullptr) << "no tracker with odometry poses";
      });
  ASSERT_EQ(indices.size(), 48u);
  for (std::size_t i = 0; i < indices.size(); ++i) EXPECT_EQ(indices[i], i);
  // Record i is off by (0.004 i, -0.002 i) and 0.001 i rad.
  double position = 0.0, heading = 0.0;
  for (int i = 0; i < 48; ++i) {
    position += std::pow(0.004 * i, 2) + std::pow(0.002 * i, 2);
    heading += std::pow(0.001 * i, 2);
  }
  ASSERT_TRUE(maps.pose_error);
  EXPECT_NEAR(maps.pose_error->position_m, std::sqrt(position / 48.0), 1e-9);
  EXPECT_NEAR(maps.pose_error->heading_deg, std::sqrt(heading / 48.0) * 180.0 / 3.14159265358979323846, 1e-9);
  // The map against a flat grid at the true poses: as agreementWithMap finds it.
  UniformGrid truth(maps.config);
  (void)directLoop(truth, run, BeamModel());
  AdaptiveGrid<9> odometry(maps.config);
  (void)directLoop(odometry, run, BeamModel(), /*odometry=*/true);
  ASSERT_TRUE(maps.truth_agreement);
  EXPECT_DOUBLE_EQ(*maps.truth_agreement, agreementWithMap(truth, odometry));
  EXPECT_LT(*maps.truth_agreement, 1.0);
}

// 'run' with its produce() counting its calls in 'calls' and, from the 'perturb_from'-th call on,
// handing out beam 0 of record 5 a centimetre longer.
MappingRun countedRun(const MappingRun& run, int& calls, int perturb_from = 0) {
  MappingRun counted = run;
  counted.produce = [&calls, perturb_from, produce = run.produce](const RecordSink& sink) {
    const int call = ++calls;
    std::size_t index = 0;
    return produce([&](const ScanRecord& record) {
      if (perturb_from > 0 && call >= perturb_from && index == 5) {
        ScanRecord changed = record;
        changed.scan.ranges[0] += 0.01F;
        sink(changed);
      } else {
        sink(record);
      }
      ++index;
    });
  };
  return counted;
}

// --pose graph: a pass of matching and loop closure first, as a plain loop of PoseTracker and
// LoopClosingTrajectory makes the poses; then every map is the map of those poses, the truth
// map the map of the true ones, and the poses handed out are the graph's.
TEST(BuildMaps, GraphPosesAreTheLoopClosedTrackedPosesAndEveryMapIsBuiltAtThem) {
  const MappingRun run = officeRun();
  MapRequest request;
  request.pose = PoseSource::Graph;
  request.compare = true;
  request.loop_closure.min_path_gap = 5.0;  // The loop is about 11 m round: close it once.
  std::vector<Pose2D> handed_out;
  std::size_t matches = 0;
  const BuiltMaps maps = buildMaps(run, request, {}, [&](std::size_t index, const ScanRecord&, const Pose2D& pose,
                                                         const MatchResult* match) {
    EXPECT_EQ(index, handed_out.size());
    handed_out.push_back(pose);
    matches += match != nullptr && match->found;
  });
  EXPECT_EQ(matches + 1, run.records.size()) << "the tracker's match of every scan but the first";
  // The poses by hand: tracked against a scratch tree of the tracking model's.
  AdaptiveGrid<9> scratch(maps.config);
  ScanInserter<BeamModel> inserter(BeamModel(), run.insert);
  ScanInserter<BeamModel> tracking_inserter(BeamModel(kDefaultHitProbability, kTrackingMissProbability), run.insert);
  PoseTracker tracker;
  LoopClosingTrajectory trajectory(request.loop_closure);
  for (const ScanRecord& record : run.records) {
    const Pose2D pose = tracker.track(scratch, record.scan, record.odometry_pose);
    if (tracker.mapUpdateDue()) (void)tracking_inserter.insertScan(scratch, pose, record.scan);
    trajectory.add(record.scan, pose);
  }
  const std::vector<Pose2D> poses = trajectory.correctedPoses();
  ASSERT_EQ(handed_out.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(handed_out[i].x, poses[i].x) << i;
    EXPECT_EQ(handed_out[i].y, poses[i].y) << i;
    EXPECT_EQ(handed_out[i].theta, poses[i].theta) << i;
  }
  ASSERT_TRUE(maps.graph);
  EXPECT_EQ(maps.graph->keyframes, trajectory.keyframes());
  EXPECT_EQ(maps.graph->loops, trajectory.loops());
  EXPECT_GT(maps.graph->loops, 0u);
  // Each map at those poses.
  AdaptiveGrid<9> tree9(maps.config);
  UniformGrid uniform(maps.config), truth(maps.config);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    (void)inserter.insertScan(tree9, poses[i], run.records[i].scan);
    (void)inserter.insertScan(uniform, poses[i], run.records[i].scan);
  }
  tree9.compact();
  EXPECT_TRUE(io::encodeMap(*maps.tree9) == io::encodeMap(tree9));
  EXPECT_TRUE(sameCells(*maps.uniform, uniform));
  (void)directLoop(truth, run, BeamModel());
  ASSERT_TRUE(maps.truth_agreement);
  EXPECT_DOUBLE_EQ(*maps.truth_agreement, agreementWithMap(truth, tree9));
  EXPECT_GT(maps.graph->seconds, 0.0);
  // Simulated again for each pass instead of held, the graph's pass comes first and the maps
  // are the same.
  const std::string path = AGM_SOURCE_DIR "/worlds/small_room.yaml";
  const MappingRun simulated = simulatedRun(sim::loadWorld(path), path);
  MapRequest small;
  small.pose = PoseSource::Graph;
  small.resolution = 0.1;
  const BuiltMaps held_maps = buildMaps(simulated, small);
  small.held_scan_bytes = 0;
  int calls = 0;
  const BuiltMaps produced_maps = buildMaps(countedRun(simulated, calls), small);
  EXPECT_EQ(calls, 3);  // The pose pass, the tree, the truth map.
  EXPECT_TRUE(io::encodeMap(*produced_maps.tree9) == io::encodeMap(*held_maps.tree9));
  EXPECT_EQ(produced_maps.graph->loops, held_maps.graph->loops);
}

// Builds 'request' (Matched, with a tracking map of its own) from 'run' and checks it against a
// plain loop: a tracker matching each scan against a tracking map that 'tracking_model' fills
// with the scans the tracker's rule takes, every scan going into a tree with the default model
// at the tracked pose. Returns how many scans the tracking map took, and how many poses differ
// from those of matching against the tree itself.
struct TrackingReplay {
  std::size_t taken = 0;
  std::size_t differ = 0;
};
TrackingReplay expectTrackingMapLoop(const MappingRun& run, const MapRequest& request, const BeamModel& tracking_model) {
  std::vector<Pose2D> handed_out;
  std::vector<MatchResult> handed_matches;
  const BuiltMaps maps = buildMaps(run, request, {}, [&](std::size_t, const ScanRecord&, const Pose2D& pose,
                                                         const MatchResult* match) {
    handed_out.push_back(pose);
    EXPECT_NE(match, nullptr);
    if (match) handed_matches.push_back(*match);
  });
  AdaptiveGrid<9> tracking(maps.config), tree9(maps.config), itself(maps.config);
  ScanInserter<BeamModel> inserter(BeamModel(), run.insert), tracking_inserter(tracking_model, run.insert);
  PoseTracker tracker(request.tracking_match, request.tracking_map_update), plain(request.tracking_match);
  TrackingReplay replay;
  EXPECT_EQ(handed_out.size(), run.records.size());
  for (std::size_t i = 0; i < run.records.size() && i < handed_out.size(); ++i) {
    const ScanRecord& record = run.records[i];
    const Pose2D pose = tracker.track(tracking, record.scan, record.odometry_pose);
    if (tracker.mapUpdateDue()) {
      (void)tracking_inserter.insertScan(tracking, pose, record.scan);
      ++replay.taken;
    }
    (void)inserter.insertScan(tree9, pose, record.scan);
    EXPECT_EQ(handed_out[i].x, pose.x) << i;
    EXPECT_EQ(handed_out[i].y, pose.y) << i;
    EXPECT_EQ(handed_out[i].theta, pose.theta) << i;
    // The match handed out beside the pose is the tracker's own.
    if (i < handed_matches.size()) {
      EXPECT_EQ(handed_matches[i].found, tracker.lastMatch().found) << i;
      EXPECT_EQ(handed_matches[i].score, tracker.lastMatch().score) << i;
      EXPECT_EQ(handed_matches[i].information, tracker.lastMatch().information) << i;
      EXPECT_EQ(handed_matches[i].degenerate_directions, tracker.lastMatch().degenerate_directions) << i;
    }
    const Pose2D matched_to_itself = plain.track(itself, record.scan, record.odometry_pose);
    (void)inserter.insertScan(itself, matched_to_itself, record.scan);
    replay.differ += matched_to_itself.x != pose.x;
  }
  tree9.compact();
  EXPECT_TRUE(io::encodeMap(*maps.tree9) == io::encodeMap(tree9));
  return replay;
}

// With a MapUpdateRule the scans are matched against a tracking map that takes only the rule's
// scans, while the map built takes them all: the pipeline's poses and map are a plain loop's
// (with the request's MatchOptions).
TEST(BuildMaps, MatchedPosesWithAMapUpdateRuleComeFromATrackingMapOfTheRulesScans) {
  MapRequest request;
  request.pose = PoseSource::Matched;
  request.tracking_map_update = MapUpdateRule{0.5, 0.5};
  request.tracking_match.translation_penalty = 5.0;  // The tracker's options reach it too.
  const TrackingReplay replay =
      expectTrackingMapLoop(officeRun(), request, BeamModel(kDefaultHitProbability, kTrackingMissProbability));
  // The loop turns 0.13 rad a scan, so about every fourth scan is taken; and the rule matters.
  EXPECT_GT(replay.taken, 8u);
  EXPECT_LT(replay.taken, 20u);
  EXPECT_GT(replay.differ, 0u);
}

// By default the tracking map takes the scans of kDefaultMapUpdate: some, not all.
TEST(BuildMaps, ByDefaultTheTrackingMapTakesTheScansOfTheDefaultMapUpdateRule) {
  const MappingRun run = officeRun();
  MapRequest request;
  request.pose = PoseSource::Matched;
  EXPECT_EQ(request.tracking_map_update.distance, 0.4);
  EXPECT_NEAR(request.tracking_map_update.angle, 15.0 * kPi / 180.0, 1e-15);
  EXPECT_EQ(request.tracking_map_update.new_space, 0.01);
  const TrackingReplay replay =
      expectTrackingMapLoop(run, request, BeamModel(kDefaultHitProbability, kTrackingMissProbability));
  EXPECT_GT(replay.taken, 1u);
  EXPECT_LT(replay.taken, run.records.size());
}

// With a tracking miss probability (by default kTrackingMissProbability) the scans are matched
// against a tracking map of their own, every scan (MapUpdateRule()) inserted with that beam
// model, while the map built keeps the request's model.
TEST(BuildMaps, MatchedPosesWithATrackingMissComeFromATrackingMapOfThatModel) {
  const MappingRun run = officeRun();
  MapRequest request;
  request.pose = PoseSource::Matched;
  request.tracking_map_update = MapUpdateRule();  // Every scan.
  const TrackingReplay by_default =
      expectTrackingMapLoop(run, request, BeamModel(kDefaultHitProbability, kTrackingMissProbability));
  EXPECT_EQ(by_default.taken, run.records.size());
  EXPECT_GT(by_default.differ, 0u);  // The tracking map's model matters.
  request.tracking_miss_probability = 0.45;
  const TrackingReplay other = expectTrackingMapLoop(run, request, BeamModel(kDefaultHitProbability, 0.45));
  EXPECT_GT(other.differ, 0u);
}

TEST(BuildMaps, ReferencePosesAreAlignedOnce) {
  MappingRun run = officeRun();
  run.truth_known = false;
  // The reference: the true poses of every third record, in a frame turned by 0.3 rad and moved.
  const Pose2D frame{5.0, -2.0, 0.3};
  for (std::size_t i = 0; i < run.records.size(); i += 3) run.reference.emplace_back(i, frame.compose(run.records[i].true_pose));
  run.reference_source = "reference";
  MapRequest request;
  const BuiltMaps maps = buildMaps(run, request);
  EXPECT_FALSE(maps.pose_error);
  ASSERT_TRUE(maps.against_reference && maps.odometry_against_reference);
  EXPECT_EQ(maps.against_reference->pairs, 16u);
  EXPECT_NEAR(maps.against_reference->rms_position, 0.0, 1e-9);  // One rigid motion apart.
  EXPECT_GT(maps.odometry_against_reference->rms_position, 0.01);
}

TEST(BuildMaps, AStreamedSimulationMapsAsTheHeldOne) {
  const std::string path = AGM_SOURCE_DIR "/worlds/small_room.yaml";
  const MappingRun streamed = simulatedRun(sim::loadWorld(path), path);
  ASSERT_TRUE(streamed.produce);
  ASSERT_TRUE(streamed.records.empty());
  const MappingRun held = heldRun(streamed);
  ASSERT_FALSE(held.produce);
  ASSERT_GT(held.records.size(), 100u);
  MapRequest request;
  request.robot_size_rule = true;
  std::size_t progress_calls = 0, last_done = 0;
  const BuiltMaps from_stream = buildMaps(streamed, request, [&](std::size_t done, std::size_t expected) {
    ++progress_calls;
    last_done = done;
    EXPECT_EQ(expected, streamed.expected_records);
  });
  const BuiltMaps from_memory = buildMaps(held, request);
  EXPECT_EQ(progress_calls, held.records.size());
  EXPECT_EQ(last_done, held.records.size());
  EXPECT_EQ(from_stream.scans, held.records.size());
  EXPECT_TRUE(io::encodeMap(*from_stream.tree9) == io::encodeMap(*from_memory.tree9));
  EXPECT_DOUBLE_EQ(from_stream.end.seconds, held.seconds);
  // The paper's rule: cells of at most half the robot, a power of 3 below the map's side.
  EXPECT_LE(from_stream.config.resolution, 0.21);
  EXPECT_GT(from_stream.config.resolution, 0.21 / 3.0);
}

TEST(BuildMaps, ASimulationIsHeldForTheMapsWhileItFitsAndSimulatedAgainPastThat) {
  const std::string path = AGM_SOURCE_DIR "/worlds/small_room.yaml";
  const MappingRun simulated = simulatedRun(sim::loadWorld(path), path);
  const MappingRun held = heldRun(simulated);
  const std::size_t records = held.records.size();
  MapRequest request;
  request.compare = true;
  request.resolution = 0.1;
  const BuiltMaps from_memory = buildMaps(held, request);
  struct Progress {
    std::size_t calls = 0, last_done = 0, last_expected = 0;
  };
  auto counting = [](Progress& p) {
    return [&p](std::size_t done, std::size_t expected) {
      EXPECT_EQ(done, p.last_done + 1);
      ++p.calls;
      p.last_done = done;
      p.last_expected = expected;
    };
  };
  // Within the default budget: simulated once, into memory, then three passes; the progress
  // total is exact once the run is held.
  int calls = 0;
  Progress within_progress;
  const BuiltMaps within = buildMaps(countedRun(simulated, calls), request, counting(within_progress));
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(within_progress.last_done, 4 * records);
  EXPECT_EQ(within_progress.last_expected, 4 * records);
  // No budget: simulated for each map, never held.
  request.held_scan_bytes = 0;
  calls = 0;
  Progress past_progress;
  const BuiltMaps past = buildMaps(countedRun(simulated, calls), request, counting(past_progress));
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(past_progress.last_done, 3 * records);
  EXPECT_EQ(past_progress.last_expected, 3 * simulated.expected_records);
  // A budget of a few records: holding starts, is given up past it, and each map is simulated
  // again (four simulations in all).
  request.held_scan_bytes = 10 * (sizeof(ScanRecord) + held.records.front().scan.ranges.size() * sizeof(float));
  calls = 0;
  Progress partly_progress;
  const BuiltMaps partly = buildMaps(countedRun(simulated, calls), request, counting(partly_progress));
  EXPECT_EQ(calls, 4);
  EXPECT_GT(partly_progress.last_done, 3 * records);
  EXPECT_LT(partly_progress.last_done, 3 * records + 10);
  for (const BuiltMaps* maps : {&within, &past, &partly}) {
    EXPECT_EQ(maps->scans, records);
    EXPECT_DOUBLE_EQ(maps->end.seconds, held.seconds);
    EXPECT_TRUE(sameCells(*maps->uniform, *from_memory.uniform));
    EXPECT_TRUE(io::encodeMap(*maps->tree9) == io::encodeMap(*from_memory.tree9));
    EXPECT_TRUE(io::encodeMap(*maps->tree4) == io::encodeMap(*from_memory.tree4));
    EXPECT_EQ(maps->rows.size(), from_memory.rows.size());
  }
}

TEST(BuildMaps, AHeldSimulationKeepsItsWarnings) {
  // A waypoint at the table's centre: the tour's warning comes with the maps whether the run is
  // held for the passes or simulated for each.
  const std::string path = AGM_SOURCE_DIR "/worlds/small_room.yaml";
  sim::World world = sim::loadWorld(path);
  world.trajectory.waypoints.insert(world.trajectory.waypoints.begin() + 1, Eigen::Vector2d(4.0, 3.0));
  world.trajectory.blocked_timeout = 2.0;
  const MappingRun simulated = simulatedRun(world, path);
  MapRequest request;
  request.compare = true;
  request.resolution = 0.1;
  const BuiltMaps single = buildMaps(simulated, MapRequest());
  ASSERT_EQ(single.end.warnings, std::vector<std::string>{path + ": waypoint 1 was not reached (blocked)"});
  const BuiltMaps held = buildMaps(simulated, request);
  request.held_scan_bytes = 0;
  const BuiltMaps simulated_again = buildMaps(simulated, request);
  EXPECT_EQ(held.end.warnings, single.end.warnings);
  EXPECT_EQ(simulated_again.end.warnings, single.end.warnings);
}

TEST(BuildMaps, ARunThatIsNotTheSameWhenProducedAgainIsAnError) {
  const std::string path = AGM_SOURCE_DIR "/worlds/small_room.yaml";
  const MappingRun simulated = simulatedRun(sim::loadWorld(path), path);
  MapRequest request;
  request.compare = true;
  request.held_scan_bytes = 0;
  int calls = 0;
  const MappingRun drifting = countedRun(simulated, calls, /*perturb_from=*/2);
  EXPECT_THROW(
      {
        try {
          (void)buildMaps(drifting, request);
        } catch (const Error& e) {
          EXPECT_EQ(std::string(e.what()),
                    path + ": the run was not the same when produced again for another map");
          throw;
        }
      },
      Error);
  EXPECT_EQ(calls, 2);  // Found at the end of the second pass.
  // Held, the later maps never see a second production.
  request.held_scan_bytes = MapRequest().held_scan_bytes;
  calls = 0;
  EXPECT_NO_THROW((void)buildMaps(countedRun(simulated, calls, 2), request));
  EXPECT_EQ(calls, 1);
}

TEST(BuildMaps, AStreamedLogMapsAsTheHeldOneAndIsReadAgainForEachMap) {
  const std::string path = AGM_SHARED_DIR "/datasets/intel_research_lab/intel.gfs.log";
  const MappingRun held = logRun(io::readCarmenLog(path), path, BoxOf::Poses, 10.0);
  const MappingRun streamed = logRun(std::make_shared<const io::CarmenLogFile>(path), path, 10.0);
  ASSERT_TRUE(streamed.produce && streamed.replayable);
  EXPECT_TRUE(streamed.records.empty());
  EXPECT_EQ(streamed.expected_records, held.records.size());
  EXPECT_EQ(streamed.origin, held.origin);
  EXPECT_EQ(streamed.size, held.size);
  EXPECT_EQ(streamed.insert.no_return_free_length, held.insert.no_return_free_length);
  // Three maps: the file is read three times, its scans never all held at once.
  MappingRun counted = streamed;
  int reads = 0;
  counted.produce = [&reads, produce = streamed.produce](const RecordSink& sink) {
    ++reads;
    return produce(sink);
  };
  MapRequest request;
  request.compare = true;
  request.resolution = 0.2;
  const BuiltMaps from_file = buildMaps(counted, request);
  const BuiltMaps from_memory = buildMaps(held, request);
  EXPECT_EQ(reads, 3);
  EXPECT_EQ(from_file.scans, held.records.size());
  EXPECT_EQ(from_file.beams, from_memory.beams);
  EXPECT_DOUBLE_EQ(from_file.end.seconds, held.seconds);
  EXPECT_TRUE(sameCells(*from_file.uniform, *from_memory.uniform));
  EXPECT_TRUE(io::encodeMap(*from_file.tree9) == io::encodeMap(*from_memory.tree9));
  EXPECT_TRUE(io::encodeMap(*from_file.tree4) == io::encodeMap(*from_memory.tree4));
}

// A corrected log with simulated odometry: the log's poses stay (now the truth), the odometry is
// dead-reckoned along them with the noise asked for, the same held or streamed and for the same
// seed, and exact without noise.
TEST(MappingRun, SimulatedOdometryDriftsAlongTheLogsPosesWhichBecomeTheTruth) {
  const std::string path = AGM_SHARED_DIR "/datasets/intel_research_lab/intel.gfs.log";
  const MappingRun held = logRun(io::readCarmenLog(path), path, BoxOf::Poses, 10.0);
  const MappingRun streamed = logRun(std::make_shared<const io::CarmenLogFile>(path), path, 10.0);
  auto odometryOf = [](const MappingRun& run) {
    std::vector<ScanRecord> records;
    (void)run.forEachRecord([&](const ScanRecord& record) { records.push_back(record); });
    return records;
  };
  const sim::OdometryNoise paper = sim::OdometryNoise::paper();
  const MappingRun noisy = withSimulatedOdometry(held, paper, 0.23, 7);
  EXPECT_TRUE(noisy.truth_known);
  EXPECT_FALSE(held.truth_known);
  const std::vector<ScanRecord> a = odometryOf(noisy);
  const std::vector<ScanRecord> b = odometryOf(withSimulatedOdometry(streamed, paper, 0.23, 7));
  const std::vector<ScanRecord> other_seed = odometryOf(withSimulatedOdometry(held, paper, 0.23, 8));
  const std::vector<ScanRecord> exact = odometryOf(withSimulatedOdometry(held, sim::OdometryNoise::none(), 0.23, 7));
  ASSERT_EQ(a.size(), held.records.size());
  ASSERT_EQ(b.size(), a.size());
  EXPECT_EQ(a.front().odometry_pose.x, held.records.front().true_pose.x);  // They agree at the start.
  double drift = 0.0, exact_error = 0.0;
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].true_pose.x, held.records[i].true_pose.x);
    EXPECT_EQ(a[i].odometry_pose.x, b[i].odometry_pose.x) << i;
    EXPECT_EQ(a[i].odometry_pose.theta, b[i].odometry_pose.theta) << i;
    differ += other_seed[i].odometry_pose.x != a[i].odometry_pose.x;
    drift = std::max(drift, (a[i].odometry_pose.position() - a[i].true_pose.position()).norm());
    exact_error = std::max(exact_error, (exact[i].odometry_pose.position() - exact[i].true_pose.position()).norm());
  }
  // 500 m of path with the paper's 0.1 m per root metre: metres of drift, not centimetres.
  EXPECT_GT(drift, 0.5);
  EXPECT_LT(exact_error, 1e-6);
  EXPECT_GT(differ, a.size() / 2);
  EXPECT_THROW((void)withSimulatedOdometry(held, paper, 0.0, 7), Error);
  sim::OdometryNoise bad = paper;
  bad.sigma_theta = -1.0;
  EXPECT_THROW((void)withSimulatedOdometry(held, bad, 0.23, 7), Error);
}

TEST(MappingRun, AReferencePairsTheSameRecordsWhetherTheRunIsHeldOrStreamed) {
  const std::string path = AGM_SHARED_DIR "/datasets/mit_csail/mit-csail.clf";
  const io::CarmenLog reference = io::readCarmenLog(AGM_SHARED_DIR "/datasets/mit_csail/csail.corrected.log");
  MappingRun held = logRun(io::readCarmenLog(path), path, BoxOf::Poses, 10.0);
  MappingRun streamed = logRun(std::make_shared<const io::CarmenLogFile>(path), path, 10.0);
  EXPECT_EQ(pairReference(held, reference, "ref"), 406u);  // datasets/SOURCES.md: all 406.
  EXPECT_EQ(pairReference(streamed, reference, "ref"), 406u);
  // The reference streamed from its file too.
  MappingRun both_streamed = logRun(std::make_shared<const io::CarmenLogFile>(path), path, 10.0);
  EXPECT_EQ(pairReference(both_streamed, io::CarmenLogFile(AGM_SHARED_DIR "/datasets/mit_csail/csail.corrected.log"),
                          "ref"),
            406u);
  for (const MappingRun* run : {&streamed, &both_streamed}) {
    ASSERT_EQ(run->reference.size(), held.reference.size());
    for (std::size_t i = 0; i < held.reference.size(); ++i) {
      EXPECT_EQ(run->reference[i].first, held.reference[i].first) << i;
      EXPECT_EQ(run->reference[i].second.position(), held.reference[i].second.position()) << i;
    }
  }
  for (std::size_t i = 0; i < held.reference.size(); ++i) {
    // Paired by identical readings: the record's ranges are the reference record's, and its
    // pose is that record's.
    EXPECT_EQ(held.records[held.reference[i].first].scan.ranges, reference.records[i].scan.ranges) << i;
    EXPECT_EQ(held.reference[i].second.position(), reference.records[i].true_pose.position()) << i;
  }
}

TEST(MappingRun, AReferencePairsRepeatedReadingsInOrderAndOnlyIdenticalOnes) {
  // Records 0..5 of the office run; the reference holds the readings of 4, 1, 1 (twice the
  // same: record 1's readings are copied to record 3) and a scan that differs from 2's by one
  // float's last bit.
  MappingRun run = officeRun();
  run.records.resize(6);
  run.records[3].scan.ranges = run.records[1].scan.ranges;
  io::CarmenLog reference;
  auto add = [&](std::vector<float> ranges, double x) {
    ScanRecord record;
    record.scan.ranges = std::move(ranges);
    record.true_pose = Pose2D{x, 0.0, 0.0};
    reference.records.push_back(record);
  };
  add(run.records[4].scan.ranges, 40.0);
  add(run.records[1].scan.ranges, 10.0);
  add(run.records[1].scan.ranges, 30.0);
  std::vector<float> nearly = run.records[2].scan.ranges;
  nearly[7] = std::nextafter(nearly[7], 100.0F);
  add(nearly, 20.0);
  EXPECT_EQ(pairReference(run, reference, "ref"), 3u);
  ASSERT_EQ(run.reference.size(), 3u);
  EXPECT_EQ(run.reference[0].first, 4u);  // The reference's order: its record 0 is record 4.
  EXPECT_EQ(run.reference[0].second.x, 40.0);
  EXPECT_EQ(run.reference[1].first, 1u);  // The first of the repeated readings, then the second.
  EXPECT_EQ(run.reference[1].second.x, 10.0);
  EXPECT_EQ(run.reference[2].first, 3u);
  EXPECT_EQ(run.reference[2].second.x, 30.0);
  EXPECT_EQ(run.reference_source, "ref");
}

TEST(BuildMaps, ARunWithoutScansOrAnImpossibleMapIsAnError) {
  MappingRun empty;
  empty.source = "empty.log";
  empty.size = Eigen::Vector2d(10.0, 10.0);
  EXPECT_THROW(
      {
        try {
          (void)buildMaps(empty, MapRequest());
        } catch (const Error& e) {
          EXPECT_STREQ(e.what(), "empty.log: no scans to map");
          throw;
        }
      },
      Error);
  MappingRun produced_nothing = empty;
  produced_nothing.produce = [](const RecordSink&) { return RunEnd(); };
  EXPECT_THROW((void)buildMaps(produced_nothing, MapRequest()), Error);
  MappingRun flat = officeRun();
  flat.size = Eigen::Vector2d(0.0, 5.0);
  EXPECT_THROW((void)buildMaps(flat, MapRequest()), Error);
}

TEST(MappingRun, LogExtentsAreTheBoxOfPosesOrReturnsPlusTheMargin) {
  MappingRun run = officeRun();
  const Eigen::AlignedBox2d poses = recordsBox(run.records, BoxOf::Poses);
  EXPECT_NEAR(poses.min().x(), 3.5, 1e-9);  // The loop's x spans 6 +- 2.5.
  EXPECT_NEAR(poses.max().x(), 8.5, 1e-9);
  const Eigen::AlignedBox2d seen = recordsBox(run.records, BoxOf::PosesAndReturns);
  // The returns reach the room's walls, at 0.3 .. 11.7 and 0.4 .. 8.3.
  EXPECT_NEAR(seen.min().x(), 0.3, 1e-6);
  EXPECT_NEAR(seen.max().y(), 8.3, 1e-6);
  setExtent(run, poses, 10.0);
  EXPECT_NEAR(run.origin.x(), -6.5, 1e-9);
  EXPECT_NEAR(run.size.x(), 25.0, 1e-9);
  // A snapped config keeps the size and moves the origin down onto the cell lattice.
  run.origin = Eigen::Vector2d(-0.07, 0.12);
  const GridConfig snapped = run.config(0.05, 3, true);
  EXPECT_NEAR(snapped.origin.x(), -0.10, 1e-12);
  EXPECT_NEAR(snapped.origin.y(), 0.10, 1e-12);
  EXPECT_EQ(snapped.size, run.size);
}

}  // namespace
}  // namespace agm::mapping
