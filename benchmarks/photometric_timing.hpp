#pragma once
/// Micro-benchmarks of photometric servoing: the feature update with its 6x6
/// Levenberg-Marquardt solve, and a whole PhotometricServo iteration. Part of benchmarks/ (not
/// of the installed library); the other feature families are timed per scheme by
/// control_iteration_us.

#include <string>
#include <vector>

namespace visualservo::benchmarks {

/// The names known to photometric_iteration_us: "photometric_desired", "photometric_current"
/// (PhotometricFeatures on 160 x 120 images with L at the desired / current image: update, then
/// the 6x6 solve of H v = g), "photometric_loop" (a whole PhotometricServo iteration: rendering,
/// features, Levenberg-Marquardt step, integration, on 160 x 120).
std::vector<std::string> photometric_benchmark_names();

/// Mean wall-clock microseconds of one iteration of `name` over `repeats` (after a warm-up).
/// Measurements alternate between two precomputed images. Throws std::invalid_argument for an
/// unknown name or repeats < 1.
double photometric_iteration_us(const std::string& name, int repeats);

}  // namespace visualservo::benchmarks
