#include "simulation_timing.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <string>

#include "visualservo/core/checks.hpp"
#include "visualservo/core/random.hpp"
#include "visualservo/geometry/pose.hpp"
#include "visualservo/geometry/targets.hpp"
#include "visualservo/simulation/servo_simulation.hpp"

namespace visualservo::benchmarks {
namespace {

// bench._task("ibvs", 4, iterations) of python/visualservo/bench.py.
void bench_task(int iterations, SimulationSetup& s, SimulationOptions& o) {
  s.target = tetrahedron(0.1);
  s.camera = Camera(500.0, 500.0, 320.0, 240.0, 0.0, 640, 480);
  s.cTo = pose(Eigen::Vector3d(0.01, -0.01, 0.62), Eigen::Vector3d(0.05, -0.05, 0.1));
  s.cdTo = pose(Eigen::Vector3d(-0.01, 0.01, 0.55), Eigen::Vector3d(-0.03, 0.04, -0.05));
  o.servo.scheme = Scheme::kIbvs;
  o.servo.gain = AdaptiveGain(0.5);
  o.dt = 0.04;
  o.max_time = iterations * o.dt;
  o.tolerance_translation = 1e-300;
  o.tolerance_rotation = 1e-300;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

double simulated_iteration_us(int iterations, int repeats, bool record_history) {
  if (iterations < 1) fail_argument("iterations", "must be >= 1");
  if (repeats < 1) fail_argument("repeats", "must be >= 1");
  SimulationSetup setup;
  SimulationOptions options;
  bench_task(iterations, setup, options);
  options.record_history = record_history;
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < repeats + 1; ++k) {  // the first one warms the caches
    const auto start = std::chrono::steady_clock::now();
    const SimulationResult result = simulate(setup, options);
    const double seconds = seconds_since(start);
    if (result.iterations != iterations) {
      throw std::runtime_error("the bench task ran " + std::to_string(result.iterations) +
                               " iterations instead of " + std::to_string(iterations));
    }
    if (k > 0) best = std::min(best, seconds);
  }
  return 1e6 * best / iterations;
}

std::vector<double> simulate_many_seconds(int tasks, int iterations, int repeats,
                                          const std::vector<int>& threads) {
  if (tasks < 1) fail_argument("tasks", "must be >= 1");
  if (iterations < 1) fail_argument("iterations", "must be >= 1");
  if (repeats < 1) fail_argument("repeats", "must be >= 1");
  SimulationSetup base;
  SimulationOptions options;
  bench_task(iterations, base, options);
  options.record_history = false;
  Random random(2026);
  std::vector<SimulationSetup> setups(static_cast<std::size_t>(tasks), base);
  for (SimulationSetup& s : setups) {
    const Eigen::Vector3d t(random.uniform_symmetric(0.02), random.uniform_symmetric(0.02),
                            0.6 + random.uniform_symmetric(0.02));
    const Eigen::Vector3d r(random.uniform_symmetric(0.1), random.uniform_symmetric(0.1),
                            random.uniform_symmetric(0.1));
    s.cTo = pose(t, r);
  }
  const std::vector<SimulationOptions> shared{options};
  std::vector<double> best(threads.size(), std::numeric_limits<double>::infinity());
  for (int k = 0; k < repeats; ++k) {
    for (std::size_t j = 0; j < threads.size(); ++j) {
      const auto start = std::chrono::steady_clock::now();
      const std::vector<SimulationResult> results = simulate_many(setups, shared, threads[j]);
      best[j] = std::min(best[j], seconds_since(start));
      if (results.size() != setups.size()) throw std::runtime_error("simulate_many lost a task");
    }
  }
  return best;
}

}  // namespace visualservo::benchmarks

#include <cstdio>

namespace visualservo::benchmarks {

void print_simulation_rows(int repeats) {
  const int runs = std::max(3, std::min(30, repeats / 500));
  const int tasks = std::max(20, std::min(4000, repeats / 5));
  std::printf("\nWhole simulated loop, 4-point IBVS (simulate; best of %d runs)\n", runs);
  std::printf("  one iteration (1000-iteration run, no history): %6.3f us   (goal <= 0.5 us)\n",
              simulated_iteration_us(1000, runs, false));
  std::printf("  500-iteration run with history:                 %6.1f us   (goal <= 300 us)\n",
              500.0 * simulated_iteration_us(500, runs, true));
  const std::vector<double> s = simulate_many_seconds(tasks, 500, 3, {1, 2});
  std::printf(
      "  simulate_many, %d tasks of 500 iterations: 1 thread %.3f s, 2 threads %.3f s: "
      "%.2fx   (goal >= 1.95x on a quiet machine)\n",
      tasks, s[0], s[1], s[0] / s[1]);
}

}  // namespace visualservo::benchmarks
