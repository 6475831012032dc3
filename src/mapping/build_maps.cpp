#include "agm/mapping/build_maps.hpp"
#include "agm/core/angle.hpp"

#include "agm/core/error.hpp"
#include "agm/core/map_agreement.hpp"
#include "agm/io/agm_file.hpp"
#include "agm/matching/pose_tracker.hpp"
#include "agm/sensor/beam_model.hpp"
#include "agm/sensor/paper_model.hpp"
#include "agm/sensor/scan_inserter.hpp"
#include "fingerprint.hpp"

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace agm::mapping {
namespace {

template <int N>
MapFigures treeFigures(MapKind kind, AdaptiveGrid<N>& tree, double seconds) {
  tree.compact();
  MapFigures row;
  row.label = std::string(mapKindLabel(kind));
  row.memory_bytes = tree.memoryBytes();
  row.file_bytes = io::serializedSize(tree, io::SaveMode::Lossless);
  row.ml_file_bytes = io::serializedSize(tree, io::SaveMode::MaxLikelihood);
  row.nodes = tree.nodeCount();
  row.leaves = tree.leafCount();
  row.depth = tree.depth();
  row.build_seconds = seconds;
  return row;
}

// What a record's scan costs held in memory, beyond the record itself.
std::size_t scanBytes(const ScanRecord& record) {
  return (record.scan.ranges.capacity() + record.scan.angles.capacity()) * sizeof(float);
}

// A fingerprint of a run as produced (every field of every record, in order, and how it
// ended), to check that a run produced again is the same run.
class RunFingerprint {
 public:
  void add(const ScanRecord& record) {
    const LaserScan& scan = record.scan;
    const double fields[] = {record.time,
                             record.true_pose.x,
                             record.true_pose.y,
                             record.true_pose.theta,
                             record.odometry_pose.x,
                             record.odometry_pose.y,
                             record.odometry_pose.theta,
                             scan.angle_min,
                             scan.angle_increment,
                             scan.range_min,
                             scan.range_max,
                             scan.mounting.x,
                             scan.mounting.y,
                             scan.mounting.theta,
                             static_cast<double>(scan.ranges.size()),
                             static_cast<double>(scan.angles.size())};
    add(fields, sizeof(fields));
    add(scan.ranges.data(), scan.ranges.size() * sizeof(float));
    add(scan.angles.data(), scan.angles.size() * sizeof(float));
  }
  void add(const RunEnd& end) {
    add(&end.seconds, sizeof(end.seconds));
    for (const std::string& warning : end.warnings) add(warning.data(), warning.size() + 1);
  }
  [[nodiscard]] std::uint64_t value() const { return hash_; }

 private:
  void add(const void* data, std::size_t bytes) { hash_ = detail::fnv1a(data, bytes, hash_); }
  std::uint64_t hash_ = detail::kFnvOffsetBasis;
};

// Hands a run's scans to each pass of a build in turn, one whole pass after another, so that
// each map is timed on its own scans and not between the simulator's steps. A held run, or one
// re-read from its file (replayable), is handed out as it is. A produced run that is not
// replayable (a simulation) is, for several passes, first produced into memory if its scans fit
// in a budget of bytes; a longer one is produced again for each pass instead, each production
// checked against the first by a fingerprint (a simulation is deterministic; a run that is not
// would build its maps from different data, which is an error rather than a table).
class RunPasses {
 public:
  RunPasses(const MappingRun& run, std::size_t passes)
      : run_(run), produce_per_pass_(passes > 1 && run.produce && !run.replayable) {}

  // Holds the run in memory for the passes, when it has to be produced for each and fits in
  // 'budget' bytes; 'on_record' is called for each record produced. Returns whether it did.
  bool holdIfItFits(std::size_t budget, const std::function<void()>& on_record) {
    if (!produce_per_pass_ || budget == 0) return false;
    struct OverBudget {};
    std::size_t scan_bytes = 0;
    try {
      held_end_ = run_.produce([&](const ScanRecord& record) {
        held_.push_back(record);
        scan_bytes += scanBytes(record);
        if (held_.capacity() * sizeof(ScanRecord) + scan_bytes > budget) throw OverBudget{};
        if (on_record) on_record();
      });
    } catch (const OverBudget&) {
      held_ = std::vector<ScanRecord>();  // Too long a run to hold: produced again for each pass.
      return false;
    }
    held_whole_ = true;
    return true;
  }
  [[nodiscard]] std::size_t heldRecords() const { return held_.size(); }

  RunEnd forEachRecord(const RecordSink& sink) {
    if (held_whole_) {
      for (const ScanRecord& record : held_) sink(record);
      return held_end_;
    }
    if (!produce_per_pass_) return run_.forEachRecord(sink);
    RunFingerprint fingerprint;
    RunEnd end = run_.produce([&](const ScanRecord& record) {
      fingerprint.add(record);
      sink(record);
    });
    fingerprint.add(end);
    if (!first_fingerprint_) {
      first_fingerprint_ = fingerprint.value();
    } else if (fingerprint.value() != *first_fingerprint_) {
      throw Error(run_.source + ": the run was not the same when produced again for another map");
    }
    return end;
  }

 private:
  const MappingRun& run_;
  bool produce_per_pass_;  // Whether the run would have to be produced for each of several passes.
  bool held_whole_ = false;
  std::vector<ScanRecord> held_;
  RunEnd held_end_;
  std::optional<std::uint64_t> first_fingerprint_;
};

// Every requested map (in Table 1's order), and a flat grid at the true poses when the requested
// map is built from other poses and the truth is known. Several maps are built one pass each,
// so that each one's time is its own: fed each scan in turn, they would evict each other's cells
// from the caches and each time would carry the others' misses (RunPasses hands out the scans).
template <class Model>
void build(const MappingRun& run, const MapRequest& request, const Model& model, BuiltMaps& maps,
           const MappingProgress& progress, const PoseSink& on_pose) {
  auto wanted = [&](MapKind kind) { return kind == request.kind || request.compare; };
  if (wanted(MapKind::Uniform)) maps.uniform.emplace(maps.config);
  if (wanted(MapKind::Tree9)) maps.tree9.emplace(maps.config);
  if (wanted(MapKind::Tree4)) maps.tree4.emplace(maps.config);
  std::optional<UniformGrid> truth_map;
  if (run.truth_known && request.pose != PoseSource::Truth) truth_map.emplace(maps.config);

  std::optional<BeamModel> tracking_model;
  if (request.tracking_miss_probability) tracking_model.emplace(kDefaultHitProbability, *request.tracking_miss_probability);
  std::optional<RunInserter<UniformGrid, Model>> uniform, truth;
  std::optional<RunInserter<AdaptiveGrid<9>, Model>> tree9;
  std::optional<RunInserter<AdaptiveGrid<4>, Model>> tree4;
  if (maps.uniform) {
    uniform.emplace(*maps.uniform, model, maps.insert, request.pose, request.tracking_map_update, request.tracking_match,
                    tracking_model);
  }
  if (maps.tree9) {
    tree9.emplace(*maps.tree9, model, maps.insert, request.pose, request.tracking_map_update, request.tracking_match,
                  tracking_model);
  }
  if (maps.tree4) {
    tree4.emplace(*maps.tree4, model, maps.insert, request.pose, request.tracking_map_update, request.tracking_match,
                  tracking_model);
  }
  if (truth_map) truth.emplace(*truth_map, model, maps.insert, PoseSource::Truth);
  const bool graph = request.pose == PoseSource::Graph;
  const std::size_t passes = std::size_t{uniform.has_value()} + std::size_t{tree9.has_value()} +
                             std::size_t{tree4.has_value()} + std::size_t{truth.has_value()} + std::size_t{graph};

  // Progress counts the records produced into memory (if the run is held for the passes) and
  // those inserted in each pass.
  RunPasses scans(run, passes);
  std::size_t total = passes * (run.produce ? run.expected_records : run.records.size());
  std::size_t done = 0;
  const std::size_t holding_total = total + run.expected_records;
  if (scans.holdIfItFits(request.held_scan_bytes, [&] {
        if (progress) progress(++done, holding_total);
      })) {
    total = done + passes * scans.heldRecords();
  } else if (done > 0) {
    total = holding_total;
  }

  // Where each reference pose's record is, so only those records' poses are kept.
  std::unordered_map<std::size_t, std::size_t> reference_slot;
  for (std::size_t i = 0; i < run.reference.size(); ++i) reference_slot.emplace(run.reference[i].first, i);
  std::vector<Pose2D> mapped(run.reference.size()), odometry(run.reference.size());
  std::vector<bool> seen(run.reference.size(), false);
  double position_sq = 0.0, heading_sq = 0.0;

  // Graph poses first, in a pass of their own: each scan matched against a scratch 9-ary tree
  // of the matched poses (the scans the tracker's rule says; every one by default), loops
  // closed over keyframes; every map then inserts at them.
  std::vector<Pose2D> graph_poses;
  std::vector<MatchResult> graph_matches;  // The tracker's, a scan each, for the pose sink.
  if (graph) {
    AdaptiveGrid<9> scratch(maps.config);
    ScanInserter<Model> inserter(model, maps.insert);
    std::optional<ScanInserter<BeamModel>> tracking_inserter;
    if (tracking_model) tracking_inserter.emplace(*tracking_model, maps.insert);
    PoseTracker tracker(request.tracking_match, request.tracking_map_update);
    LoopClosingTrajectory trajectory(request.loop_closure);
    double seconds = 0.0;  // Of matching and loop closure, not of producing the scans.
    (void)scans.forEachRecord([&](const ScanRecord& record) {
      const auto start = std::chrono::steady_clock::now();
      const Pose2D pose = tracker.track(scratch, record.scan, record.odometry_pose);
      if (tracker.mapUpdateDue()) insertTracking(scratch, pose, record.scan, tracking_inserter, inserter);
      trajectory.add(record.scan, pose);
      if (on_pose) graph_matches.push_back(tracker.lastMatch());
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (progress) progress(++done, total);
    });
    const auto start = std::chrono::steady_clock::now();
    graph_poses = trajectory.correctedPoses();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    maps.graph = BuiltMaps::GraphFigures{trajectory.keyframes(), trajectory.loops(), seconds};
  }

  // One pass of one map; the requested map's also scores and hands out its poses.
  // The truth map's pass inserts at the true poses, the others at the graph's when there is one.
  auto pass = [&](auto& inserter, bool chosen, bool at_graph_poses) {
    if (!inserter) return;
    std::size_t index = 0;
    const RunEnd end = scans.forEachRecord([&](const ScanRecord& record) {
      if (at_graph_poses && index >= graph_poses.size()) {
        throw Error(run.source + ": more scans than the pose pass had");
      }
      const Pose2D pose = at_graph_poses ? inserter->insertAt(record, graph_poses[index]) : inserter->insert(record);
      if (chosen) {
        maps.beams += record.scan.size();
        if (run.truth_known) {
          position_sq += (pose.position() - record.true_pose.position()).squaredNorm();
          heading_sq += std::pow(Pose2D::normalizeAngle(pose.theta - record.true_pose.theta), 2);
        }
        if (const auto slot = reference_slot.find(index); slot != reference_slot.end()) {
          mapped[slot->second] = pose;
          odometry[slot->second] = record.odometry_pose;
          seen[slot->second] = true;
        }
        if (on_pose) {
          const MatchResult* match = !isTracked(request.pose) ? nullptr
                                     : at_graph_poses             ? &graph_matches[index]
                                                                  : &inserter->lastMatch();
          on_pose(index, record, pose, match);
        }
      }
      ++index;
      if (progress) progress(++done, total);
    });
    if (chosen) {
      maps.scans = index;
      maps.end = end;
    }
  };
  pass(uniform, request.kind == MapKind::Uniform, graph);
  pass(tree9, request.kind == MapKind::Tree9, graph);
  pass(tree4, request.kind == MapKind::Tree4, graph);
  pass(truth, false, false);
  if (maps.scans == 0) throw Error(run.source + ": no scans to map");

  // Table 1's rows; the trees' agreement with the flat grid when it was built too.
  if (uniform) {
    MapFigures row;
    row.label = std::string(mapKindLabel(MapKind::Uniform));
    row.build_seconds = uniform->seconds();
    row.memory_bytes = maps.uniform->memoryBytes();
    row.file_bytes = io::serializedSize(*maps.uniform);
    if (request.kind == MapKind::Uniform) {
      maps.stats = uniform->stats();
      maps.chosen_row = maps.rows.size();
    }
    maps.rows.push_back(row);
  }
  auto tree_row = [&](MapKind kind, auto& tree, const auto& inserter) {
    if (!tree) return;
    if (kind == request.kind) {
      maps.stats = inserter->stats();
      maps.chosen_row = maps.rows.size();
    }
    maps.rows.push_back(treeFigures(kind, *tree, inserter->seconds()));
    if (maps.uniform) maps.rows.back().agreement = agreementWithMap(*maps.uniform, *tree);
  };
  tree_row(MapKind::Tree9, maps.tree9, tree9);
  tree_row(MapKind::Tree4, maps.tree4, tree4);
  if (maps.graph) {
    for (MapFigures& row : maps.rows) row.build_seconds += maps.graph->seconds;
  }

  if (run.truth_known) {
    const double n = static_cast<double>(maps.scans);
    maps.pose_error = PoseError{std::sqrt(position_sq / n), degrees(std::sqrt(heading_sq / n))};
  }
  if (truth_map) {
    switch (request.kind) {
      case MapKind::Tree9: maps.truth_agreement = agreementWithMap(*truth_map, *maps.tree9); break;
      case MapKind::Tree4: maps.truth_agreement = agreementWithMap(*truth_map, *maps.tree4); break;
      case MapKind::Uniform: maps.truth_agreement = agreementWithMap(*truth_map, *maps.uniform); break;
    }
  }
  if (!run.reference.empty()) {
    std::vector<Pose2D> estimate, odometry_estimate, reference;
    for (std::size_t i = 0; i < run.reference.size(); ++i) {
      if (!seen[i]) continue;  // A reference index past the run's records.
      estimate.push_back(mapped[i]);
      odometry_estimate.push_back(odometry[i]);
      reference.push_back(run.reference[i].second);
    }
    if (!reference.empty()) {
      maps.against_reference = alignedError(estimate, reference);
      maps.odometry_against_reference = alignedError(odometry_estimate, reference);
    }
  }
}

}  // namespace

GridConfig mapConfig(const MappingRun& run, const MapRequest& request) {
  if (!run.produce && run.records.empty()) throw Error(run.source + ": no scans to map");
  if (!request.robot_size_rule && !(request.resolution >= kMinMapResolution)) {
    throw Error("MapRequest::resolution: expected a cell size of at least " + shortestNumber(kMinMapResolution) +
                " m, got " + shortestNumber(request.resolution));
  }
  GridConfig config = run.config(request.robot_size_rule ? 0.0 : request.resolution, splitSide(request.kind));
  config.validate();
  return config;
}

BuiltMaps buildMaps(const MappingRun& run, const MapRequest& request, const MappingProgress& progress,
                    const PoseSink& on_pose) {
  BuiltMaps maps;
  maps.config = mapConfig(run, request);
  maps.insert = run.insert;
  if (request.no_return_free_length) maps.insert.no_return_free_length = *request.no_return_free_length;
  if (request.model == SensorModelKind::Paper) {
    build(run, request, PaperModel(), maps, progress, on_pose);
  } else {
    build(run, request, BeamModel(), maps, progress, on_pose);
  }
  return maps;
}

AdaptiveGrid<9> treeOf(const UniformGrid& grid) {
  AdaptiveGrid<9> tree(grid.config());
  grid.forEachCell([&](CellKey key, LogOdds value) {
    if (!value.isUnknown()) tree.set(key, value);
  });
  tree.compact();
  return tree;
}

}  // namespace agm::mapping
