#pragma once
// The tracker's second refinement: the scan's points fitted to the lines of the points of the
// scans before it (point-to-line Gauss-Newton, as ICP's point-to-plane variant), starting from
// the grid match and held to it by a prior.
//
// Why: the grid match (scan_matcher.hpp) refines on the bilinearly interpolated cell value,
// whose slope is that of a wall blurred over a cell or two, so a match's heading is good to
// 0.05 to 0.09 degrees a scan, about 2.5x what 300 returns of 2 cm noise allow; the tracked
// heading then wanders as a random walk between those steps (Willow Garage: up to 0.66 degrees
// within 50 scans of straight driving). The points themselves are sharper: each voxel of
// PointMap holds the mean of the returns that fell in it, and a scan point is scored by its
// distance from the line through the voxel means around it. The prior keeps what the grid match
// decided where the points do not: along an aisle whose ends the lidar does not see, the
// points' lines constrain nothing along the aisle, and the pose stays at the grid match (which
// the degeneracy check has already held to the odometry there).

#include "agm/core/cell_key.hpp"
#include "agm/core/error.hpp"
#include "agm/core/lattice.hpp"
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
#include <unordered_map>
#include <utility>
#include <vector>

namespace agm {

// A point's line is fitted to the voxels within at most this many of its own (PointMap::lineNear).
inline constexpr int kMaxPointReach = 5;

struct PointRefineOptions {
  bool enabled = true;
  double voxel = 0.05;  // Side of a PointMap voxel, metres.
  // A scan point's line is fitted to the voxel means within this many voxels of its own on each
  // side (1: a 3 x 3 neighbourhood, 15 cm; 2 blurred corners and clutter into the lines and
  // scored worse on every simulated world, 3 worse still on three of the four it was run on).
  int reach = 1;
  double point_sigma = 0.02;        // A return's noise across its line, metres (the lidar's R).
  // The prior's standard deviations about the grid match. 7.5 mm and 0.02 rad: with 5 mm the
  // prior overrode the points on office50 (0.30 m RMS against 0.23 m), with 1 cm Willow Garage
  // drifted to 0.086 m against 0.062 m (the paper's Q, docs/matching/README.md; chosen before
  // lines kept to a wall's side); a tighter heading prior (0.005 rad) split the worlds both ways.
  double prior_sigma_xy = 0.0075;
  double prior_sigma_theta = 0.02;
  int max_iterations = 10;
  double max_residual = 0.15;  // Points farther from their line are not used, metres.
  double huber = 0.04;         // Residuals past this are down-weighted (Huber), metres.
  std::size_t min_points = 20;  // Fewer points on lines: the grid match is kept.
  // A voxel's mean is fixed once it holds this many returns (0: every return counts). Every
  // scan's returns go in at its tracked pose, drift and all, so a mean of every return follows
  // the drift and lends it to the scans after; a fixed mean holds the points where they were
  // first seen, and a robot back in a place it mapped is drawn to what it saw there then. 30
  // returns of the lidar's 2 cm make a mean good to about 4 mm. Off by default: with 30, on five
  // noise draws of each simulated world, the maze's error fell from 0.013-0.051 m to 0.012-0.016
  // m and the TurtleBot3 house's by up to 24 %, but the MIT CSAIL log's rose from 0.078 to 0.085
  // m (0.073 to 0.097 m with loops closed), and with loops closed three of the six worlds' own
  // draws came out worse (docs/matching/README.md).
  std::size_t max_voxel_points = 0;
};

// The first option of 'options' out of range, as "voxel: expected a finite number > 0, got 0";
// empty when all are valid. The voxel is at least 1 mm, the reach at most kMaxPointReach (5)
// voxels (a point's line reads (2 reach + 1)^2 voxels) and the iterations at most 100.
inline std::string pointRefineProblem(const PointRefineOptions& options) {
  // A voxel under a millimetre would give every return its own (and 1 / voxel may overflow).
  if (!(options.voxel >= 0.001 && std::isfinite(options.voxel))) {
    return "voxel: expected a finite size >= 0.001 m, got " + shortestNumber(options.voxel);
  }
  const std::pair<const char*, double> lengths[] = {
      {"point_sigma", options.point_sigma},
      {"prior_sigma_xy", options.prior_sigma_xy},
      {"prior_sigma_theta", options.prior_sigma_theta},
      {"max_residual", options.max_residual},
      {"huber", options.huber}};
  if (std::string problem = firstRefused(lengths, [](double v) { return v > 0.0 && std::isfinite(v); },
                                                  "a finite number > 0");
      !problem.empty()) {
    return problem;
  }
  if (options.reach < 0 || options.reach > kMaxPointReach) {
    return "reach: expected 0 to " + std::to_string(kMaxPointReach) + " voxels, got " + std::to_string(options.reach);
  }
  if (options.max_iterations < 0 || options.max_iterations > 100) {
    return "max_iterations: expected 0 to 100, got " + std::to_string(options.max_iterations);
  }
  return {};
}

// The scans' returns as the mean of those in each voxel of a square lattice.
class PointMap {
 public:
  // Voxels are the cells of a lattice of side 'voxel' from the origin (CellKeys).
  // A voxel's mean takes its first 'max_voxel_points' returns (0: all of them;
  // PointRefineOptions::max_voxel_points says why).
  explicit PointMap(double voxel = PointRefineOptions().voxel, std::size_t max_voxel_points = 0)
      : lattice_(Eigen::Vector2d::Zero(), voxel), max_voxel_points_(max_voxel_points) {}

