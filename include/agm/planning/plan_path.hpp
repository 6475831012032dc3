#pragma once
// planPath: A* over a tree's free leaves, with the robot's radius as clearance, then smoothing
// by line of sight.
//
// The search graph is the tree's free space at the tree's own sizes. Each free leaf is a node
// when its whole square is a clear position for the robot (Clearance::squareClear: no blocking
// cell within the radius of it); a free leaf that is not is divided, as if split, into its k x k
// sub-squares, recursively, down to the finest cells, which are nodes when their centres are
// clear. Open space is therefore a few large nodes, and only the rim within the radius of a
// wall is searched cell by cell, as a flat grid would be. Two nodes are neighbours when their
// squares share a border or a corner (at any sizes; found through the tree with
// forEachLeafIn); an edge goes from one node's centre to the midpoint of the shared border and
// on to the other's centre, costs that length, and needs no collision test between two wholly
// clear squares (each half lies inside one of them). Other edges are tested with
// Clearance::segmentClear. The start and goal take the place of their nodes' centres.
//
// planPathToNearest searches towards several goals at once (A* with the distance to the nearest
// goal as its heuristic, which stays admissible and consistent) and stops at the first goal it
// takes from the open list: one search for "the nearest frontier by path", where one search a
// goal would pay for every goal tried, and a search exhausting all the start reaches for each
// one that no path reaches.

#include "agm/core/adaptive_grid.hpp"
#include "agm/core/error.hpp"
#include "agm/planning/clearance.hpp"
#include "agm/planning/smooth_path.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <queue>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace agm::planning {

enum class PlanStatus : std::uint8_t { Found, StartBlocked, GoalBlocked, Unreachable, OutsideMap };

[[nodiscard]] constexpr const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::Found: return "found";
    case PlanStatus::StartBlocked: return "start blocked";
    case PlanStatus::GoalBlocked: return "goal blocked";
    case PlanStatus::Unreachable: return "unreachable";
    default: return "outside the map";
  }
}

// A square of finest cells of a map: its minimum cell and its side in cells.
struct Square {
  CellKey min;
  std::int64_t cells = 1;
  bool operator==(const Square& o) const { return min == o.min && cells == o.cells; }
  bool operator!=(const Square& o) const { return !(*this == o); }
  [[nodiscard]] bool containsKey(CellKey key) const {
    return key.x >= min.x && key.y >= min.y && key.x - min.x < cells && key.y - min.y < cells;
  }
};
struct SquareHash {
  std::size_t operator()(const Square& s) const {
    return CellKeyHash()(s.min) ^ (static_cast<std::size_t>(s.cells) * 0x9e3779b97f4a7c15ull);
  }
};

struct PlanOptions {
  double radius = 0.2;               // The robot's radius, metres: the clearance kept.
  bool unknown_blocks = false;       // Keep the radius from unknown cells too.
  bool smooth = true;                // Smooth the path by line of sight.
  std::size_t max_expansions = 5'000'000;  // Give up (Unreachable) after this many.
  // When > 0, a search from the goal towards the start runs first, for at most this many
  // expansions; if it runs out of nodes the goal lies in a pocket the start is not in, and the
  // answer is Unreachable at the pocket's cost, not at the cost of searching everything the
  // start reaches (an explorer's frontier goals seen through gaps too narrow for the robot).
  // Otherwise the search from the start runs as usual and both searches' nodes are counted.
  // Off by default: the graph's positions depend on the direction a square is entered from,
  // so in a rare tie the two directions could disagree on a path that squeezes past a corner
  // (on the tests' 200 random pairs of generated maps they never do, and agm explore's
  // figures are the same with it to the digit). The probe never runs past max_expansions.
  std::size_t reverse_probe = 0;
  // Keep, when the search from the start runs out of nodes (the goal is unreachable), every node
  // it reached in PlanResult::reached: the start's whole part of the search graph, so a caller
  // with more goals from the same start, on the same map and with the same radius and
  // unknown_blocks, can rule out those outside it without a search each (clearNodeAt). An empty
  // 'reached' says nothing: the goal was found, or blocked, or the reverse probe answered (its
  // pocket is the goal's side), or max_expansions ran out.
  bool keep_reached = false;
};

