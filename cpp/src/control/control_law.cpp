#include "visualservo/control/control_law.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "visualservo/core/all_finite.hpp"
#include "visualservo/core/checks.hpp"
#include "visualservo/core/stable_norm.hpp"
#include "visualservo/geometry/twist_transform.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__SSE2__) && defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define VISUALSERVO_AVX_SUMS 1
#endif

namespace visualservo {
namespace {

#if defined(VISUALSERVO_AVX_SUMS)
// The sums of normal_equations_fit in one pass with 256-bit registers, on processors with AVX
// (checked at run time: the library is built for baseline x86-64). Every entry is the same
// sequence of products and additions as in the two SSE2 passes, lane by lane (no fused
// multiply-add: the target is AVX alone), so the sums are bit for bit those of the SSE2 code, in
// about half the time: one load of each row instead of two, four lanes instead of two, and the
// three entries of rows 4 and 5 in one register (lane shuffles within 128 bits, cheap on every
// AVX processor, rather than permutations across them). u[i][c] for c >= i (and some entries
// below), g[c].
__attribute__((target("avx"))) void normal_sums_avx(const double* rows, const double* w,
                                                    const double* b, Eigen::Index k, bool weighted,
                                                    double (*u)[6], double* g) {
  __m256d n0 = _mm256_setzero_pd(), n0h = n0, n1 = n0, n1h = n0, n2 = n0, n3 = n0, n45 = n0;
  __m256d g0 = n0, g0h = n0;
  for (Eigen::Index j = 0; j < k; ++j) {
    const double wj = weighted ? w[j] * w[j] : 1.0;
    const double* r = rows + 6 * j;
    const __m256d s = _mm256_set1_pd(wj);
    const __m256d lo = _mm256_loadu_pd(r), hi = _mm256_loadu_pd(r + 2);  // r0..r3, r2..r5
    const __m256d q0 = _mm256_mul_pd(s, _mm256_broadcast_sd(r));         // wj r_0 in each lane
    n0 = _mm256_add_pd(n0, _mm256_mul_pd(q0, lo));
    n0h = _mm256_add_pd(n0h, _mm256_mul_pd(q0, hi));
    const __m256d q1 = _mm256_mul_pd(s, _mm256_broadcast_sd(r + 1));
    n1 = _mm256_add_pd(n1, _mm256_mul_pd(q1, lo));
    n1h = _mm256_add_pd(n1h, _mm256_mul_pd(q1, hi));
    n2 = _mm256_add_pd(n2, _mm256_mul_pd(_mm256_mul_pd(s, _mm256_broadcast_sd(r + 2)), hi));
    n3 = _mm256_add_pd(n3, _mm256_mul_pd(_mm256_mul_pd(s, _mm256_broadcast_sd(r + 3)), hi));
    const __m256d r45 = _mm256_broadcast_pd(reinterpret_cast<const __m128d*>(r + 4));
    const __m256d q45 = _mm256_mul_pd(s, _mm256_permute_pd(r45, 0xC));  // wj (r4, r4, r5, r5)
    n45 = _mm256_add_pd(n45, _mm256_mul_pd(q45, _mm256_permute_pd(r45, 0xE)));  // r4 r5 r5 r5
    const __m256d eb = _mm256_set1_pd(wj * b[j]);
    g0 = _mm256_add_pd(g0, _mm256_mul_pd(eb, lo));
    g0h = _mm256_add_pd(g0h, _mm256_mul_pd(eb, hi));
  }
  // The entries that two registers hold (columns 2 and 3) are equal: the later store keeps one.
  _mm256_storeu_pd(&u[0][0], n0), _mm256_storeu_pd(&u[0][2], n0h);
  _mm256_storeu_pd(&u[1][0], n1), _mm256_storeu_pd(&u[1][2], n1h);
  _mm256_storeu_pd(&u[2][2], n2), _mm256_storeu_pd(&u[3][2], n3);
  double last[4];  // (4,4), (4,5), (5,5), (5,5)
  _mm256_storeu_pd(last, n45);
  u[4][4] = last[0];
  u[4][5] = last[1];
  u[5][5] = last[2];
  _mm256_storeu_pd(g, g0), _mm256_storeu_pd(g + 2, g0h);
}

bool has_avx() {
  static const bool avx = __builtin_cpu_supports("avx");
  return avx;
}
#endif

// Reweighting steps of the robust law (each a weighted least-squares fit and new weights).
constexpr int kRobustIterations = 5;

double checked_threshold(double singular_threshold) {
  if (!(singular_threshold >= 0.0 && singular_threshold < 1.0)) {
    std::ostringstream os;
    os << "must be in [0, 1), got " << singular_threshold;
    fail_argument("singular_threshold", os.str());
  }
  return singular_threshold;
}

/// ||e||, or throws naming "e" if even the scaled norm overflows.
double checked_error_norm(const Eigen::Ref<const Eigen::VectorXd>& e) {
  const double n = stable_norm(e);
  if (!std::isfinite(n)) fail_argument("e", "is too large: its norm overflows");
  return n;
}

}  // namespace

const char* control_status_name(ControlStatus status) { return enum_name(status); }

ControlLaw::ControlLaw(const AdaptiveGain& gain, double singular_threshold, double condition_limit)
    : gain_(gain),
      condition_limit_(condition_limit),
      max_linear_(std::numeric_limits<double>::infinity()),
      max_angular_(std::numeric_limits<double>::infinity()),
      eTc_(Pose::Identity()),
      V_ec_(Matrix6d::Identity()),
      pinv_(checked_threshold(singular_threshold)) {
  if (!(condition_limit > 1.0)) fail_argument("condition_limit", "must be > 1 (inf: no limit)");
  // The fast path only vouches for matrices below both limits; the rest get the exact SVD.
  pinv_.set_fast_condition_limit(std::min(1e4, condition_limit));
}

void ControlLaw::set_saturation(double max_linear_speed, double max_angular_speed) {
  if (!(max_linear_speed > 0.0)) fail_argument("max_linear_speed", "must be > 0 (inf: none)");
  if (!(max_angular_speed > 0.0)) fail_argument("max_angular_speed", "must be > 0 (inf: none)");
  max_linear_ = max_linear_speed;
  max_angular_ = max_angular_speed;
}

void ControlLaw::set_eTc(const Pose& eTc) {
  require_finite(eTc.matrix(), "eTc");
  eTc_ = eTc;
  V_ec_ = twist_transform(eTc);
}

const ControlOutput& ControlLaw::compute(const Eigen::Ref<const InteractionMatrix>& L,
                                         const Eigen::Ref<const Eigen::VectorXd>& e) {
  return compute_least_squares(L, e, false);
}

const ControlOutput& ControlLaw::compute_partitioned(const Eigen::Ref<const InteractionMatrix>& L,
                                                     const Eigen::Ref<const Eigen::VectorXd>& e) {
  return compute_least_squares(L, e, true);
}

const ControlOutput& ControlLaw::compute_least_squares(const Eigen::Ref<const InteractionMatrix>& L,
                                                       const Eigen::Ref<const Eigen::VectorXd>& e,
                                                       bool partitioned) {
  if (e.size() != L.rows()) {
    std::ostringstream os;
    os << "has size " << e.size() << " but L has " << L.rows() << " rows";
    fail_argument("e", os.str());
  }
  if (!all_finite(e)) fail_argument("e", "contains NaN or inf");
  const double error_norm = checked_error_norm(e);
  if (partitioned) {
    pinv_.compute_partitioned(L);
  } else {
    pinv_.compute(L);
  }
  Vector6d x;
  pinv_.solve(e, x);
  out_.error_norm = error_norm;
  out_.rank = pinv_.rank();
  out_.condition_number = pinv_.condition_number();
  out_.used_svd = pinv_.used_svd();
  if (out_.rank < 6) {
    out_.status = ControlStatus::kSingular;
  } else if (out_.condition_number > condition_limit_) {
    out_.status = ControlStatus::kIllConditioned;
  } else {
    out_.status = ControlStatus::kOk;
  }
  finish(x, gain_.value(out_.error_norm));
  return out_;
}

const ControlOutput& ControlLaw::compute_weighted(const Eigen::Ref<const InteractionMatrix>& L,
                                                  const Eigen::Ref<const Eigen::VectorXd>& e,
                                                  const Eigen::Ref<const Eigen::VectorXd>& active) {
  if (e.size() != L.rows()) {
    std::ostringstream os;
    os << "has size " << e.size() << " but L has " << L.rows() << " rows";
    fail_argument("e", os.str());
  }
  if (!all_finite(e)) fail_argument("e", "contains NaN or inf");
  if (active.size() != e.size()) fail_argument("active", "must have one entry per row of e");
  if (!all_finite(L)) fail_argument("L", "contains NaN or inf");
  const Eigen::Index m = e.size();
  if (WL_.rows() != m) WL_.resize(m, 6);
  if (We_.size() != m) We_.resize(m);
  Eigen::Index k = 0;  // the active rows (gathered for an M-estimator)
  if (robust_.kind() == RobustKind::kNone) {
    robust_.compute(e, active);  // the mask: every active row weighs 1
  } else {
    // IRLS on the active rows, gathered once: each fit is a pass over them into the 6 x 6 normal
    // equations (the pseudo-inverse of the weighted rows only where these cannot vouch for the
    // solution), each reweighting a median and a MAD of their residuals. The residuals are those
    // of the weighted fit e ~ L x, r = e - L x, so that the rows a camera motion explains (the
    // inliers, however large their error) keep their weight and the rows it cannot explain lose
    // it. From the plain fit of the active rows.
    if (rows_L_.rows() != m) {
      rows_L_.resize(m, 6);
      rows_e_.resize(m);
      rows_r_.resize(m);
      rows_w_.resize(m);
      rows_scratch_.resize(m);
      rows_index_.resize(m);
    }
    double largest = 0.0;
    for (Eigen::Index i = 0; i < m; ++i) {
      if (active(i) == 0.0) continue;
      rows_L_.row(k) = L.row(i);
      rows_e_(k) = e(i);
      rows_index_(k) = static_cast<int>(i);
      largest = std::max(largest, L.row(i).cwiseAbs().maxCoeff());
      ++k;
    }
    // Entries whose squares overflow or underflow: the pseudo-inverse scales them exactly.
    rows_scaled_ = largest > 0x1p400 || (largest > 0.0 && largest < 0x1p-400);
    Vector6d x = Vector6d::Zero();
    if (k > 0) reweighted_fit(L, e, k, false, x);
    for (int iteration = 0; iteration < kRobustIterations; ++iteration) {
      // A fit beyond the largest double (e near 1e300): the weights of e itself, and the final
      // law reports the overflow.
      if (!x.allFinite()) x.setZero();
      gathered_residuals(k, x);
      robust_.compute_into(rows_r_.head(k), rows_w_.head(k), rows_scratch_);
      if (iteration + 1 == kRobustIterations || k == 0) break;
      reweighted_fit(L, e, k, true, x);
    }
    // The final weights of the gathered rows, in place (the rows not gathered weigh 0).
    robust_.set_weights(rows_w_.head(k), rows_index_.head(k), m);
  }
  const Eigen::VectorXd& w = robust_.weights();
  if (robust_.kind() != RobustKind::kNone && !rows_scaled_ && k >= 6) {
    // The law on the final weights, by the normal equations of the gathered rows where they
    // vouch for the solution (full rank, kappa_F below the fast limit: what the pseudo-inverse's
    // fast path finds and reports), else by the pseudo-inverse below.
    for (Eigen::Index j = 0; j < k; ++j) rows_r_(j) = rows_w_(j) * rows_e_(j);
    const double error_norm = checked_error_norm(rows_r_.head(k));  // ||W e||
    Vector6d x;
    double kappa = 0.0;
    if (normal_equations_fit(k, true, x, &kappa)) {
      out_.error_norm = error_norm;
      out_.rank = 6;
      out_.condition_number = kappa;
      out_.used_svd = false;
      out_.status = kappa > condition_limit_ ? ControlStatus::kIllConditioned : ControlStatus::kOk;
      finish(x, gain_.value(error_norm));
      return out_;
    }
  }
  WL_.noalias() = w.asDiagonal() * L;
  We_.noalias() = w.asDiagonal() * e;
  return compute_least_squares(WL_, We_, false);
}

void ControlLaw::reweighted_fit(const Eigen::Ref<const InteractionMatrix>& L,
                                const Eigen::Ref<const Eigen::VectorXd>& e, Eigen::Index k,
                                bool weighted, Vector6d& x) {
  if (!rows_scaled_ && k >= 6 && normal_equations_fit(k, weighted, x, nullptr)) return;
  // The pseudo-inverse of all m rows, those not gathered weighing 0 (its workspace sized once).
  WL_.setZero();
  We_.setZero();
  for (Eigen::Index j = 0; j < k; ++j) {
    const Eigen::Index i = rows_index_(j);
    const double w = weighted ? rows_w_(j) : 1.0;
    WL_.row(i) = w * L.row(i);
    We_(i) = w * e(i);
  }
  pinv_.compute(WL_);
  pinv_.solve(We_, x);
}

void ControlLaw::gathered_residuals(Eigen::Index k, const Vector6d& x) {
  // r_j = e_j - l_j x, a row at a time (Eigen's product of a dynamic row-major matrix took as
  // long as a fit).
  const double* rows = rows_L_.data();
  const double* b = rows_e_.data();
  double* r = rows_r_.data();
#if defined(__SSE2__)
  const __m128d x0 = _mm_loadu_pd(x.data()), x1 = _mm_loadu_pd(x.data() + 2);
  const __m128d x2 = _mm_loadu_pd(x.data() + 4);
  for (Eigen::Index j = 0; j < k; ++j) {
    const double* l = rows + 6 * j;
    const __m128d d =
        _mm_add_pd(_mm_add_pd(_mm_mul_pd(_mm_loadu_pd(l), x0), _mm_mul_pd(_mm_loadu_pd(l + 2), x1)),
                   _mm_mul_pd(_mm_loadu_pd(l + 4), x2));
    r[j] = b[j] - _mm_cvtsd_f64(_mm_add_sd(d, _mm_unpackhi_pd(d, d)));
  }
#else
  for (Eigen::Index j = 0; j < k; ++j) {
    const double* l = rows + 6 * j;
    double d = 0.0;
    for (int c = 0; c < 6; ++c) d += l[c] * x(c);
    r[j] = b[j] - d;
  }
#endif
}

bool ControlLaw::normal_equations_fit(Eigen::Index k, bool weighted, Vector6d& x,
                                      double* condition) const {
  // N = L^t W^2 L and g = L^t W^2 e over the gathered rows, a row at a time into the upper
  // triangle's pairs of entries (SSE2; Eigen's 6 x 6 outer product per row took a quarter of a
  // 200-point robust update, perf). There rows of weight 0 are added too (as zeros): skipping
  // them was a branch that Tukey's scattered zero weights mispredicted.
  Matrix6d N;
  Vector6d g;
  const double* rows = rows_L_.data();
  const double* w = rows_w_.data();
  const double* b = rows_e_.data();
#if defined(__SSE2__)
  // Two passes, so that each one's accumulators and operands fit in the 16 SSE registers (one
  // pass over all 15 spilled them): rows 0 and 1 of N with g, then rows 2 to 5. The rows are
  // still in the L1 cache for the second.
  double u[6][6];
#if defined(VISUALSERVO_AVX_SUMS)
  if (has_avx()) {
    normal_sums_avx(rows, w, b, k, weighted, u, g.data());
  } else
#endif
  {
    __m128d a00 = _mm_setzero_pd(), a01 = a00, a02 = a00, a10 = a00, a11 = a00, a12 = a00;
    __m128d g0 = a00, g1 = a00, g2 = a00;
    for (Eigen::Index j = 0; j < k; ++j) {
      const double wj = weighted ? w[j] * w[j] : 1.0;
      const double* r = rows + 6 * j;
      const __m128d p0 = _mm_loadu_pd(r), p1 = _mm_loadu_pd(r + 2), p2 = _mm_loadu_pd(r + 4);
      const __m128d q0 = _mm_mul_pd(_mm_set1_pd(wj), p0);
      const __m128d b0 = _mm_unpacklo_pd(q0, q0), b1 = _mm_unpackhi_pd(q0, q0);
      a00 = _mm_add_pd(a00, _mm_mul_pd(b0, p0));
      a01 = _mm_add_pd(a01, _mm_mul_pd(b0, p1));
      a02 = _mm_add_pd(a02, _mm_mul_pd(b0, p2));
      a10 = _mm_add_pd(a10, _mm_mul_pd(b1, p0));
      a11 = _mm_add_pd(a11, _mm_mul_pd(b1, p1));
      a12 = _mm_add_pd(a12, _mm_mul_pd(b1, p2));
      const __m128d eb = _mm_set1_pd(wj * b[j]);
      g0 = _mm_add_pd(g0, _mm_mul_pd(eb, p0));
      g1 = _mm_add_pd(g1, _mm_mul_pd(eb, p1));
      g2 = _mm_add_pd(g2, _mm_mul_pd(eb, p2));
    }
    _mm_storeu_pd(&u[0][0], a00), _mm_storeu_pd(&u[0][2], a01), _mm_storeu_pd(&u[0][4], a02);
    _mm_storeu_pd(&u[1][0], a10), _mm_storeu_pd(&u[1][2], a11), _mm_storeu_pd(&u[1][4], a12);
    _mm_storeu_pd(g.data(), g0);
    _mm_storeu_pd(g.data() + 2, g1);
    _mm_storeu_pd(g.data() + 4, g2);
    __m128d a21 = _mm_setzero_pd(), a22 = a21, a31 = a21, a32 = a21, a42 = a21, a52 = a21;
    for (Eigen::Index j = 0; j < k; ++j) {
      const double wj = weighted ? w[j] * w[j] : 1.0;
      const double* r = rows + 6 * j;
      const __m128d p1 = _mm_loadu_pd(r + 2), p2 = _mm_loadu_pd(r + 4);
      const __m128d s = _mm_set1_pd(wj);
      const __m128d q1 = _mm_mul_pd(s, p1), q2 = _mm_mul_pd(s, p2);
      const __m128d b2 = _mm_unpacklo_pd(q1, q1), b3 = _mm_unpackhi_pd(q1, q1);
      const __m128d b4 = _mm_unpacklo_pd(q2, q2), b5 = _mm_unpackhi_pd(q2, q2);
      a21 = _mm_add_pd(a21, _mm_mul_pd(b2, p1));
      a22 = _mm_add_pd(a22, _mm_mul_pd(b2, p2));
      a31 = _mm_add_pd(a31, _mm_mul_pd(b3, p1));
      a32 = _mm_add_pd(a32, _mm_mul_pd(b3, p2));
      a42 = _mm_add_pd(a42, _mm_mul_pd(b4, p2));
      a52 = _mm_add_pd(a52, _mm_mul_pd(b5, p2));
    }
    _mm_storeu_pd(&u[2][2], a21), _mm_storeu_pd(&u[2][4], a22);
    _mm_storeu_pd(&u[3][2], a31), _mm_storeu_pd(&u[3][4], a32);
    _mm_storeu_pd(&u[4][4], a42);
    _mm_storeu_pd(&u[5][4], a52);
  }
  for (int i = 0; i < 6; ++i) {
    for (int c = i; c < 6; ++c) N(i, c) = N(c, i) = u[i][c];
  }
#else
  N.setZero();
  g.setZero();
  for (Eigen::Index j = 0; j < k; ++j) {
    const double wj = weighted ? w[j] * w[j] : 1.0;
    if (wj == 0.0) continue;
    const double* r = rows + 6 * j;
    for (int i = 0; i < 6; ++i) {
      const double q = wj * r[i];
      for (int c = i; c < 6; ++c) N(i, c) += q * r[c];
      g(i) += b[j] * q;
    }
  }
  for (int i = 0; i < 6; ++i) {
    for (int c = i + 1; c < 6; ++c) N(c, i) = N(i, c);
  }
#endif
  // The pseudo-inverse's fast path: N = U^t U, and the solution only if the Frobenius-norm
  // condition number ||U||_F ||U^-1||_F (||U||_F^2 = trace N) is below its fast limit; else the
  // pseudo-inverse decides (its SVD, the rank).
  const Eigen::LLT<Matrix6d> llt(N);
  if (llt.info() != Eigen::Success) return false;
  Matrix6d U_inverse = Matrix6d::Identity();
  llt.matrixU().solveInPlace(U_inverse);
  const double kappa = std::sqrt(N.trace()) * U_inverse.norm();
  if (!(std::isfinite(kappa) && kappa <= pinv_.fast_condition_limit())) return false;
  x = llt.solve(g);
  if (condition != nullptr) *condition = kappa;
  return x.allFinite();
}

const ControlOutput& ControlLaw::compute_with_inverse(const Matrix6d& L_inverse,
                                                      const Eigen::Ref<const Eigen::VectorXd>& e) {
  if (e.size() != 6) {
    std::ostringstream os;
    os << "has size " << e.size() << " but L^-1 is 6 x 6";
    fail_argument("e", os.str());
  }
  require_finite(e, "e");
  require_finite(L_inverse, "L_inverse");
  out_.error_norm = checked_error_norm(e);
  // Fast: kappa_F = ||L^-1||_F ||L||_F >= kappa_2; exact SVD only when it exceeds the limit.
  lu_.compute(L_inverse);
  const Matrix6d L = lu_.inverse();
  const double kappa =
      L.allFinite() ? L.norm() * L_inverse.norm() : std::numeric_limits<double>::infinity();
  if (std::isfinite(kappa) && kappa <= pinv_.fast_condition_limit()) {
    out_.used_svd = false;
    out_.condition_number = kappa;
    out_.rank = 6;
  } else {
    out_.used_svd = true;
    svd_.compute(L_inverse);
    const Vector6d& sigma = svd_.singularValues();
    out_.rank = 0;
    if (svd_.info() != Eigen::Success) {
      // The SVD refused its input: its singular values are undefined, L^-1 is treated as
      // singular.
      out_.condition_number = std::numeric_limits<double>::infinity();
    } else {
      out_.condition_number =
          sigma(5) > 0.0 ? sigma(0) / sigma(5) : std::numeric_limits<double>::infinity();
      for (int i = 0; i < 6; ++i) {
        if (sigma(i) > singular_threshold() * sigma(0) && sigma(i) > 0.0) ++out_.rank;
      }
    }
  }
  if (out_.rank < 6) {
    out_.status = ControlStatus::kSingular;
  } else if (out_.condition_number > condition_limit_) {
    out_.status = ControlStatus::kIllConditioned;
  } else {
    out_.status = ControlStatus::kOk;
  }
  const Vector6d x = L_inverse * e;
  finish(x, gain_.value(out_.error_norm));
  return out_;
}

void ControlLaw::finish(const Vector6d& raw, double lambda) {
  out_.gain = lambda;
  out_.twist = -lambda * raw;
  if (!out_.twist.allFinite()) {
    // L^+ e (or lambda L^+ e) beyond the largest double: no twist can be commanded.
    overflow();
    return;
  }
  double scale = 1.0;
  const double v = out_.twist.head<3>().norm();
  const double w = out_.twist.tail<3>().norm();
  if (v > max_linear_) scale = std::min(scale, max_linear_ / v);
  if (w > max_angular_) scale = std::min(scale, max_angular_ / w);
  out_.saturation_scale = scale;
  if (scale < 1.0) out_.twist *= scale;
  out_.twist_e.noalias() = V_ec_ * out_.twist;
  if (!out_.twist_e.allFinite()) overflow();
}

void ControlLaw::overflow() {
  out_.status = ControlStatus::kOverflow;
  out_.twist.setZero();
  out_.twist_e.setZero();
  out_.saturation_scale = 1.0;
}

std::string ControlLaw::repr() const {
  std::ostringstream os;
  os << "ControlLaw(gain=" << gain_.repr() << ", singular_threshold=" << singular_threshold()
     << ", condition_limit=" << condition_limit_ << ", max_linear_speed=" << max_linear_
     << ", max_angular_speed=" << max_angular_ << ")";
  return os.str();
}

}  // namespace visualservo
