#pragma once
// The standard log-odds beam model (OctoMap's): every cell a beam crosses gets a miss, the
// cell of its end gets a hit. Defaults: hit 0.7, miss 0.4.

#include "agm/core/error.hpp"
#include "agm/core/log_odds.hpp"
#include "agm/sensor/beam.hpp"

#include <string>

namespace agm {

class BeamModel {
 public:
  static constexpr bool kFreeCellsOnlyLower = true;
  static constexpr bool kUniformDeltas = true;  // One hit and one miss for every cell.

  // The probabilities the constructor takes (also what --tracking-miss and Python's tracking_miss
  // are checked against before any work).
  [[nodiscard]] static constexpr bool isHitProbability(double p) { return p > 0.5 && p < 1.0; }
  [[nodiscard]] static constexpr bool isMissProbability(double p) { return p > 0.0 && p < 0.5; }

  // 'hit_probability' must be in (0.5, 1) and 'miss_probability' in (0, 0.5).
  explicit BeamModel(double hit_probability = kDefaultHitProbability,
                     double miss_probability = kDefaultMissProbability) {
    if (!isHitProbability(hit_probability)) {
      throw Error("BeamModel: hit probability must be in (0.5, 1), got " +
                  shortestNumber(hit_probability));
    }
    if (!isMissProbability(miss_probability)) {
      throw Error("BeamModel: miss probability must be in (0, 0.5), got " +
                  shortestNumber(miss_probability));
    }
    hit_ = LogOddsDelta::fromProbability(hit_probability);
    miss_ = LogOddsDelta::fromProbability(miss_probability);
  }

  [[nodiscard]] LogOddsDelta freeCell(const Beam&, const Eigen::Vector2d&) const { return miss_; }
  [[nodiscard]] LogOddsDelta hitCell(const Beam&, const Eigen::Vector2d&) const { return hit_; }
  [[nodiscard]] LogOddsDelta hit() const { return hit_; }
  [[nodiscard]] LogOddsDelta miss() const { return miss_; }

 private:
  LogOddsDelta hit_;
  LogOddsDelta miss_;
};

}  // namespace agm
