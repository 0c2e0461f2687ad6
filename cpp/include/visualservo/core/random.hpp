#pragma once
/// A small, fast, seedable pseudo-random generator (xoshiro256**, seeded by splitmix64) with its
/// own uniform and normal variates, so that the same seed gives the same numbers bit for bit on
/// every platform and standard library. Each object owns its state: no global state.

#include <cstdint>

namespace visualservo {

class Random {
 public:
  explicit Random(std::uint64_t seed = 0);

  /// Next raw 64-bit output.
  std::uint64_t next();
  /// Uniform in [0, 1), 53 random bits.
  double uniform();
  /// Uniform in [-half_width, half_width).
  double uniform_symmetric(double half_width);
  /// Standard normal (mean 0, standard deviation 1), by the polar Box-Muller method.
  double normal();

  std::uint64_t seed() const { return seed_; }

 private:
  std::uint64_t seed_;
  std::uint64_t state_[4];
  bool has_spare_normal_ = false;
  double spare_normal_ = 0.0;
};

}  // namespace visualservo
