#include "visualservo/features/point_moment_features.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>

#include "visualservo/core/checks.hpp"
#include "visualservo/features/angle_error.hpp"
#include "visualservo/features/degenerate_feature.hpp"
#include "visualservo/features/point_interaction.hpp"

namespace visualservo {

namespace {
using Complex = std::complex<double>;
// Thresholds of the data's choices (docs in the header): a normalized moment strength below
// kChoiceThreshold does not define an orientation or an invariant; below kReferenceThreshold
// c_21 does not define the full-turn branch.
constexpr double kChoiceThreshold = 0.2;
constexpr double kReferenceThreshold = 0.05;
constexpr double kNoOrientation = 1e-6;
constexpr double kTwoPi = 2.0 * M_PI;

// Complex products by their real formulas: std::complex's operator* and operator/ handle inf
// and NaN by a library call (C99 Annex G), several times slower on the per-update path; the
// inputs here are finite (checked), the outputs checked by update_value's finish_update.
inline Complex mul(const Complex& p, const Complex& q) {
  return {p.real() * q.real() - p.imag() * q.imag(), p.real() * q.imag() + p.imag() * q.real()};
}
inline Complex times_i(const Complex& p) { return {-p.imag(), p.real()}; }

// exp(-2 pi i j / h) for h = 2, 3, 4 and j < h: the turn from branch 0 of alpha to branch j.
constexpr double kHalfRoot3 = 0.86602540378443864676;
const Complex kBranchTurn[5][4] = {
    {},
    {},
    {{1.0, 0.0}, {-1.0, 0.0}},
    {{1.0, 0.0}, {-0.5, -kHalfRoot3}, {-0.5, kHalfRoot3}},
    {{1.0, 0.0}, {0.0, -1.0}, {-1.0, 0.0}, {0.0, 1.0}},
};
}  // namespace

PointMomentFeatures::PointMomentFeatures(const Camera& camera, MomentOrientation orientation,
                                         MomentInvariants invariants)
    : camera_(camera.pinhole()),
      inverse_fx_(1.0 / camera.fx()),
      inverse_fy_(1.0 / camera.fy()),
      orientation_option_(orientation),
      invariants_option_(invariants) {}

double PointMomentFeatures::alpha_period() const {
  return full_turn_ ? kTwoPi : kTwoPi / static_cast<double>(harmonic_);
}

void PointMomentFeatures::choose(const Points2& xy) {
  const Eigen::RowVector2d g = xy.colwise().mean();
  double a = 0.0, sum3 = 0.0, sum4 = 0.0;
  Complex c20, c21, c30, c40;
  for (Eigen::Index k = 0; k < xy.rows(); ++k) {
    const Complex z(xy(k, 0) - g(0), xy(k, 1) - g(1));
    const double r2 = std::norm(z);
    a += r2;
    sum3 += r2 * std::sqrt(r2);
    sum4 += r2 * r2;
    c20 += z * z;
    c21 += z * r2;
    c30 += z * z * z;
    c40 += (z * z) * (z * z);
  }
  if (!(a > 0.0)) fail_degenerate("pixels", "the points coincide in the image: no moments");
  const double r2 = std::abs(c20) / a, r3 = std::abs(c30) / sum3, r4 = std::abs(c40) / sum4;
  orientation_ = orientation_option_;
  if (orientation_ == MomentOrientation::kAuto) {
    if (r2 >= kChoiceThreshold) {
      orientation_ = MomentOrientation::kSecondOrder;
    } else if (r4 >= kChoiceThreshold) {
      orientation_ = MomentOrientation::kFourthOrder;
    } else if (r3 >= kChoiceThreshold) {
      orientation_ = MomentOrientation::kThirdOrder;
    } else if (std::max({r2, r3, r4}) > kNoOrientation) {  // the strongest of weak moments
      orientation_ = r2 >= r3 && r2 >= r4 ? MomentOrientation::kSecondOrder
                     : r4 >= r3           ? MomentOrientation::kFourthOrder
                                          : MomentOrientation::kThirdOrder;
    } else {
      fail_degenerate("pixels",
                      "the moments up to order 4 of the points define no orientation alpha "
                      "(c20 = c30 = c40 = 0, e.g. a regular pentagon seen fronto-parallel)");
    }
  }
  harmonic_ = orientation_ == MomentOrientation::kSecondOrder  ? 2
              : orientation_ == MomentOrientation::kThirdOrder ? 3
                                                               : 4;
  invariants_ = invariants_option_;
  if (invariants_ == MomentInvariants::kAuto) {
    invariants_ = r2 >= kChoiceThreshold && r3 >= kChoiceThreshold ? MomentInvariants::kAsymmetric
                                                                   : MomentInvariants::kSymmetric;
  }
  full_turn_ = std::abs(c21) >= kReferenceThreshold * sum3;
  // c_30 is the orientation moment of a 3-fold symmetric set (and S = |c_30| / a^(3/2) is then
  // stationary): S is built from c_21 there, which the 3-fold symmetry cancels.
  first_harmonic_ = harmonic_ == 3;
  derotation_ = first_harmonic_ ? (full_turn_ ? 1 : 0) : (full_turn_ ? 3 : 4);
}

template <int H, bool Symmetric>
void PointMomentFeatures::compute_as(const Eigen::Ref<const Points2>& pixels,
                                     const Eigen::Ref<const Eigen::VectorXd>& depths,
                                     Eigen::VectorXd& s, InteractionMatrix& L) {
  constexpr int h = H;
  constexpr bool symmetric = Symmetric, first_harmonic = H == 3;
  const Eigen::Index n = n_;
  const double inv_n = 1.0 / static_cast<double>(n);
  double xg = 0.0, yg = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double y = (pixels(k, 1) - camera_.cy()) * inverse_fy_;
    const double x = (pixels(k, 0) - camera_.cx() - camera_.skew() * y) * inverse_fx_;
    xy_(k, 0) = x;
    xy_(k, 1) = y;
    xg += x;
    yg += y;
  }
  xg *= inv_n;
  yg *= inv_n;
  double m20 = 0, m11 = 0, m02 = 0, m30 = 0, m21 = 0, m12 = 0, m03 = 0;
  Complex c40;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double X = xy_(k, 0) - xg, Y = xy_(k, 1) - yg;
    m20 += X * X, m11 += X * Y, m02 += Y * Y;
    m30 += X * X * X, m21 += X * X * Y, m12 += X * Y * Y, m03 += Y * Y * Y;
    if constexpr (h == 4) {
      const Complex z2(X * X - Y * Y, 2.0 * X * Y);
      c40 += mul(z2, z2);
    }
  }
  const double a = m20 + m02;
  if (!(a > 0.0)) fail_degenerate("pixels", "the points coincide in the image: no moments");
  const double c1 = m20 - m02, s1 = 2.0 * m11, I1 = c1 * c1 + s1 * s1;
  const double c2 = m03 - 3.0 * m21, s2 = m30 - 3.0 * m12, I2 = c2 * c2 + s2 * s2;
  // Complex moments: c_20 = c1 + i s1, c_30 = s2 - i c2, c_21 = (mu30 + mu12) + i (mu21 + mu03).
  const Complex c20(c1, s1), c30(s2, -c2), c21(m30 + m12, m21 + m03);
  const Complex o = h == 2 ? c20 : h == 3 ? c30 : c40;
  const double a2 = a * a, a3 = a2 * a;
  if (!(std::norm(o) > 1e-12 * (h == 2 ? a2 : h == 3 ? a3 : a2 * a2))) {
    fail_degenerate("pixels", h == 2 ? "the second-order moments of the points are isotropic "
                                       "(mu20 = mu02, mu11 = 0, e.g. a square seen "
                                       "fronto-parallel): the orientation alpha is undefined"
                                     : "the orientation moment of the points vanishes: the "
                                       "orientation alpha is undefined");
  }
  const double inv_h = 1.0 / h;
  double alpha = std::atan2(o.imag(), o.real()) * inv_h;
  // exp(-i alpha); for the asymmetric invariants only its direction is used (the full-turn
  // branch), so with c_20 a positive multiple of it without trigonometry: exp(i arg(o) / 2) is
  // along |o| + o (Re o >= 0) or along |Im o| + i sign(Im o) (|o| - Re o) (Re o < 0), the sign
  // of Im o taken as atan2 takes it (signbit).
  Complex turn;
  if constexpr (h == 2 && !symmetric) {
    const double r = std::sqrt(std::norm(o));
    turn = o.real() >= 0.0
               ? Complex(r + o.real(), -o.imag())
               : Complex(std::abs(o.imag()), std::signbit(o.imag()) ? r - o.real() : o.real() - r);
  } else {
    turn = Complex(std::cos(alpha), -std::sin(alpha));
  }
  if (full_turn_) {
    // The branch alpha + 2 pi j / h whose c_21 exp(-i alpha) is nearest the desired direction:
    // the largest Re(q exp(-2 pi i j / h)), q = c_21 exp(-i alpha) conj(reference).
    const Complex q = mul(mul(c21, turn), Complex(reference_x_, -reference_y_));
    int best = 0;
    for (int j = 1; j < h; ++j) {
      if (mul(q, kBranchTurn[h][j]).real() > mul(q, kBranchTurn[h][best]).real()) best = j;
    }
    if (best != 0) {
      alpha = wrap_angle_period(alpha + kTwoPi * best * inv_h);
      turn = mul(turn, kBranchTurn[h][best]);
    }
  }
  const double an = depth_star_ * std::sqrt(a_star_ / a);
  const double k_rot = derotation_;
  const double inv_a15 = 1.0 / (a * std::sqrt(a));
  Complex u(inv_a15, 0.0);  // exp(-i k alpha) / a^(3/2), k = 0, 1, 3 or 4
  if constexpr (symmetric) {
    for (int k = 0; k < derotation_; ++k) u = mul(u, turn);
  }
  const Complex w = first_harmonic ? c21 : c30;
  const Complex S = mul(w, u);
  s(0) = an * xg;
  s(1) = an * yg;
  s(2) = an;
  if constexpr (symmetric) {
    s(3) = S.real();
    s(4) = S.imag();
  } else {
    s(3) = I1 / a2;
    s(4) = I2 / a3;
  }
  s(5) = alpha;
  mu2_ << m20, m11, m02;
  centroid_ << xg, yg;

  // L = sum_k G_k L_k, G_k (6 x 2) the gradient of s with respect to (x_k, y_k). For a
  // holomorphic moment c_p0 (c_20, c_30, c_40): d c / dx_k = D_k, d c / dy_k = i D_k with
  // D_k = p z_k^(p-1) - (p / n) c_(p-1)0 (the centroid's share), so d alpha / dx_k =
  // Im(D_k / o) / h, d alpha / dy_k = Re(D_k / o) / h.
  const double inv_norm_o = 1.0 / std::norm(o);
  const Complex inv_o(o.real() * inv_norm_o, -o.imag() * inv_norm_o);  // 1 / o
  const double inv_a = 1.0 / a, c20_n = inv_n * c1, s20_n = inv_n * s1;
  // Per-point factors by products with reciprocals formed once (a division per point and
  // coefficient was a third of an update's time).
  const double dan_da = -0.5 * an * inv_a, an_n = an * inv_n;
  const double inv_a2 = inv_a * inv_a, inv_a3 = inv_a2 * inv_a;
  const double k_I1 = 2.0 * I1 * inv_a3, k_I2 = 3.0 * I2 * inv_a3 * inv_a;
  const Complex c20_over_n(c20_n, s20_n), c30_over_n = inv_n * c30;
  // Rows 2..5 of L (a_n, the two invariants, alpha) as sum_k G_k L_k, G_k (4 x 2) their
  // gradient with respect to (x_k, y_k); rows 0 and 1 (x_n = x_g a_n, y_n = y_g a_n) from row 2
  // and the sums of L_k's rows: d x_n / d(x_k, y_k) = x_g d a_n / d(x_k, y_k) + (a_n / n)
  // (1, 0), so L's row 0 = x_g (row 2) + (a_n / n) sum_k L_k,row 0 (row 1 alike with y). Fixed
  // sizes: no general matrix product; a third fewer operations per point than all six rows.
  Eigen::Matrix<double, 4, 6> Lr = Eigen::Matrix<double, 4, 6>::Zero();
  Eigen::Matrix<double, 4, 2> G;
  double sum_iz = 0.0, sum_x_iz = 0.0, sum_y_iz = 0.0, sum_x_y = 0.0, sum_px = 0.0;
  double sum_py = 0.0, sum_x = 0.0, sum_y = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double X = xy_(k, 0) - xg, Y = xy_(k, 1) - yg;
    const Complex z(X, Y);
    const double da_x = 2.0 * X, da_y = 2.0 * Y;
    const double dan_x = dan_da * da_x, dan_y = dan_da * da_y;
    const Complex z2 = mul(z, z);
    const Complex d30 = 3.0 * (z2 - c20_over_n);  // D_k of c_30
    // d w / dx_k and d w / dy_k: c_30 is holomorphic; c_21 has D_z = 2 |z|^2 - 2 a / n and
    // D_zbar = z^2 - c_20 / n (d / dx = D_z + D_zbar, d / dy = i (D_z - D_zbar)).
    Complex dw_x = d30, dw_y = times_i(d30);
    if constexpr (first_harmonic) {
      const Complex dz(2.0 * (X * X + Y * Y - inv_n * a), 0.0), dzb = z2 - c20_over_n;
      dw_x = dz + dzb;
      dw_y = times_i(dz - dzb);
    }
    const Complex d_o = h == 2 ? 2.0 * z : h == 3 ? d30 : 4.0 * (mul(z2, z) - c30_over_n);
    const Complex ratio = mul(d_o, inv_o);
    const double dalpha_x = ratio.imag() * inv_h, dalpha_y = ratio.real() * inv_h;
    G(0, 0) = dan_x;
    G(0, 1) = dan_y;
    if constexpr (symmetric) {
      // dS = u dw - S (1.5 da / a + i k dalpha); for w = c_30, u dw_y = i u dw_x.
      const Complex u_dw_x = mul(u, dw_x);
      const Complex u_dw_y = first_harmonic ? mul(u, dw_y) : times_i(u_dw_x);
      const Complex dS_x = u_dw_x - mul(S, Complex(1.5 * da_x * inv_a, k_rot * dalpha_x));
      const Complex dS_y = u_dw_y - mul(S, Complex(1.5 * da_y * inv_a, k_rot * dalpha_y));
      G(1, 0) = dS_x.real();
      G(1, 1) = dS_y.real();
      G(2, 0) = dS_x.imag();
      G(2, 1) = dS_y.imag();
    } else {
      // I1 = c1^2 + s1^2 with (c1, s1) = c_20: d c_20 / dx_k = 2 z_k (its centroid share
      // vanishes), d / dy_k = 2 i z_k.
      const double dI1_x = 4.0 * (c1 * X + s1 * Y), dI1_y = 4.0 * (s1 * X - c1 * Y);
      // I2 = c2^2 + s2^2 with s2 - i c2 = c_30, holomorphic: d c_30 / dx_k = d30 (D_k above),
      // d / dy_k = i d30.
      const double ds2_x = d30.real(), dc2_x = -d30.imag(), dc2_y = -ds2_x, ds2_y = dc2_x;
      const double dI2_x = 2.0 * (c2 * dc2_x + s2 * ds2_x);
      const double dI2_y = 2.0 * (c2 * dc2_y + s2 * ds2_y);
      G(1, 0) = dI1_x * inv_a2 - k_I1 * da_x;  // d(I1 / a^2) = dI1 / a^2 - 2 I1 da / a^3
      G(1, 1) = dI1_y * inv_a2 - k_I1 * da_y;
      G(2, 0) = dI2_x * inv_a3 - k_I2 * da_x;  // d(I2 / a^3) = dI2 / a^3 - 3 I2 da / a^4
      G(2, 1) = dI2_y * inv_a3 - k_I2 * da_y;
    }
    G(3, 0) = dalpha_x;
    G(3, 1) = dalpha_y;
    // Lr += G L_k, L_k = normalized_point_interaction(x, y, Z) (eq. 2), column by column: no
    // products with its zeros, each column a 4-vector operation on G's two columns.
    const double x = xy_(k, 0), y = xy_(k, 1), iz = 1.0 / depths(k);
    const double x_iz = x * iz, y_iz = y * iz, x_y = x * y, px = 1.0 + x * x, py = 1.0 + y * y;
    const auto g0 = G.col(0), g1 = G.col(1);
    Lr.col(0) -= iz * g0;
    Lr.col(1) -= iz * g1;
    Lr.col(2) += x_iz * g0 + y_iz * g1;
    Lr.col(3) += x_y * g0 + py * g1;
    Lr.col(4) -= px * g0 + x_y * g1;
    Lr.col(5) += y * g0 - x * g1;
    sum_iz += iz, sum_x_iz += x_iz, sum_y_iz += y_iz, sum_x_y += x_y;
    sum_px += px, sum_py += py, sum_x += x, sum_y += y;
  }
  L.middleRows<4>(2) = Lr;
  const double row_x[6] = {-sum_iz, 0.0, sum_x_iz, sum_x_y, -sum_px, sum_y};   // sum L_k,row 0
  const double row_y[6] = {0.0, -sum_iz, sum_y_iz, sum_py, -sum_x_y, -sum_x};  // sum L_k,row 1
  for (int c = 0; c < 6; ++c) {
    L(0, c) = xg * Lr(0, c) + an_n * row_x[c];
    L(1, c) = yg * Lr(0, c) + an_n * row_y[c];
  }
}

