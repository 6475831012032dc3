#pragma once
// Frontiers on the tree: where known free space meets unknown space, the places an explorer
// goes next (Yamauchi 1997), found from the tree's leaves at their own sizes.
//
// A frontier is made of border pieces: the part of a border an unknown leaf shares with a free
// leaf (a segment along a lattice line; leaves meeting only at a corner share none). They are
// found by a descent from the root that skips every subtree whose summary holds no unknown
// cell, and every subtree whose square, grown by one cell, holds no free cell (asked of the
// inner nodes' summaries with anyIn), so a mapped floor's interior and the unexplored outside
// are both passed over near the root. Pieces that share an end point belong to one region (a
// piece cannot end inside another, so the regions are the frontier's connected curves). Each
// region has its length, a centroid (the length-weighted mean of its pieces' midpoints) and a
// goal: a clear free position just inside the known side of one of its pieces, the one nearest
// the centroid, checked to be reachable from a given start by planPath when one is given.

#include "agm/core/adaptive_grid.hpp"
#include "agm/planning/clearance.hpp"
#include "agm/planning/plan_path.hpp"
#include "agm/sensor/pose2d.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

namespace agm::planning {

// One border piece: from 'a' to 'b' (metres) between an unknown leaf and a free leaf.
struct FrontierPiece {
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();
  Eigen::Vector2d into_free = Eigen::Vector2d::Zero();  // Unit normal pointing into the free leaf.
  Eigen::AlignedBox2d free_leaf;                        // The free leaf's square.
  [[nodiscard]] double length() const { return (b - a).norm(); }
  [[nodiscard]] Eigen::Vector2d midpoint() const { return 0.5 * (a + b); }
};

struct FrontierRegion {
  std::vector<FrontierPiece> pieces;
  double length_m = 0.0;                          // Of the border, metres.
  std::size_t cells = 0;                          // Finest cell edges along it (length / resolution).
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  Eigen::AlignedBox2d bounds;                     // Of its pieces.
  bool has_goal = false;                          // A clear free goal was found ...
  bool reachable = false;                         // ... and planPath reached it from 'from'.
  Pose2D goal;                                    // Facing the centroid.
  double path_length_m = 0.0;                     // Of that plan, when planned.
};

struct FrontierOptions {
  double radius = 0.2;           // The robot's radius: goals keep it from occupied cells.
  double min_length = 0.0;       // Regions shorter than this (metres) are dropped.
  std::optional<Eigen::Vector2d> from;  // Plan to each goal from here (sets 'reachable').
  int goal_tries = 4;            // Candidate goals planned to per region before giving up.
  std::optional<Eigen::AlignedBox2d> goal_bounds;  // Goals only inside this box, when set.
  // Only border pieces whose unknown side lies inside this box, when set: a simulated world's
  // extent, beyond which the map stays unknown for ever (nothing is there to map) wherever no
  // wall bounds the world, so without the box its edge is a frontier that never closes.
  std::optional<Eigen::AlignedBox2d> unknown_bounds;
};

struct FrontierStats {
  std::size_t nodes_visited = 0;    // Tree nodes the descent looked at.
  std::size_t unknown_leaves = 0;   // Unknown leaves it tested for free neighbours.
  std::size_t pieces = 0;
};

namespace detail {

template <int N>
class FrontierFinder {
 public:
  FrontierFinder(const AdaptiveGrid<N>& map, FrontierStats& stats,
                 std::optional<Eigen::AlignedBox2d> unknown_bounds = std::nullopt)
      : map_(map), stats_(stats), unknown_bounds_(std::move(unknown_bounds)) {}

  std::vector<FrontierPiece> pieces() {
    descend(map_.rootNode(), 0, map_.rootMinKey());
    return std::move(pieces_);
  }

 private:
  [[nodiscard]] std::uint8_t summaryOf(Node node) const {
    return node.isLeaf() ? Summary::of(map_.rules().classify(node.value())) : node.summary();
  }