  // Adds 'points' (robot frame) as seen from 'pose' by a sensor at 'sensor' (robot frame),
  // those inside 'bounds' only (the map the scans are tracked on: so the voxels, like its
  // cells, are bounded by its area).
  void add(const Pose2D& pose, const std::vector<Eigen::Vector2d>& points,
           const Eigen::AlignedBox2d& bounds = everywhere(), const Eigen::Vector2d& sensor = Eigen::Vector2d::Zero()) {
    const Eigen::Vector2d origin = pose.transform(sensor);
    for (const Eigen::Vector2d& p : points) {
      const Eigen::Vector2d w = pose.transform(p);
      if (!bounds.contains(w)) continue;  // Also every non-finite point.
      const std::optional<CellKey> key = lattice_.tryKeyAt(w);
      if (!key) continue;  // Too far from the origin for a key.
      Voxel& v = voxels_[*key];
      // The sides a voxel is seen from keep counting once its mean is fixed.
      const Eigen::Vector2d towards = origin - w;
      const double length = towards.norm();
      if (length > 0.0) v.facing += towards / length;
      if (max_voxel_points_ != 0 && static_cast<std::uint64_t>(v.count) >= max_voxel_points_) continue;
      v.sum += w;
      ++v.count;
    }
  }
  [[nodiscard]] std::size_t voxels() const { return voxels_.size(); }
  // The box of every finite point.
  [[nodiscard]] static Eigen::AlignedBox2d everywhere() {
    const double inf = std::numeric_limits<double>::infinity();
    return Eigen::AlignedBox2d(Eigen::Vector2d(-inf, -inf), Eigen::Vector2d(inf, inf));
  }

