#include "visualservo/control/robust_weights.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "visualservo/core/checks.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#endif

namespace visualservo {

const char* robust_kind_name(RobustKind kind) { return enum_name(kind); }

RobustWeights::RobustWeights(RobustKind kind, double tuning, double min_scale)
    : kind_(kind), tuning_(tuning), min_scale_(min_scale) {
  if (kind != RobustKind::kNone && kind != RobustKind::kHuber && kind != RobustKind::kTukey) {
    fail_argument("robust", "unknown robust estimator");
  }
  if (!(tuning >= 0.0) || !std::isfinite(tuning)) {
    fail_argument("tuning", "must be finite and > 0 (0: the estimator's default)");
  }
  if (!(min_scale >= 0.0) || !std::isfinite(min_scale)) {
    fail_argument("min_scale", "must be finite and >= 0");
  }
  if (tuning_ == 0.0) tuning_ = kind == RobustKind::kTukey ? 4.6851 : 1.345;
}

namespace {

// Places the k-th smallest of v[0, n) at v[k], the smaller ones before it and the larger after
// (what std::nth_element does): quickselect with a median-of-three pivot and a branchless
// partition. The residuals of a servo change every call, so the branches of std::nth_element's
// partition mispredict: 6-7 us per 400 values against 2.7 us here (varying inputs; on one input
// repeated the predictor learns it and std::nth_element wins). Ranges below 24 values, and any
// range still large after 40 rounds (many equal values), finish with std::nth_element.
void select_in_place(double* v, Eigen::Index n, Eigen::Index k) {
  Eigen::Index lo = 0, hi = n;  // the range [lo, hi) holds the k-th
  for (int round = 0; round < 40 && hi - lo > 24; ++round) {
    const Eigen::Index mid = lo + (hi - lo) / 2;
    double a = v[lo], b = v[mid], c = v[hi - 1];
    if (a > b) std::swap(a, b);
    if (b > c) std::swap(b, c);
    if (a > b) std::swap(a, b);
    v[lo] = a;
    v[mid] = c;
    v[hi - 1] = b;  // the pivot, the median of the three, last
    const double pivot = b;
    Eigen::Index store = lo;  // [lo, store) < pivot <= [store, i)
    for (Eigen::Index i = lo; i < hi - 1; ++i) {
      const double x = v[i];
      const bool less = x < pivot;
      v[i] = v[store];
      v[store] = x;
      store += less;
    }
    v[hi - 1] = v[store];
    v[store] = pivot;
    if (store == k) return;
    if (store < k) {
      lo = store + 1;
    } else {
      hi = store;
    }
  }
  std::nth_element(v + lo, v + k, v + hi);
}

// One round's partition of src[0, len) about `pivot`: the values below it to the front of src
// (in order), those above it to other[0, greater) (in order), the equal ones dropped; returns
// how many are below. Without a branch: each value is stored to both places and the counts
// advance by the comparisons (so the stores never depend on a prediction).
Eigen::Index partition_scalar(double* src, double* other, Eigen::Index len, double pivot,
                              Eigen::Index& greater) {
  Eigen::Index less = 0;
  greater = 0;
  for (Eigen::Index i = 0; i < len; ++i) {
    const double x = src[i];
    src[less] = x;  // less <= i: a value already read
    other[greater] = x;
    less += x < pivot;
    greater += x > pivot;
  }
  return less;
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define VISUALSERVO_AVX2_PARTITION 1
// The 32-bit lane indices that move the values of a 4-bit mask's set lanes (of four doubles) to
// the front, in order.
struct CompressTable {
  alignas(32) int lanes[16][8];
  int count[16];
  constexpr CompressTable() : lanes(), count() {
    for (int mask = 0; mask < 16; ++mask) {
      int out = 0;
      for (int lane = 0; lane < 4; ++lane) {
        if (mask & (1 << lane)) {
          lanes[mask][2 * out] = 2 * lane;
          lanes[mask][2 * out + 1] = 2 * lane + 1;
          ++out;
        }
      }
      count[mask] = out;
    }
  }
};
constexpr CompressTable kCompress;

// partition_scalar four values at a time, on processors with AVX2 (checked at run time): two
// comparisons, and each side's values moved to the front of the register and stored at once.
// The stores of four values stay within what was read: less and greater are at most i, and
// the block [i, i + 4) is loaded before it is overwritten. Same result as partition_scalar.
__attribute__((target("avx2"))) Eigen::Index partition_avx2(double* src, double* other,
                                                            Eigen::Index len, double pivot,
                                                            Eigen::Index& greater_out) {
  const __m256d p = _mm256_set1_pd(pivot);
  Eigen::Index less = 0, greater = 0, i = 0;
  for (; i + 4 <= len; i += 4) {
    const __m256d x = _mm256_loadu_pd(src + i);
    const int below = _mm256_movemask_pd(_mm256_cmp_pd(x, p, _CMP_LT_OQ));
    const int above = _mm256_movemask_pd(_mm256_cmp_pd(x, p, _CMP_GT_OQ));
    const __m256i xi = _mm256_castpd_si256(x);
    const __m256i lb = _mm256_load_si256(reinterpret_cast<const __m256i*>(kCompress.lanes[below]));
    const __m256i la = _mm256_load_si256(reinterpret_cast<const __m256i*>(kCompress.lanes[above]));
    _mm256_storeu_pd(src + less, _mm256_castsi256_pd(_mm256_permutevar8x32_epi32(xi, lb)));
    _mm256_storeu_pd(other + greater, _mm256_castsi256_pd(_mm256_permutevar8x32_epi32(xi, la)));
    less += kCompress.count[below];
    greater += kCompress.count[above];
  }
  for (; i < len; ++i) {
    const double x = src[i];
    src[less] = x;
    other[greater] = x;
    less += x < pivot;
    greater += x > pivot;
  }
  greater_out = greater;
  return less;
}

bool has_avx2() {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2;
}
#endif

// The median of v[0, n) (n > 0; finite values), overwriting v and buffer[0, n): the same value
// as median_in_place, about twice as fast. Quickselect with the same median-of-three pivot, but
// each round partitions out of place, three ways and without a branch (x < pivot to the front of
// the range, x > pivot to the other buffer, the values equal to the pivot dropped and counted):
// the in-place partition's swap read back the value it had just stored, a store-to-load
// dependency on every element. The ranges then alternate between v and buffer. For an even n the
// two middle order statistics are selected together (the lower one is the largest below the
// upper one's part, or the pivot) and averaged as median_in_place does.
double median_with_buffer(double* v, double* buffer, Eigen::Index n) {
  const bool even = n % 2 == 0;
  Eigen::Index k = n / 2;  // the upper middle; for an even n also the order statistic k - 1
  double* src = v;
  double* other = buffer;
  Eigen::Index len = n;
  for (int round = 0;; ++round) {
    if (len <= 24 || round >= 40) {
      std::nth_element(src, src + k, src + len);
      const double at = src[k];
      if (!even) return at;
      return 0.5 * (*std::max_element(src, src + k) + at);  // k >= 1 here (see below)
    }
    // The pivot: the median of three, or for a long range the median of three medians of
    // three (Tukey's ninther: fewer rounds; any pivot selects the same value).
    const auto median3 = [](double a, double b, double c) {
      return std::max(std::min(a, b), std::min(std::max(a, b), c));
    };
    double pivot = 0.0;
    if (len > 128) {
      const Eigen::Index e = len / 8;
      const Eigen::Index m = len / 2;
      pivot = median3(median3(src[0], src[e], src[2 * e]), median3(src[m - e], src[m], src[m + e]),
                      median3(src[len - 1 - 2 * e], src[len - 1 - e], src[len - 1]));
    } else {
      pivot = median3(src[0], src[len / 2], src[len - 1]);
    }
    Eigen::Index greater = 0;
#if defined(VISUALSERVO_AVX2_PARTITION)
    const Eigen::Index less = has_avx2() ? partition_avx2(src, other, len, pivot, greater)
                                         : partition_scalar(src, other, len, pivot, greater);
#else
    const Eigen::Index less = partition_scalar(src, other, len, pivot, greater);
#endif
    const Eigen::Index equal = len - less - greater;  // >= 1: the pivot is one of the values
    if (k < less) {                                   // both wanted statistics below the pivot
      len = less;
      continue;
    }
    if (k < less + equal) {
      if (!even) return pivot;
      if (k - 1 >= less) return 0.5 * (pivot + pivot);
      return 0.5 * (*std::max_element(src, src + less) + pivot);
    }
    if (even && k - 1 < less + equal) {  // k = less + equal: the smallest above, the pivot below
      return 0.5 * (pivot + *std::min_element(other, other + greater));
    }
    // Both above the pivot (so k - 1 >= 0 there too).
    k -= less + equal;
    std::swap(src, other);
    len = greater;
  }
}

// The weights of u = |r - med| / sigma without a branch on u (whether a residual is an
// outlier changes from call to call, and the branches mispredicted): Huber 1 for u <= c, c / u
// beyond, as c / max(u, c) (c / c is exactly 1); Tukey (1 - q^2)^2 for q = u / c < 1, 0 beyond,
// with q^2 capped at 1 (a NaN q, 0 / 0 with a zero scale floor, weighs 0 as before).
inline double huber_weight(double u, double c) { return c / std::max(u, c); }
inline double tukey_weight(double u, double c) {
  const double q = u / c;
  const double q2 = std::min(1.0, q * q);
  return (1.0 - q2) * (1.0 - q2);
}

}  // namespace

double median_in_place(Eigen::Ref<Eigen::VectorXd> values, Eigen::Index n) {
  double* begin = values.data();
  double* middle = begin + n / 2;
  select_in_place(begin, n, n / 2);
  if (n % 2 == 1) return *middle;
  // The largest of the lower half (vectorised: std::max_element's branch took a pass as long).
  const double lower = values.head(n / 2).maxCoeff();
  return 0.5 * (lower + *middle);
}

const Eigen::VectorXd& RobustWeights::compute(const Eigen::Ref<const Eigen::VectorXd>& residuals) {
  const Eigen::Index m = residuals.size();
  if (weights_.size() != m) weights_.resize(m);
  if (work_.size() != m) work_.resize(m);
  compute_into(residuals, weights_, work_);
  return weights_;
}

void RobustWeights::compute_into(const Eigen::Ref<const Eigen::VectorXd>& residuals,
                                 Eigen::Ref<Eigen::VectorXd> weights,
                                 Eigen::Ref<Eigen::VectorXd> scratch) {
  const Eigen::Index n = residuals.size();
  if (weights.size() != n) fail_argument("weights", "must have one entry per residual");
  if (scratch.size() < n) fail_argument("scratch", "must hold at least one value per residual");
  require_finite(residuals, "residuals");
  median_ = 0.0;
  scale_ = min_scale_;
  if (n == 0 || kind_ == RobustKind::kNone) {
    weights.setOnes();
    return;
  }
  scratch.head(n) = residuals;
  // The weights are free until the end: the medians' second buffer (unless they alias the
  // residuals, which the medians must leave intact).
  const double* r_begin = residuals.data();
  const double* w_begin = weights.data();
  const bool buffer = w_begin + n <= r_begin || r_begin + n <= w_begin;
  median_ =
      buffer ? median_with_buffer(scratch.data(), weights.data(), n) : median_in_place(scratch, n);
  scratch.head(n) = (residuals.array() - median_).abs();
  const double mad =
      buffer ? median_with_buffer(scratch.data(), weights.data(), n) : median_in_place(scratch, n);
  scale_ = std::max(1.4826 * mad, min_scale_);
  const double med = median_, c_sigma = tuning_ * scale_;
  if (c_sigma > 0.0 && std::isfinite(c_sigma) && std::isfinite(1.0 / c_sigma)) {
    // d_i = |r_i - med| (scratch is reordered). In products and one quotient that vectorise (the
    // two quotients a weight took were a tenth of a 200-point robust update, perf), equal to the
    // definitions below to rounding: Huber c / max(d / sigma, c) = c sigma / max(d, c sigma),
    // Tukey q = d / (c sigma). A scale whose product with c overflows or underflows, or 0
    // (min_scale 0), takes the definitions.
    const auto d = (residuals.array() - med).abs();
    if (kind_ == RobustKind::kHuber) {
      weights.array() = c_sigma / d.max(c_sigma);
    } else {
      const double inverse = 1.0 / c_sigma;
      weights.array() = (1.0 - (d * inverse).square().min(1.0)).square();
    }
    return;
  }
  if (kind_ == RobustKind::kHuber) {
    for (Eigen::Index i = 0; i < n; ++i) {
      weights(i) = huber_weight(std::abs(residuals(i) - median_) / scale_, tuning_);
    }
  } else {
    for (Eigen::Index i = 0; i < n; ++i) {
      weights(i) = tukey_weight(std::abs(residuals(i) - median_) / scale_, tuning_);
    }
  }
}

void RobustWeights::set_weights(const Eigen::Ref<const Eigen::VectorXd>& weights,
                                const Eigen::Ref<const Eigen::VectorXi>& rows, Eigen::Index m) {
  if (rows.size() != weights.size() || m < rows.size()) {
    fail_argument("rows", "must have one entry per weight, at most m");
  }
  if (weights_.size() != m) weights_.resize(m);
  weights_.setZero();
  for (Eigen::Index j = 0; j < rows.size(); ++j) {
    const int i = rows(j);
    if (i < 0 || i >= m) fail_argument("rows", "must be row indices in [0, m)");
    weights_(i) = weights(j);
  }
}

const Eigen::VectorXd& RobustWeights::compute(const Eigen::Ref<const Eigen::VectorXd>& residuals,
                                              const Eigen::Ref<const Eigen::VectorXd>& active) {
  const Eigen::Index m = residuals.size();
  if (active.size() != m) fail_argument("active", "must have one entry per residual");
  require_finite(residuals, "residuals");
  if (weights_.size() != m) weights_.resize(m);
  if (work_.size() != m) work_.resize(m);
  // The active mask goes into weights_ first: work_ may be `active` itself.
  for (Eigen::Index i = 0; i < m; ++i) weights_(i) = active(i) != 0.0 ? 1.0 : 0.0;
  Eigen::Index n = 0;
  for (Eigen::Index i = 0; i < m; ++i) {
    if (weights_(i) != 0.0) work_(n++) = residuals(i);
  }
  median_ = 0.0;
  scale_ = min_scale_;
  if (n == 0 || kind_ == RobustKind::kNone) return weights_;
  median_ = median_in_place(work_, n);
  n = 0;
  for (Eigen::Index i = 0; i < m; ++i) {
    if (weights_(i) != 0.0) work_(n++) = std::abs(residuals(i) - median_);
  }
  scale_ = std::max(1.4826 * median_in_place(work_, n), min_scale_);
  for (Eigen::Index i = 0; i < m; ++i) {
    if (weights_(i) == 0.0) continue;
    const double u = std::abs(residuals(i) - median_) / scale_;
    weights_(i) = kind_ == RobustKind::kHuber ? huber_weight(u, tuning_) : tukey_weight(u, tuning_);
  }
  return weights_;
}

std::string RobustWeights::repr() const {
  std::ostringstream os;
  os << "RobustWeights(kind='" << robust_kind_name(kind_) << "', tuning=" << tuning_
     << ", min_scale=" << min_scale_ << ")";
  return os.str();
}

}  // namespace visualservo
