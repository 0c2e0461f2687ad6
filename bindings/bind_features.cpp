// Python bindings of cpp/include/visualservo/features/*.hpp.

#include "array_conversions.hpp"
#include "bind_areas.hpp"

namespace visualservo::bindings {

void bind_features(py::module_& m) { (void)m; }

}  // namespace visualservo::bindings