struct PlanResult {
  PlanStatus status = PlanStatus::Unreachable;
  std::string message;                    // Why, when status is not Found.
  std::vector<Eigen::Vector2d> waypoints; // Start to goal (smoothed when asked).
  std::vector<Eigen::Vector2d> raw;       // The searched path: centres and border midpoints.
  double length = 0.0;                    // Of 'waypoints', metres.
  std::size_t expanded = 0;               // Nodes taken from the open list.
  std::size_t generated = 0;              // Nodes ever put on it.
  std::size_t goal = 0;                   // Which goal of planPathToNearest's it reaches.
  std::vector<Square> reached;            // With PlanOptions::keep_reached (see there).

  [[nodiscard]] bool ok() const { return status == PlanStatus::Found; }
};

namespace detail {

template <int N>
class TreePlanner {
 public:
  TreePlanner(const AdaptiveGrid<N>& map, const PlanOptions& options)
      : map_(map), lattice_(map.lattice()),
        clearance_(map, ClearanceOptions{options.radius + kMargin, options.unknown_blocks}), options_(options) {}

  // The planner keeps this much (metres) more than the radius, so that smoothing, whose corner
  // cuts end where a segment just clears an obstacle, never leaves a segment that a test with
  // the plain radius refuses by a rounding error.
  static constexpr double kMargin = 1e-6;

  // The node holding 'p' when it is a wholly clear square (a goal there is connected exactly as
  // the square is, wherever in it the goal lies), else nothing.
  std::optional<Square> clearNodeAt(const Eigen::Vector2d& p) {
    if (!map_.contains(p) || map_.occupancy(p) != Occupancy::Free) return std::nullopt;
    const Square s = squareAt(p);
    if (!squareClear(s)) return std::nullopt;
    return s;
  }

