#pragma once
// Scan-to-map matching: given the map so far, a scan and a pose guess, the pose in a window
// around the guess that best explains the scan.
//
// Two stages, as real-time SLAM front ends do:
// 1. A correlative search over (x, y, heading) with branch and bound (Cartographer's
//    fast_correlative_scan_matcher_2d.cc). The scan's neighbourhood is read once from the map's
//    leaves (a tree hands over whole leaves, so a large free leaf fills its cells at once) into
//    a window of finest cells, and max-pooled into a pyramid whose level h holds, for each cell,
//    the largest value in the 2^h x 2^h block above and to the right of it. A candidate that
//    stands for a 2^h x 2^h block of translations is scored on level h, an upper bound of
//    every translation below it, so whole blocks are dropped when their bound cannot beat the
//    best full-resolution score found so far. The result is the exact best of the discrete
//    search (searchExhaustive() is the brute-force reference it must agree with).
// 2. A Gauss-Newton refinement on the bilinearly interpolated cell value (Hector SLAM's
//    scan matcher), from the search's best, to sub-cell accuracy.
// 3. Degeneracy: where the scan does not constrain the pose (along an aisle whose ends the
//    lidar does not see), the correction's component in that direction is dropped and the
//    prediction kept there ("solution remapping", Zhang, Kaess and Singh, ICRA 2016): the
//    eigenvectors of the scan's information (the mean of J J^T over its points, at the
//    refined pose) whose eigenvalue is below MatchOptions::min_information. Without it the
//    small slopes a real map has along an aisle (the last scans' own pattern of hits on a
//    wall it grazes) move the pose anywhere along it: office50 with the paper's Q slid 4.3 m
//    in six metres of corridor.
//
// Scoring: a scan point scores the value of the cell it lands in: by default its occupancy
// evidence, max(0, 2p - 1) for occupancy probability p (MatchValue::Evidence), so a point on
// a free cell scores no more than one on an unknown cell and only walls attract; or p itself
// (MatchValue::Probability). A cell never observed scores MatchOptions::unknown_value. The
// score of a pose is the mean over the scan's returns, in [0, 1].
//
// Works on any map with lattice(), logOdds(CellKey) and rules() (AdaptiveGrid<N>, UniformGrid);
// maps with forEachLeafIn(box, visitor) are read leaf by leaf.

#include "agm/core/cell_key.hpp"
#include "agm/core/angle.hpp"
#include "agm/core/error.hpp"
#include "agm/core/lattice.hpp"
#include "agm/core/log_odds.hpp"
#include "agm/matching/point_map.hpp"
#include "agm/sensor/laser_scan.hpp"
#include "agm/sensor/pose2d.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace agm {

// What a scan point scores in an observed cell of occupancy probability p.
enum class MatchValue : std::uint8_t {
  Evidence,     // max(0, 2p - 1): free cells score as little as unknown ones.
  Probability,  // p.
};

// The value by its name, "evidence" or "probability" (the CLI's --match-score, Python's score=).
[[nodiscard]] inline std::optional<MatchValue> matchValueNamed(std::string_view name) {
  if (name == "evidence") return MatchValue::Evidence;
  if (name == "probability") return MatchValue::Probability;
  return std::nullopt;
}

