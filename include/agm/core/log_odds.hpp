#pragma once
// Quantised log-odds: the value every cell of every agm map stores.
//
// Why quantised: a tree node is 4 bytes (see node.hpp), so a leaf has 16 bits for its value.
// Like Cartographer's probability_values.h we reserve one code for "never observed", and
// unlike it we quantise the log-odds rather than the probability, so an update is one integer
// addition and a clamp, and a sequence of updates gives the same value in every map type
// (the flat UniformGrid holds the same quantised numbers in floats, exactly).
// The quantum, 1/1024, is far below the sensor model's own resolution (a hit adds 868 steps).

#include "agm/core/error.hpp"
#include "agm/core/occupancy.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace agm {
namespace detail {

// std::log is not constexpr in C++17; this is, so defaults can be computed at compile time.
// Range reduction to [1, 2) by powers of two, then ln(x) = 2 atanh((x - 1) / (x + 1)).
constexpr double constexprLog(double x) {
  if (!(x > 0.0) || x == std::numeric_limits<double>::infinity()) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  constexpr double kLn2 = 0.693147180559945309417232121458;
  int exponent = 0;
  while (x >= 2.0) { x *= 0.5; ++exponent; }
  while (x < 1.0) { x *= 2.0; --exponent; }
  const double z = (x - 1.0) / (x + 1.0);  // |z| <= 1/3: the series converges fast.
  const double z2 = z * z;
  double term = z, sum = 0.0;
  for (int n = 0; n < 40; ++n) {
    sum += term / (2.0 * n + 1.0);
    term *= z2;
  }
  return 2.0 * sum + exponent * kLn2;
}

// log(p / (1 - p)) for p in (0, 1).
constexpr double logit(double probability) {
  return constexprLog(probability / (1.0 - probability));
}

constexpr long roundToLong(double value) {
  return value >= 0.0 ? static_cast<long>(value + 0.5) : -static_cast<long>(-value + 0.5);
}

}  // namespace detail

// A cell's occupancy belief in quantised log-odds, or "unknown" (never observed).
class LogOdds {
 public:
  using Steps = std::int16_t;
  static constexpr double kQuantum = 1.0 / 1024.0;  // Log-odds per step.
  static constexpr Steps kUnknownSteps = std::numeric_limits<Steps>::min();
  // About +-8 log-odds (p from 0.00034 to 0.99966), far past any clamp a sensor model needs
  // (OctoMap's 0.971 is 3.5): the range a 9-ary tree's finest cells hold in 14 bits
  // (finest_block.hpp). Every map type saturates here, so their values stay the same.
  static constexpr Steps kMaxSteps = 8191;

  // The default value is unknown.
  constexpr LogOdds() = default;

  [[nodiscard]] static constexpr LogOdds fromSteps(int steps) {
    return LogOdds(static_cast<Steps>(steps > kMaxSteps ? kMaxSteps
                                      : steps < -kMaxSteps ? -kMaxSteps : steps));
  }
  // Rounds 'log_odds' to the nearest step, saturating at +-kMaxSteps.
  [[nodiscard]] static constexpr LogOdds fromValue(double log_odds) {
    const double steps = log_odds / kQuantum;
    if (steps >= kMaxSteps) return fromSteps(kMaxSteps);
    if (steps <= -kMaxSteps) return fromSteps(-kMaxSteps);
    return fromSteps(static_cast<int>(detail::roundToLong(steps)));
  }
  // 'probability' must be in (0, 1); 0 and 1 saturate.
  [[nodiscard]] static constexpr LogOdds fromProbability(double probability) {
    if (probability <= 0.0) return fromSteps(-kMaxSteps);
    if (probability >= 1.0) return fromSteps(kMaxSteps);
    return fromValue(detail::logit(probability));
  }
  [[nodiscard]] static constexpr LogOdds unknown() { return LogOdds(); }
  // kUnknownSteps or a value within +-kMaxSteps, unchecked: for decoding stored values (a file's
  // loader saturates wider ones with fromSteps first).
  [[nodiscard]] static constexpr LogOdds fromStepsUnchecked(Steps steps) { return LogOdds(steps); }

