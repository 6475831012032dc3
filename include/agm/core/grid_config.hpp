#pragma once
// What a map covers and how finely: the input of every map's constructor.

#include "agm/core/branching.hpp"
#include "agm/core/error.hpp"
#include "agm/core/log_odds.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

namespace agm {

struct GridConfig {
  Eigen::Vector2d origin{0.0, 0.0};  // Minimum corner of the map, metres.
  Eigen::Vector2d size{50.0, 50.0};  // The map's a x b, metres.
  // Side of the finest cells, metres. When 0, it follows from 'robot_size' (the paper's rule).
  double resolution = 0.0;
  // Robot diameter, metres. Used only when 'resolution' is 0: cells stop splitting at half the
  // robot's size, so the finest cells are the largest root / k^d that is <= robot_size / 2.
  double robot_size = 0.0;
  OccupancyParams occupancy;
  // A tree grows its root (by a factor k per step) to take points outside it, up to
  // 'max_depth' levels; with growth off, such points are an error.
  bool allow_growth = true;
  int max_depth = 0;  // 0: the deepest the keys allow (maxDepthForSide(k)).
  // The most nodes a tree may allocate; an update past it throws rather than exhausting memory.
  std::size_t max_nodes = std::size_t{1} << 28;
  // The largest side, metres, a tree's root may grow to, so that a far-away reading or pose
  // cannot make one beam cross millions of cells: a point past it is outside the map, as one
  // past 'max_depth' is (insertScan skips such beams). A map configured larger keeps its size
  // but never grows; 0 means no limit but 'max_depth'.
  double max_extent = 10000.0;

  // A config for 'robot_size' with the paper's rule applied for branching side 'k'.
  [[nodiscard]] static GridConfig forRobot(Eigen::Vector2d origin, Eigen::Vector2d size,
                                           double robot_size, int k = 3) {
    GridConfig config;
    config.origin = origin;
    config.size = size;
    config.robot_size = robot_size;
    config.resolution = config.resolvedResolution(k);
    return config;
  }

  static constexpr double kMaxOrigin = 1e9;  // Metres, each coordinate.
  // The coarsest cell, metres (1000 km): past it a map's figures are hundreds of digits long
  // (a file's header said 1e300) and nothing a robot maps needs it.
  static constexpr double kMaxResolution = 1e6;

  // Throws agm::Error naming the field and value when the config cannot make a map.
  void validate() const {
    auto bad = [](const std::string& field, const std::string& expected, double value) {
      return Error("GridConfig." + field + ": expected " + expected + ", got " +
                   shortestNumber(value));
    };
    // Within 10^9 m of 0 (the Earth is 4e7 m round): past that a map's far corner rounds back
    // onto its origin (1e300 + 50 == 1e300) and the map has no extent to draw or export.
    if (!(std::abs(origin.x()) <= kMaxOrigin) || !(std::abs(origin.y()) <= kMaxOrigin)) {
      throw bad("origin", "finite coordinates within 1e9 m of 0",
                std::abs(origin.x()) <= kMaxOrigin ? origin.y() : origin.x());
    }
    for (int i = 0; i < 2; ++i) {
      if (!(size[i] > 0.0) || !std::isfinite(size[i])) {
        throw bad(i == 0 ? "size.x" : "size.y", "a positive finite size in metres", size[i]);
      }
    }
    if (!(resolution >= 0.0) || !std::isfinite(resolution)) {
      throw bad("resolution", "a positive finite cell size in metres (or 0 to use robot_size)",
                resolution);
    }
    if (resolution > kMaxResolution) throw bad("resolution", "a cell size of at most 1e6 m", resolution);
    if (resolution == 0.0 && !(robot_size > 0.0 && std::isfinite(robot_size))) {
      throw bad("robot_size", "a positive robot size in metres when resolution is 0", robot_size);
    }
    if (!(robot_size >= 0.0) || !std::isfinite(robot_size)) {
      throw bad("robot_size", "0 (none given) or a positive finite robot size in metres", robot_size);
    }
    if (max_depth < 0) throw bad("max_depth", "0 (no limit) or a positive depth", max_depth);
    if (max_nodes == 0) throw bad("max_nodes", "a positive node budget", 0.0);
    if (!(max_extent >= 0.0) || !std::isfinite(max_extent)) {
      throw bad("max_extent", "0 (no limit) or a positive finite side in metres", max_extent);
    }
    occupancy.validate();
  }

  // The finest cell size for a tree of branching side 'k' (the resolution if set, else the
  // paper's rule: the largest side / k^d not above robot_size / 2, side = max(a, b)).
  // Returns 0 when the rule cannot apply (a size or robot_size that is not positive and
  // finite, or k < 2), for validate() to report; it never loops more than ~2,100 times.
  [[nodiscard]] double resolvedResolution(int k) const {
    if (resolution > 0.0) return resolution;
    const double side = std::max(size.x(), size.y());
    if (k < 2 || !(side > 0.0) || !std::isfinite(side) || !(robot_size > 0.0) ||
        !std::isfinite(robot_size)) {
      return 0.0;
    }
    double cell = side;
    // A relative tolerance, so 50 / 3^5 = 0.2058 counts as below 0.21 despite rounding.
    while (cell > robot_size / 2.0 * (1.0 + 1e-12)) cell /= k;
    return cell;
  }
};

}  // namespace agm
