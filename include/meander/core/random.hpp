#pragma once
// Seeded random streams, one per purpose (DESIGN.md §2), with distributions written here so that
// the numbers are the same on every standard library (std::normal_distribution is not portable).

#include <cstdint>
#include <string_view>

namespace meander {

// xoshiro256** (Blackman & Vigna): small, fast, and its output sequence is fully specified.
class Rng {
 public:
  explicit Rng(uint64_t seed);

  // A deterministic, independent stream for one purpose, e.g. Rng::ForPurpose(seed, "odometry").
  static Rng ForPurpose(uint64_t seed, std::string_view purpose);

  uint64_t NextU64();
  // Uniform in [0, 1), 53 random bits.
  double Uniform();
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Uniform integer in [0, n), n > 0, without modulo bias.
  uint64_t UniformInt(uint64_t n);
  // Standard normal by the Marsaglia polar method (the spare value is kept).
  double Normal();
  double Normal(double mean, double stddev) { return mean + stddev * Normal(); }
  // Von Mises with mean mu and concentration kappa >= 0 (Best & Fisher 1979); result in [-pi, pi).
  double VonMises(double mu, double kappa);

 private:
  uint64_t s_[4];
  bool has_spare_ = false;
  double spare_ = 0.0;
};

// SplitMix64 step, used for seeding and for hashing purposes into seeds.
uint64_t SplitMix64(uint64_t& state);

}  // namespace meander
