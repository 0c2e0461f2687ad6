// visualservo_bench: the C++ figures of benchmarks/, printed (no binding overhead).
// Usage: visualservo_bench [repeats]   (default 20000 control iterations, 2000 poses per figure)

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "control_iteration.hpp"
#include "estimation_timing.hpp"
#include "photometric_timing.hpp"
#include "simulation_timing.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/targets.hpp"

namespace vs = visualservo;

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 20000;
  if (repeats < 1) {
    std::fprintf(stderr, "usage: %s [repeats >= 1]\n", argv[0]);
    return 2;
  }
  std::printf("Control path (features, L, pseudo-inverse, twist), microseconds per iteration\n");
  std::printf("  %-20s%10s%11s\n", "scheme", "4 points", "20 points");
  for (const auto& entry : vs::EnumNames<vs::Scheme>::table) {
    const vs::Scheme scheme = entry.value;
    std::printf("  %-20s%10.2f%11.2f\n", vs::scheme_name(scheme),
                vs::benchmarks::control_iteration_us(scheme, 4, repeats),
                vs::benchmarks::control_iteration_us(scheme, 20, repeats));
  }
  std::printf("  %-20s%10.2f%11.2f\n", "ibvs (mean L)",
              vs::benchmarks::control_iteration_us(vs::Scheme::kIbvs, 4, repeats,
                                                   vs::InteractionChoice::kMean),
              vs::benchmarks::control_iteration_us(vs::Scheme::kIbvs, 20, repeats,
                                                   vs::InteractionChoice::kMean));

  std::printf("\nPhotometric servoing on 160 x 120, microseconds per iteration\n");
  for (const auto& name : vs::benchmarks::photometric_benchmark_names()) {
    const double us = vs::benchmarks::photometric_iteration_us(name, std::max(1, repeats / 50));
    std::printf("  %-20s%10.1f  (%.0f iterations/s)\n", name.c_str(), us, 1e6 / us);
  }

  std::printf("\nPOSIT, microseconds per pose (noise-free, 1 m ahead)\n");
  const vs::Camera camera(800.0, 800.0, 320.0, 240.0, 0.0, 640, 480);
  const vs::Pose cTo = vs::pose(Eigen::Vector3d(0.03, -0.02, 1.0), Eigen::Vector3d(0.4, -0.3, 0.2));
  std::mt19937 random(7);
  std::uniform_real_distribution<double> box(-0.1, 0.1);
  for (const int n : {4, 8, 20, 100}) {
    vs::Points3 model(n, 3);
    for (int i = 0; i < n; ++i) model.row(i) << box(random), box(random), box(random);
    const vs::Posit solver(model);
    const vs::Points2 pixels = camera.project(vs::transform_points(cTo, model));
    vs::PositOptions options;
    const double plain =
        vs::benchmarks::estimation_us(solver, pixels, camera, options, std::max(1, repeats / 10));
    options.refine = true;
    const double refined =
        vs::benchmarks::estimation_us(solver, pixels, camera, options, std::max(1, repeats / 10));
    std::printf("  n = %3d: POSIT %8.2f, POSIT + refinement %8.2f\n", n, plain, refined);
  }
  vs::benchmarks::print_simulation_rows(repeats);
  return 0;
}
