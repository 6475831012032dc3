#pragma once
// UniformGrid: a flat array of float log-odds at the finest resolution, the classic
// occupancy grid and the baseline every benchmark compares against. It has the interface of
// AdaptiveGrid (keys, update, set, queries), so sensor code is written once for both.
//
// Cells hold the same quantised log-odds as the tree (LogOdds steps, exactly representable
// in a float), so both maps fed the same updates hold the same values bit for bit. A float
// per cell is what the paper's uniform grid spends (4 bytes), and what memoryBytes() counts.

#include "agm/core/cell_key.hpp"
#include "agm/core/error.hpp"
#include "agm/core/grid_config.hpp"
#include "agm/core/lattice.hpp"
#include "agm/core/log_odds.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace agm {

class UniformGrid {
 public:
  // Throws agm::Error naming the field when 'config' is invalid or too large to allocate.
  // With resolution 0, the paper's rule for robot_size is applied with 'side_for_robot_rule'
  // (3, the paper's tree) so the grid matches AdaptiveGrid<9> built from the same config.
  explicit UniformGrid(const GridConfig& config, int side_for_robot_rule = 3) : config_(config) {
    config_.validate();
    config_.resolution = config_.resolvedResolution(side_for_robot_rule);
    lattice_ = Lattice(config_.origin, config_.resolution);
    rules_ = OccupancyRules(config_.occupancy);
    free_at_most_ = static_cast<float>(rules_.freeAtMostSteps()) / kStepsPerUnit;
    occupied_at_least_ = static_cast<float>(rules_.occupiedAtLeastSteps()) / kStepsPerUnit;
    const double cols = std::ceil(config_.size.x() / config_.resolution * (1.0 - 1e-12));
    const double rows = std::ceil(config_.size.y() / config_.resolution * (1.0 - 1e-12));
    if (cols * rows > static_cast<double>(config_.max_nodes)) {
      throw Error("UniformGrid: " + shortestNumber(cols) + " x " + shortestNumber(rows) +
                  " cells exceed the budget GridConfig::max_nodes = " +
                  std::to_string(config_.max_nodes));
    }
    width_ = static_cast<std::int32_t>(cols);
    height_ = static_cast<std::int32_t>(rows);
    cells_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), kUnknown);
  }

  [[nodiscard]] const GridConfig& config() const { return config_; }
  [[nodiscard]] const Lattice& lattice() const { return lattice_; }
  [[nodiscard]] const OccupancyRules& rules() const { return rules_; }
  [[nodiscard]] double resolution() const { return config_.resolution; }
  [[nodiscard]] std::int32_t width() const { return width_; }
  [[nodiscard]] std::int32_t height() const { return height_; }
  [[nodiscard]] Eigen::AlignedBox2d bounds() const {
    return {lattice_.origin(), lattice_.cornerOf(CellKey{width_, height_})};
  }

  // One unsigned comparison an axis (a negative index wraps past the width): on every query.
  [[nodiscard]] bool contains(CellKey key) const {
    return static_cast<std::uint32_t>(key.x) < static_cast<std::uint32_t>(width_) &&
           static_cast<std::uint32_t>(key.y) < static_cast<std::uint32_t>(height_);
  }
  [[nodiscard]] bool contains(const Eigen::Vector2d& point) const {
    const auto key = lattice_.tryKeyAt(point);
    return key && contains(*key);
  }
  // A flat grid cannot grow: true only when it already holds 'key'.
  bool tryGrowToContain(CellKey key) const { return contains(key); }

  // Adds 'delta' to the cell, clamped; returns whether its value changed. Throws agm::Error
  // (changing nothing) for a non-finite point or one outside the grid.
  bool update(const Eigen::Vector2d& point, LogOddsDelta delta) {
    return update(lattice_.keyAt(point), delta);
  }
  bool update(CellKey key, LogOddsDelta delta) {
    (void)at(key);  // Throws, naming the point, when 'key' is outside.
    return updateContained(key, delta);
  }
  // As update(), without the bounds check. Precondition: contains(key).
  bool updateContained(CellKey key, LogOddsDelta delta) {
    float& cell = cells_[index(key)];
    const LogOdds old = decode(cell);
    const LogOdds next = rules_.apply(old, delta);
    cell = encode(next);
    return next != old;
  }
  bool set(CellKey key, LogOdds value) {
    float& cell = at(key);
    const LogOdds old = decode(cell);
    cell = encode(value);
    return value != old;
  }
  void clear() { std::fill(cells_.begin(), cells_.end(), kUnknown); }

  // Unknown outside the grid.
  [[nodiscard]] LogOdds logOdds(CellKey key) const {
    return contains(key) ? logOddsContained(key) : LogOdds::unknown();
  }
  // As logOdds(key), without the bounds check. Precondition: contains(key).
  [[nodiscard]] LogOdds logOddsContained(CellKey key) const { return decode(cells_[index(key)]); }
  [[nodiscard]] LogOdds logOdds(const Eigen::Vector2d& point) const {
    const auto key = lattice_.tryKeyAt(point);
    return key ? logOdds(*key) : LogOdds::unknown();
  }
  template <class Where>
  [[nodiscard]] double probability(const Where& where) const { return logOdds(where).probability(); }
  // rules().classify(logOdds(...)), the cell classified as it is stored (cellOccupancy), not
  // decoded first: a query is then a bounds check, one load and two comparisons, as a textbook
  // grid's is. Decoding to LogOdds and classifying the steps took 1.3x (ACES) to 4.7x (Freiburg
  // 079) the time a random point query takes now, side by side (bench/README.md).
  [[nodiscard]] Occupancy occupancy(CellKey key) const {
    return contains(key) ? cellOccupancy(cells_[index(key)]) : Occupancy::Unknown;
  }
  [[nodiscard]] Occupancy occupancy(const Eigen::Vector2d& point) const {
    const auto key = lattice_.tryKeyAt(point);
    return key ? occupancy(*key) : Occupancy::Unknown;
  }
  // rules().classify() of a cell as the grid stores it (NaN for unknown): exact, because a cell
  // holds a whole number of steps and so do the thresholds, both exact as floats.
  // Precondition: 'cell' is such a value (from cells(), cellValue() or applied()); a float
  // between two steps may classify otherwise than its decoded value.
  [[nodiscard]] Occupancy cellOccupancy(float cell) const {
    return cell >= occupied_at_least_ ? Occupancy::Occupied
                                      : (cell <= free_at_most_ ? Occupancy::Free : Occupancy::Unknown);
  }

  // Calls visitor(CellKey, LogOdds) for every cell, row by row from the minimum y.
  template <class Visitor>
  void forEachCell(Visitor&& visitor) const {
    for (std::int32_t y = 0; y < height_; ++y) {
      for (std::int32_t x = 0; x < width_; ++x) visitor(CellKey{x, y}, decode(cells_[index({x, y})]));
    }
  }

  // updateContained() in float arithmetic, for loops over many cells (the scan inserter's
  // misses): the cells, a cell's index, and a cell's value after 'delta'. A cell holds a whole
  // number of LogOdds steps (2^-10 each, at most 8191 of them), so float addition and
  // clamping give exactly what LogOdds arithmetic gives; write only what applied() (or a
  // CellUpdate) returns.
  [[nodiscard]] float* cellData() { return cells_.data(); }
  [[nodiscard]] std::size_t cellIndex(CellKey key) const { return index(key); }
  // One delta's update with its constants (the delta and the clamps as floats) worked out once,
  // for a loop that applies it to many cells: worked out at every cell, they were conversions
  // and multiplications in the loop.
  struct CellUpdate {
    float delta, lowest, highest;
    [[nodiscard]] float operator()(float cell) const {
      return std::min(std::max((std::isnan(cell) ? 0.0f : cell) + delta, lowest), highest);
    }
  };
  [[nodiscard]] CellUpdate cellUpdate(LogOddsDelta delta) const {
    return {static_cast<float>(delta.steps) / kStepsPerUnit, encode(rules_.clampMin()), encode(rules_.clampMax())};
  }
  [[nodiscard]] float applied(float cell, LogOddsDelta delta) const { return cellUpdate(delta)(cell); }
  // A value as a cell holds it (NaN for unknown).
  [[nodiscard]] static float cellValue(LogOdds value) { return encode(value); }

  [[nodiscard]] std::size_t cellCount() const { return cells_.size(); }
  [[nodiscard]] std::size_t memoryBytes() const {
    return sizeof(*this) + cells_.capacity() * sizeof(float);
  }
  // The raw cells (log-odds), row-major from the minimum corner; NaN means unknown.
  [[nodiscard]] const std::vector<float>& cells() const { return cells_; }

 private:
  static constexpr float kUnknown = std::numeric_limits<float>::quiet_NaN();

  [[nodiscard]] std::size_t index(CellKey key) const {
    return static_cast<std::size_t>(key.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(key.x);
  }
  float& at(CellKey key) {
    if (!contains(key)) {
      throw Error("UniformGrid: point " + Lattice::toString(lattice_.centreOf(key)) +
                  " is outside the grid [" + Lattice::toString(bounds().min()) + " .. " +
                  Lattice::toString(bounds().max()) + "]");
    }
    return cells_[index(key)];
  }
  // A step count times 2^-10 is exact in a float, and so is the way back.
  static float encode(LogOdds value) {
    return value.isUnknown() ? kUnknown : static_cast<float>(value.value());
  }
  // Exact: the cell is a whole number of steps, and scaling by 2^10 is exact in a float.
  static LogOdds decode(float cell) {
    return std::isnan(cell) ? LogOdds::unknown()
                            : LogOdds::fromStepsUnchecked(static_cast<LogOdds::Steps>(cell * kStepsPerUnit));
  }
  static constexpr float kStepsPerUnit = static_cast<float>(1.0 / LogOdds::kQuantum);

  GridConfig config_;
  Lattice lattice_;
  OccupancyRules rules_;
  float free_at_most_ = 0.0f;       // rules_'s thresholds as cell values (cellOccupancy).
  float occupied_at_least_ = 0.0f;
  std::int32_t width_ = 0;
  std::int32_t height_ = 0;
  std::vector<float> cells_;
};

}  // namespace agm