  // A path to the goal of 'goals' the search reaches first. Goals outside the map or blocked
  // are passed over; when all are, the first one's reason is the answer (a start outside the
  // map comes first, then no goal inside it, then a blocked start, then no goal clear).
  PlanResult run(const Eigen::Vector2d& start, const std::vector<Eigen::Vector2d>& goals) {
    PlanResult result;
    const auto outside = [&](const std::string& what, const Eigen::Vector2d& p) {
      result.status = PlanStatus::OutsideMap;
      result.message = what + " " + Lattice::toString(p) + " is outside the map " +
                       Lattice::toString(map_.bounds().min()) + " .. " + Lattice::toString(map_.bounds().max());
      return result;
    };
    if (!map_.contains(start)) return outside("start", start);
    const auto inside = std::find_if(goals.begin(), goals.end(), [&](const Eigen::Vector2d& g) { return map_.contains(g); });
    if (inside == goals.end()) return outside("goal", goals.empty() ? start : goals.front());
    if (const std::string why = blockedWhy(start); !why.empty()) {
      result.status = PlanStatus::StartBlocked;
      result.message = "start " + Lattice::toString(start) + " " + why;
      return result;
    }
    std::string first_blocked;
    std::vector<std::size_t> usable;
    for (std::size_t i = 0; i < goals.size(); ++i) {
      if (!map_.contains(goals[i])) continue;
      const std::string why = blockedWhy(goals[i]);
      if (why.empty()) {
        usable.push_back(i);
      } else if (first_blocked.empty()) {
        first_blocked = "goal " + Lattice::toString(goals[i]) + " " + why;
      }
    }
    if (usable.empty()) {
      result.status = PlanStatus::GoalBlocked;
      result.message = first_blocked;
      return result;
    }
    start_ = start;
    const Square start_square = squareAt(start);
    for (const std::size_t i : usable) {
      const Square square = squareAt(goals[i]);
      // Goals in one node: the one nearest the start in a straight line stands for them all (a
      // node has one position; in the start's own node, that is the nearest by any path).
      const auto [it, inserted] = goal_of_square_.try_emplace(square, static_cast<int>(goals_.size()));
      if (inserted) {
        goals_.push_back(Goal{square, goals[i], i});
      } else if ((goals[i] - start).norm() < (goals_[static_cast<std::size_t>(it->second)].point - start).norm()) {
        goals_[static_cast<std::size_t>(it->second)] = Goal{square, goals[i], i};
      }
    }
    start_sq_ = start_square;
    // A goal in the start's own node is reached in a straight line when that is clear: it is
    // the answer unless another goal is nearer in a straight line, which a search bounded by its
    // distance then has to rule out. Either way that goal leaves the search (the start's record
    // is no goal): when the straight line is not clear (a finest cell whose corner it grazes),
    // a search could only "reach" it by standing still.
    std::optional<PlanResult> here;
    if (const auto same = goal_of_square_.find(start_sq_); same != goal_of_square_.end()) {
      const Goal goal = goals_[static_cast<std::size_t>(same->second)];
      const double d = (goal.point - start).norm();
      if (clearance_.segmentClear(start, goal.point)) {
        here.emplace();
        here->status = PlanStatus::Found;
        here->raw = {start, goal.point};
        here->waypoints = here->raw;
        here->length = d;
        here->goal = goal.index;
        const bool nearest = std::all_of(goals_.begin(), goals_.end(), [&](const Goal& other) {
          return !((other.point - start).norm() < d);
        });
        if (nearest) return *here;
      }
      goals_.erase(goals_.begin() + same->second);
      goal_of_square_.clear();
      for (std::size_t i = 0; i < goals_.size(); ++i) goal_of_square_.emplace(goals_[i].square, static_cast<int>(i));
    }
    if (here) {
      bound_ = here->length;
      search(result);
      if (result.ok() && pathLength(result.raw) < here->length) return result;
      here->expanded = result.expanded;
      here->generated = result.generated;
      return *here;
    }
    if (!goals_.empty()) search(result);
    if (result.status == PlanStatus::Unreachable && result.message.empty()) {
      result.message = "no collision-free path from " + Lattice::toString(start_) + " to " +
                       (goals.size() == 1 ? Lattice::toString(goals.front())
                                          : "any of " + std::to_string(goals.size()) + " goals") +
                       " through free space";
    }
    return result;
  }

 private:
  struct Goal {
    Square square;
    Eigen::Vector2d point;
    std::size_t index = 0;  // In the caller's list.
  };

  struct Record {
    Square square;
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    Eigen::Vector2d via = Eigen::Vector2d::Zero();  // The border point on the way from the parent.
    double g = 0.0;
    int parent = -1;
    int goal = -1;        // Index in goals_ when the square is a goal's.
    bool clear = false;   // The whole square is a clear position.
    bool closed = false;
    bool lazy = false;    // The parent is not a neighbour: the straight segment is unchecked.
  };

  // Empty when a robot may stand at 'p' (checked: inside the map), else why not.
  std::string blockedWhy(const Eigen::Vector2d& p) const {
    const Occupancy kind = map_.occupancy(p);
    if (kind != Occupancy::Free) return std::string("lies in ") + agm::toString(kind) + " space";
    if (!clearance_.pointClear(p)) {
      return "is within the robot's radius " + shortestNumber(options_.radius) + " m of a blocking cell";
    }
    return {};
  }

  [[nodiscard]] Eigen::Vector2d centreOf(const Square& s) const {
    return lattice_.cornerOf(s.min) +
           Eigen::Vector2d::Constant(0.5 * lattice_.resolution() * static_cast<double>(s.cells));
  }
  [[nodiscard]] Eigen::AlignedBox2d boxOf(const Square& s) const { return lattice_.boxOf(s.min, s.cells); }

  bool squareClear(const Square& s) {
    auto [it, inserted] = square_clear_.try_emplace(s, false);
    if (inserted) it->second = clearance_.squareClear(boxOf(s));
    return it->second;
  }
  bool centreClear(const Square& s) {
    auto [it, inserted] = centre_clear_.try_emplace(s, false);
    if (inserted) it->second = clearance_.pointClear(centreOf(s));
    return it->second;
  }

