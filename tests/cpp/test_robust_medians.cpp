// The median and the scale 1.4826 MAD of RobustWeights (robust_weights.cpp's selection) against
// the order statistics of the sorted values: odd and even counts, ties, many equal values,
// sorted and reversed inputs, values of very different magnitudes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "visualservo/control/robust_weights.hpp"

namespace vs = visualservo;

namespace {

// The median as the definition gives it: the middle of the sorted values, or the mean of the
// two middle ones (as 0.5 (a + b)).
double sorted_median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void expect_median_and_scale(const Eigen::VectorXd& r, const char* what) {
  for (vs::RobustKind kind : {vs::RobustKind::kHuber, vs::RobustKind::kTukey}) {
    vs::RobustWeights weights(kind, 0.0, 0.0);
    weights.compute(r);
    const std::vector<double> values(r.data(), r.data() + r.size());
    const double median = sorted_median(values);
    std::vector<double> deviations(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) deviations[i] = std::abs(values[i] - median);
    EXPECT_EQ(weights.median(), median) << what << " n=" << r.size();
    EXPECT_EQ(weights.scale(), 1.4826 * sorted_median(deviations)) << what << " n=" << r.size();
  }
}

}  // namespace

TEST(RobustMedians, MedianAndScaleAreTheSortedOrderStatistics) {
  std::mt19937 generator(7);
  std::normal_distribution<double> normal(0.0, 3.0);
  for (int n = 1; n <= 520; n += (n < 60 ? 1 : 37)) {
    Eigen::VectorXd r(n);
    for (int i = 0; i < n; ++i) r(i) = normal(generator);
    expect_median_and_scale(r, "normal");
    // Outliers of another magnitude among them.
    for (int i = 0; i < n; i += 5) r(i) *= 1e6;
    expect_median_and_scale(r, "outliers");
    // Ties: values on a coarse grid, and many equal to one value.
    for (int i = 0; i < n; ++i) r(i) = std::round(normal(generator));
    expect_median_and_scale(r, "grid");
    for (int i = 0; i < n; i += 2) r(i) = 1.5;
    expect_median_and_scale(r, "equal half");
    // Sorted and reversed.
    std::sort(r.data(), r.data() + n);
    expect_median_and_scale(r, "sorted");
    std::reverse(r.data(), r.data() + n);
    expect_median_and_scale(r, "reversed");
    r.setConstant(-2.25);
    expect_median_and_scale(r, "constant");
  }
}