struct MatchOptions {
  // Half-widths of the search window around the guess: metres, and radians.
  double linear_window = 0.3;
  double angular_window = radians(10.0);
  // Heading step, radians. 0: the step that moves the scan's farthest return by at most one
  // cell, acos(1 - res^2 / (2 r^2)) (Cartographer's rule).
  double angular_step = 0.0;
  // Pyramid levels above the finest cells; -1: enough that one top candidate covers the
  // linear window (at most 6).
  int max_height = -1;
  // What a scan point scores in an observed cell, and in a cell never observed.
  MatchValue value = MatchValue::Evidence;
  double unknown_value = 0.0;
  // A search result scoring below this is "not found" (the guess is returned).
  double min_score = 0.0;
  // A prior on the guess: the score of a candidate loses translation_penalty * d^2 (d its
  // offset from the guess, metres) and rotation_penalty * a^2 (a radians), so where the scan
  // leaves a direction unconstrained (a long corridor) the search keeps the prediction rather
  // than picking any offset along it. The refinement carries the same prior. 0 turns it off.
  double translation_penalty = 0.5;
  double rotation_penalty = 2.0;
  // Returns used: beams are taken at a stride so at most this many remain (0: all).
  std::size_t max_points = 0;
  // Refinement: Gauss-Newton iterations, and its stopping rule (a step smaller than both).
  bool refine = true;
  int max_iterations = 20;
  double stop_translation = 1e-4;  // metres
  double stop_rotation = 1e-5;     // radians
  // Degeneracy (the file comment): directions whose information is below this keep the
  // prediction. The information is the mean over the scan's points of J J^T, J the gradient
  // of a point's value with respect to the pose in cells (a heading change in cells of motion
  // at the points' RMS range), so it does not depend on the cell size. With evidence scores,
  // office50's scans (the paper's Q) measured 0.025 to 0.05 in their least constrained
  // direction in rooms, 0.003 to 0.009 in a corridor whose ends the lidar did not see. 0 turns
  // it off (the refined pose is returned as it is).
  double min_information = 0.015;
  // PoseTracker's second refinement, against the points of the scans it has tracked
  // (point_map.hpp); matchScan itself has no such points and ignores this.
  PointRefineOptions points;
  // PoseTracker only (matchScan ignores it): once matches have kept a direction (an aisle whose
  // ends the lidar does not see), the prediction along it is the odometry's, off by a random
  // walk of the path so driven, and the first scan that sees the aisle's end again must be
  // searched wide enough to take that back. The tracker's window is then
  // kept_window_growth * sqrt(d) (d: the metres tracked since the last match that kept no
  // direction) where that is wider than linear_window, and at most max_linear_window. 0.3 m per
  // square-root metre is three standard deviations of the paper's Q (0.1). On office50's
  // `--seed 101` with the paper's Q an aisle left the tracked pose 0.6 m off in x, beyond the
  // 0.3 m window where its end came into view; with the widening the match at the end of another
  // aisle, 2.8 m kept, took 0.44 m of it back (0.53 -> 0.17 m RMS for the tour). On logs thinned
  // to a scan a metre it can cost (Killian Court 23.4 -> 28.9 m: docs/matching/README.md).
  // 0 turns it off.
  double kept_window_growth = 0.3;
  double max_linear_window = 2.0;
};

// The first option of 'options' out of range, as "linear_window: expected a finite number >= 0,
// got nan"; empty when all are valid. The angular window is at most pi (a half-turn each way
// is every heading), the pyramid at most 8 levels (the automatic rule takes at most 6), the
// refinement at most 1000 iterations.
inline std::string matchOptionsProblem(const MatchOptions& options) {
  const auto shown = [](double v) { return shortestNumber(v); };
  const std::pair<const char*, double> non_negative[] = {
      {"linear_window", options.linear_window},
      {"angular_step", options.angular_step},
      {"translation_penalty", options.translation_penalty},
      {"rotation_penalty", options.rotation_penalty},
      {"stop_translation", options.stop_translation},
      {"stop_rotation", options.stop_rotation},
      {"min_information", options.min_information},
      {"kept_window_growth", options.kept_window_growth},
      {"max_linear_window", options.max_linear_window}};
  if (std::string problem = firstRefused(non_negative, [](double v) { return v >= 0.0 && std::isfinite(v); },
                                                  "a finite number >= 0");
      !problem.empty()) {
    return problem;
  }
  if (!(options.angular_window >= 0.0 && options.angular_window <= kPi)) {
    return "angular_window: expected 0 to pi radians, got " + shown(options.angular_window);
  }
  if (!(options.unknown_value >= 0.0 && options.unknown_value <= 1.0)) {
    return "unknown_value: expected a score in [0, 1], got " + shown(options.unknown_value);
  }
  if (!std::isfinite(options.min_score)) return "min_score: expected a finite score, got " + shown(options.min_score);
  if (options.max_height < -1 || options.max_height > 8) {
    return "max_height: expected -1 (automatic) to 8 levels, got " + std::to_string(options.max_height);
  }
  if (options.max_iterations < 0 || options.max_iterations > 1000) {
    return "max_iterations: expected 0 to 1000, got " + std::to_string(options.max_iterations);
  }
  return {};
}

