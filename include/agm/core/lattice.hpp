#pragma once
// The finest cells of a map: conversions between points in metres and CellKeys.

#include "agm/core/cell_key.hpp"
#include "agm/core/error.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

namespace agm {

class Lattice {
 public:
  Lattice() = default;
  // 'resolution' must be positive and finite (checked by GridConfig::validate()).
  Lattice(Eigen::Vector2d origin, double resolution)
      : origin_(origin), resolution_(resolution), inverse_resolution_(1.0 / resolution) {}

  [[nodiscard]] const Eigen::Vector2d& origin() const { return origin_; }
  [[nodiscard]] double resolution() const { return resolution_; }

  // The key of the cell holding 'point', or nullopt when 'point' is not finite or so far
  // away that its key does not fit 32 bits. Cells are half-open: [x0, x0 + res).
  [[nodiscard]] std::optional<CellKey> tryKeyAt(const Eigen::Vector2d& point) const {
    const double fx = std::floor((point.x() - origin_.x()) * inverse_resolution_);
    const double fy = std::floor((point.y() - origin_.y()) * inverse_resolution_);
    constexpr double kLimit = static_cast<double>(std::numeric_limits<std::int32_t>::max());
    if (!(std::abs(fx) < kLimit) || !(std::abs(fy) < kLimit)) return std::nullopt;
    return CellKey{static_cast<std::int32_t>(fx), static_cast<std::int32_t>(fy)};
  }

  // As tryKeyAt, but throws agm::Error naming the point when there is no key.
  [[nodiscard]] CellKey keyAt(const Eigen::Vector2d& point) const {
    if (!std::isfinite(point.x()) || !std::isfinite(point.y())) {
      throw Error("point " + toString(point) + " is not finite");
    }
    if (auto key = tryKeyAt(point)) return *key;
    throw Error("point " + toString(point) + " is too far from the map's origin for a 32-bit key");
  }

  [[nodiscard]] Eigen::Vector2d centreOf(CellKey key) const {
    return origin_ + resolution_ * Eigen::Vector2d(key.x + 0.5, key.y + 0.5);
  }
  [[nodiscard]] Eigen::Vector2d cornerOf(CellKey key) const {
    return origin_ + resolution_ * Eigen::Vector2d(key.x, key.y);
  }
  // The square of 'cells' x 'cells' finest cells whose minimum cell is 'key'.
  [[nodiscard]] Eigen::AlignedBox2d boxOf(CellKey key, std::int64_t cells = 1) const {
    const Eigen::Vector2d corner = cornerOf(key);
    return {corner, corner + Eigen::Vector2d::Constant(resolution_ * static_cast<double>(cells))};
  }

  [[nodiscard]] static std::string toString(const Eigen::Vector2d& p) {
    return "(" + shortestNumber(p.x()) + ", " + shortestNumber(p.y()) + ")";
  }

 private:
  Eigen::Vector2d origin_{0.0, 0.0};
  double resolution_ = 1.0;
  double inverse_resolution_ = 1.0;
};

}  // namespace agm
