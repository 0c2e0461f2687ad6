// Python bindings of cpp/include/visualservo/estimation/*.hpp.

#include "array_conversions.hpp"
#include "bind_areas.hpp"

namespace visualservo::bindings {

void bind_estimation(py::module_& m) { (void)m; }

}  // namespace visualservo::bindings
