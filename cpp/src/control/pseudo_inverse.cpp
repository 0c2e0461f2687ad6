#include "visualservo/control/pseudo_inverse.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "visualservo/core/all_finite.hpp"
#include "visualservo/core/checks.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

// Complete unrolling of the 6 x 6 kernels' loops (their bounds are constants once the outer
// loops are unrolled): the same operations in the same order, without the loop control and
// the vectorisation attempts of loops with run-time trip counts (GCC; others unroll as they
// see fit).
#if defined(__GNUC__) && !defined(__clang__)
#define VS_UNROLL _Pragma("GCC unroll 6")
#else
#define VS_UNROLL
#endif

namespace visualservo {

PseudoInverse::PseudoInverse(double relative_threshold, double fast_condition_limit)
    : threshold_(relative_threshold), fast_limit_(fast_condition_limit) {
  if (!(relative_threshold >= 0.0 && relative_threshold < 1.0)) {
    fail_argument("relative_threshold", "must be in [0, 1)");
  }
  set_fast_condition_limit(fast_condition_limit);
  U_inverse_.setZero();
  scaled_rows_.setZero();
  row_scale_.setOnes();
  tau_.setZero();
  sigma_.setZero();
  sigma_inverse_.setZero();
}

void PseudoInverse::set_fast_condition_limit(double limit) {
  if (!(limit >= 1.0)) fail_argument("fast_condition_limit", "must be >= 1");
  fast_limit_ = limit;
}

namespace {

// max |L(i, j)| if every entry of L is finite, else +inf (NaN included). One pass over the
// columns, two lanes at a time, in place of all_finite(L) and L.cwiseAbs().maxCoeff() (two
// passes; the two were 7 % of a 4-point IBVS iteration, perf). The
// maximum is exact whatever the order, so the value is that of maxCoeff.
double finite_largest_magnitude(const Eigen::Ref<const InteractionMatrix>& L) {
  const Eigen::Index m = L.rows();
  double largest = 0.0, nan_test = 0.0;  // nan_test: sum of L * 0, NaN iff an entry is not finite
#if defined(__SSE2__)
  // Two pairs of accumulators (independent chains), over the columns as one run when they are
  // contiguous.
  const __m128d sign = _mm_set1_pd(-0.0), zero = _mm_setzero_pd();
  __m128d most0 = zero, most1 = zero, test0 = zero, test1 = zero;
  const bool contiguous = L.outerStride() == m;
  const Eigen::Index run = contiguous ? 6 * m : m;
  for (int j = 0; j < (contiguous ? 1 : 6); ++j) {
    const double* c = L.col(j).data();
    Eigen::Index k = 0;
    for (; k + 3 < run; k += 4) {
      const __m128d x0 = _mm_loadu_pd(c + k), x1 = _mm_loadu_pd(c + k + 2);
      most0 = _mm_max_pd(most0, _mm_andnot_pd(sign, x0));
      most1 = _mm_max_pd(most1, _mm_andnot_pd(sign, x1));
      test0 = _mm_add_pd(test0, _mm_mul_pd(x0, zero));
      test1 = _mm_add_pd(test1, _mm_mul_pd(x1, zero));
    }
    for (; k < run; ++k) {
      largest = std::max(largest, std::abs(c[k]));
      nan_test += c[k] * 0.0;
    }
  }
  double lanes[2], tests[2];
  _mm_storeu_pd(lanes, _mm_max_pd(most0, most1));
  _mm_storeu_pd(tests, _mm_add_pd(test0, test1));
  largest = std::max(largest, std::max(lanes[0], lanes[1]));
  nan_test += tests[0] + tests[1];
#else
  for (int j = 0; j < 6; ++j) {
    const double* c = L.col(j).data();
    for (Eigen::Index k = 0; k < m; ++k) {
      largest = std::max(largest, std::abs(c[k]));
      nan_test += c[k] * 0.0;
    }
  }
#endif
  return nan_test == 0.0 ? largest : std::numeric_limits<double>::infinity();
}

}  // namespace

void PseudoInverse::compute(const Eigen::Ref<const InteractionMatrix>& L, bool exact) {
  const Eigen::Index m = L.rows();
  if (m < 1) fail_argument("L", "has no rows");
  partitioned_ = false;
  // One pass for both: the largest |entry|, and whether every entry is finite.
  const double largest = finite_largest_magnitude(L);
  if (!(largest <= std::numeric_limits<double>::max())) fail_argument("L", "contains NaN or inf");
  // Entries so large that L^t L overflows, or so small that it underflows: factorise
  // 2^k L instead (exact: a power of two), with max |2^k L| in [0.5, 1), and undo the scale
  // in solve and singular_values. Entries of real interaction matrices are far inside
  // [2^-400, 2^400], where nothing changes.
  scale_exponent_ = 0;
  if (largest > kScaleAbove || (largest > 0.0 && largest < kScaleBelow)) {
    int exponent = 0;
    std::frexp(largest, &exponent);
    scale_exponent_ = -exponent;
    if (scaled_.rows() != m) scaled_.resize(m, 6);
    const int k = scale_exponent_;
    scaled_ = L.unaryExpr([k](double x) { return std::ldexp(x, k); });
    factorise(scaled_, exact);
    return;
  }
  factorise(L, exact);
}

namespace {

// The fast path's kernels, written out for the fixed 6 columns (Eigen's general products took
// half of a 4-point IBVS iteration: its GEMM kernel and packing for L^t L with a run-time row
// count, the blocked triangular solve for U^-1; perf on visualservo_bench).

// N = L^t L (L col-major m x 6). Each entry N(i, j) = sum_k L(k, i) L(k, j) is summed in the
// order k = 0, 1, ..., m - 1 from 0 (the arithmetic of a plain dot product, so the same bits as
// before), but a row k of L at a time into 12 accumulators of two entries each (SSE2), the
// upper triangle in pairs (i, j), (i, j + 1): 12 independent chains instead of 21 dot products
// with a horizontal step per pair of terms (this product was a sixth of a
// 4-point IBVS iteration, perf).
void normal_matrix(const Eigen::Ref<const InteractionMatrix>& L, Matrix6d& N) {
  const Eigen::Index m = L.rows();
  const Eigen::Index stride = L.outerStride();
  const double* l = L.data();
#if defined(__SSE2__)
  // acc[i][p] holds N(i, 2p), N(i, 2p + 1) for the pairs that touch the upper triangle.
  __m128d a00 = _mm_setzero_pd(), a01 = a00, a02 = a00;  // row 0: (0,1) (2,3) (4,5)
  __m128d a10 = a00, a11 = a00, a12 = a00;               // row 1: (0,1) (2,3) (4,5)
  __m128d a21 = a00, a22 = a00;                          // row 2: (2,3) (4,5)
  __m128d a31 = a00, a32 = a00;                          // row 3: (2,3) (4,5)
  __m128d a42 = a00, a52 = a00;                          // rows 4, 5: (4,5)
  for (Eigen::Index k = 0; k < m; ++k) {
    const double* r = l + k;
    const __m128d p0 = _mm_loadh_pd(_mm_load_sd(r), r + stride);
    const __m128d p1 = _mm_loadh_pd(_mm_load_sd(r + 2 * stride), r + 3 * stride);
    const __m128d p2 = _mm_loadh_pd(_mm_load_sd(r + 4 * stride), r + 5 * stride);
    const __m128d b0 = _mm_unpacklo_pd(p0, p0), b1 = _mm_unpackhi_pd(p0, p0);
    const __m128d b2 = _mm_unpacklo_pd(p1, p1), b3 = _mm_unpackhi_pd(p1, p1);
    const __m128d b4 = _mm_unpacklo_pd(p2, p2), b5 = _mm_unpackhi_pd(p2, p2);
    a00 = _mm_add_pd(a00, _mm_mul_pd(b0, p0));
    a01 = _mm_add_pd(a01, _mm_mul_pd(b0, p1));
    a02 = _mm_add_pd(a02, _mm_mul_pd(b0, p2));
    a10 = _mm_add_pd(a10, _mm_mul_pd(b1, p0));
    a11 = _mm_add_pd(a11, _mm_mul_pd(b1, p1));
    a12 = _mm_add_pd(a12, _mm_mul_pd(b1, p2));
    a21 = _mm_add_pd(a21, _mm_mul_pd(b2, p1));
    a22 = _mm_add_pd(a22, _mm_mul_pd(b2, p2));
    a31 = _mm_add_pd(a31, _mm_mul_pd(b3, p1));
    a32 = _mm_add_pd(a32, _mm_mul_pd(b3, p2));
    a42 = _mm_add_pd(a42, _mm_mul_pd(b4, p2));
    a52 = _mm_add_pd(a52, _mm_mul_pd(b5, p2));
  }
  double u[6][6];
  _mm_storeu_pd(&u[0][0], a00), _mm_storeu_pd(&u[0][2], a01), _mm_storeu_pd(&u[0][4], a02);
  _mm_storeu_pd(&u[1][0], a10), _mm_storeu_pd(&u[1][2], a11), _mm_storeu_pd(&u[1][4], a12);
  _mm_storeu_pd(&u[2][2], a21), _mm_storeu_pd(&u[2][4], a22);
  _mm_storeu_pd(&u[3][2], a31), _mm_storeu_pd(&u[3][4], a32);
  _mm_storeu_pd(&u[4][4], a42);
  _mm_storeu_pd(&u[5][4], a52);
  for (int i = 0; i < 6; ++i) {
    for (int j = i; j < 6; ++j) {
      N(i, j) = u[i][j];
      N(j, i) = u[i][j];
    }
  }
#else
  for (int j = 0; j < 6; ++j) {
    const double* lj = l + j * stride;
    for (int i = 0; i <= j; ++i) {
      const double* li = l + i * stride;
      double sum = 0.0;
      for (Eigen::Index k = 0; k < m; ++k) sum += li[k] * lj[k];
      N(i, j) = sum;
      N(j, i) = sum;
    }
  }
#endif
}

// g = L^t b, each g(j) = sum_k L(k, j) b(k) summed in the order k = 0, 1, ... from 0 (the
// same bits as a plain dot product), two entries of g at a time (SSE2).
void transposed_product(const InteractionMatrix& L, const Eigen::Ref<const Eigen::VectorXd>& b,
                        Vector6d& g) {
  const Eigen::Index m = L.rows();
  const double* l = L.data();
  const double* bk = b.data();
#if defined(__SSE2__)
  __m128d g0 = _mm_setzero_pd(), g1 = g0, g2 = g0;
  for (Eigen::Index k = 0; k < m; ++k) {
    const double* r = l + k;
    const __m128d x = _mm_set1_pd(bk[k]);
    g0 = _mm_add_pd(g0, _mm_mul_pd(_mm_loadh_pd(_mm_load_sd(r), r + m), x));
    g1 = _mm_add_pd(g1, _mm_mul_pd(_mm_loadh_pd(_mm_load_sd(r + 2 * m), r + 3 * m), x));
    g2 = _mm_add_pd(g2, _mm_mul_pd(_mm_loadh_pd(_mm_load_sd(r + 4 * m), r + 5 * m), x));
  }
  _mm_storeu_pd(g.data(), g0);
  _mm_storeu_pd(g.data() + 2, g1);
  _mm_storeu_pd(g.data() + 4, g2);
#else
  for (int j = 0; j < 6; ++j) {
    const double* lj = l + j * m;
    double sum = 0.0;
    for (Eigen::Index k = 0; k < m; ++k) sum += lj[k] * bk[k];
    g(j) = sum;
  }
#endif
}

// The 15 entries below the diagonal set to 0, written out.
void zero_strict_lower(Matrix6d& A) {
  double* a = A.data();  // column-major: A(i, j) = a[i + 6 j]
  a[1] = a[2] = a[3] = a[4] = a[5] = 0.0;
  a[8] = a[9] = a[10] = a[11] = 0.0;
  a[15] = a[16] = a[17] = 0.0;
  a[22] = a[23] = 0.0;
  a[29] = 0.0;
}

// The 6 entries below the diagonal of a 4 x 4 set to 0.
void zero_strict_lower(Eigen::Matrix4d& A) {
  double* a = A.data();
  a[1] = a[2] = a[3] = 0.0;
  a[6] = a[7] = 0.0;
  a[11] = 0.0;
}

// Cholesky factor U (upper, U^t U = N) of a symmetric n x n N (n = 6, or 4 for
// compute_partitioned; only N's upper triangle is read); false unless N is numerically positive
// definite (a pivot <= 0 or NaN).
template <int n>
bool cholesky_upper(const Eigen::Matrix<double, n, n>& N, Eigen::Matrix<double, n, n>& U) {
  // The strict lower triangle only (U.setZero() compiled to a `rep stos` of the whole matrix,
  // whose start-up cost showed in the profile); the rest is written below.
  zero_strict_lower(U);
  VS_UNROLL
  for (int k = 0; k < n; ++k) {
    double pivot = N(k, k);
    VS_UNROLL
    for (int j = 0; j < k; ++j) pivot -= U(j, k) * U(j, k);
    if (!(pivot > 0.0)) return false;
    const double d = std::sqrt(pivot);
    U(k, k) = d;
    VS_UNROLL
    for (int i = k + 1; i < n; ++i) {  // independent divisions: they pipeline
      double x = N(k, i);
      VS_UNROLL
      for (int j = 0; j < k; ++j) x -= U(j, k) * U(j, i);
      U(k, i) = x / d;
    }
  }
  return true;
}

// X = U^-1 for an upper-triangular n x n U with a non-zero diagonal (back substitution), row by
// row from the last, so that the divisions of one row are independent of each other (a column
// at a time chained them; divisions dominated the first version of this kernel). Reciprocals
// instead of divisions would be faster still, but lose the accuracy the tests ask of eq. (11).
template <int n>
void upper_inverse(const Eigen::Matrix<double, n, n>& U, Eigen::Matrix<double, n, n>& X) {
  zero_strict_lower(X);  // (the rest is written below)
  VS_UNROLL
  for (int i = n - 1; i >= 0; --i) {
    X(i, i) = 1.0 / U(i, i);
    VS_UNROLL
    for (int j = i + 1; j < n; ++j) {
      double x = 0.0;
      VS_UNROLL
      for (int k = i + 1; k <= j; ++k) x -= U(i, k) * X(k, j);
      X(i, j) = x / U(i, i);
    }
  }
}

// The index of the lowest set bit of a non-zero mask of 6 bits.
int lowest_bit(unsigned mask) {
  int j = 0;
  while (!(mask & 1u)) mask >>= 1, ++j;
  return j;
}

}  // namespace

void PseudoInverse::compute_partitioned(const Eigen::Ref<const InteractionMatrix>& L, bool exact) {
  if (!exact && fast_limit_ > 1.0 && L.rows() >= 6 && factorise_partitioned(L)) return;
  compute(L, exact);
}

bool PseudoInverse::factorise_partitioned(const Eigen::Ref<const InteractionMatrix>& L) {
  const Eigen::Index m = L.rows() - 2;  // the rows of J
  // The form: one non-zero entry in each of the last two rows (a NaN counts as non-zero, so
  // that compute finds it and names it), in two columns p != q, zero in the other rows.
  unsigned row_p = 0, row_q = 0;  // bit j: entry j of row m (m + 1) is not zero
  for (int j = 0; j < 6; ++j) {
    row_p |= static_cast<unsigned>(L(m, j) != 0.0) << j;
    row_q |= static_cast<unsigned>(L(m + 1, j) != 0.0) << j;
  }
  if (row_p == 0 || (row_p & (row_p - 1)) != 0 || row_q == 0 || (row_q & (row_q - 1)) != 0 ||
      row_p == row_q) {
    return false;
  }
  const int p = lowest_bit(row_p), q = lowest_bit(row_q);
  const double* lp = L.col(p).data();
  const double* lq = L.col(q).data();
  double others = 0.0;  // 0 iff columns p and q are zero in J's rows (NaN otherwise too)
  for (Eigen::Index k = 0; k < m; ++k) others += std::abs(lp[k]) + std::abs(lq[k]);
  if (!(others == 0.0)) return false;
  const double Dp = L(m, p), Dq = L(m + 1, q);
  // compute's scale rule for D (the entries of J: below, by J^t J's diagonal).
  for (const double d : {Dp, Dq}) {
    if (!(std::abs(d) <= kScaleAbove && std::abs(d) >= kScaleBelow)) return false;
  }
  int c[4];  // J's columns, increasing
  unsigned rest = 0x3Fu & ~(row_p | row_q);
  for (int j = 0; j < 4; ++j, rest &= rest - 1) c[j] = lowest_bit(rest);
  if (J_rows_.rows() != m) J_rows_.resize(m, 4);
  // N = J^t J, each entry summed in the order k = 0, 1, ... from 0 (the arithmetic of
  // normal_matrix: the bits of compute(L)'s entries, to which L's zero rows add nothing), and
  // J copied row by row for solve. A kernel of its own: normal_matrix on all 6 columns of L and
  // transposed_product in solve cost about 800 instructions more per 4-point iteration (callgrind),
  // which made the partitioned control path 1.34x image points' instead of 1.12x.
  const double* j0 = L.col(c[0]).data();
  const double* j1 = L.col(c[1]).data();
  const double* j2 = L.col(c[2]).data();
  const double* j3 = L.col(c[3]).data();
  double* rows = J_rows_.data();
  Eigen::Matrix4d N;  // its upper triangle
#if defined(__SSE2__)
  __m128d a00 = _mm_setzero_pd(), a01 = a00, a10 = a00, a11 = a00, a21 = a00, a31 = a00;
  for (Eigen::Index k = 0; k < m; ++k) {
    const __m128d p0 = _mm_loadh_pd(_mm_load_sd(j0 + k), j1 + k);
    const __m128d p1 = _mm_loadh_pd(_mm_load_sd(j2 + k), j3 + k);
    _mm_storeu_pd(rows + 4 * k, p0);
    _mm_storeu_pd(rows + 4 * k + 2, p1);
    const __m128d b0 = _mm_unpacklo_pd(p0, p0), b1 = _mm_unpackhi_pd(p0, p0);
    const __m128d b2 = _mm_unpacklo_pd(p1, p1), b3 = _mm_unpackhi_pd(p1, p1);
    a00 = _mm_add_pd(a00, _mm_mul_pd(b0, p0));
    a01 = _mm_add_pd(a01, _mm_mul_pd(b0, p1));
    a10 = _mm_add_pd(a10, _mm_mul_pd(b1, p0));
    a11 = _mm_add_pd(a11, _mm_mul_pd(b1, p1));
    a21 = _mm_add_pd(a21, _mm_mul_pd(b2, p1));
    a31 = _mm_add_pd(a31, _mm_mul_pd(b3, p1));
  }
  double u[4][4];  // row by row; the entries (1, 0) and (3, 2) of the pairs are not read
  _mm_storeu_pd(&u[0][0], a00), _mm_storeu_pd(&u[0][2], a01);
  _mm_storeu_pd(&u[1][0], a10), _mm_storeu_pd(&u[1][2], a11);
  _mm_storeu_pd(&u[2][2], a21);
  _mm_storeu_pd(&u[3][2], a31);
  for (int i = 0; i < 4; ++i) {
    for (int j = i; j < 4; ++j) N(i, j) = u[i][j];
  }
#else
  const double* cols[4] = {j0, j1, j2, j3};
  for (Eigen::Index k = 0; k < m; ++k) {
    for (int j = 0; j < 4; ++j) rows[4 * k + j] = cols[j][k];
  }
  for (int i = 0; i < 4; ++i) {
    for (int j = i; j < 4; ++j) {
      double sum = 0.0;
      for (Eigen::Index k = 0; k < m; ++k) sum += cols[i][k] * cols[j][k];
      N(i, j) = sum;
    }
  }
#endif
  // compute's scale rule for J: a column whose squared norm is beyond 2^+-800 (an entry beyond
  // 2^400, or all below 2^-400 times the root of m), NaN or inf goes to compute.
  for (int j = 0; j < 4; ++j) {
    if (!(N(j, j) <= kScaleAbove * kScaleAbove && N(j, j) >= kScaleBelow * kScaleBelow)) {
      return false;
    }
  }
  // cholesky_upper and upper_inverse on J's columns: the entries of compute(L)'s factors in
  // those columns (their other terms are products with exact zeros).
  Eigen::Matrix4d U, X;
  if (!cholesky_upper(N, U)) return false;
  upper_inverse(U, X);
  // |D| as cholesky_upper finds it, sqrt(D^2), and its inverse.
  const double dp = std::sqrt(Dp * Dp), dq = std::sqrt(Dq * Dq);
  const double ip = 1.0 / dp, iq = 1.0 / dq;
  const double kappa = std::sqrt(U.squaredNorm() + dp * dp + dq * dq) *
                       std::sqrt(X.squaredNorm() + ip * ip + iq * iq);
  if (!(std::isfinite(kappa) && kappa <= fast_limit_)) return false;
  U_inverse_.topLeftCorner<4, 4>() = X;
  for (int i = 0; i < 4; ++i) block_columns_[i] = c[i];
  rows_ = L.rows();
  block_p_ = p;
  block_q_ = q;
  block_p_value_ = Dp;
  block_q_value_ = Dq;
  block_inverse_p_ = ip;
  block_inverse_q_ = iq;
  partitioned_ = true;
  scale_exponent_ = 0;
  used_svd_ = false;
  rank_ = 6;
  condition_ = kappa;
  sigma_.setZero();
  return true;
}

void PseudoInverse::factorise(const Eigen::Ref<const InteractionMatrix>& L, bool exact) {
  const Eigen::Index m = L.rows();
  rows_ = m;
  if (!exact && fast_limit_ > 1.0) {
    Matrix6d N, U;
    if (m >= 6) {
      normal_matrix(L, N);
      if (cholesky_upper(N, U)) {
        upper_inverse(U, U_inverse_);
        const double kappa = U.norm() * U_inverse_.norm();
        if (std::isfinite(kappa) && kappa <= fast_limit_) {
          if (L_.rows() != m) L_.resize(m, 6);
          if (L.outerStride() == m) {  // one run of 6 m values (Eigen's per-column copy with
            std::copy_n(L.data(), 6 * m, L_.data());  // its alignment steps: 260 instructions)
          } else {
            L_ = L;
          }
          used_svd_ = false;
          rank_ = 6;
          condition_ = kappa;
          sigma_.setZero();
          return;
        }
      }
    } else if (factorise_few_rows(L)) {
      return;
    }
  }
  compute_svd(L);
}

bool PseudoInverse::factorise_few_rows(const Eigen::Ref<const InteractionMatrix>& L) {
  // m < 6 (full row rank when well conditioned): L^+ = L^t (L L^t)^-1, the minimum-norm
  // solution. Rows first scaled to unit norm, D L (exact for full row rank:
  // (D L)^+ = L^+ D^-1, so L^+ b = (D L)^+ (D b)): the rows of an ellipse's L differ by
  // orders of magnitude (centroid against second-order moments), which says nothing of its
  // rank. (D L)(D L)^t (m x m) in the top-left block, the identity below: the Cholesky factor
  // and its inverse are then block diagonal, their top-left blocks those of it.
  const Eigen::Index m = L.rows();
  row_scale_.setOnes();
  double largest_row = 0.0, smallest_row = std::numeric_limits<double>::infinity();
  for (Eigen::Index r = 0; r < m; ++r) {
    const double norm = L.row(r).norm();
    largest_row = std::max(largest_row, norm);
    smallest_row = std::min(smallest_row, norm);
    row_scale_(r) = norm > 0.0 ? 1.0 / norm : 0.0;
  }
  if (!(smallest_row > 0.0)) return false;  // a zero row: rank-deficient, the SVD decides
  for (Eigen::Index r = 0; r < m; ++r) scaled_rows_.row(r) = row_scale_(r) * L.row(r);
  Matrix6d N, U;
  N.setIdentity();
  N.topLeftCorner(m, m).noalias() = scaled_rows_.topRows(m) * scaled_rows_.topRows(m).transpose();
  if (!cholesky_upper(N, U)) return false;
  upper_inverse(U, U_inverse_);
  // kappa_F of the m x m factor: an upper bound of sigma_max / sigma_m of D L (at most sqrt(m)
  // times too large). The rank the SVD path would find is m too: sigma_m(L) / sigma_1(L) >=
  // (smallest / largest row norm) / (sqrt(m) kappa_F(D L)) must clear the threshold.
  const double kappa = U.topLeftCorner(m, m).norm() * U_inverse_.topLeftCorner(m, m).norm();
  const bool rank_vouched =
      (smallest_row / largest_row) / (std::sqrt(static_cast<double>(m)) * kappa) > threshold_;
  if (!(std::isfinite(kappa) && kappa <= fast_limit_ && rank_vouched)) return false;
  if (L_.rows() != m) L_.resize(m, 6);
  L_ = scaled_rows_.topRows(m);
  used_svd_ = false;
  rank_ = static_cast<int>(m);
  // Over all 6 singular values (the documented meaning): +inf, L has fewer rows than columns.
  condition_ = std::numeric_limits<double>::infinity();
  sigma_.setZero();
  return true;
}

void PseudoInverse::compute_svd(const Eigen::Ref<const InteractionMatrix>& L) {
  const Eigen::Index m = L.rows();
  used_svd_ = true;
  Matrix6d R;
  if (m > 6) {
    if (qr_.rows() != m) qr_.resize(m, 6);
    qr_ = L;
    // Householder QR by hand (H_k = I - tau_k v_k v_k^t, v_k(0) = 1, the rest of v_k stored
    // below the diagonal): no temporaries, hence no allocation.
    for (int k = 0; k < 6; ++k) {
      const double alpha = qr_(k, k);
      const double tail2 = qr_.col(k).tail(m - k - 1).squaredNorm();
      if (tail2 == 0.0) {
        tau_(k) = 0.0;
        continue;
      }
      const double beta = -std::copysign(std::sqrt(alpha * alpha + tail2), alpha);
      qr_.col(k).tail(m - k - 1) /= (alpha - beta);
      tau_(k) = (beta - alpha) / beta;
      qr_(k, k) = beta;
      for (int j = k + 1; j < 6; ++j) {
        const double w = qr_(k, j) + qr_.col(k).tail(m - k - 1).dot(qr_.col(j).tail(m - k - 1));
        qr_(k, j) -= tau_(k) * w;
        qr_.col(j).tail(m - k - 1) -= (tau_(k) * w) * qr_.col(k).tail(m - k - 1);
      }
    }
    R = qr_.topRows<6>().triangularView<Eigen::Upper>();
  } else {
    R.setZero();
    R.topRows(m) = L;
  }
  svd_.compute(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  sigma_ = svd_.singularValues();
  // The SVD refused R (a triangular factor that overflowed): its outputs are undefined, L is
  // treated as of rank 0 (the zero solution, condition inf) instead of read unchecked.
  if (svd_.info() != Eigen::Success) sigma_.setZero();
  if (m < 6) sigma_.tail(6 - m).setZero();  // exactly zero: L has only m rows
  const double cutoff = threshold_ * sigma_(0);
  rank_ = 0;
  for (int i = 0; i < 6; ++i) {
    // A singular value whose inverse overflows (possible only with threshold 0) is dropped too.
    if (sigma_(i) > cutoff && sigma_(i) > 0.0 && std::isfinite(1.0 / sigma_(i))) {
      sigma_inverse_(i) = 1.0 / sigma_(i);
      ++rank_;
    } else {
      sigma_inverse_(i) = 0.0;
    }
  }
  condition_ = sigma_(5) > 0.0 ? sigma_(0) / sigma_(5) : std::numeric_limits<double>::infinity();
  // Singular values of L itself (2^-k times those of 2^k L); may underflow to 0 or overflow
  // to inf only when those of L are beyond the range of doubles.
  if (scale_exponent_ != 0) {
    for (int i = 0; i < 6; ++i) sigma_(i) = std::ldexp(sigma_(i), -scale_exponent_);
  }
}

void PseudoInverse::solve(const Eigen::Ref<const Eigen::VectorXd>& b, Vector6d& x) {
  if (rows_ == 0) fail_argument("solve", "call compute(L) first");
  if (b.size() != rows_) {
    std::ostringstream os;
    os << "has size " << b.size() << " but L has " << rows_ << " rows";
    fail_argument("e", os.str());
  }
  if (partitioned_) {
    // The steps of the m >= 6 path below on J's columns (4 x 4 U^-1) and on p and q; g = J^t
    // b_top summed in the order k = 0, 1, ... from 0 as in transposed_product.
    const Eigen::Index m = rows_ - 2;
    const double* bk = b.data();
    const double* rows = J_rows_.data();
    double g[4], h[4];
#if defined(__SSE2__)
    __m128d g0 = _mm_setzero_pd(), g1 = g0;
    for (Eigen::Index k = 0; k < m; ++k) {
      const __m128d y = _mm_set1_pd(bk[k]);
      g0 = _mm_add_pd(g0, _mm_mul_pd(_mm_loadu_pd(rows + 4 * k), y));
      g1 = _mm_add_pd(g1, _mm_mul_pd(_mm_loadu_pd(rows + 4 * k + 2), y));
    }
    _mm_storeu_pd(g, g0);
    _mm_storeu_pd(g + 2, g1);
#else
    for (int j = 0; j < 4; ++j) {
      double sum = 0.0;
      for (Eigen::Index k = 0; k < m; ++k) sum += rows[4 * k + j] * bk[k];
      g[j] = sum;
    }
#endif
    VS_UNROLL
    for (int i = 0; i < 4; ++i) {  // h = U^-t g
      double sum = 0.0;
      VS_UNROLL
      for (int k = 0; k <= i; ++k) sum += U_inverse_(k, i) * g[k];
      h[i] = sum;
    }
    VS_UNROLL
    for (int i = 0; i < 4; ++i) {  // x = U^-1 h
      double sum = 0.0;
      VS_UNROLL
      for (int k = i; k < 4; ++k) sum += U_inverse_(i, k) * h[k];
      x(block_columns_[i]) = sum;
    }
    // The last two rows' columns: g = D b_bottom, h = g / |D|, x = h / |D|.
    x(block_p_) = block_inverse_p_ * (block_inverse_p_ * (block_p_value_ * bk[m]));
    x(block_q_) = block_inverse_q_ * (block_inverse_q_ * (block_q_value_ * bk[m + 1]));
    return;
  }
  if (!used_svd_) {
    if (rows_ >= 6) {
      // x = U^-1 U^-t L^t b, U^-1 upper triangular.
      Vector6d g, h;
      transposed_product(L_, b, g);
      VS_UNROLL
      for (int i = 0; i < 6; ++i) {  // h = U^-t g
        double sum = 0.0;
        VS_UNROLL
        for (int k = 0; k <= i; ++k) sum += U_inverse_(k, i) * g(k);
        h(i) = sum;
      }
      VS_UNROLL
      for (int i = 0; i < 6; ++i) {  // x = U^-1 h
        double sum = 0.0;
        VS_UNROLL
        for (int k = i; k < 6; ++k) sum += U_inverse_(i, k) * h(k);
        x(i) = sum;
      }
    } else {  // x = (D L)^t ((D L) (D L)^t)^-1 D b, L_ = D L
      Vector6d c = Vector6d::Zero();
      c.head(rows_) = row_scale_.head(rows_).cwiseProduct(b);
      const Vector6d y = U_inverse_ * (U_inverse_.transpose() * c);
      x.noalias() = L_.transpose() * y.head(rows_);
    }
    unscale(x);
    return;
  }
  Vector6d c = Vector6d::Zero();
  if (rows_ > 6) {
    if (b_ws_.size() != rows_) b_ws_.resize(rows_);
    b_ws_ = b;
    for (int k = 0; k < 6; ++k) {
      const Eigen::Index n = rows_ - k - 1;
      const double w = b_ws_(k) + qr_.col(k).tail(n).dot(b_ws_.tail(n));
      b_ws_(k) -= tau_(k) * w;
      b_ws_.tail(n) -= (tau_(k) * w) * qr_.col(k).tail(n);
    }
    c = b_ws_.head<6>();
  } else {
    c.head(rows_) = b;
  }
  if (rank_ == 0) {
    // Nothing to invert (and, after a refused SVD, factors that must not be read).
    x.setZero();
    return;
  }
  const Vector6d y = sigma_inverse_.cwiseProduct(svd_.matrixU().transpose() * c);
  x.noalias() = svd_.matrixV() * y;
  unscale(x);
}

void PseudoInverse::unscale(Vector6d& x) const {
  // L^+ = 2^k (2^k L)^+; may overflow to inf when the solution is beyond the range of doubles.
  if (scale_exponent_ == 0) return;
  for (int i = 0; i < 6; ++i) x(i) = std::ldexp(x(i), scale_exponent_);
}

Eigen::Matrix<double, 6, Eigen::Dynamic> PseudoInverse::matrix() {
  if (rows_ == 0) fail_argument("matrix", "call compute(L) first");
  Eigen::Matrix<double, 6, Eigen::Dynamic> P(6, rows_);
  Eigen::VectorXd unit = Eigen::VectorXd::Zero(rows_);
  Vector6d x;
  for (Eigen::Index j = 0; j < rows_; ++j) {
    unit(j) = 1.0;
    solve(unit, x);
    P.col(j) = x;
    unit(j) = 0.0;
  }
  require_finite_result(P, "L", "is too small: its pseudo-inverse overflows");
  return P;
}

double PseudoInverse::condition_number() const {
  if (rows_ == 0) return std::numeric_limits<double>::quiet_NaN();
  return condition_;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> pseudo_inverse(
    const Eigen::Ref<const InteractionMatrix>& L, double relative_threshold) {
  PseudoInverse p(relative_threshold);
  p.compute(L, true);
  return p.matrix();
}

}  // namespace visualservo