  // Calls emit(square, wholly_clear) for the graph nodes inside the free leaf square 'leaf'
  // that overlap the key range [lo, hi] (inclusive).
  template <class Emit>
  void decompose(const Square& q, CellKey lo, CellKey hi, Emit& emit) {
    if (q.min.x > hi.x || q.min.y > hi.y || q.min.x + q.cells - 1 < lo.x || q.min.y + q.cells - 1 < lo.y) return;
    if (squareClear(q)) {
      emit(q, true);
      return;
    }
    if (q.cells == 1) {
      if (q == start_sq_ || goal_of_square_.count(q) != 0 || centreClear(q)) emit(q, false);
      return;
    }
    const std::int64_t child = q.cells / AdaptiveGrid<N>::kSide;
    for (int i = 0; i < N; ++i) {
      const Square c{CellKey{static_cast<std::int32_t>(q.min.x + (i % AdaptiveGrid<N>::kSide) * child),
                             static_cast<std::int32_t>(q.min.y + (i / AdaptiveGrid<N>::kSide) * child)},
                     child};
      decompose(c, lo, hi, emit);
    }
  }

  // Calls emit(square, wholly_clear) for every graph node overlapping the keys [lo, hi].
  template <class Emit>
  void nodesIn(CellKey lo, CellKey hi, Emit&& emit) {
    const double shrink = 0.25 * lattice_.resolution();
    Eigen::AlignedBox2d box(lattice_.cornerOf(lo), lattice_.cornerOf(CellKey{hi.x + 1, hi.y + 1}));
    box.min() += Eigen::Vector2d::Constant(shrink);
    box.max() -= Eigen::Vector2d::Constant(shrink);
    leaves_.clear();
    map_.forEachLeafIn(box, [&](const LeafInfo<N>& leaf) {
      if (leaf.occupancy == Occupancy::Free) leaves_.push_back(Square{leaf.min_key, leaf.cells});
    });
    for (const Square& leaf : leaves_) decompose(leaf, lo, hi, emit);
  }

  // The node square holding 'p' (a free point), or its finest cell when no node holds it.
  // Called before the start's square is set; the squares of goals placed before are special by
  // then, which makes more finest cells nodes but never changes the node that holds 'p'.
  Square squareAt(const Eigen::Vector2d& p) {
    const CellKey key = lattice_.keyAt(p);
    Square found{key, 1};
    nodesIn(key, key, [&](const Square& s, bool) {
      if (s.containsKey(key)) found = s;
    });
    return found;
  }

  int recordOf(const Square& s, bool clear) {
    auto [it, inserted] = index_.try_emplace(s, static_cast<int>(records_.size()));
    if (inserted) {
      Record r;
      r.square = s;
      const auto goal = goal_of_square_.find(s);
      r.goal = goal == goal_of_square_.end() ? -1 : goal->second;
      r.position = s == start_sq_ ? start_ : r.goal >= 0 ? goals_[static_cast<std::size_t>(r.goal)].point : centreOf(s);
      r.g = std::numeric_limits<double>::infinity();
      r.clear = clear;
      records_.push_back(r);
    }
    return it->second;
  }

  // The midpoint of the border (or the corner) squares 'a' and 'b' share.
  [[nodiscard]] Eigen::Vector2d sharedPoint(const Square& a, const Square& b) const {
    Eigen::Vector2d mid;
    for (int axis = 0; axis < 2; ++axis) {
      const std::int64_t amin = axis == 0 ? a.min.x : a.min.y;
      const std::int64_t bmin = axis == 0 ? b.min.x : b.min.y;
      const double lo = static_cast<double>(std::max(amin, bmin));
      const double hi = static_cast<double>(std::min(amin + a.cells, bmin + b.cells));
      mid[axis] = lattice_.origin()[axis] + lattice_.resolution() * 0.5 * (lo + hi);
    }
    return mid;
  }