// The most the options may ask of a match, checked before anything is allocated: the linear
// window in cells of the map each way (2048: 102.4 m at 5 cm; the tracker widens to at most
// 2 m), and the headings times the scan's returns (2^25 rotated returns, 256 MiB).
inline constexpr int kMaxLinearWindowCells = 2048;
inline constexpr double kMaxRotatedPoints = double(std::int64_t{1} << 25);

struct MatchResult {
  Pose2D pose;                 // The matched pose (the guess when !found).
  bool found = false;          // Whether the search scored at least min_score.
  double score = 0.0;          // The search's best score, in [0, 1].
  double refined_score = 0.0;  // Mean interpolated value at 'pose' after refinement.
  int iterations = 0;          // Gauss-Newton iterations run.
  std::size_t candidates = 0;  // Candidates scored by the search (all levels).
  std::size_t points = 0;      // Scan returns used.
  double angular_step = 0.0;   // The heading step searched, radians.
  // The scan's information at 'pose' (eigenvalues, ascending; see min_information), and how
  // many of its directions kept the prediction.
  std::array<double, 3> information{};
  int degenerate_directions = 0;
};

// The search's discretisation and its best: heading index, and translation in cells.
struct SearchBest {
  int angle = 0;  // In [-angles, angles]; the heading is guess.theta + angle * step.
  int dx = 0;     // In [-linear_cells, linear_cells].
  int dy = 0;
  double score = -1.0;
  std::size_t candidates = 0;
};

namespace detail {

struct AnyLeafVisitor {
  template <class Leaf>
  void operator()(const Leaf&) const {}
};
template <class Map, class = void>
struct HasLeafVisit : std::false_type {};
template <class Map>
struct HasLeafVisit<Map, std::void_t<decltype(std::declval<const Map&>().forEachLeafIn(
                             std::declval<Eigen::AlignedBox2d>(), AnyLeafVisitor()))>>
    : std::true_type {};

}  // namespace detail

// What a scan point scores in an observed cell of occupancy probability 'p'.
[[nodiscard]] inline double cellValue(double p, MatchValue value) {
  return value == MatchValue::Evidence ? std::max(0.0, 2.0 * p - 1.0) : p;
}

