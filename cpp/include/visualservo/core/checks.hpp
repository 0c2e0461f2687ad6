#pragma once
/// Input validation at the library boundary. Every check throws std::invalid_argument with a
/// message that names the argument and says what is wrong.

#include <Eigen/Core>
#include <cmath>
#include <stdexcept>
#include <string>

namespace visualservo {

/// Throws std::invalid_argument("<name>: <what>").
[[noreturn]] void fail_argument(const std::string& name, const std::string& what);

/// Requires every coefficient of `m` to be finite (no NaN, no inf).
template <typename Derived>
void require_finite(const Eigen::DenseBase<Derived>& m, const std::string& name) {
  if (!m.allFinite()) fail_argument(name, "contains NaN or inf");
}

/// Requires a finite scalar.
void require_finite(double value, const std::string& name);

/// Requires a finite value > 0.
void require_positive(double value, const std::string& name);

/// Requires a finite value >= 0.
void require_non_negative(double value, const std::string& name);

}  // namespace visualservo