  // The edge from node 'a' to its neighbour 'b': whether it is clear, its length, and the
  // point it passes on the way (the shared border's midpoint, or the straight segment's when
  // the straight line between their positions is clear).
  struct Edge {
    bool clear = false;
    double length = 0.0;
    Eigen::Vector2d via = Eigen::Vector2d::Zero();
  };
  Edge edge(const Record& a, const Record& b) {
    Edge e;
    e.via = sharedPoint(a.square, b.square);
    // Into a goal, with several goals, the straight segment when it is clear: which goal is
    // nearest is decided on these costs, and the border's midpoint can add much to a short one
    // (the tests' short paths: up to 1.67x the nearest without this, 1.08x with it).
    const bool straight_first = (a.goal >= 0 || b.goal >= 0) && severalGoals();
    if (a.clear && b.clear && !straight_first) {  // Each half lies inside one wholly clear square.
      e.clear = true;
      e.length = (e.via - a.position).norm() + (b.position - e.via).norm();
      return e;
    }
    if (clearance_.segmentClear(a.position, b.position)) {
      e.clear = true;
      e.via = 0.5 * (a.position + b.position);
      e.length = (b.position - a.position).norm();
      return e;
    }
    e.clear = clearance_.segmentClear(a.position, e.via) && clearance_.segmentClear(e.via, b.position);
    e.length = (e.via - a.position).norm() + (b.position - e.via).norm();
    return e;
  }

  // Whether the search chooses among goal nodes. Two refinements of Lazy Theta* apply only then
  // (edges into a goal straight where clear, and a goal requeued when its line of sight fails):
  // with one goal node the search is planPath's as it always was, and agm explore's figures
  // with it.
  [[nodiscard]] bool severalGoals() const { return goals_.size() > 1; }

  // The heuristic: the straight distance from 'p' to the nearest goal.
  [[nodiscard]] double toNearestGoal(const Eigen::Vector2d& p) const {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Goal& goal : goals_) nearest = std::min(nearest, (p - goal.point).norm());
    return nearest;
  }

