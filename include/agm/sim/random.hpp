#pragma once
// Random numbers that are the same on every run and every standard library: std::mt19937_64
// is fully specified by the standard, but std::normal_distribution is not, so the Gaussian
// is sampled here (Box-Muller) from the generator's raw 64-bit output.

#include <cstdint>
#include <random>

namespace agm::sim {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  // Uniform on [0, 1), with 53 random bits.
  [[nodiscard]] double uniform();

  // Standard normal (mean 0, sigma 1).
  [[nodiscard]] double normal();

  // Normal with mean 0 and standard deviation 'sigma'. Draws even when 'sigma' is 0, so
  // turning one noise source off does not shift the others' streams.
  [[nodiscard]] double normal(double sigma) { return sigma * normal(); }

  // The raw engine, for tests that check the stream against the standard's reference values.
  [[nodiscard]] std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;  // Box-Muller makes two samples; the second waits here.
  bool has_spare_ = false;
};

// A well-mixed 64-bit value from 'seed' and 'stream' (SplitMix64), so each noise source of
// one simulation gets its own independent generator from the world's single seed.
[[nodiscard]] std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream);

}  // namespace agm::sim
