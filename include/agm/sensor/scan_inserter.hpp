#pragma once
// Laser scans into a map: the inverse sensor model writes, the map stores (Cartographer's
// split of probability_grid.h and probability_grid_range_data_inserter_2d.h). ScanInserter
// is a template over the model and its functions over the map, so AdaptiveGrid<9>,
// AdaptiveGrid<4> and UniformGrid take the same scans through the same code.
//
// Per scan, each cell changes at most once, from its value before the scan, and a hit beats a
// miss in the same cell. With a model whose updates are the same for every cell (BeamModel),
// that is Cartographer's order: the hits are applied first, then each ray's misses as the ray
// is walked, a cell at a time, skipping cells the scan already marked (a flat grid's marks are a
// byte a cell, CellStamps; a tree's a bit a cell of the scan's window, ScanMarks); on a tree
// the walk edits the tree as it goes (ray_update.hpp: leaves split where the ray enters them,
// finest cells written in place, nodes settled as the walk leaves them), so no cell is looked
// up twice. Other models (PaperModel) gather the scan's updates in a hash
// set first (the larger update wins), then apply them. On a tree, rays walk leaves at their
// own size; a leaf the model can only lower and that is already clamped at the minimum is
// skipped whole, which is where the tree saves the most work in open space.

#include "agm/core/adaptive_grid.hpp"
#include "agm/core/error.hpp"
#include "agm/core/uniform_grid.hpp"
#include "agm/sensor/beam.hpp"
#include "agm/sensor/beam_model.hpp"
#include "agm/sensor/cell_stamps.hpp"
#include "agm/sensor/cell_update_set.hpp"
#include "agm/sensor/laser_scan.hpp"
#include "agm/sensor/pose2d.hpp"
#include "agm/sensor/ray_traversal.hpp"
#include "agm/sensor/ray_update.hpp"
#include "agm/sensor/scan_marks.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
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

// Whether 'Model' declares kUniformDeltas = true: freeCell() and hitCell() the same for every
// beam and cell (so "the larger update wins" is "a hit wins"). Models that do not say are
// taken as not uniform.
template <class Model, class = void>
struct UniformDeltas : std::false_type {};
template <class Model>
struct UniformDeltas<Model, std::void_t<decltype(Model::kUniformDeltas)>>
    : std::bool_constant<Model::kUniformDeltas> {};

// Updates a flat grid's cells; the tree's counterpart is AdaptiveGridCursor.
struct UniformGridWriter {
  UniformGrid* grid;
  bool update(CellKey key, LogOddsDelta delta) { return grid->updateContained(key, delta); }
};
}  // namespace detail

