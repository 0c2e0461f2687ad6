// The compiled core of visualservo, imported as visualservo._core.

#include <pybind11/pybind11.h>

#include "bind_areas.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "visualservo C++ core (Eigen): geometry, cameras, stereo rigs, features, control, "
      "estimation, robots";
  visualservo::bindings::bind_geometry(m);
  visualservo::bindings::bind_camera(m);
  visualservo::bindings::bind_features(m);
  visualservo::bindings::bind_control(m);
  visualservo::bindings::bind_estimation(m);
  visualservo::bindings::bind_robots(m);
  visualservo::bindings::bind_servo(m);
  visualservo::bindings::bind_simulation(m);
  visualservo::bindings::bind_pickling(m);
}