void PointMomentFeatures::compute(const Eigen::Ref<const Points2>& pixels,
                                  const Eigen::Ref<const Eigen::VectorXd>& depths,
                                  Eigen::VectorXd& s, InteractionMatrix& L) {
  // One loop per orientation and invariants: no choice inside the per-point loops.
  const bool symmetric = invariants_ == MomentInvariants::kSymmetric;
  switch (harmonic_) {
    case 2:
      return symmetric ? compute_as<2, true>(pixels, depths, s, L)
                       : compute_as<2, false>(pixels, depths, s, L);
    case 3:
      return symmetric ? compute_as<3, true>(pixels, depths, s, L)
                       : compute_as<3, false>(pixels, depths, s, L);
    default:
      return symmetric ? compute_as<4, true>(pixels, depths, s, L)
                       : compute_as<4, false>(pixels, depths, s, L);
  }
}

void PointMomentFeatures::set_desired(const Eigen::Ref<const Points2>& pixels,
                                      const Eigen::Ref<const Eigen::VectorXd>& depths) {
  require_pixels_and_depths(pixels, depths);
  n_ = pixels.rows();
  xy_.resize(n_, 2);
  depth_star_ = depths.mean();
  // a* first (a_n = Z* at the desired pose), then the desired features with it.
  const Points2 xy = camera_.normalize(pixels);
  const Eigen::RowVector2d g = xy.colwise().mean();
  a_star_ = (xy.rowwise() - g).squaredNorm();
  choose(xy);
  // s* on the principal branch (full_turn_ off), then the reference direction of c_21
  // exp(-i alpha*) that picks the branch of later updates.
  const bool full_turn = full_turn_;
  full_turn_ = false;
  Eigen::VectorXd s_star(6);
  InteractionMatrix L_star(6, 6);
  compute(pixels, depths, s_star, L_star);
  full_turn_ = full_turn;
  if (full_turn_) {
    Complex c21;
    for (Eigen::Index k = 0; k < n_; ++k) {
      const Complex z(xy(k, 0) - g(0), xy(k, 1) - g(1));
      c21 += z * std::norm(z);
    }
    const Complex q = c21 * std::polar(1.0, -s_star(5));
    reference_x_ = q.real() / std::abs(q);
    reference_y_ = q.imag() / std::abs(q);
  }
  s_star_ = s_star;
  finish_desired(L_star.allFinite(), "pixels, depths");  // s, e, L zeros until update
  pixels_ws_.setZero(n_, 2);
  depths_ws_.setZero(n_);
}

