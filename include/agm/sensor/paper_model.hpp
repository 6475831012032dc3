#pragma once
// The inverse sensor model of the paper's section 3.4, as printed, for each cell i a beam
// reaches:
//   range term, eq. (2):  a = (d_i - d_min)^2 / (d(s) - d_min)^2
//   angle term, eq. (3):  b = 1 - (phi_i)^2 / phi_max^2
//   combined, eq. (14):   p = a b / (1 + 2 a b - a - b)
// where d_i is the distance from the sensor to the cell's centre, d(s) the reading, d_min the
// sensor's minimum range. p is then fused into the cell's log-odds as logit(p) (the prior is
// p = 0.5, so its log-odds is 0).
//
// Our readings of the printed text:
// - Eq. (3) as printed subtracts d_min from an angle ("(phi_i - d_min)^2"), which mixes units.
//   We read phi_i as the angle between the beam's axis and the direction from the sensor to
//   the cell's centre (eq. (3) is then 1 on the axis and falls off quadratically), and phi_max
//   as the beam's angular width (the angle between neighbouring beams, so neighbouring beams'
//   terms overlap and leave no gaps). Cells further off the axis than phi_max get b = 0.
// - Eq. (14) is the independent-opinion pool: since 1 + 2ab - a - b = ab + (1 - a)(1 - b),
//   p = ab / (ab + (1 - a)(1 - b)), the Bayes combination of two independent opinions over a
//   uniform prior. It is written that way below.
// - a and b are clamped to [epsilon, 1 - epsilon] before pooling, so p is never 0 or 1 and
//   its log-odds stay finite (at a = 1 and b = 0 the pool is 0 / 0 otherwise).
// The model raises cells near the beam's axis close to the reading and lowers the others; it
// is here to reproduce the paper, BeamModel is the default for mapping.

#include "agm/core/error.hpp"
#include "agm/core/angle.hpp"
#include "agm/core/log_odds.hpp"
#include "agm/sensor/beam.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace agm {

class PaperModel {
 public:
  static constexpr bool kFreeCellsOnlyLower = false;

  // 'epsilon' in (0, 0.5): how far the terms are kept from 0 and 1.
  explicit PaperModel(double epsilon = 0.02) : epsilon_(epsilon) {
    if (!(epsilon > 0.0 && epsilon < 0.5)) {
      throw Error("PaperModel: epsilon must be in (0, 0.5), got " + shortestNumber(epsilon));
    }
  }

  // Equation (2) for a cell whose centre is 'distance' from the sensor.
  [[nodiscard]] double rangeTerm(const Beam& beam, double distance) const {
    const double span = beam.range - beam.range_min;
    if (!(span > 0.0)) return clampTerm(1.0);
    const double d = std::clamp(distance, beam.range_min, beam.range) - beam.range_min;
    return clampTerm(d * d / (span * span));
  }
  // Equation (3) for a cell whose centre is 'off_axis' radians from the beam's axis.
  [[nodiscard]] double angleTerm(const Beam& beam, double off_axis) const {
    const double width = beam.angular_width;
    if (!(width > 0.0)) return clampTerm(1.0);
    return clampTerm(1.0 - off_axis * off_axis / (width * width));
  }
  // Equation (14), the independent-opinion pool of 'a' and 'b'.
  [[nodiscard]] static double pool(double a, double b) {
    return a * b / (a * b + (1.0 - a) * (1.0 - b));
  }
  // The paper's p{x_i = OCC | X_Z(s), D(s)} for the cell centred at 'centre'.
  [[nodiscard]] double occupancyProbability(const Beam& beam, const Eigen::Vector2d& centre) const {
    const Eigen::Vector2d offset = centre - beam.origin;
    const double distance = offset.norm();
    double off_axis = 0.0;
    if (distance > 0.0) {
      off_axis = std::abs(std::remainder(std::atan2(offset.y(), offset.x()) - beam.bearing,
                                         2.0 * kPi));
    }
    return pool(rangeTerm(beam, distance), angleTerm(beam, off_axis));
  }

  [[nodiscard]] LogOddsDelta freeCell(const Beam& beam, const Eigen::Vector2d& centre) const {
    return delta(beam, centre);
  }
  [[nodiscard]] LogOddsDelta hitCell(const Beam& beam, const Eigen::Vector2d& centre) const {
    return delta(beam, centre);
  }

 private:
  [[nodiscard]] double clampTerm(double value) const {
    return std::clamp(value, epsilon_, 1.0 - epsilon_);
  }
  [[nodiscard]] LogOddsDelta delta(const Beam& beam, const Eigen::Vector2d& centre) const {
    const double p = occupancyProbability(beam, centre);
    return LogOddsDelta::fromValue(std::log(p / (1.0 - p)));
  }

  double epsilon_;
};

}  // namespace agm
