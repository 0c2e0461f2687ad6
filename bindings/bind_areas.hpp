#pragma once
// One binding function per area of the C++ core, each defined in bind_<area>.cpp.

#include <pybind11/pybind11.h>

namespace visualservo::bindings {

void bind_geometry(pybind11::module_& m);
void bind_camera(pybind11::module_& m);
void bind_features(pybind11::module_& m);
void bind_control(pybind11::module_& m);
void bind_estimation(pybind11::module_& m);
void bind_robots(pybind11::module_& m);
void bind_servo(pybind11::module_& m);
/// The members of a task stack (bind_task_features.cpp), called by bind_servo.
void bind_task_features(pybind11::module_& m);
void bind_simulation(pybind11::module_& m);
/// pickle and copy of the value types bound by the others (bind_pickling.cpp), called last.
void bind_pickling(pybind11::module_& m);

}  // namespace visualservo::bindings