// One matching problem: the map's values around a guess, their max-pooled pyramid, and the
// scan's points. Build it once per scan; search and refine on it.
class MatchProblem {
 public:
  template <class Map>
  MatchProblem(const Map& map, const std::vector<Eigen::Vector2d>& points, const Pose2D& guess,
               const MatchOptions& options)
      : points_(points), guess_(guess), options_(options), lattice_(map.lattice()) {
    const double res = lattice_.resolution();
    double reach = 0.0;
    double sum_sq = 0.0;
    for (const auto& p : points_) {
      reach = std::max(reach, p.norm());
      sum_sq += p.squaredNorm();
    }
    // Heading changes are weighed as the motion they give at the points' RMS range (at least a
    // cell): the information and the degeneracy check measure them in cells of that motion.
    rms_range_ = std::max(res, std::sqrt(sum_sq / static_cast<double>(std::max<std::size_t>(points_.size(), 1))));
    angular_step_ = options.angular_step > 0.0 ? options.angular_step
                    : reach > res ? std::acos(1.0 - res * res / (2.0 * reach * reach))
                                  : options.angular_window;
    // The options' share of the work, checked in doubles before anything is cast or allocated:
    // the linear window in cells, and the headings times the points (the rotated scans held).
    const double linear_cells = std::ceil(options.linear_window / res - 1e-9);
    if (!(linear_cells <= kMaxLinearWindowCells)) {
      throw Error("matchPoints: MatchOptions::linear_window: expected at most " + std::to_string(kMaxLinearWindowCells) +
                  " cells of the map (" + shortestNumber(kMaxLinearWindowCells * res) + " m at " + shortestNumber(res) +
                  " m), got " + shortestNumber(options.linear_window) + " m");
    }
    const double headings = angular_step_ > 0.0 ? 2.0 * std::floor(options.angular_window / angular_step_ + 1e-9) + 1.0 : 1.0;
    if (!(headings * static_cast<double>(std::max<std::size_t>(points_.size(), 1)) <= kMaxRotatedPoints)) {
      throw Error("matchPoints: " + shortestNumber(headings) + " headings (an angular window of " +
                  shortestNumber(options.angular_window) + " rad in steps of " + shortestNumber(angular_step_) + ") of " +
                  std::to_string(points_.size()) + " returns are more than the 2^25 rotated returns a match holds; "
                  "expected a coarser MatchOptions::angular_step or a narrower angular_window");
    }
    angles_ = static_cast<int>((headings - 1.0) / 2.0);
    linear_cells_ = std::max(0, static_cast<int>(linear_cells));
    height_ = options.max_height;
    if (height_ < 0) {
      height_ = 0;
      while ((1 << height_) < 2 * linear_cells_ + 1 && height_ < 6) ++height_;
    }
    // The window of cells: every point at every candidate, plus a margin of one cell. Its size
    // follows the scan's farthest return (a log's 80 m at 2 cm: 8,200 cells a side, a few
    // hundred MB a pyramid), which the input decides; the options' part is bounded above.
    const double margin = reach + options.linear_window + 2.0 * res;
    const CellKey lo = lattice_.keyAt(guess.position() - Eigen::Vector2d::Constant(margin));
    const CellKey hi = lattice_.keyAt(guess.position() + Eigen::Vector2d::Constant(margin));
    min_ = lo;
    width_ = hi.x - lo.x + 1;
    rows_ = hi.y - lo.y + 1;
    fill(map);
    buildPyramid();
    rotated_.resize(static_cast<std::size_t>(2 * angles_ + 1));
    for (int a = -angles_; a <= angles_; ++a) {
      const double theta = guess.theta + a * angular_step_;
      const double c = std::cos(theta), s = std::sin(theta);
      auto& cells = rotated_[static_cast<std::size_t>(a + angles_)];
      cells.reserve(points_.size());
      for (const auto& p : points_) {
        const Eigen::Vector2d q(guess.x + c * p.x() - s * p.y(), guess.y + s * p.x() + c * p.y());
        const CellKey key = lattice_.keyAt(q);
        cells.push_back({key.x - min_.x, key.y - min_.y});
      }
    }
  }

  [[nodiscard]] int angles() const { return angles_; }
  [[nodiscard]] int linearCells() const { return linear_cells_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] double angularStep() const { return angular_step_; }
  [[nodiscard]] std::size_t pointCount() const { return points_.size(); }

  // The discrete score of heading index 'a' and translation (dx, dy) cells, on pyramid level
  // 'h' (0: the exact score; h > 0: an upper bound of every (dx..dx+2^h-1, dy..dy+2^h-1)).
  // The penalty of MatchOptions is included: for a block, its least value over the block.
  [[nodiscard]] double score(int a, int dx, int dy, int h = 0) const {
    if (points_.empty()) return 0.0;
    const auto& cells = rotated_[static_cast<std::size_t>(a + angles_)];
    const std::vector<float>& level = pyramid_[static_cast<std::size_t>(h)];
    double sum = 0.0;
    for (const auto& c : cells) sum += at(level, c[0] + dx, c[1] + dy);
    return sum / static_cast<double>(points_.size()) - penalty(a, dx, dy, (1 << h) - 1);
  }

