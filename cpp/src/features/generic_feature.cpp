#include "visualservo/features/generic_feature.hpp"

#include <utility>

#include "visualservo/core/all_finite.hpp"
#include "visualservo/core/checks.hpp"

namespace visualservo {

GenericFeature::GenericFeature(std::string name) : name_(std::move(name)) {}

void GenericFeature::set_desired(const Eigen::Ref<const Eigen::VectorXd>& s_star) {
  const std::string where = "feature '" + name_ + "': desired";
  if (s_star.size() < 1) fail_argument(where, "must have at least one component");
  if (!all_finite(s_star)) fail_argument(where, "must be finite (no NaN or inf)");
  s_star_ = s_star;
  finish_desired(true, "desired");
}

void GenericFeature::update(const Eigen::Ref<const Eigen::VectorXd>& s,
                            const Eigen::Ref<const Eigen::MatrixXd>& L) {
  if (!has_desired_) fail_argument("feature '" + name_ + "'", "has no desired value yet");
  const Eigen::Index m = s_star_.size();
  if (s.size() != m) {
    fail_argument("feature '" + name_ + "': s", "must have " + std::to_string(m) +
                                                    " components (as its desired value), got " +
                                                    std::to_string(s.size()));
  }
  if (L.rows() != m || L.cols() != 6) {
    fail_argument("feature '" + name_ + "': L", "must be " + std::to_string(m) + " x 6, got " +
                                                    std::to_string(L.rows()) + " x " +
                                                    std::to_string(L.cols()));
  }
  if (!all_finite(s)) {
    clear_value();
    fail_argument("feature '" + name_ + "': s", "must be finite (no NaN or inf)");
  }
  if (!all_finite(L)) {
    clear_value();
    fail_argument("feature '" + name_ + "': L", "must be finite (no NaN or inf)");
  }
  s_ = s;
  L_ = L;
  finish_update("s, L");
}

}  // namespace visualservo
