#pragma once
// Division of 32-bit unsigned numbers by a divisor fixed in advance, as one multiply and a
// shift (Granlund and Montgomery, "Division by invariant integers using multiplication",
// PLDI 1994, the round-up method): a division instruction is several times slower, and a
// point query on an AdaptiveGrid divides twice. Exact for every n < 2^31 (the product then
// fits 64 bits); the lookup table's keys are local cells, below 2^31.

#include <cstdint>

namespace agm {

class UnsignedDivider {
 public:
  UnsignedDivider() = default;
  // Precondition: divisor >= 1.
  explicit UnsignedDivider(std::uint32_t divisor) {
    int bits = 0;  // The least 'bits' with 2^bits >= divisor.
    while ((std::uint64_t{1} << bits) < divisor) ++bits;
    shift_ = 32 + bits;
    // ceil(2^(32 + bits) / divisor) < 2^33.
    const std::uint64_t power = std::uint64_t{1} << shift_;
    multiplier_ = power / divisor + (power % divisor != 0 ? 1 : 0);
  }
  // floor(n / divisor). Precondition: n < 2^31.
  [[nodiscard]] std::uint64_t divide(std::uint32_t n) const { return (std::uint64_t{n} * multiplier_) >> shift_; }

 private:
  std::uint64_t multiplier_ = std::uint64_t{1} << 32;
  int shift_ = 32;
};

}  // namespace agm