  // The line through the voxel means within 'reach' voxels (at most kMaxPointReach) of the one
  // holding 'p': their mean and the unit normal of their principal direction. False when fewer
  // than three voxels are there or they are no line (the smaller spread over 0.3 of the larger:
  // a corner, clutter); with a 'view', the same for the voxels of 'p''s side (below).
  //
  // With a 'view' (the direction from 'p' towards the sensor that saw it), only voxels seen
  // from the side of the line 'p' is seen from count: the two faces of a wall a voxel or two
  // thick lie within reach of each other, and a line through both is the wall's middle, which
  // pulls every return into the wall. So the line through all of them is split by the side
  // each voxel was seen from and fitted again to 'p''s side. Where all of them are no line (the
  // faces two voxel rows apart: a blob), the voxels seen from behind 'p' (their direction
  // against 'view') are left out and the rest tried the same way. Not that first: a wall seen
  // from one side at a grazing angle, from either end, has voxels whose directions oppose, and
  // leaving those out of every line lost more on the real logs than it gained (docs/matching/README.md,
  // "A wall's two faces").
  bool lineNear(const Eigen::Vector2d& p, int reach, Eigen::Vector2d& mean, Eigen::Vector2d& normal,
                const Eigen::Vector2d& view = Eigen::Vector2d::Zero()) const {
    const std::optional<CellKey> at = lattice_.tryKeyAt(p);
    if (!at) return false;
    reach = std::clamp(reach, 0, kMaxPointReach);
    std::array<Seen, (2 * kMaxPointReach + 1) * (2 * kMaxPointReach + 1)> seen;
    int n = 0;
    for (std::int64_t dy = -reach; dy <= reach; ++dy) {
      for (std::int64_t dx = -reach; dx <= reach; ++dx) {
        const std::int64_t x = at->x + dx, y = at->y + dy;
        if (x != static_cast<std::int32_t>(x) || y != static_cast<std::int32_t>(y)) continue;  // Past the keys.
        const auto it = voxels_.find(CellKey{static_cast<std::int32_t>(x), static_cast<std::int32_t>(y)});
        if (it == voxels_.end()) continue;
        seen[static_cast<std::size_t>(n++)] = Seen{it->second.sum / static_cast<double>(it->second.count), it->second.facing};
      }
    }
    if (!fitLine(seen.data(), n, mean, normal)) {
      // No line: without the voxels seen from behind 'p' (none left out: the same blob).
      const int front = keepIf(seen.data(), n, [&](const Seen& voxel) { return voxel.facing.dot(view) >= 0.0; });
      if (front == n || !fitLine(seen.data(), front, mean, normal)) return false;
      n = front;
    }
    const double side = view.dot(normal);
    const int kept = keepIf(seen.data(), n, [&](const Seen& voxel) { return voxel.facing.dot(normal) * side >= 0.0; });
    return kept == n || fitLine(seen.data(), kept, mean, normal);
  }

 private:
  struct Seen {
    Eigen::Vector2d mean;    // A voxel's mean ...
    Eigen::Vector2d facing;  // ... and its Voxel::facing.
  };
  // Moves the voxels of seen[0, n) that 'keep' holds to the front, in order; returns how many.
  template <class Keep>
  static int keepIf(Seen* seen, int n, Keep&& keep) {
    return static_cast<int>(std::remove_if(seen, seen + n, [&](const Seen& voxel) { return !keep(voxel); }) - seen);
  }
  // The line through seen[0, n): see lineNear.
  static bool fitLine(const Seen* seen, int n, Eigen::Vector2d& mean, Eigen::Vector2d& normal) {
    if (n < 3) return false;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    Eigen::Matrix2d outer = Eigen::Matrix2d::Zero();
    for (int i = 0; i < n; ++i) {
      sum += seen[i].mean;
      outer += seen[i].mean * seen[i].mean.transpose();
    }
    mean = sum / n;
    const Eigen::Matrix2d spread = outer / n - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(spread);
    const double small = eigen.eigenvalues()(0), large = eigen.eigenvalues()(1);
    if (!(large > 0.0) || small > 0.3 * large) return false;
    normal = eigen.eigenvectors().col(0);
    return true;
  }

  struct Voxel {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    Eigen::Vector2d facing = Eigen::Vector2d::Zero();  // The sum of the unit directions towards the sensors.
    std::int64_t count = 0;  // 64 bits: a hostile log can put every return of every scan in one voxel.
  };

