// Python bindings of cpp/include/visualservo/control/*.hpp.

#include "array_conversions.hpp"
#include "bind_areas.hpp"

namespace visualservo::bindings {

void bind_control(py::module_& m) { (void)m; }

}  // namespace visualservo::bindings
