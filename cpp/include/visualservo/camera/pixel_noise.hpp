#pragma once
/// Seeded measurement noise on pixel coordinates, for simulated sensors.

#include <string>

#include "visualservo/core/enum_names.hpp"
#include "visualservo/core/random.hpp"
#include "visualservo/core/types.hpp"

namespace visualservo {

/// Kind of noise: none, uniform in [-amplitude, amplitude), or Gaussian with standard deviation
/// `amplitude`, independently on u and on v.
enum class NoiseKind { kNone, kUniform, kGaussian };

template <>
struct EnumNames<NoiseKind> {
  static constexpr const char* noun = "noise kind";
  static constexpr const char* argument = "kind";
  static constexpr EnumName<NoiseKind> table[] = {
      {NoiseKind::kNone, "none"},
      {NoiseKind::kUniform, "uniform"},
      {NoiseKind::kGaussian, "gaussian"},
  };
};

/// Seeded noise on pixel coordinates.
///
/// Adds independent noise to u and v of every pixel. The object owns its generator: the same
/// seed and the same calls give the same noise, bit for bit.
class PixelNoise {
 public:
  /// Largest amplitude (pixels): a million pixels is noise far beyond any image, and larger ones
  /// (1e308) make the noisy pixels infinite.
  static constexpr double kMaxAmplitude = 1e6;

  /// amplitude_u, amplitude_v in pixels (0 <= amplitude <= 1e6): half-width
  /// (uniform) or sigma (Gaussian). Throws std::invalid_argument naming the amplitude otherwise.
  PixelNoise(NoiseKind kind, double amplitude_u, double amplitude_v, std::uint64_t seed = 0);

  /// Uniform noise in [-half_width, half_width) on u and v (pixels, at most 1e6).
  static PixelNoise uniform(double half_width_u, double half_width_v, std::uint64_t seed = 0);
  /// Gaussian noise with standard deviations (pixels, at most 1e6).
  static PixelNoise gaussian(double sigma_u, double sigma_v, std::uint64_t seed = 0);
  /// No noise.
  static PixelNoise none();

  /// Noisy copy of `pixels` (n, 2).
  Points2 apply(const Eigen::Ref<const Points2>& pixels);
  /// Adds the noise to `pixels` in place (no allocation).
  void apply_in_place(Eigen::Ref<Points2> pixels);

  /// Restarts the generator from `seed`.
  void reseed(std::uint64_t seed);

  NoiseKind kind() const { return kind_; }
  double amplitude_u() const { return amplitude_u_; }
  double amplitude_v() const { return amplitude_v_; }
  std::uint64_t seed() const { return random_.seed(); }
  std::string repr() const;

 private:
  double sample(double amplitude);

  NoiseKind kind_;
  double amplitude_u_, amplitude_v_;
  Random random_;
};

/// Pixels rounded to the nearest multiple of `step` (pixels, > 0): the quantisation of a sensor
/// that reports integer pixel coordinates when step = 1. A pixel with |p / step| >= 2^52 (a step
/// so small that p is already a multiple of it to within rounding) is kept as it is. Throws
/// std::invalid_argument naming "step" unless it is finite and > 0, "pixels" for NaN/inf.
Points2 quantize(const Eigen::Ref<const Points2>& pixels, double step = 1.0);

/// The same in place (NaN/inf pixels stay NaN/inf: the caller validates).
void quantize_in_place(Eigen::Ref<Points2> pixels, double step = 1.0);

}  // namespace visualservo