  // A* with lazy line-of-sight parents (Lazy Theta*, Nash, Koenig and Tovey 2010): a node
  // reached from 'current' takes current's parent as its own when that is shorter, and the
  // straight segment from that parent is checked only when the node is expanded; if it is
  // blocked the node falls back to its best expanded neighbour over a checked edge.
  void search(PlanResult& result) {
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    const int s = recordOf(start_sq_, squareClear(start_sq_));
    records_[static_cast<std::size_t>(s)].g = 0.0;
    open.emplace(toNearestGoal(start_), s);
    result.generated = 1;
    std::vector<std::pair<Square, bool>> neighbours;
    std::vector<int> neighbour_index;
    while (!open.empty()) {
      const auto [f, index] = open.top();
      open.pop();
      if (!(f < bound_)) break;  // No goal nearer than the bound is left (the heuristic is consistent).
      if (records_[static_cast<std::size_t>(index)].closed) continue;
      records_[static_cast<std::size_t>(index)].closed = true;
      ++result.expanded;
      const Square sq = records_[static_cast<std::size_t>(index)].square;
      neighbours.clear();
      nodesIn(CellKey{sq.min.x - 1, sq.min.y - 1},
              CellKey{static_cast<std::int32_t>(sq.min.x + sq.cells), static_cast<std::int32_t>(sq.min.y + sq.cells)},
              [&](const Square& n, bool n_clear) {
                if (n != sq) neighbours.emplace_back(n, n_clear);
              });
      neighbour_index.clear();
      for (const auto& [n, n_clear] : neighbours) neighbour_index.push_back(recordOf(n, n_clear));
      Record* current = &records_[static_cast<std::size_t>(index)];
      if (current->lazy) {  // Check the line of sight assumed when it was reached.
        const Record& parent = records_[static_cast<std::size_t>(current->parent)];
        if (!clearance_.segmentClear(parent.position, current->position)) {
          current->g = std::numeric_limits<double>::infinity();
          current->parent = -1;
          for (const int ni : neighbour_index) {
            const Record& n = records_[static_cast<std::size_t>(ni)];
            if (!n.closed || !(n.g < current->g)) continue;
            Edge e;
            Eigen::Vector2d position = current->position;
            if (current->clear && current->goal < 0) {
              position = e.via = sharedPoint(n.square, current->square);
              e.length = (position - n.position).norm();
              e.clear = n.clear || clearance_.segmentClear(n.position, position);
            } else {
              e = edge(n, *current);
            }
            if (e.clear && n.g + e.length < current->g) {
              current->g = n.g + e.length;
              current->parent = ni;
              current->via = e.via;
              current->position = position;
            }
          }
          current->lazy = false;
          if (current->parent < 0) {  // Not reachable this way after all.
            current->closed = false;
            --result.expanded;
            continue;
          }
          // A goal whose assumed line of sight was blocked now costs more than it was queued
          // at: with several goals it goes back on the open list, so that a goal nearer by the
          // corrected cost comes first (with one, the search finishes on it: severalGoals).
          if (current->goal >= 0 && severalGoals()) {
            current->closed = false;
            --result.expanded;
            open.emplace(current->g, index);
            continue;
          }
        }
      }
      if (current->goal >= 0) {
        result.goal = goals_[static_cast<std::size_t>(current->goal)].index;
        finish(result, index);
        return;
      }
      if (result.expanded >= options_.max_expansions) break;
      for (const int ni : neighbour_index) {
        current = &records_[static_cast<std::size_t>(index)];
        Record& next = records_[static_cast<std::size_t>(ni)];
        if (next.closed) continue;
        const Eigen::Vector2d shared = sharedPoint(current->square, next.square);
        // A wholly clear square is entered where the path crosses into it: its position is
        // that border point, so a path across a large square costs its true straight length.
        const bool entered = next.clear && next.goal < 0;
        const Eigen::Vector2d position = entered ? shared : next.position;
        const double straight = (position - current->position).norm();
        if (!(current->g + straight < next.g)) continue;  // Not even the best case improves it.
        Edge e;
        if (entered) {
          e.via = shared;
          e.length = straight;
          e.clear = current->clear || clearance_.segmentClear(current->position, shared);
        } else {
          e = edge(*current, next);
        }
        if (!e.clear) continue;
        double g = current->g + e.length;
        int parent = index;
        bool lazy = false;
        if (current->parent >= 0) {
          const Record& grand = records_[static_cast<std::size_t>(current->parent)];
          const double through = grand.g + (position - grand.position).norm();
          if (through < g) {
            g = through;
            parent = current->parent;
            lazy = true;
          }
        }
        if (!(g < next.g)) continue;
        next.g = g;
        next.parent = parent;
        next.via = e.via;
        next.lazy = lazy;
        next.position = position;
        open.emplace(g + toNearestGoal(position), ni);
        ++result.generated;
      }
    }
    result.status = PlanStatus::Unreachable;
    if (result.expanded >= options_.max_expansions) {
      result.message = "no path found within " + std::to_string(options_.max_expansions) + " expansions";
    } else if (options_.keep_reached && open.empty()) {  // All the start's side (not a bound's stop).
      for (const Record& r : records_) {
        if (r.closed) result.reached.push_back(r.square);
      }
    }
  }

  void finish(PlanResult& result, int goal_index) {
    std::vector<Eigen::Vector2d> reversed;
    for (int i = goal_index; i >= 0; i = records_[static_cast<std::size_t>(i)].parent) {
      const Record& r = records_[static_cast<std::size_t>(i)];
      reversed.push_back(r.position);
      if (r.parent >= 0 && !r.lazy && r.via != r.position) reversed.push_back(r.via);
    }
    result.raw.assign(reversed.rbegin(), reversed.rend());
    result.status = PlanStatus::Found;
    result.waypoints = options_.smooth
                           ? smoothPath(result.raw, [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
                               return clearance_.segmentClear(a, b);
                             })
                           : result.raw;
    result.length = pathLength(result.waypoints);
  }