void PointMomentFeatures::set_desired_from_points(const Eigen::Ref<const Points3>& points_d) {
  set_desired_from_projection(camera_, points_d, [this](const Points2& pixels, const auto& depths) {
    set_desired(pixels, depths);
  });
}

void PointMomentFeatures::update(const Eigen::Ref<const Points2>& pixels,
                                 const Eigen::Ref<const Eigen::VectorXd>& depths) {
  require_desired("update");
  require_pixels_and_depths(pixels, depths, n_);
  update_value("pixels, depths", [&] { compute(pixels, depths, s_, L_); });
  e_(5) = wrap_angle_period(e_(5), alpha_period());  // alpha is defined modulo its period
}

void PointMomentFeatures::update_with_plane(const Eigen::Ref<const Points2>& pixels,
                                            const Eigen::Vector3d& plane) {
  require_desired("update_with_plane");
  require_same_count(pixels.rows(), n_, "pixels");
  require_finite(pixels, "pixels");
  require_finite(plane, "plane");
  for (Eigen::Index k = 0; k < n_; ++k) {
    const double y = (pixels(k, 1) - camera_.cy()) * inverse_fy_;
    const double x = (pixels(k, 0) - camera_.cx() - camera_.skew() * y) * inverse_fx_;
    const double inverse_depth = plane(0) * x + plane(1) * y + plane(2);
    if (!(inverse_depth > 0.0)) {
      fail_argument("pixels, plane", "the plane puts a point at or behind the camera (1/Z <= 0)");
    }
    depths_ws_(k) = 1.0 / inverse_depth;
  }
  update_value("pixels, plane", [&] { compute(pixels, depths_ws_, s_, L_); });
  e_(5) = wrap_angle_period(e_(5), alpha_period());
}