  // The prior's least penalty over translations (dx..dx+extra, dy..dy+extra) at heading 'a'.
  [[nodiscard]] double penalty(int a, int dx, int dy, int extra = 0) const {
    const auto nearest = [&](int lo) { return lo > 0 ? lo : lo + extra < 0 ? lo + extra : 0; };
    const double res = lattice_.resolution();
    const double tx = nearest(dx) * res, ty = nearest(dy) * res, r = a * angular_step_;
    return options_.translation_penalty * (tx * tx + ty * ty) + options_.rotation_penalty * r * r;
  }

  [[nodiscard]] Pose2D poseOf(int a, int dx, int dy) const {
    const double res = lattice_.resolution();
    return {guess_.x + dx * res, guess_.y + dy * res,
            Pose2D::normalizeAngle(guess_.theta + a * angular_step_)};
  }

  // Branch and bound over the whole window: the exact best of score(a, dx, dy).
  [[nodiscard]] SearchBest searchBranchAndBound() const {
    SearchBest best;
    best.score = -1.0;
    const int step = 1 << height_;
    std::vector<Candidate> top;
    for (int a = -angles_; a <= angles_; ++a) {
      for (int dx = -linear_cells_; dx <= linear_cells_; dx += step) {
        for (int dy = -linear_cells_; dy <= linear_cells_; dy += step) {
          top.push_back({a, dx, dy, score(a, dx, dy, height_)});
        }
      }
    }
    best.candidates = top.size();
    sortDescending(top);
    descend(top, height_, best);
    return best;
  }

  // The reference: every candidate scored at full resolution; ties go to the first in
  // (angle, dx, dy) order.
  [[nodiscard]] SearchBest searchExhaustive() const {
    SearchBest best;
    for (int a = -angles_; a <= angles_; ++a) {
      for (int dx = -linear_cells_; dx <= linear_cells_; ++dx) {
        for (int dy = -linear_cells_; dy <= linear_cells_; ++dy) {
          const double s = score(a, dx, dy);
          ++best.candidates;
          if (s > best.score) best = {a, dx, dy, s, best.candidates};
        }
      }
    }
    return best;
  }

  // The bilinearly interpolated cell value at 'p' (metres) and its gradient; cell values sit at
  // cell centres.
  [[nodiscard]] double interpolate(const Eigen::Vector2d& p, Eigen::Vector2d* gradient) const {
    const double res = lattice_.resolution();
    const Eigen::Vector2d g = (p - lattice_.origin()) / res - Eigen::Vector2d(0.5, 0.5);
    const double fx = std::floor(g.x()), fy = std::floor(g.y());
    const int x0 = static_cast<int>(fx) - min_.x, y0 = static_cast<int>(fy) - min_.y;
    const double tx = g.x() - fx, ty = g.y() - fy;
    const std::vector<float>& base = pyramid_[0];
    const double v00 = at(base, x0, y0), v10 = at(base, x0 + 1, y0);
    const double v01 = at(base, x0, y0 + 1), v11 = at(base, x0 + 1, y0 + 1);
    if (gradient) {
      *gradient = Eigen::Vector2d(((1 - ty) * (v10 - v00) + ty * (v11 - v01)) / res,
                                  ((1 - tx) * (v01 - v00) + tx * (v11 - v10)) / res);
    }
    return (1 - ty) * ((1 - tx) * v00 + tx * v10) + ty * ((1 - tx) * v01 + tx * v11);
  }

  // The mean interpolated value of the scan at 'pose'.
  [[nodiscard]] double smoothScore(const Pose2D& pose) const {
    if (points_.empty()) return 0.0;
    double sum = 0.0;
    for (const auto& p : points_) sum += interpolate(pose.transform(p), nullptr);
    return sum / static_cast<double>(points_.size());
  }

  // The refinement's cost at 'pose': sum_i (1 - M(T(pose) p_i))^2, plus the prior on the
  // guess scaled by the number of points.
  [[nodiscard]] double cost(const Pose2D& pose) const {
    double sum = 0.0;
    for (const auto& p : points_) sum += std::pow(1.0 - interpolate(pose.transform(p), nullptr), 2);
    const double n = static_cast<double>(points_.size());
    const double dx = pose.x - guess_.x, dy = pose.y - guess_.y;
    const double da = Pose2D::normalizeAngle(pose.theta - guess_.theta);
    return sum + n * (options_.translation_penalty * (dx * dx + dy * dy) + options_.rotation_penalty * da * da);
  }

