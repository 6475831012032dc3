// The textbook grid's insertion, in a translation unit and a library of its own, its
// functions page-aligned (bench/CMakeLists.txt): its machine code changes only with the two
// small agm headers it reads (pose2d.hpp, laser_scan.hpp), and no longer moves against cache
// sets and branch predictors when agm's other code changes. Inlined into the benchmarks' code
// beside agm's, it ran up to 5% faster or slower from one agm change to the next with its own
// code unchanged, and every ratio moved with it; page-aligned, two such binaries gave it the
// same time within 0.6% (bench/README.md). One cold path still moves: the linker may take the
// copy of std::vector's growth that another file made.
#include "textbook_grid.hpp"

namespace agm::bench {

// Inlined into insertScan, as the header-only version was.
inline void TextbookGrid::touch(std::size_t i, float delta) {
  if (marks_[i]) return;
  marks_[i] = 1;
  touched_.push_back(i);
  float& cell = cells_[i];
  const float base = std::isnan(cell) ? 0.0f : cell;
  cell = std::clamp(base + delta, clamp_min_, clamp_max_);
}

inline void TextbookGrid::traceMisses(double x0, double y0, double x1, double y1) {
  int x = cellX(x0), y = cellY(y0);
  const int end_x = cellX(x1), end_y = cellY(y1);
  const double dx = x1 - x0, dy = y1 - y0;
  const int step_x = dx > 0 ? 1 : (dx < 0 ? -1 : 0);
  const int step_y = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  const double inf = std::numeric_limits<double>::infinity();
  const double delta_x = step_x != 0 ? resolution_ / std::abs(dx) : inf;
  const double delta_y = step_y != 0 ? resolution_ / std::abs(dy) : inf;
  const double edge_x = origin_x_ + (x + (step_x > 0 ? 1 : 0)) * resolution_;
  const double edge_y = origin_y_ + (y + (step_y > 0 ? 1 : 0)) * resolution_;
  double t_max_x = step_x != 0 ? (edge_x - x0) / dx : inf;
  double t_max_y = step_y != 0 ? (edge_y - y0) / dy : inf;
  for (;;) {
    if (inside(x, y)) touch(index(x, y), miss_);
    if (x == end_x && y == end_y) return;
    if (t_max_x < t_max_y) {
      if (t_max_x > 1.0) return;
      x += step_x;
      t_max_x += delta_x;
    } else {
      if (t_max_y > 1.0) return;
      y += step_y;
      t_max_y += delta_y;
    }
  }
}

void TextbookGrid::insertScan(const Pose2D& pose, const LaserScan& scan, double no_return_free_length) {
  const Pose2D sensor = pose.compose(scan.mounting);
  const double ox = sensor.x, oy = sensor.y;
  touched_.clear();
  ends_.clear();
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    double range = scan.ranges[i];
    if (std::isnan(range) || range < 0.0 || range < scan.range_min) continue;
    const bool hit = range < scan.range_max;
    if (!hit) {
      if (no_return_free_length < 0.0) continue;
      range = std::min(no_return_free_length, scan.range_max);
    }
    const double angle = sensor.theta + scan.angle(i);
    ends_.push_back({ox + range * std::cos(angle), oy + range * std::sin(angle), hit});
  }
  // Hits first, so a hit wins over any miss of the same scan.
  for (const End& end : ends_) {
    if (!end.hit) continue;
    const int x = cellX(end.x), y = cellY(end.y);
    if (inside(x, y)) touch(index(x, y), hit_);
  }
  for (const End& end : ends_) traceMisses(ox, oy, end.x, end.y);
  for (const std::size_t i : touched_) marks_[i] = 0;
}

}  // namespace agm::bench
