// Python bindings of cpp/include/visualservo/robots/*.hpp.

#include "array_conversions.hpp"
#include "bind_areas.hpp"

namespace visualservo::bindings {

void bind_robots(py::module_& m) { (void)m; }

}  // namespace visualservo::bindings
