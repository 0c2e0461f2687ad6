#include "visualservo/features/partitioned_ibvs_features.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "visualservo/core/checks.hpp"
#include "visualservo/features/angle_error.hpp"
#include "visualservo/features/degenerate_feature.hpp"
#include "visualservo/features/point_interaction.hpp"  // eq. (2)

namespace visualservo {
namespace {

double cross(const Points2& p, int o, int a, int b) {
  return (p(a, 0) - p(o, 0)) * (p(b, 1) - p(o, 1)) - (p(a, 1) - p(o, 1)) * (p(b, 0) - p(o, 0));
}

// Convex hull of the points (Andrew's monotone chain) into hull (counter-clockwise in the
// (x, y) axes, no repeated vertex); returns the number of vertices. order (a permutation of
// 0..n-1, kept from the previous call: nearly sorted, so the insertion sort of std::sort is
// quick) and hull (size 2n + 1) are workspaces: no allocation.
Eigen::Index convex_hull(const Points2& p, std::vector<int>& order, std::vector<int>& hull) {
  const int n = static_cast<int>(p.rows());
  const auto before = [&p](int a, int b) {
    return p(a, 0) < p(b, 0) || (p(a, 0) == p(b, 0) && p(a, 1) < p(b, 1));
  };
  for (int i = 1; i < n; ++i) {  // insertion sort: linear when nearly sorted
    const int key = order[i];
    int j = i - 1;
    for (; j >= 0 && before(key, order[j]); --j) order[j + 1] = order[j];
    order[j + 1] = key;
  }
  int k = 0;
  for (int i = 0; i < n; ++i) {  // lower chain
    while (k >= 2 && cross(p, hull[k - 2], hull[k - 1], order[i]) <= 0.0) --k;
    hull[k++] = order[i];
  }
  for (int i = n - 2, lower = k + 1; i >= 0; --i) {  // upper chain
    while (k >= lower && cross(p, hull[k - 2], hull[k - 1], order[i]) <= 0.0) --k;
    hull[k++] = order[i];
  }
  return k - 1;  // the last vertex repeats the first
}

}  // namespace

PartitionedIbvsFeatures::PartitionedIbvsFeatures(const Camera& camera)
    : camera_(camera.pinhole()), inverse_fx_(1.0 / camera.fx()), inverse_fy_(1.0 / camera.fy()) {}

void PartitionedIbvsFeatures::compute(const Eigen::Ref<const Points2>& pixels,
                                      const Eigen::Ref<const Eigen::VectorXd>& depths,
                                      Eigen::VectorXd& s, InteractionMatrix& L, double& area,
                                      InteractionMatrix* A) {
  const Eigen::Index n = n_;
  const double fx = camera_.fx(), fy = camera_.fy(), skew = camera_.skew();
  const double cx = camera_.cx(), cy = camera_.cy();
  double xy_norm2 = 0.0;  // ||J_xy||_F^2 (the columns v_x, v_y, omega_x, omega_y of the points)
  for (Eigen::Index i = 0; i < n; ++i) {
    const double u = pixels(i, 0), v = pixels(i, 1);
    const double y = (v - cy) * inverse_fy_;
    const double x = (u - cx - skew * y) * inverse_fx_;
    xy_(i, 0) = x;
    xy_(i, 1) = y;
    s(2 * i) = u;
    s(2 * i + 1) = v;
    // normalized_point_interaction(x, y, Z) written entry by entry (a 2x6 temporary on the
    // stack costs a store-forwarding stall per point on this path).
    const double iz = 1.0 / depths(i);
    const double row_x[6] = {-iz, 0.0, x * iz, x * y, -(1.0 + x * x), y};
    const double row_y[6] = {0.0, -iz, y * iz, 1.0 + y * y, -x * y, -x};
    for (int k = 0; k < 6; ++k) {  // eq. (2)
      Ln_(2 * i, k) = row_x[k];
      Ln_(2 * i + 1, k) = row_y[k];
      const double a = fx * row_x[k] + skew * row_y[k], b = fy * row_y[k];
      L(2 * i, k) = a;
      L(2 * i + 1, k) = b;
      if (A != nullptr && k != 2 && k != 5) {
        (*A)(2 * i, k) = a;
        (*A)(2 * i + 1, k) = b;
        xy_norm2 += a * a + b * b;
      }
    }
  }
  xy_norm2_ = xy_norm2;
  // theta_z: the directed segment i -> j.
  const double dx = xy_(seg_j_, 0) - xy_(seg_i_, 0), dy = xy_(seg_j_, 1) - xy_(seg_i_, 1);
  const double d2 = dx * dx + dy * dy;
  if (!(d2 > 0.0)) {
    fail_degenerate("pixels", "the two points of the orientation segment coincide in the image");
  }
  s(2 * n) = std::atan2(dy, dx);
  const double inverse_d2 = 1.0 / d2;
  L.row(2 * n) = (dx * inverse_d2) * (Ln_.row(2 * seg_j_ + 1) - Ln_.row(2 * seg_i_ + 1)) -
                 (dy * inverse_d2) * (Ln_.row(2 * seg_j_) - Ln_.row(2 * seg_i_));
  // ln sigma: sigma^2 the area of the convex hull (shoelace), and its gradient.
  const Eigen::Index h = convex_hull(xy_, order_, hull_);
  hull_size_ = h;
  area = 0.0;
  for (Eigen::Index k = 0, prev = h - 1; k < h; prev = k++) {
    const int a = hull_[prev], b = hull_[k];
    area += 0.5 * (xy_(a, 0) * xy_(b, 1) - xy_(b, 0) * xy_(a, 1));
  }
  if (h < 3 || !(area > 1e-12 * d2)) {
    fail_degenerate("pixels",
                    "the points are collinear in the image: the feature polygon has no area");
  }
  s(2 * n + 1) = 0.5 * std::log(area);
  Eigen::Matrix<double, 1, 6> row = Eigen::Matrix<double, 1, 6>::Zero();
  for (Eigen::Index k = 0, prev = h - 1; k < h; prev = k++) {
    const int p = hull_[prev], c = hull_[k], q = hull_[k + 1 < h ? k + 1 : 0];
    const double ax = 0.5 * (xy_(q, 1) - xy_(p, 1)), ay = 0.5 * (xy_(p, 0) - xy_(q, 0));
    row += ax * Ln_.row(2 * c) + ay * Ln_.row(2 * c + 1);
  }
  L.row(2 * n + 1) = row * (0.5 / area);
}

void PartitionedIbvsFeatures::set_desired(const Eigen::Ref<const Points2>& pixels,
                                          const Eigen::Ref<const Eigen::VectorXd>& depths) {
  require_pixels_and_depths(pixels, depths);
  n_ = pixels.rows();
  const Eigen::Index m = 2 * n_ + 2;
  xy_.resize(n_, 2);
  Ln_.resize(2 * n_, 6);
  order_.resize(static_cast<std::size_t>(n_));
  std::iota(order_.begin(), order_.end(), 0);
  hull_.assign(static_cast<std::size_t>(2 * n_ + 1), 0);
  // The longest segment of the desired image (normalized coordinates) gives theta_z.
  const Points2 xy = camera_.normalize(pixels);
  double longest = -1.0;
  for (Eigen::Index i = 0; i < n_; ++i) {
    for (Eigen::Index j = i + 1; j < n_; ++j) {
      const double d = (xy.row(j) - xy.row(i)).squaredNorm();
      if (d > longest) longest = d, seg_i_ = i, seg_j_ = j;
    }
  }
  Eigen::VectorXd s_star(m);
  InteractionMatrix L_star(m, 6);
  compute(pixels, depths, s_star, L_star, area_star_, nullptr);
  const double l_wz = L_star(2 * n_, 5), l_vz = L_star(2 * n_ + 1, 2);
  if (!(std::abs(l_vz) > 1e-9)) {
    fail_degenerate("depths",
                    "the polygon area does not change with v_z at the desired pose: the "
                    "partitioned law cannot control the depth");
  }
  gain_wz_ = 1.0 / l_wz;  // -1 exactly: the image rotates at -omega_z
  gain_vz_ = 1.0 / l_vz;  // about Z* for a target parallel to the image plane
  s_star_ = s_star;
  finish_desired(L_star.allFinite(), "pixels, depths");  // s, e, L zeros until update
  A_.setZero(m, 6);
  b_.setZero(m);
  pixels_ws_.setZero(n_, 2);
  depths_ws_.setZero(n_);
}

void PartitionedIbvsFeatures::set_desired_from_points(const Eigen::Ref<const Points3>& points_d) {
  set_desired_from_projection(camera_, points_d, [this](const Points2& pixels, const auto& depths) {
    set_desired(pixels, depths);
  });
}

void PartitionedIbvsFeatures::update(const Eigen::Ref<const Points2>& pixels,
                                     const Eigen::Ref<const Eigen::VectorXd>& depths) {
  require_desired("update");
  require_pixels_and_depths(pixels, depths, n_);
  update_value("pixels, depths", [&] { compute(pixels, depths, s_, L_, area_, &A_); });  // and A
  const Eigen::Index n2 = 2 * n_;
  e_(n2) = wrap_angle_period(e_(n2));
  // The partitioned law as v = -lambda A^+ b (see the header). The columns v_z and omega_z of
  // A's top rows stay zero from set_desired.
  const double x_vz = gain_vz_ * e_(n2 + 1), x_wz = gain_wz_ * e_(n2);
  const double c = 0.5 * std::sqrt(xy_norm2_);
  A_(n2, 5) = c;
  A_(n2 + 1, 2) = c;
  for (Eigen::Index r = 0; r < n2; ++r) b_(r) = e_(r) - L_(r, 2) * x_vz - L_(r, 5) * x_wz;
  b_(n2) = c * x_wz;
  b_(n2 + 1) = c * x_vz;
}

void PartitionedIbvsFeatures::update_from_points(const Eigen::Ref<const Points3>& points_c) {
  update_from_projection(camera_, points_c, n_, pixels_ws_, depths_ws_,
                         /*clear_on_overflow=*/false, [this] { update(pixels_ws_, depths_ws_); });
}

std::string PartitionedIbvsFeatures::repr() const {
  std::ostringstream os;
  os << "PartitionedIbvsFeatures(points=" << n_ << ", segment=(" << seg_i_ << ", " << seg_j_
     << "), camera=" << camera_.repr() << ")";
  return os.str();
}

}  // namespace visualservo