  // The scan's information at 'pose' (MatchOptions::min_information): J J^T averaged over the
  // points, in cells, with the heading scaled to cells of motion at the points' RMS range.
  [[nodiscard]] Eigen::Matrix3d information(const Pose2D& pose) const {
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    if (points_.empty()) return h;
    const double res = lattice_.resolution();
    const double n = static_cast<double>(points_.size());
    const double c = std::cos(pose.theta), s = std::sin(pose.theta), range = rms_range_;
    for (const auto& p : points_) {
      Eigen::Vector2d grad;
      (void)interpolate(pose.transform(p), &grad);
      const double turn = grad.x() * (-s * p.x() - c * p.y()) + grad.y() * (c * p.x() - s * p.y());
      const Eigen::Vector3d j(grad.x(), grad.y(), turn / range);
      h += j * j.transpose();
    }
    return h * (res * res / n);
  }

  // 'pose' with its offset from the guess kept only along the directions the scan constrains
  // (information at least MatchOptions::min_information; all of them when it is 0); the
  // eigenvalues go to 'eigenvalues' and the count of directions that kept the guess to 'dropped'.
  [[nodiscard]] Pose2D keepGuessWhereUnconstrained(const Pose2D& pose, std::array<double, 3>& eigenvalues,
                                                   int& dropped) const {
    dropped = 0;
    eigenvalues = {0.0, 0.0, 0.0};
    if (points_.empty()) return pose;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(information(pose));
    const double res = lattice_.resolution(), range = rms_range_;
    Eigen::Vector3d offset((pose.x - guess_.x) / res, (pose.y - guess_.y) / res,
                           Pose2D::normalizeAngle(pose.theta - guess_.theta) * range / res);
    for (int i = 0; i < 3; ++i) {
      eigenvalues[static_cast<std::size_t>(i)] = solver.eigenvalues()(i);
      if (options_.min_information > 0.0 && !(solver.eigenvalues()(i) >= options_.min_information)) {
        const Eigen::Vector3d v = solver.eigenvectors().col(i);
        offset -= v.dot(offset) * v;
        ++dropped;
      }
    }
    if (dropped == 0) return pose;
    return {guess_.x + offset.x() * res, guess_.y + offset.y() * res,
            Pose2D::normalizeAngle(guess_.theta + offset.z() * res / range)};
  }

  // Gauss-Newton on cost() from 'start' (Hector SLAM). A step that does not lower the cost is
  // halved (up to four times); the refinement stops when a step is below both thresholds of
  // the stopping rule, after 'max_iterations', or when no halving helps. It never leaves the
  // search window. Returns the pose and the iterations run.
  [[nodiscard]] std::pair<Pose2D, int> refine(const Pose2D& start) const {
    Pose2D pose = start;
    double current = cost(pose);
    int iterations = 0;
    while (iterations < options_.max_iterations) {
      ++iterations;
      Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
      Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
      const double c = std::cos(pose.theta), s = std::sin(pose.theta);
      for (const auto& p : points_) {
        Eigen::Vector2d grad;
        const double value = interpolate(pose.transform(p), &grad);
        const Eigen::Vector3d jacobian(grad.x(), grad.y(),
                                       grad.x() * (-s * p.x() - c * p.y()) +
                                           grad.y() * (c * p.x() - s * p.y()));
        hessian += jacobian * jacobian.transpose();
        rhs += jacobian * (1.0 - value);
      }
      const double n = static_cast<double>(points_.size());
      const Eigen::Vector3d prior(n * options_.translation_penalty, n * options_.translation_penalty,
                                  n * options_.rotation_penalty);
      hessian.diagonal() += prior;
      rhs -= prior.cwiseProduct(Eigen::Vector3d(pose.x - guess_.x, pose.y - guess_.y,
                                                Pose2D::normalizeAngle(pose.theta - guess_.theta)));
      // A small damping keeps the step finite where the map is flat in some direction.
      hessian.diagonal().array() += 1e-9 + 1e-6 * hessian.diagonal().maxCoeff();
      Eigen::Vector3d delta = hessian.ldlt().solve(rhs);
      if (!delta.allFinite()) break;
      bool improved = false;
      for (int halving = 0; halving < 5 && !improved; ++halving, delta *= 0.5) {
        const Pose2D next{pose.x + delta.x(), pose.y + delta.y(),
                          Pose2D::normalizeAngle(pose.theta + delta.z())};
        if (!insideWindow(next)) continue;
        const double next_cost = cost(next);
        if (next_cost < current) {
          pose = next;
          current = next_cost;
          improved = true;
        }
      }
      if (!improved) break;
      if (delta.head<2>().norm() < options_.stop_translation && std::abs(delta.z()) < options_.stop_rotation) break;
    }
    return {pose, iterations};
  }