  [[nodiscard]] constexpr bool isUnknown() const { return steps_ == kUnknownSteps; }
  [[nodiscard]] constexpr Steps steps() const { return steps_; }
  // The log-odds; 0 (the prior, p = 0.5) for an unknown cell.
  [[nodiscard]] constexpr double value() const { return isUnknown() ? 0.0 : steps_ * kQuantum; }
  // The occupancy probability; 0.5 for an unknown cell.
  [[nodiscard]] double probability() const { return 1.0 / (1.0 + std::exp(-value())); }

  constexpr bool operator==(LogOdds other) const { return steps_ == other.steps_; }
  constexpr bool operator!=(LogOdds other) const { return steps_ != other.steps_; }

 private:
  constexpr explicit LogOdds(Steps steps) : steps_(steps) {}
  Steps steps_ = kUnknownSteps;
};

// The change one observation makes to a cell, quantised once so that every map applies
// exactly the same integer update.
struct LogOddsDelta {
  int steps = 0;

  // The largest change worth storing: any delta this large moves every cell from one end of
  // the value range to the other, so larger ones saturate here (and stay far from INT_MAX).
  static constexpr int kMaxSteps = 2 * LogOdds::kMaxSteps;

  // Rounds 'log_odds' to the nearest step, saturating at +-kMaxSteps (so 1e300 and infinities
  // are the largest update, not an overflowing conversion). NaN is no evidence: 0 steps.
  [[nodiscard]] static constexpr LogOddsDelta fromValue(double log_odds) {
    const double steps = log_odds / LogOdds::kQuantum;
    if (steps != steps) return {0};  // NaN.
    if (steps >= kMaxSteps) return {kMaxSteps};
    if (steps <= -kMaxSteps) return {-kMaxSteps};
    return {static_cast<int>(detail::roundToLong(steps))};
  }
  // The update of an inverse sensor model that says 'probability' (e.g. 0.7 for a hit); 0 and
  // 1 saturate, as LogOdds::fromProbability does, and NaN is 0 steps.
  [[nodiscard]] static constexpr LogOddsDelta fromProbability(double probability) {
    if (probability <= 0.0) return {-kMaxSteps};
    if (probability >= 1.0) return {kMaxSteps};
    return fromValue(detail::logit(probability));
  }
  [[nodiscard]] constexpr double value() const { return steps * LogOdds::kQuantum; }
  constexpr bool operator==(LogOddsDelta other) const { return steps == other.steps; }
};

// OctoMap's defaults for a laser beam's endpoint and the cells it crosses.
inline constexpr double kDefaultHitProbability = 0.7;
inline constexpr double kDefaultMissProbability = 0.4;

// How a map clamps and classifies its cells. Probabilities, validated on construction of a map.
struct OccupancyParams {
  double clamp_min = 0.1192;          // OctoMap's default clamping range.
  double clamp_max = 0.971;
  double free_threshold = 0.25;       // The paper's p_min: free at or below (ROS map_server: 0.25).
  double occupied_threshold = 0.65;   // The paper's p_max: occupied at or above.

  // Throws agm::Error naming the field when a value is outside (0, 1) or out of order.
  void validate() const {
    auto check = [](const char* name, double value) {
      if (!(value > 0.0 && value < 1.0)) {
        throw Error(std::string("OccupancyParams.") + name +
                    ": expected a probability in (0, 1), got " + shortestNumber(value));
      }
    };
    check("clamp_min", clamp_min);
    check("clamp_max", clamp_max);
    check("free_threshold", free_threshold);
    check("occupied_threshold", occupied_threshold);
    if (!(clamp_min < clamp_max)) {
      throw Error("OccupancyParams: expected clamp_min < clamp_max, got " +
                  shortestNumber(clamp_min) + " >= " + shortestNumber(clamp_max));
    }
    // A cell's log-odds saturate at +-LogOdds::kMaxSteps steps (p from 0.00034 to 0.99966): a
    // threshold past that could never be reached. Clamps past it simply saturate.
    constexpr double kMaxLogOdds = LogOdds::kMaxSteps * LogOdds::kQuantum;
    if (detail::logit(occupied_threshold) > kMaxLogOdds) {
      throw Error("OccupancyParams.occupied_threshold: expected at most 0.99966 (a cell's log-odds saturate at " +
                  shortestNumber(kMaxLogOdds) + "), got " + shortestNumber(occupied_threshold));
    }
    if (detail::logit(free_threshold) < -kMaxLogOdds) {
      throw Error("OccupancyParams.free_threshold: expected at least 0.00034 (a cell's log-odds saturate at -" +
                  shortestNumber(kMaxLogOdds) + "), got " + shortestNumber(free_threshold));
    }
    if (!(free_threshold < occupied_threshold)) {
      throw Error("OccupancyParams: expected free_threshold < occupied_threshold, got " +
                  shortestNumber(free_threshold) + " >= " + shortestNumber(occupied_threshold));
    }
  }
};

