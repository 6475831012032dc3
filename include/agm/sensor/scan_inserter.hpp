#pragma once
// Laser scans into a map: the inverse sensor model writes, the map stores (Cartographer's
// split of probability_grid.h and probability_grid_range_data_inserter_2d.h). ScanInserter
// is a template over the model and its functions over the map, so AdaptiveGrid<9>,
// AdaptiveGrid<4> and UniformGrid take the same scans through the same code.
//
// Per scan, each cell changes at most once: the updates of all beams are gathered first
// (a hit beats a miss in the same cell), then applied, each from the cell's value before the
// scan. On a tree, the rays walk leaves at their own size; a leaf the model can only lower
// and that is already clamped at the minimum is skipped whole, which is where the tree saves
// the most work in open space.

#include "agm/core/adaptive_grid.hpp"
#include "agm/core/error.hpp"
#include "agm/core/uniform_grid.hpp"
#include "agm/sensor/beam.hpp"
#include "agm/sensor/beam_model.hpp"
#include "agm/sensor/cell_update_set.hpp"
#include "agm/sensor/laser_scan.hpp"
#include "agm/sensor/pose2d.hpp"
#include "agm/sensor/ray_traversal.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace agm {

struct InsertOptions {
  // What to do with a reading at or above range_max (no return): a negative value skips it;
  // a value >= 0 clears free space along it up to min(that length, range_max), with no hit.
  double no_return_free_length = -1.0;
};

struct InsertStats {
  std::size_t beams = 0;               // Beams offered.
  std::size_t beams_used = 0;          // Beams that updated the map (with or without a hit).
  std::size_t skipped_invalid = 0;     // NaN, -inf or negative readings.
  std::size_t skipped_below_min = 0;   // Readings below range_min.
  std::size_t skipped_no_return = 0;   // No-return readings, when they are not cleared.
  std::size_t no_return_cleared = 0;   // No-return readings cleared as free space.
  std::size_t skipped_outside = 0;     // Beams whose end the map could not hold.
  std::size_t cells_updated = 0;       // Finest cells whose value changed.
  std::size_t cell_updates = 0;        // Finest-cell updates applied (changed or not).
  std::size_t ray_steps = 0;           // Steps of the ray walks: leaves, and finest cells inside.
  std::uint64_t leaves_split = 0;
  std::uint64_t leaves_merged = 0;

  InsertStats& operator+=(const InsertStats& o) {
    beams += o.beams; beams_used += o.beams_used; skipped_invalid += o.skipped_invalid;
    skipped_below_min += o.skipped_below_min; skipped_no_return += o.skipped_no_return;
    no_return_cleared += o.no_return_cleared; skipped_outside += o.skipped_outside;
    cells_updated += o.cells_updated; cell_updates += o.cell_updates; ray_steps += o.ray_steps;
    leaves_split += o.leaves_split; leaves_merged += o.leaves_merged;
    return *this;
  }
};

namespace detail {
template <class Map>
std::uint64_t splitsOf(const Map& map) {
  if constexpr (std::is_same_v<Map, UniformGrid>) { (void)map; return 0; } else { return map.splitCount(); }
}
template <class Map>
std::uint64_t mergesOf(const Map& map) {
  if constexpr (std::is_same_v<Map, UniformGrid>) { (void)map; return 0; } else { return map.mergeCount(); }
}
}  // namespace detail

template <class Model = BeamModel>
class ScanInserter {
 public:
  explicit ScanInserter(Model model = Model(), InsertOptions options = InsertOptions())
      : model_(std::move(model)), options_(options) {}

  [[nodiscard]] const Model& model() const { return model_; }
  [[nodiscard]] const InsertOptions& options() const { return options_; }