 private:
  struct Candidate {
    int a, dx, dy;
    double score;
  };

  template <class Map>
  void fill(const Map& map) {
    const std::size_t count = static_cast<std::size_t>(width_) * static_cast<std::size_t>(rows_);
    std::vector<float> base(count, static_cast<float>(options_.unknown_value));
    const auto valueOf = [&](LogOdds v) {
      return v.isUnknown() ? static_cast<float>(options_.unknown_value)
                           : static_cast<float>(cellValue(v.probability(), options_.value));
    };
    if constexpr (detail::HasLeafVisit<Map>::value) {
      const Eigen::AlignedBox2d box = lattice_.boxOf(min_).extend(
          lattice_.boxOf(CellKey{min_.x + width_ - 1, min_.y + rows_ - 1}));
      map.forEachLeafIn(box, [&](const auto& leaf) {
        if (leaf.value.isUnknown()) return;
        const float v = valueOf(leaf.value);
        const std::int64_t x0 = std::max<std::int64_t>(leaf.min_key.x - min_.x, 0);
        const std::int64_t y0 = std::max<std::int64_t>(leaf.min_key.y - min_.y, 0);
        const std::int64_t x1 = std::min<std::int64_t>(leaf.min_key.x - min_.x + leaf.cells, width_);
        const std::int64_t y1 = std::min<std::int64_t>(leaf.min_key.y - min_.y + leaf.cells, rows_);
        for (std::int64_t y = y0; y < y1; ++y) {
          float* row = base.data() + y * width_;
          std::fill(row + x0, row + std::max(x0, x1), v);
        }
      });
    } else {
      for (int y = 0; y < rows_; ++y) {
        for (int x = 0; x < width_; ++x) {
          base[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)] =
              valueOf(map.logOdds(CellKey{min_.x + x, min_.y + y}));
        }
      }
    }
    pyramid_.clear();
    pyramid_.push_back(std::move(base));
  }

  // Level h: each cell the max of level h-1 at (x, y), (x+s, y), (x, y+s), (x+s, y+s),
  // s = 2^(h-1), so it is the max over the 2^h x 2^h block from (x, y).
  void buildPyramid() {
    for (int h = 1; h <= height_; ++h) {
      const std::vector<float>& below = pyramid_.back();
      const int s = 1 << (h - 1);
      std::vector<float> level(below.size());
      for (int y = 0; y < rows_; ++y) {
        for (int x = 0; x < width_; ++x) {
          level[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)] =
              std::max(std::max(at(below, x, y), at(below, x + s, y)),
                       std::max(at(below, x, y + s), at(below, x + s, y + s)));
        }
      }
      pyramid_.push_back(std::move(level));
    }
  }

  [[nodiscard]] float at(const std::vector<float>& level, int x, int y) const {
    if (x < 0 || y < 0 || x >= width_ || y >= rows_) return static_cast<float>(options_.unknown_value);
    return level[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)];
  }

  [[nodiscard]] bool insideWindow(const Pose2D& pose) const {
    const double slack = lattice_.resolution();
    return std::abs(pose.x - guess_.x) <= options_.linear_window + slack &&
           std::abs(pose.y - guess_.y) <= options_.linear_window + slack &&
           std::abs(Pose2D::normalizeAngle(pose.theta - guess_.theta)) <=
               options_.angular_window + angular_step_;
  }

  static void sortDescending(std::vector<Candidate>& candidates) {
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& l, const Candidate& r) { return l.score > r.score; });
  }

  void descend(const std::vector<Candidate>& candidates, int h, SearchBest& best) const {
    for (const Candidate& c : candidates) {
      if (c.score <= best.score) break;  // Sorted: nothing after it can do better.
      if (h == 0) {
        best.angle = c.a;
        best.dx = c.dx;
        best.dy = c.dy;
        best.score = c.score;
        continue;
      }
      const int half = 1 << (h - 1);
      std::vector<Candidate> children;
      children.reserve(4);
      for (int ox = 0; ox <= half; ox += half) {
        for (int oy = 0; oy <= half; oy += half) {
          const int dx = c.dx + ox, dy = c.dy + oy;
          if (dx > linear_cells_ || dy > linear_cells_) continue;
          children.push_back({c.a, dx, dy, score(c.a, dx, dy, h - 1)});
        }
      }
      best.candidates += children.size();
      sortDescending(children);
      descend(children, h - 1, best);
    }
  }

  std::vector<Eigen::Vector2d> points_;
  Pose2D guess_;
  MatchOptions options_;
  Lattice lattice_;
  double angular_step_ = 0.0;
  double rms_range_ = 0.0;  // The points' RMS distance from the scan's origin, at least a cell.
  int angles_ = 0;
  int linear_cells_ = 0;
  int height_ = 0;
  CellKey min_;
  int width_ = 0;
  int rows_ = 0;
  std::vector<std::vector<float>> pyramid_;             // Level h at index h.
  std::vector<std::vector<std::array<int, 2>>> rotated_;  // Per heading: cells, window-relative.
};