// OccupancyParams in quantised form: the arithmetic of every update and query.
class OccupancyRules {
 public:
  constexpr OccupancyRules() : OccupancyRules(OccupancyParams{}) {}
  constexpr explicit OccupancyRules(const OccupancyParams& params)
      : clamp_min_(LogOdds::fromProbability(params.clamp_min).steps()),
        clamp_max_(LogOdds::fromProbability(params.clamp_max).steps()),
        free_at_most_(floorSteps(detail::logit(params.free_threshold))),
        occupied_at_least_(ceilSteps(detail::logit(params.occupied_threshold))) {}

  // The value of a cell holding 'cell' after the observation 'delta': an unknown cell starts
  // from the prior (0), and the result is clamped. Any 'delta.steps', INT_MIN and INT_MAX
  // included, is safe: the sum is taken in 64 bits.
  [[nodiscard]] constexpr LogOdds apply(LogOdds cell, LogOddsDelta delta) const {
    const long long base = cell.isUnknown() ? 0 : cell.steps();
    long long next = base + delta.steps;
    if (next < clamp_min_) next = clamp_min_;
    if (next > clamp_max_) next = clamp_max_;
    return LogOdds::fromSteps(static_cast<int>(next));
  }

  // Whether apply(cell, delta) != cell, without the arithmetic: a negative delta leaves only a
  // cell at the minimum clamp as it is, a positive one only a cell at the maximum, and a zero
  // delta every known cell inside the clamps (an unknown cell always changes: it becomes known).
  [[nodiscard]] constexpr bool changes(LogOdds cell, LogOddsDelta delta) const {
    if (delta.steps < 0) return cell.steps() != clamp_min_;
    if (delta.steps > 0) return cell.steps() != clamp_max_;
    return cell.isUnknown() || cell.steps() < clamp_min_ || cell.steps() > clamp_max_;
  }

  // Free at or below the free threshold, occupied at or above the occupied one, compared on
  // the quantised value so that every map type classifies a value the same way.
  // Without a branch (tree settling classifies every cell of a block): free_at_most_ is below
  // occupied_at_least_ (the thresholds are ordered), so at most one of the two terms is 1.
  [[nodiscard]] constexpr Occupancy classify(LogOdds cell) const {
    const bool known = !cell.isUnknown();
    const unsigned free = known & (cell.steps() <= free_at_most_);
    const unsigned occupied = known & (cell.steps() >= occupied_at_least_);
    return static_cast<Occupancy>(free * static_cast<unsigned>(Occupancy::Free) +
                                  occupied * static_cast<unsigned>(Occupancy::Occupied));
  }

  // The thresholds of classify() in steps: free at or below the first, occupied at or above
  // the second.
  [[nodiscard]] constexpr int freeAtMostSteps() const { return free_at_most_; }
  [[nodiscard]] constexpr int occupiedAtLeastSteps() const { return occupied_at_least_; }

  [[nodiscard]] constexpr LogOdds clampMin() const { return LogOdds::fromSteps(clamp_min_); }
  [[nodiscard]] constexpr LogOdds clampMax() const { return LogOdds::fromSteps(clamp_max_); }

 private:
  static constexpr int floorSteps(double log_odds) {
    const long rounded = detail::roundToLong(log_odds / LogOdds::kQuantum);
    return static_cast<int>(rounded * LogOdds::kQuantum > log_odds ? rounded - 1 : rounded);
  }
  static constexpr int ceilSteps(double log_odds) {
    const long rounded = detail::roundToLong(log_odds / LogOdds::kQuantum);
    return static_cast<int>(rounded * LogOdds::kQuantum < log_odds ? rounded + 1 : rounded);
  }

  int clamp_min_, clamp_max_, free_at_most_, occupied_at_least_;
};

}  // namespace agm
