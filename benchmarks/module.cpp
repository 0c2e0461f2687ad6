// visualservo._bench: the C++ timings of benchmarks/ for `python benchmarks/python/bench.py`. Built
// in the build tree next to visualservo._core, never installed (see benchmarks/README.md).

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "../bindings/casters.hpp"
#include "control_iteration.hpp"
#include "estimation_timing.hpp"
#include "photometric_timing.hpp"
#include "simulation_timing.hpp"
#include "visualservo/core/checks.hpp"

namespace vs = visualservo;
namespace py = pybind11;
using visualservo::bindings::named_errors;

PYBIND11_MODULE(_bench, m) {
  m.doc() = "C++ timings of benchmarks/ (build tree only; not part of the installed package)";
  py::module_::import("visualservo._core");  // Camera and the other bound types
  m.def(
      "schemes",
      []() {
        std::vector<std::string> names;
        for (const auto& entry : vs::EnumNames<vs::Scheme>::table) names.emplace_back(entry.name);
        return names;
      },
      "The scheme names of `Scheme` timed by control_iteration_us, as simulate takes them.");
  m.def(
      "control_iteration_us",
      [](const std::string& scheme, int n_points, int repeats, const std::string& interaction) {
        return vs::benchmarks::control_iteration_us(vs::scheme_from_name(scheme), n_points, repeats,
                                                    vs::interaction_choice_from_name(interaction));
      },
      py::arg("scheme"), py::arg("n_points") = 4, py::arg("repeats") = 10000,
      py::arg("interaction") = "current", named_errors,
      "Mean microseconds of one control iteration of `scheme` with n_points points "
      "(benchmarks/control_iteration.hpp).");
  m.def("photometric_names", &vs::benchmarks::photometric_benchmark_names,
        "The names known to photometric_iteration_us (benchmarks/photometric_timing.hpp).");
  m.def("photometric_iteration_us", &vs::benchmarks::photometric_iteration_us, py::arg("name"),
        py::arg("repeats") = 300, named_errors,
        "Mean microseconds of one photometric iteration on 160 x 120 images "
        "(benchmarks/photometric_timing.hpp).");
  m.def(
      "estimation_us",
      [](const Eigen::Ref<const vs::Points3>& object_points,
         const Eigen::Ref<const vs::Points2>& image_points, const vs::Camera& camera, bool refine,
         int repeat) {
        const vs::Posit solver(object_points);
        vs::PositOptions options;
        options.refine = refine;
        py::gil_scoped_release release;
        return vs::benchmarks::estimation_us(solver, image_points, camera, options, repeat);
      },
      py::arg("object_points"), py::arg("image_points"), py::arg("camera"), py::kw_only(),
      py::arg("refine") = false, py::arg("repeat") = 1000, named_errors,
      "Mean microseconds of one Posit.estimate call timed inside C++ "
      "(benchmarks/estimation_timing.hpp).");
  // The whole simulated loop (benchmarks/simulation_timing.hpp).
  m.def(
      "simulated_iteration_us",
      [](int iterations, int repeats, bool record_history) {
        py::gil_scoped_release release;
        return vs::benchmarks::simulated_iteration_us(iterations, repeats, record_history);
      },
      py::arg("iterations") = 1000, py::arg("repeats") = 10, py::arg("record_history") = false,
      named_errors,
      "Best microseconds per iteration of a simulate() run of the bench task (4-point IBVS) "
      "taking `iterations` steps (benchmarks/simulation_timing.hpp).");
  m.def(
      "simulate_many_seconds",
      [](int tasks, int iterations, int repeats, const std::vector<int>& threads) {
        py::gil_scoped_release release;
        return vs::benchmarks::simulate_many_seconds(tasks, iterations, repeats, threads);
      },
      py::arg("tasks") = 4000, py::arg("iterations") = 500, py::arg("repeats") = 3,
      py::arg("threads") = std::vector<int>{1, 2}, named_errors,
      "Best seconds of simulate_many over `tasks` bench runs on each thread count, measured "
      "interleaved (benchmarks/simulation_timing.hpp).");
}
