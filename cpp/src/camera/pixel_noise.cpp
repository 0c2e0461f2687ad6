#include "visualservo/camera/pixel_noise.hpp"

#include <cmath>
#include <sstream>

#include "visualservo/core/checks.hpp"

namespace visualservo {

namespace {

void require_amplitude(double value, const char* name) {
  require_non_negative(value, name);
  if (value > PixelNoise::kMaxAmplitude) {
    std::ostringstream os;
    os << "must be <= " << PixelNoise::kMaxAmplitude << " pixels (noise beyond any image), got "
       << value;
    fail_argument(name, os.str());
  }
}

}  // namespace

PixelNoise::PixelNoise(NoiseKind kind, double amplitude_u, double amplitude_v, std::uint64_t seed)
    : kind_(kind), amplitude_u_(amplitude_u), amplitude_v_(amplitude_v), random_(seed) {
  require_amplitude(amplitude_u, "amplitude_u");
  require_amplitude(amplitude_v, "amplitude_v");
}

PixelNoise PixelNoise::uniform(double half_width_u, double half_width_v, std::uint64_t seed) {
  require_amplitude(half_width_u, "half_width_u");
  require_amplitude(half_width_v, "half_width_v");
  return PixelNoise(NoiseKind::kUniform, half_width_u, half_width_v, seed);
}

PixelNoise PixelNoise::gaussian(double sigma_u, double sigma_v, std::uint64_t seed) {
  require_amplitude(sigma_u, "sigma_u");
  require_amplitude(sigma_v, "sigma_v");
  return PixelNoise(NoiseKind::kGaussian, sigma_u, sigma_v, seed);
}

PixelNoise PixelNoise::none() { return PixelNoise(NoiseKind::kNone, 0.0, 0.0, 0); }

double PixelNoise::sample(double amplitude) {
  switch (kind_) {
    case NoiseKind::kUniform:
      return random_.uniform_symmetric(amplitude);
    case NoiseKind::kGaussian:
      return amplitude * random_.normal();
    case NoiseKind::kNone:
      break;
  }
  return 0.0;
}

void PixelNoise::apply_in_place(Eigen::Ref<Points2> pixels) {
  if (kind_ == NoiseKind::kNone) return;
  for (Eigen::Index i = 0; i < pixels.rows(); ++i) {
    pixels(i, 0) += sample(amplitude_u_);
    pixels(i, 1) += sample(amplitude_v_);
  }
}

Points2 PixelNoise::apply(const Eigen::Ref<const Points2>& pixels) {
  require_finite(pixels, "pixels");
  Points2 noisy = pixels;
  apply_in_place(noisy);
  return noisy;
}

void PixelNoise::reseed(std::uint64_t seed) { random_ = Random(seed); }

std::string PixelNoise::repr() const {
  std::ostringstream os;
  const char* name = kind_ == NoiseKind::kUniform    ? "uniform"
                     : kind_ == NoiseKind::kGaussian ? "gaussian"
                                                     : "none";
  os << "PixelNoise(kind='" << name << "', amplitude_u=" << amplitude_u_
     << ", amplitude_v=" << amplitude_v_ << ", seed=" << random_.seed() << ")";
  return os.str();
}

void quantize_in_place(Eigen::Ref<Points2> pixels, double step) {
  if (!(std::isfinite(step) && step > 0.0)) require_positive(step, "step");
  // Where |p / step| >= 2^52 (or overflows, for a denormal step) every double near p is
  // already a multiple of step to within rounding: p is kept instead of inf * step.
  constexpr double kExact = 4503599627370496.0;  // 2^52
  for (Eigen::Index i = 0; i < pixels.rows(); ++i) {
    for (Eigen::Index j = 0; j < 2; ++j) {
      const double q = pixels(i, j) / step;
      if (!(std::abs(q) < kExact)) continue;
      const double r = step * std::round(q);
      // Near the largest double the nearest multiple may not exist: the next one towards zero.
      pixels(i, j) = std::isfinite(r) ? r : step * std::trunc(q);
    }
  }
}

Points2 quantize(const Eigen::Ref<const Points2>& pixels, double step) {
  require_finite(pixels, "pixels");
  Points2 q = pixels;
  quantize_in_place(q, step);
  return q;
}

}  // namespace visualservo