// Matches a scan's returns 'points' (the robot's frame, as scanPoints gives them, at most
// options.max_points of them) against 'map' in the window of 'options' around 'guess'. Throws
// agm::Error for a non-finite guess.
template <class Map>
[[nodiscard]] MatchResult matchPoints(const Map& map, const std::vector<Eigen::Vector2d>& points, const Pose2D& guess,
                                      const MatchOptions& options = MatchOptions()) {
  MatchResult result;
  result.pose = guess;
  if (!guess.isFinite()) throw Error("matchPoints: the guess pose is not finite");
  if (const std::string problem = matchOptionsProblem(options); !problem.empty()) {
    throw Error("matchPoints: MatchOptions::" + problem);
  }
  const MatchProblem problem(map, points, guess, options);
  result.points = problem.pointCount();
  result.angular_step = problem.angularStep();
  if (result.points == 0) return result;
  const SearchBest best = problem.searchBranchAndBound();
  result.candidates = best.candidates;
  result.score = best.score;
  if (!(best.score >= options.min_score) || best.score + problem.penalty(best.angle, best.dx, best.dy) <= options.unknown_value) {
    return result;
  }
  result.found = true;
  result.pose = problem.poseOf(best.angle, best.dx, best.dy);
  if (options.refine) {
    const auto [pose, iterations] = problem.refine(result.pose);
    result.pose = pose;
    result.iterations = iterations;
  }
  result.pose = problem.keepGuessWhereUnconstrained(result.pose, result.information, result.degenerate_directions);
  result.refined_score = problem.smoothScore(result.pose);
  return result;
}

// Matches 'scan' against 'map' in the window of 'options' around 'guess' (both poses are the
// robot's; the scan's mounting is applied). Throws agm::Error for a non-finite guess.
template <class Map>
[[nodiscard]] MatchResult matchScan(const Map& map, const LaserScan& scan, const Pose2D& guess,
                                    const MatchOptions& options = MatchOptions()) {
  return matchPoints(map, scanPoints(scan, options.max_points), guess, options);
}

}  // namespace agm
