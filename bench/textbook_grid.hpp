#pragma once
// The honest baseline: the flat occupancy grid a competent engineer writes from the textbook
// for the same job, with no agm code on its path. Float log-odds cells (NaN = unknown), the
// Amanatides-Woo walk with incremental tMax / tDelta, one update per cell per scan through a
// 1-byte mark array over the whole grid (Cartographer's update marker: hits first, so a hit
// beats a miss), and OctoMap's hit / miss / clamp numbers. agm's own maps are timed against
// this, never against agm's UniformGrid. Its queries (a cell's class, castRay) are the
// textbook's too: one load and two comparisons, and the same walk with a threshold test.

#include "agm/sensor/laser_scan.hpp"
#include "agm/sensor/pose2d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace agm::bench {

// The cells a grid covers: 'width' x 'height' of side 'resolution' from 'origin' (the minimum
// corner).
struct TextbookShape {
  double origin_x = 0.0, origin_y = 0.0;
  int width = 0, height = 0;
  double resolution = 0.0;
};

class TextbookGrid {
 public:
  explicit TextbookGrid(const TextbookShape& shape)
      : origin_x_(shape.origin_x), origin_y_(shape.origin_y), resolution_(shape.resolution),
        width_(shape.width), height_(shape.height),
        cells_(static_cast<std::size_t>(shape.width) * static_cast<std::size_t>(shape.height),
               std::numeric_limits<float>::quiet_NaN()),
        marks_(cells_.size(), 0) {}

  // Inserts one scan taken at 'pose' (the mounting composed on top). Readings that are NaN,
  // negative or below range_min are skipped; a no-return (>= range_max) clears free space up to
  // 'no_return_free_length' when that is >= 0, else it is skipped. Compiled in textbook_grid.cpp,
  // apart from agm's code (see there).
  void insertScan(const Pose2D& pose, const LaserScan& scan, double no_return_free_length);

  [[nodiscard]] float logOdds(int x, int y) const { return cells_[index(x, y)]; }

  // The cell that holds a point, as (x, y), inside the grid or not.
  void cellOf(double px, double py, int& x, int& y) const {
    x = cellX(px);
    y = cellY(py);
  }
  // A cell's class by agm's default thresholds (occupied at p >= 0.65, free at p <= 0.25);
  // NaN (unknown) compares false with both. 0 unknown (and outside the grid), 1 free,
  // 2 occupied: the bounds test every map's query makes.
  [[nodiscard]] int classAt(int x, int y) const {
    if (!inside(x, y)) return 0;
    const float cell = cells_[index(x, y)];
    return cell >= occupied_at_least_ ? 2 : (cell <= free_at_most_ ? 1 : 0);
  }

  // The distance from (x0, y0) along the unit vector (dx, dy) to where the ray enters the first
  // occupied cell within 'max_range', or nullopt (none, or the ray leaves the grid first). A ray
  // starting in an occupied cell hits at 0; one starting outside the grid hits nothing.
  [[nodiscard]] std::optional<double> castRay(double x0, double y0, double dx, double dy, double max_range) const {
    int x = cellX(x0), y = cellY(y0);
    if (!inside(x, y)) return std::nullopt;
    const int step_x = dx > 0 ? 1 : (dx < 0 ? -1 : 0);
    const int step_y = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
    const double inf = std::numeric_limits<double>::infinity();
    const double delta_x = step_x != 0 ? resolution_ / std::abs(dx) : inf;
    const double delta_y = step_y != 0 ? resolution_ / std::abs(dy) : inf;
    double t_max_x = step_x != 0 ? (origin_x_ + (x + (step_x > 0 ? 1 : 0)) * resolution_ - x0) / dx : inf;
    double t_max_y = step_y != 0 ? (origin_y_ + (y + (step_y > 0 ? 1 : 0)) * resolution_ - y0) / dy : inf;
    double t = 0.0;
    for (;;) {
      if (cells_[index(x, y)] >= occupied_at_least_) return t;
      if (t_max_x < t_max_y) {
        t = t_max_x;
        x += step_x;
        t_max_x += delta_x;
      } else {
        t = t_max_y;
        y += step_y;
        t_max_y += delta_y;
      }
      if (t > max_range || !inside(x, y)) return std::nullopt;
    }
  }
  [[nodiscard]] std::size_t memoryBytes() const {
    return cellBytes() + marks_.capacity();
  }
  // The map itself, 4 B a cell (the mark array is scratch for one scan).
  [[nodiscard]] std::size_t cellBytes() const { return cells_.capacity() * sizeof(float); }

 private:
  struct End {
    double x, y;
    bool hit;
  };

  int cellX(double x) const { return static_cast<int>(std::floor((x - origin_x_) / resolution_)); }
  int cellY(double y) const { return static_cast<int>(std::floor((y - origin_y_) / resolution_)); }
  // One unsigned comparison an axis, as UniformGrid::contains does (a trick every flat grid may
  // use, so the baseline has it too).
  bool inside(int x, int y) const {
    return static_cast<unsigned>(x) < static_cast<unsigned>(width_) && static_cast<unsigned>(y) < static_cast<unsigned>(height_);
  }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
  }

  // Inline, defined in textbook_grid.cpp, the one file that calls them.
  inline void touch(std::size_t i, float delta);
  // Amanatides & Woo (1987): every cell from the origin's to the end's, each a miss.
  inline void traceMisses(double x0, double y0, double x1, double y1);

  // OctoMap's defaults: hit 0.7, miss 0.4, clamped to [0.1192, 0.971].
  const float hit_ = static_cast<float>(std::log(0.7 / 0.3));
  const float miss_ = static_cast<float>(std::log(0.4 / 0.6));
  const float clamp_min_ = static_cast<float>(std::log(0.1192 / 0.8808));
  const float clamp_max_ = static_cast<float>(std::log(0.971 / 0.029));
  const float occupied_at_least_ = static_cast<float>(std::log(0.65 / 0.35));
  const float free_at_most_ = static_cast<float>(std::log(0.25 / 0.75));
  double origin_x_, origin_y_, resolution_;
  int width_, height_;
  std::vector<float> cells_;
  std::vector<std::uint8_t> marks_;
  std::vector<std::size_t> touched_;
  std::vector<End> ends_;
};

}  // namespace agm::bench