void PointMomentFeatures::update_from_points(const Eigen::Ref<const Points3>& points_c) {
  update_from_projection(camera_, points_c, n_, pixels_ws_, depths_ws_,
                         /*clear_on_overflow=*/false, [this] { update(pixels_ws_, depths_ws_); });
}

std::string PointMomentFeatures::repr() const {
  std::ostringstream os;
  os << "PointMomentFeatures(points=" << n_ << ", desired_depth=" << depth_star_
     << ", orientation='" << enum_name(orientation_) << "', invariants='" << enum_name(invariants_)
     << "', full_turn=" << (full_turn_ ? "True" : "False") << ", camera=" << camera_.repr() << ")";
  return os.str();
}

Eigen::Vector3d plane_inverse_depth(const Eigen::Vector3d& p_c, const Eigen::Vector3d& n_c) {
  require_finite(p_c, "p_c");
  require_finite(n_c, "n_c");
  // (A, B, C) = n / (n . p) does not depend on |n|: a unit normal first, so that a normal near
  // 1e300 does not overflow n . p.
  const double norm = n_c.stableNorm();
  if (!(norm > 0.0)) fail_argument("n_c", "the normal is zero");
  const Eigen::Vector3d n = n_c / norm;
  const double d = n.dot(p_c);
  if (!(std::abs(d) > 1e-12)) {
    fail_argument("p_c, n_c", "the plane passes through the camera centre (n . p = 0)");
  }
  const Eigen::Vector3d abc = n / d;
  require_finite_result(abc, "p_c",
                        "the plane is so close to the camera centre that 1/Z overflows");
  return abc;
}

}  // namespace visualservo