  // Inserts 'scan' taken by a robot at 'pose' (the scan's mounting is applied on top).
  // Throws agm::Error for a non-finite pose or angle parameters, or per-beam angles whose
  // count differs from the ranges'; bad readings are skipped and counted, never thrown.
  template <class Map>
  InsertStats insertScan(Map& map, const Pose2D& pose, const LaserScan& scan) {
    if (!pose.isFinite()) {
      throw Error("insertScan: pose (" + std::to_string(pose.x) + ", " + std::to_string(pose.y) +
                  ", " + std::to_string(pose.theta) + ") is not finite");
    }
    if (!scan.mounting.isFinite()) throw Error("insertScan: the scan's mounting pose is not finite");
    if (!scan.angles.empty() && scan.angles.size() != scan.ranges.size()) {
      throw Error("insertScan: the scan has " + std::to_string(scan.ranges.size()) +
                  " ranges but " + std::to_string(scan.angles.size()) + " angles");
    }
    if (scan.angles.empty() && (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_increment))) {
      throw Error("insertScan: angle_min and angle_increment must be finite");
    }
    if (!std::isfinite(scan.range_max) || !(scan.range_max > 0.0) || !(scan.range_min >= 0.0)) {
      throw Error("insertScan: expected 0 <= range_min and a finite range_max > 0, got " +
                  std::to_string(scan.range_min) + " and " + std::to_string(scan.range_max));
    }
    const Pose2D sensor = pose.compose(scan.mounting);
    InsertStats stats;
    stats.beams = scan.size();
    Beam beam;
    beam.origin = sensor.position();
    beam.range_min = scan.range_min;
    beam.angular_width = std::abs(scan.angle_increment);
    begin(map);
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const double reading = scan.ranges[i];
      if (std::isnan(reading) || reading < 0.0) { ++stats.skipped_invalid; continue; }
      if (reading < scan.range_min) { ++stats.skipped_below_min; continue; }
      beam.has_return = reading < scan.range_max;  // +inf is a no-return, as in ROS.
      beam.range = reading;
      if (!beam.has_return) {
        if (options_.no_return_free_length < 0.0) { ++stats.skipped_no_return; continue; }
        beam.range = std::min(options_.no_return_free_length, scan.range_max);
        ++stats.no_return_cleared;
      }
      beam.bearing = sensor.theta + scan.angle(i);
      beam.end = beam.origin + beam.range * Eigen::Vector2d(std::cos(beam.bearing), std::sin(beam.bearing));
      if (gather(map, beam)) ++stats.beams_used; else ++stats.skipped_outside;
    }
    finish(map, stats);
    return stats;
  }

  // One ray from 'origin' to 'end': free cells along it, and a hit at 'end' if 'hit'.
  template <class Map>
  InsertStats insertRay(Map& map, const Eigen::Vector2d& origin, const Eigen::Vector2d& end, bool hit) {
    requireFinite(origin, "origin");
    requireFinite(end, "end");
    InsertStats stats;
    stats.beams = 1;
    begin(map);
    const Beam beam = rayBeam(origin, end, hit);
    if (gather(map, beam)) ++stats.beams_used; else ++stats.skipped_outside;
    finish(map, stats);
    return stats;
  }

  // Each point is a beam end with a hit, seen from 'origin'; one update per cell for the cloud.
  // Non-finite points are skipped and counted.
  template <class Map>
  InsertStats insertPointCloud(Map& map, const Eigen::Vector2d& origin,
                               const std::vector<Eigen::Vector2d>& points) {
    requireFinite(origin, "origin");
    InsertStats stats;
    stats.beams = points.size();
    begin(map);
    for (const Eigen::Vector2d& point : points) {
      if (!std::isfinite(point.x()) || !std::isfinite(point.y())) { ++stats.skipped_invalid; continue; }
      if (gather(map, rayBeam(origin, point, true))) ++stats.beams_used; else ++stats.skipped_outside;
    }
    finish(map, stats);
    return stats;
  }

 private:
  static void requireFinite(const Eigen::Vector2d& p, const char* what) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
      throw Error(std::string("insertRay: ") + what + " " + Lattice::toString(p) + " is not finite");
    }
  }
  static Beam rayBeam(const Eigen::Vector2d& origin, const Eigen::Vector2d& end, bool hit) {
    Beam beam;
    beam.origin = origin;
    beam.end = end;
    beam.range = (end - origin).norm();
    beam.bearing = std::atan2(end.y() - origin.y(), end.x() - origin.x());
    beam.has_return = hit;
    return beam;
  }

  template <class Map>
  void begin(const Map& map) {
    updates_.clear();
    splits_before_ = detail::splitsOf(map);
    merges_before_ = detail::mergesOf(map);
  }

  // Records the beam's updates. Returns false (recording nothing) when the map cannot hold
  // the beam's origin and end: a tree that may not grow that far. A flat grid takes the part
  // of the beam inside it.
  template <class Map>
  bool gather(Map& map, const Beam& beam) {
    const auto from = map.lattice().tryKeyAt(beam.origin);
    const auto to = map.lattice().tryKeyAt(beam.end);
    if (!from || !to) return false;
    if constexpr (!std::is_same_v<Map, UniformGrid>) {
      if (!map.tryGrowToContain(*from) || !map.tryGrowToContain(*to)) return false;
    }
    const Lattice& lattice = map.lattice();
    const LogOdds floor = map.rules().clampMin();
    const RayParam ray(lattice, beam.origin, beam.end);
    // The hit goes to the cell that holds the end point, as Lattice::keyAt() says; when the
    // end lies on a cell boundary, the walk may end in the neighbour, which then gets a miss.
    const CellKey end_key = *to;
    bool hit_recorded = false;
    auto record = [&](CellKey key, bool last) {
      const Eigen::Vector2d centre = lattice.centreOf(key);
      const bool hit = last && beam.has_return && key == end_key;
      hit_recorded = hit_recorded || hit;
      updates_.add(key, hit ? model_.hitCell(beam, centre) : model_.freeCell(beam, centre));
    };
    walkRay(map, ray, [&](const RaySpan& span) {
      ++ray_steps_;
      if (span.cells == 1) {
        // A miss on a cell clamped at the minimum changes nothing; a hit is always recorded,
        // so that it still beats another beam's miss.
        if (Model::kFreeCellsOnlyLower && span.value == floor && !(span.ends_inside && beam.has_return)) {
          return true;
        }
        record(span.min_key, span.ends_inside);
        return true;
      }
      if (Model::kFreeCellsOnlyLower && span.value == floor &&
          (!span.ends_inside || !beam.has_return)) {
        return true;  // Every cell here is free and clamped: the beam changes nothing.
      }
      walkFinestInside(ray, span, 1.0, [&](CellKey key, double, double, bool last) {
        ++ray_steps_;
        record(key, last && span.ends_inside);
        return true;
      });
      return true;
    });
    if (beam.has_return && !hit_recorded && map.contains(end_key)) {
      updates_.add(end_key, model_.hitCell(beam, lattice.centreOf(end_key)));
    }
    return true;
  }

  template <class Map>
  void finish(Map& map, InsertStats& stats) {
    // Every key came from a walk inside the map (grown to hold the beams' ends).
    for (const CellUpdateSet::Entry& entry : updates_.entries()) {
      if (map.updateContained(entry.key, entry.delta)) ++stats.cells_updated;
    }
    stats.cell_updates += updates_.size();
    stats.ray_steps += ray_steps_;
    ray_steps_ = 0;
    stats.leaves_split += detail::splitsOf(map) - splits_before_;
    stats.leaves_merged += detail::mergesOf(map) - merges_before_;
    updates_.clear();
  }

  Model model_;
  InsertOptions options_;
  CellUpdateSet updates_;
  std::uint64_t splits_before_ = 0;
  std::uint64_t merges_before_ = 0;
  std::size_t ray_steps_ = 0;
};

// One-call forms for a single scan; keep a ScanInserter to reuse its buffers across scans.
template <class Map, class Model = BeamModel>
InsertStats insertScan(Map& map, const Pose2D& pose, const LaserScan& scan, Model model = Model(),
                       InsertOptions options = InsertOptions()) {
  return ScanInserter<Model>(std::move(model), options).insertScan(map, pose, scan);
}
template <class Map, class Model = BeamModel>
InsertStats insertRay(Map& map, const Eigen::Vector2d& origin, const Eigen::Vector2d& end, bool hit,
                      Model model = Model()) {
  return ScanInserter<Model>(std::move(model)).insertRay(map, origin, end, hit);
}
template <class Map, class Model = BeamModel>
InsertStats insertPointCloud(Map& map, const Eigen::Vector2d& origin,
                             const std::vector<Eigen::Vector2d>& points, Model model = Model()) {
  return ScanInserter<Model>(std::move(model)).insertPointCloud(map, origin, points);
}

}  // namespace agm