  Lattice lattice_;
  std::size_t max_voxel_points_;
  std::unordered_map<CellKey, Voxel, CellKeyHash> voxels_;
};

struct PointRefineResult {
  Pose2D pose;
  bool refined = false;    // False: no step taken (too few points on lines); 'pose' is the start.
  std::size_t points = 0;  // Points on lines in the last iteration.
  int iterations = 0;      // Steps taken (0 when not refined).
};

// Refines 'start' by fitting 'points' (robot frame) to the lines of 'map', with the prior of
// 'options' about 'start'. 'sensor' is where the sensor sits on the robot (robot frame): each
// point's side of a wall is the side facing it (PointMap::lineNear's view).
inline PointRefineResult refineOnPoints(const PointMap& map, const std::vector<Eigen::Vector2d>& points,
                                        const Pose2D& start, const PointRefineOptions& options = PointRefineOptions(),
                                        const Eigen::Vector2d& sensor = Eigen::Vector2d::Zero()) {
  PointRefineResult result;
  result.pose = start;
  Pose2D pose = start;
  const double point_weight = 1.0 / (options.point_sigma * options.point_sigma);
  const Eigen::Vector3d prior(1.0 / (options.prior_sigma_xy * options.prior_sigma_xy),
                              1.0 / (options.prior_sigma_xy * options.prior_sigma_xy),
                              1.0 / (options.prior_sigma_theta * options.prior_sigma_theta));
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    std::size_t used = 0;
    for (const Eigen::Vector2d& p : points) {
      const Eigen::Vector2d w(pose.x + c * p.x() - s * p.y(), pose.y + s * p.x() + c * p.y());
      const Eigen::Vector2d back = sensor - p;  // Towards the sensor, robot frame.
      const Eigen::Vector2d view(c * back.x() - s * back.y(), s * back.x() + c * back.y());
      Eigen::Vector2d mean, normal;
      if (!map.lineNear(w, options.reach, mean, normal, view)) continue;
      const double r = normal.dot(w - mean);
      if (!(std::abs(r) <= options.max_residual)) continue;
      const double weight = point_weight * (std::abs(r) <= options.huber ? 1.0 : options.huber / std::abs(r));
      const Eigen::Vector2d turned(-s * p.x() - c * p.y(), c * p.x() - s * p.y());  // d w / d theta
      const Eigen::Vector3d j(normal.x(), normal.y(), normal.dot(turned));
      h += weight * j * j.transpose();
      g += weight * r * j;
      ++used;
    }
    result.points = used;
    if (used < options.min_points) {
      result.iterations = 0;  // The start is returned: no step of this refinement stands.
      return result;
    }
    const Eigen::Vector3d offset(pose.x - start.x, pose.y - start.y, Pose2D::normalizeAngle(pose.theta - start.theta));
    h += prior.asDiagonal();
    g += prior.cwiseProduct(offset);
    const Eigen::Vector3d step = -h.ldlt().solve(g);
    if (!step.allFinite()) {
      result.iterations = 0;
      return result;
    }
    pose = Pose2D{pose.x + step.x(), pose.y + step.y(), Pose2D::normalizeAngle(pose.theta + step.z())};
    result.iterations = iteration + 1;
    if (step.head<2>().norm() < 1e-5 && std::abs(step.z()) < 1e-6) break;
  }
  result.pose = pose;
  result.refined = result.iterations > 0;
  return result;
}

// The second refinement as the tracker and the loop closure run it: 'start' refined on 'map'
// when the map holds more than kMinRefineVoxels voxels, else 'start' as it is (against a map of
// a scan or two with few returns the grid match stands).
inline constexpr std::size_t kMinRefineVoxels = 50;
[[nodiscard]] inline Pose2D refinedWhereMapped(const PointMap& map, const std::vector<Eigen::Vector2d>& points,
                                               const Pose2D& start, const PointRefineOptions& options,
                                               const Eigen::Vector2d& sensor) {
  return map.voxels() > kMinRefineVoxels ? refineOnPoints(map, points, start, options, sensor).pose : start;
}

}  // namespace agm
