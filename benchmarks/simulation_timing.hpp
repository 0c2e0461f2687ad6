#pragma once
/// Timings of the whole simulated servo loop: one simulated 4-point IBVS
/// iteration of simulate() (sensing, features, L, pseudo-inverse, twist, integration, status
/// checks), a whole 500-iteration run with its history, and simulate_many on 1 and 2 threads.
/// The task is that of `python benchmarks/python/bench.py` (bench._task): the tetrahedron of edge
/// 0.1 m, a 500 px camera (640 x 480), lambda = 0.5, dt = 0.04 s, tolerances 1e-300 so that every
/// run takes exactly its `iterations` steps. Part of benchmarks/ (not of the installed library).

#include <vector>

namespace visualservo::benchmarks {

/// Best over `repeats` of the microseconds per iteration of simulate() on the bench task run for
/// `iterations` steps, with or without the history. Throws std::invalid_argument for
/// iterations < 1 or repeats < 1, std::runtime_error if a run does not take every step.
double simulated_iteration_us(int iterations, int repeats, bool record_history);

/// Best over `repeats` of the seconds of simulate_many() over `tasks` runs of `iterations` steps
/// (no history) from seeded random starts around the bench task, on each thread count of
/// `threads`, measured interleaved (one repetition of every count, then the next) so that a load
/// change hits them alike. Returns one figure per entry of `threads`.
std::vector<double> simulate_many_seconds(int tasks, int iterations, int repeats,
                                          const std::vector<int>& threads);

}  // namespace visualservo::benchmarks

namespace visualservo::benchmarks {

/// Prints the simulation rows with their goals (visualservo_bench [repeats]): the
/// default repeats = 20000 times 4,000 simulate_many tasks; fewer repeats, fewer tasks (CI's
/// short mode).
void print_simulation_rows(int repeats);

}  // namespace visualservo::benchmarks