  const AdaptiveGrid<N>& map_;
  const Lattice& lattice_;
  Clearance<N> clearance_;
  PlanOptions options_;
  Eigen::Vector2d start_ = Eigen::Vector2d::Zero();
  Square start_sq_{CellKey{0, 0}, 0};
  std::vector<Goal> goals_;
  std::unordered_map<Square, int, SquareHash> goal_of_square_;
  double bound_ = std::numeric_limits<double>::infinity();  // Only goals nearer by the search's cost.
  std::unordered_map<Square, bool, SquareHash> square_clear_, centre_clear_;
  std::unordered_map<Square, int, SquareHash> index_;
  std::vector<Record> records_;
  std::vector<Square> leaves_;
};

}  // namespace detail

// A collision-free path for a disc of radius options.radius from 'start' to 'goal' on 'map',
// or the reason there is none: a point outside the map (OutsideMap), a start or goal that is
// not free or is within the radius of a blocking cell (StartBlocked, GoalBlocked), or no path
// through the free leaves (Unreachable).
template <int N>
[[nodiscard]] PlanResult planPath(const AdaptiveGrid<N>& map, const Eigen::Vector2d& start,
                                  const Eigen::Vector2d& goal, const PlanOptions& options = PlanOptions()) {
  std::size_t probed = 0, probe_generated = 0;
  if (options.reverse_probe > 0) {
    PlanOptions probe = options;
    probe.max_expansions = std::min(options.reverse_probe, options.max_expansions);
    probe.smooth = false;
    probe.keep_reached = false;  // The pocket found is the goal's side, not the start's.
    detail::TreePlanner<N> reverse(map, probe);
    PlanResult back = reverse.run(goal, {start});
    probed = back.expanded;
    probe_generated = back.generated;
    if (back.status == PlanStatus::Unreachable && back.expanded < probe.max_expansions) {
      back.message = "no collision-free path from " + Lattice::toString(start) + " to " +
                     Lattice::toString(goal) + " through free space (the goal's side closes after " +
                     std::to_string(back.expanded) + " nodes)";
      return back;
    }
  }
  detail::TreePlanner<N> planner(map, options);
  PlanResult result = planner.run(start, {goal});
  result.expanded += probed;
  result.generated += probe_generated;
  return result;
}

// The node of planPath's search graph (for 'options'' radius and unknown_blocks) that holds 'p',
// when that node is a wholly clear square, else nothing (then only a search can tell). A goal at
// 'p' is reachable exactly when this square is among the PlanResult::reached of a failed search
// from the same start on the same map with the same radius and unknown_blocks
// (PlanOptions::keep_reached).
template <int N>
[[nodiscard]] std::optional<Square> clearNodeAt(const AdaptiveGrid<N>& map, const Eigen::Vector2d& p,
                                                const PlanOptions& options) {
  return detail::TreePlanner<N>(map, options).clearNodeAt(p);
}

// The path from 'start' to whichever of 'goals' is nearest by the search's path cost (before
// smoothing), in one search; PlanResult::goal says which. Goals outside the map or blocked are
// passed over (the answer is OutsideMap or GoalBlocked only when every goal is); of goals in one
// node of the search, the one nearest the start in a straight line is the one reached (within a
// wholly clear square, so at most the square's size off; a goal's node is a dead end of fixed
// position, so a path that would cross another goal's large square goes round it, again at most
// that square's size longer). Unreachable when no path reaches any
// (or there is no goal).
// With one goal this is planPath (its reverse_probe included); with more, reverse_probe is not
// used: a probe from each goal would cost more than the search it might save.
template <int N>
[[nodiscard]] PlanResult planPathToNearest(const AdaptiveGrid<N>& map, const Eigen::Vector2d& start,
                                           const std::vector<Eigen::Vector2d>& goals,
                                           const PlanOptions& options = PlanOptions()) {
  if (goals.size() == 1) return planPath(map, start, goals.front(), options);
  if (goals.empty()) {
    PlanResult none;
    none.message = "no goal to plan to";
    return none;
  }
  detail::TreePlanner<N> planner(map, options);
  return planner.run(start, goals);
}

}  // namespace agm::planning