// Keep one per map (or per thread) and reuse it: it keeps its buffers from scan to scan. For a
// flat grid those include its marks, a byte a cell of the largest grid it filled (a tree's are
// a bit a cell of one scan's box).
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
      throw Error("insertScan: pose (" + shortestNumber(pose.x) + ", " + shortestNumber(pose.y) +
                  ", " + shortestNumber(pose.theta) + ") is not finite");
    }
    if (!scan.mounting.isFinite()) throw Error("insertScan: the scan's mounting pose is not finite");
    scan.requireAnglesMatchRanges("insertScan");
    if (scan.angles.empty() && (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_increment))) {
      throw Error("insertScan: angle_min and angle_increment must be finite");
    }
    if (!std::isfinite(scan.range_max) || !(scan.range_max > 0.0) || !(scan.range_min >= 0.0)) {
      throw Error("insertScan: expected 0 <= range_min and a finite range_max > 0, got " +
                  shortestNumber(scan.range_min) + " and " + shortestNumber(scan.range_max));
    }
    const Pose2D sensor = pose.compose(scan.mounting);
    InsertStats stats;
    stats.beams = scan.size();
    beams_.clear();
    Beam beam;
    beam.origin = sensor.position();
    beam.range_min = scan.range_min;
    beam.angular_width = std::abs(scan.angle_increment);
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
      beams_.push_back(beam);
    }
    insertBeams(map, stats);
    return stats;
  }

  // One ray from 'origin' to 'end': free cells along it, and a hit at 'end' if 'hit'.
  template <class Map>
  InsertStats insertRay(Map& map, const Eigen::Vector2d& origin, const Eigen::Vector2d& end, bool hit) {
    requireFinite(origin, "origin");
    requireFinite(end, "end");
    InsertStats stats;
    stats.beams = 1;
    beams_.assign(1, rayBeam(origin, end, hit));
    insertBeams(map, stats);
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
    beams_.clear();
    for (const Eigen::Vector2d& point : points) {
      if (!std::isfinite(point.x()) || !std::isfinite(point.y())) { ++stats.skipped_invalid; continue; }
      beams_.push_back(rayBeam(origin, point, true));
    }
    insertBeams(map, stats);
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

  // The beam and the finest cells of its ends, once the map holds them.
  struct PlacedBeam {
    Beam beam;
    CellKey from;
    CellKey to;
  };

  // Inserts beams_ as one scan.
  template <class Map>
  void insertBeams(Map& map, InsertStats& stats) {
    const std::uint64_t splits_before = detail::splitsOf(map);
    const std::uint64_t merges_before = detail::mergesOf(map);
    place(map, stats);
    constexpr bool kMarkable = detail::UniformDeltas<Model>::value && Model::kFreeCellsOnlyLower;
    if (!placed_.empty()) {
      if constexpr (kMarkable) {
        if (resetMarks(map)) {
          insertMarked(map, stats);
        } else {
          insertGathered(map, stats);
        }
      } else {
        insertGathered(map, stats);
      }
    }
    stats.leaves_split += detail::splitsOf(map) - splits_before;
    stats.leaves_merged += detail::mergesOf(map) - merges_before;
    if constexpr (!std::is_same_v<Map, UniformGrid>) map.reclaim();
  }

  // Fills placed_ with the beams whose ends the map holds (growing a tree once for the scan's
  // box when it can, else beam by beam); counts the others as outside. A flat grid takes the
  // part of a beam inside it.
  template <class Map>
  void place(Map& map, InsertStats& stats) {
    placed_.clear();
    const Lattice& lattice = map.lattice();
    bool all_inside = false;
    if constexpr (!std::is_same_v<Map, UniformGrid>) {
      Eigen::AlignedBox2d box;
      for (const Beam& beam : beams_) {
        box.extend(beam.origin);
        box.extend(beam.end);
      }
      const auto lo = lattice.tryKeyAt(box.min());
      const auto hi = lattice.tryKeyAt(box.max());
      all_inside = !beams_.empty() && lo && hi && map.tryGrowToContain(*lo) && map.tryGrowToContain(*hi);
    }
    // A scan's beams share their origin: its key is worked out once.
    Eigen::Vector2d last_origin(std::numeric_limits<double>::quiet_NaN(), 0.0);
    std::optional<CellKey> from;
    for (const Beam& beam : beams_) {
      if (!(beam.origin == last_origin)) {
        last_origin = beam.origin;
        from = lattice.tryKeyAt(beam.origin);
      }
      const auto to = lattice.tryKeyAt(beam.end);
      bool held = from && to;
      if constexpr (!std::is_same_v<Map, UniformGrid>) {
        held = held && (all_inside || (map.tryGrowToContain(*from) && map.tryGrowToContain(*to)));
      }
      if (!held) {
        ++stats.skipped_outside;
        continue;
      }
      ++stats.beams_used;
      placed_.push_back({beam, *from, *to});
    }
  }

  // Sets the marks' window to the placed beams' box (one cell more on each side, where a walk
  // ending on a cell boundary may finish), clipped to the map. False when it is too large.
  template <class Map>
  bool resetMarks(const Map& map) {
    if constexpr (std::is_same_v<Map, UniformGrid>) {
      stamps_.reset(map.cellCount());
      return true;
    }
    CellKey lo = placed_.front().from, hi = lo;
    for (const PlacedBeam& placed : placed_) {
      for (const CellKey key : {placed.from, placed.to}) {
        lo = {std::min(lo.x, key.x), std::min(lo.y, key.y)};
        hi = {std::max(hi.x, key.x), std::max(hi.y, key.y)};
      }
    }
    CellKey map_lo, map_hi;
    if constexpr (std::is_same_v<Map, UniformGrid>) {
      map_lo = {0, 0};
      map_hi = {map.width() - 1, map.height() - 1};
    } else {
      map_lo = map.rootMinKey();
      map_hi = {static_cast<std::int32_t>(map_lo.x + map.rootCells() - 1),
                static_cast<std::int32_t>(map_lo.y + map.rootCells() - 1)};
    }
    auto widen = [](std::int32_t v, int by, std::int32_t limit, bool up) {
      const std::int64_t w = std::int64_t{v} + (up ? by : -by);
      return static_cast<std::int32_t>(up ? std::min<std::int64_t>(w, limit) : std::max<std::int64_t>(w, limit));
    };
    lo = {widen(lo.x, 1, map_lo.x, false), widen(lo.y, 1, map_lo.y, false)};
    hi = {widen(hi.x, 1, map_hi.x, true), widen(hi.y, 1, map_hi.y, true)};
    return marks_.reset(lo, hi);
  }

  // Hits first, then each ray's misses as it is walked, each cell once (see the file comment).
  template <class Map>
  void insertMarked(Map& map, InsertStats& stats) {
    const Lattice& lattice = map.lattice();
    const OccupancyRules& rules = map.rules();
    const Eigen::Vector2d centre_unused = Eigen::Vector2d::Zero();
    if constexpr (std::is_same_v<Map, UniformGrid>) {
      CellStamps::Window marks = stamps_.window();
      applyHits(map, stats, detail::UniformGridWriter{&map}, [&](CellKey key) { return marks.mark(map.cellIndex(key)); });
      // Each cell read and written once, in float arithmetic (UniformGrid::cellUpdate).
      float* cells = map.cellData();
      const float floor = UniformGrid::cellValue(rules.clampMin());
      // The counts and the marks in locals: kept in registers, not stored and loaded again
      // around each cell's writes, which could alias them.
      std::uint64_t steps = 0, updates = 0, changed = 0;
      for (const PlacedBeam& placed : placed_) {
        const UniformGrid::CellUpdate miss = map.cellUpdate(model_.freeCell(placed.beam, centre_unused));
        steps += walkGridCells(map, RayParam(lattice, placed.beam.origin, placed.beam.end, placed.from), [&](CellKey key, double, double, bool) {
          const std::size_t index = map.cellIndex(key);
          float& cell = cells[index];
          // A miss cannot lower a cell clamped at the minimum, which no cell this scan hit is.
          if (cell != floor && marks.mark(index)) {
            ++updates;
            const float next = miss(cell);
            // NaN (unknown) differs from every value, so an unknown cell counts as changed.
            if (!(next == cell)) ++changed;
            cell = next;
          }
          return true;
        });
      }
      stats.ray_steps += steps;
      stats.cell_updates += updates;
      stats.cells_updated += changed;
    } else {
      ScanMarks::Window marks = marks_.window();  // As above: locals, not reloaded each cell.
      applyHits(map, stats, map.cursor(), [&](CellKey key) { return marks.mark(key); });
      // The tree is edited as each ray is walked (ray_update.hpp).
      TreeRayUpdater<Map::kBranching> updater(map);
      std::uint64_t updates = 0, changed = 0;
      for (const PlacedBeam& placed : placed_) {
        const LogOddsDelta miss = model_.freeCell(placed.beam, centre_unused);
        auto affects = [&](LogOdds value) { return rules.changes(value, miss); };
        auto update = [&](CellKey key, LogOdds old) {
          if (!marks.mark(key)) return old;
          ++updates;
          const LogOdds next = rules.apply(old, miss);
          if (next != old) ++changed;
          return next;
        };
        stats.ray_steps += updater.update(RayParam(lattice, placed.beam.origin, placed.beam.end, placed.from), affects, update);
      }
      stats.cell_updates += updates;
      stats.cells_updated += changed;
    }
  }
  // The scan's hits, each cell once, through 'writer' (a flat grid's or a tree's cursor).
  template <class Map, class Writer, class Mark>
  void applyHits(const Map& map, InsertStats& stats, Writer writer, Mark&& mark) {
    const Eigen::Vector2d centre_unused = Eigen::Vector2d::Zero();
    for (const PlacedBeam& placed : placed_) {
      if (!placed.beam.has_return || !map.contains(placed.to) || !mark(placed.to)) continue;
      ++stats.cell_updates;
      if (writer.update(placed.to, model_.hitCell(placed.beam, centre_unused))) ++stats.cells_updated;
    }
  }

  // Gathers every beam's updates (the larger wins in a cell), then applies them.
  template <class Map>
  void insertGathered(Map& map, InsertStats& stats) {
    updates_.clear();
    for (const PlacedBeam& placed : placed_) gather(map, placed, stats);
    // Every key came from a walk inside the map (grown to hold the beams' ends).
    for (const CellUpdateSet::Entry& entry : updates_.entries()) {
      if (map.updateContained(entry.key, entry.delta)) ++stats.cells_updated;
    }
    stats.cell_updates += updates_.size();
    updates_.clear();
  }

  // Records one beam's updates.
  template <class Map>
  void gather(const Map& map, const PlacedBeam& placed, InsertStats& stats) {
    const Beam& beam = placed.beam;
    const Lattice& lattice = map.lattice();
    const LogOdds floor = map.rules().clampMin();
    const RayParam ray(lattice, beam.origin, beam.end, placed.from);
    // The hit goes to the cell that holds the end point, as Lattice::keyAt() says; when the
    // end lies on a cell boundary, the walk may end in the neighbour, which then gets a miss.
    const CellKey end_key = placed.to;
    bool hit_recorded = false;
    auto record = [&](CellKey key, bool last) {
      const Eigen::Vector2d centre = lattice.centreOf(key);
      const bool hit = last && beam.has_return && key == end_key;
      hit_recorded = hit_recorded || hit;
      updates_.add(key, hit ? model_.hitCell(beam, centre) : model_.freeCell(beam, centre));
    };
    walkRay(map, ray, [&](const RaySpan& span) {
      ++stats.ray_steps;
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
        ++stats.ray_steps;
        record(key, last && span.ends_inside);
        return true;
      });
      return true;
    });
    if (beam.has_return && !hit_recorded && map.contains(end_key)) {
      updates_.add(end_key, model_.hitCell(beam, lattice.centreOf(end_key)));
    }
  }

  Model model_;
  InsertOptions options_;
  // Buffers reused from scan to scan.
  std::vector<Beam> beams_;
  std::vector<PlacedBeam> placed_;
  ScanMarks marks_;    // A tree's.
  CellStamps stamps_;  // A flat grid's.
  CellUpdateSet updates_;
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