  void descend(Node node, int level, CellKey min) {
    ++stats_.nodes_visited;
    const std::int64_t cells = map_.levelCells(level);
    if ((summaryOf(node) & Summary::kUnknown) == 0) return;
    const double res = map_.resolution();
    const Eigen::AlignedBox2d square = map_.lattice().boxOf(min, cells);
    const Eigen::Vector2d grow = Eigen::Vector2d::Constant(0.5 * res);
    if (!map_.anyIn(Eigen::AlignedBox2d(square.min() - grow, square.max() + grow), Occupancy::Free)) return;
    if (node.isLeaf()) {
      unknownLeaf(min, cells);
      return;
    }
    const std::int64_t child = cells / AdaptiveGrid<N>::kSide;
    for (int i = 0; i < N; ++i) {
      const CellKey child_min{static_cast<std::int32_t>(min.x + (i % AdaptiveGrid<N>::kSide) * child),
                              static_cast<std::int32_t>(min.y + (i / AdaptiveGrid<N>::kSide) * child)};
      descend(map_.childOf(node, level, i), level + 1, child_min);
    }
  }

  // Adds the border pieces the unknown leaf [min, min + cells)^2 shares with free leaves.
  void unknownLeaf(CellKey min, std::int64_t cells) {
    ++stats_.unknown_leaves;
    const double res = map_.resolution();
    const Eigen::AlignedBox2d square = map_.lattice().boxOf(min, cells);
    const Eigen::Vector2d grow = Eigen::Vector2d::Constant(0.5 * res);
    map_.forEachLeafIn(Eigen::AlignedBox2d(square.min() - grow, square.max() + grow), [&](const LeafInfo<N>& leaf) {
      if (leaf.occupancy != Occupancy::Free) return;
      // Overlap of the two squares' closures, in cell edges: a segment when they share a border.
      std::int64_t lo[2], hi[2];
      const std::int64_t umin[2] = {min.x, min.y}, fmin[2] = {leaf.min_key.x, leaf.min_key.y};
      for (int axis = 0; axis < 2; ++axis) {
        lo[axis] = std::max(umin[axis], fmin[axis]);
        hi[axis] = std::min(umin[axis] + cells, fmin[axis] + leaf.cells);
      }
      const bool vertical = lo[0] == hi[0] && hi[1] > lo[1];    // A shared line x = const.
      const bool horizontal = lo[1] == hi[1] && hi[0] > lo[0];
      if (!vertical && !horizontal) return;
      FrontierPiece piece;
      piece.a = map_.lattice().origin() + res * Eigen::Vector2d(static_cast<double>(lo[0]), static_cast<double>(lo[1]));
      piece.b = map_.lattice().origin() + res * Eigen::Vector2d(static_cast<double>(hi[0]), static_cast<double>(hi[1]));
      const int axis = vertical ? 0 : 1;
      piece.into_free = Eigen::Vector2d::Zero();
      piece.into_free[axis] = fmin[axis] >= umin[axis] + cells ? 1.0 : -1.0;
      piece.free_leaf = leaf.bounds;
      if (unknown_bounds_ && !unknown_bounds_->contains(piece.midpoint() - 0.5 * res * piece.into_free)) return;
      ends_.push_back({lo[0], lo[1]});
      ends_.push_back({hi[0], hi[1]});
      pieces_.push_back(piece);
      ++stats_.pieces;
    });
  }

 public:
  // The lattice end points of piece i are ends()[2i] and ends()[2i + 1].
  std::vector<std::array<std::int64_t, 2>> ends_;

 private:
  const AdaptiveGrid<N>& map_;
  FrontierStats& stats_;
  std::optional<Eigen::AlignedBox2d> unknown_bounds_;
  std::vector<FrontierPiece> pieces_;
};

inline std::size_t findRoot(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace detail

// The frontier regions of 'map', longest first. With options.from set, each region's goal is
// planned to from there (PlanOptions with options.radius) and 'reachable' tells the outcome.
template <int N>
[[nodiscard]] std::vector<FrontierRegion> findFrontiers(const AdaptiveGrid<N>& map,
                                                        const FrontierOptions& options = FrontierOptions(),
                                                        FrontierStats* stats_out = nullptr) {
  FrontierStats stats;
  detail::FrontierFinder<N> finder(map, stats, options.unknown_bounds);
  std::vector<FrontierPiece> pieces = finder.pieces();
  // Regions: pieces joined through shared end points.
  std::vector<std::size_t> parent(pieces.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  std::unordered_map<CellKey, std::size_t, CellKeyHash> first_at;
  for (std::size_t i = 0; i < finder.ends_.size(); ++i) {
    const CellKey end{static_cast<std::int32_t>(finder.ends_[i][0]), static_cast<std::int32_t>(finder.ends_[i][1])};
    const auto [it, inserted] = first_at.try_emplace(end, i / 2);
    if (!inserted) parent[detail::findRoot(parent, i / 2)] = detail::findRoot(parent, it->second);
  }
  std::unordered_map<std::size_t, std::size_t> region_of;
  std::vector<FrontierRegion> regions;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const std::size_t root = detail::findRoot(parent, i);
    const auto [it, inserted] = region_of.try_emplace(root, regions.size());
    if (inserted) regions.emplace_back();
    regions[it->second].pieces.push_back(pieces[i]);
  }
  const Clearance<N> clearance(map, ClearanceOptions{options.radius, false});
  const double res = map.resolution();
  std::vector<FrontierRegion> kept;
  for (FrontierRegion& region : regions) {
    Eigen::Vector2d weighted = Eigen::Vector2d::Zero();
    for (const FrontierPiece& piece : region.pieces) {
      region.length_m += piece.length();
      weighted += piece.length() * piece.midpoint();
      region.bounds.extend(piece.a);
      region.bounds.extend(piece.b);
    }
    if (region.length_m < options.min_length) continue;
    region.cells = static_cast<std::size_t>(std::llround(region.length_m / res));
    region.centroid = weighted / region.length_m;
    // Goal candidates: just inside the free leaf of each piece, nearest the centroid first.
    struct Candidate {
      double distance;
      Eigen::Vector2d point;
    };
    std::vector<Candidate> candidates;
    const double back = options.radius + res;
    for (const FrontierPiece& piece : region.pieces) {
      for (const double along : {0.5, 0.25, 0.75}) {
        if (along != 0.5 && piece.length() < 4.0 * back) continue;
        const Eigen::Vector2d p = piece.a + along * (piece.b - piece.a) + back * piece.into_free;
        if (options.goal_bounds && !options.goal_bounds->contains(p)) continue;
        if (map.occupancy(p) != Occupancy::Free || !clearance.pointClear(p)) continue;
        candidates.push_back({(p - region.centroid).norm(), p});
      }
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& x, const Candidate& y) { return x.distance < y.distance; });
    int tries = 0;
    for (const Candidate& candidate : candidates) {
      if (options.from && tries >= options.goal_tries) break;
      const Eigen::Vector2d towards = region.centroid - candidate.point;
      const double heading = towards.norm() > 0.0 ? std::atan2(towards.y(), towards.x()) : 0.0;
      if (!region.has_goal) {
        region.has_goal = true;
        region.goal = Pose2D{candidate.point.x(), candidate.point.y(), heading};
      }
      if (!options.from) break;
      ++tries;
      PlanOptions plan;
      plan.radius = options.radius;
      const PlanResult result = planPath(map, *options.from, candidate.point, plan);
      if (result.ok()) {
        region.reachable = true;
        region.goal = Pose2D{candidate.point.x(), candidate.point.y(), heading};
        region.path_length_m = result.length;
        break;
      }
    }
    kept.push_back(std::move(region));
  }
  std::sort(kept.begin(), kept.end(),
            [](const FrontierRegion& x, const FrontierRegion& y) { return x.length_m > y.length_m; });
  if (stats_out != nullptr) *stats_out = stats;
  return kept;
}

}  // namespace agm::planning
