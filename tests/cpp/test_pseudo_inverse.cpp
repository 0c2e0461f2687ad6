#include <gtest/gtest.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "visualservo/control/pseudo_inverse.hpp"
#include "visualservo/core/random.hpp"

namespace vs = visualservo;

namespace {
vs::InteractionMatrix random_matrix(vs::Random& r, Eigen::Index m) {
  vs::InteractionMatrix L(m, 6);
  for (Eigen::Index i = 0; i < m; ++i)
    for (int j = 0; j < 6; ++j) L(i, j) = r.uniform_symmetric(100.0);
  return L;
}
// Reference pseudo-inverse from Eigen's complete orthogonal decomposition.
Eigen::MatrixXd reference(const Eigen::MatrixXd& L) {
  return L.completeOrthogonalDecomposition().pseudoInverse();
}
}  // namespace

TEST(PseudoInverse, MatchesReferenceForAllShapes) {
  vs::Random r(10);
  for (Eigen::Index m : {1, 3, 5, 6, 7, 8, 12, 40, 80}) {
    const vs::InteractionMatrix L = random_matrix(r, m);
    const Eigen::MatrixXd ref = reference(L);
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(L).singularValues();
    Eigen::VectorXd b(m);
    for (Eigen::Index i = 0; i < m; ++i) b(i) = r.uniform_symmetric(1.0);
    for (bool exact : {true, false}) {
      vs::PseudoInverse p;
      p.compute(L, exact);
      // m < 6: the fast path of L^t (L L^t)^-1 unless L's nonzero singular values spread.
      const double spread = sv(0) / sv(std::min<Eigen::Index>(m, 6) - 1);
      EXPECT_EQ(p.used_svd(), exact || spread > 1e4) << m;
      const Eigen::MatrixXd P = p.matrix();
      EXPECT_LT((P - ref).cwiseAbs().maxCoeff(), 1e-11 * ref.cwiseAbs().maxCoeff()) << m << exact;
      EXPECT_EQ(p.rank(), std::min<int>(6, static_cast<int>(m)));
      vs::Vector6d x;
      p.solve(b, x);
      EXPECT_LT((x - P * b).cwiseAbs().maxCoeff(), 1e-13 * (1.0 + x.cwiseAbs().maxCoeff())) << m;
      if (m < 6) {
        EXPECT_TRUE(std::isinf(p.condition_number()));
        continue;
      }
      const double kappa = sv(0) / sv(5);
      if (p.used_svd()) {
        for (Eigen::Index i = 0; i < sv.size(); ++i) {
          EXPECT_NEAR(p.singular_values()(i), sv(i), 1e-10 * sv(0));
        }
        EXPECT_NEAR(p.condition_number(), kappa, 1e-8 * kappa);
      } else {  // Frobenius bound: kappa_2 <= kappa_F <= 6 kappa_2
        EXPECT_GE(p.condition_number(), kappa * (1 - 1e-9));
        EXPECT_LE(p.condition_number(), 6.0 * kappa);
      }
    }
  }
}

// Fewer rows than 6 with rows of very different norms (an ellipse's L: centroid rows about 1,
// second-order moment rows about 1e-3): the fast path on the rows scaled to unit norm is the
// exact minimum-norm solution, and a nearly rank-deficient L still goes to the SVD.
TEST(PseudoInverse, FastPathForFewRowsOfUnequalNorms) {
  vs::Random r(11);
  for (Eigen::Index m : {2, 4, 5}) {
    vs::InteractionMatrix L = random_matrix(r, m);
    for (Eigen::Index i = 0; i < m; ++i) L.row(i) *= std::pow(10.0, -0.75 * static_cast<double>(i));
    const Eigen::MatrixXd ref = reference(L);
    vs::PseudoInverse p;
    p.compute(L);
    EXPECT_FALSE(p.used_svd()) << m;
    EXPECT_EQ(p.rank(), m);
    EXPECT_TRUE(std::isinf(p.condition_number()));
    const Eigen::MatrixXd P = p.matrix();
    for (Eigen::Index j = 0; j < m; ++j) {  // column by column: their scales differ too
      EXPECT_LT((P.col(j) - ref.col(j)).norm(), 1e-11 * ref.col(j).norm()) << m << " " << j;
    }
    vs::InteractionMatrix D = L;  // row 1 nearly a multiple of row 0
    D.row(1) = L.row(0) * 1e-3 + 1e-12 * L.row(1);
    p.compute(D);
    EXPECT_TRUE(p.used_svd()) << m;
  }
}

TEST(PseudoInverse, TruncatesSingularDirectionsInsteadOfBlowingUp) {
  vs::Random r(11);
  vs::InteractionMatrix L = random_matrix(r, 8);
  L.col(5) = 2.0 * L.col(1) - L.col(3);  // rank 5
  vs::PseudoInverse p(1e-6);
  p.compute(L);
  EXPECT_EQ(p.rank(), 5);
  const Eigen::MatrixXd P = p.matrix();
  EXPECT_TRUE(P.allFinite());
  EXPECT_LT((P - reference(L)).cwiseAbs().maxCoeff(), 1e-10);
  // A nearly singular L: the tiny singular value is dropped, the solution stays bounded.
  L(0, 5) += 1e-9;
  p.compute(L);
  EXPECT_EQ(p.rank(), 5);
  EXPECT_LT(p.matrix().cwiseAbs().maxCoeff(), 1.0);
  vs::PseudoInverse exact(0.0);
  exact.compute(L);
  EXPECT_EQ(exact.rank(), 6);
  EXPECT_GT(exact.matrix().cwiseAbs().maxCoeff(), 1e3);
  const vs::InteractionMatrix Z = vs::InteractionMatrix::Zero(8, 6);
  p.compute(Z);
  EXPECT_EQ(p.rank(), 0);
  EXPECT_EQ(p.matrix().cwiseAbs().maxCoeff(), 0.0);
}

TEST(PseudoInverse, RejectsBadInput) {
  vs::PseudoInverse p;
  vs::Vector6d x;
  EXPECT_THROW(p.solve(Eigen::VectorXd::Zero(8), x), std::invalid_argument);
  vs::InteractionMatrix L = vs::InteractionMatrix::Identity(8, 6);
  L(2, 3) = std::nan("");
  EXPECT_THROW(p.compute(L), std::invalid_argument);
  EXPECT_THROW(p.compute(vs::InteractionMatrix(0, 6)), std::invalid_argument);
  p.compute(vs::InteractionMatrix::Identity(8, 6));
  EXPECT_THROW(p.solve(Eigen::VectorXd::Zero(7), x), std::invalid_argument);
  EXPECT_THROW(vs::PseudoInverse(-1.0), std::invalid_argument);
  EXPECT_THROW(vs::PseudoInverse(1.0), std::invalid_argument);
}

namespace {
// A matrix of the partitioned law's form, [[J, 0], [0, D]] up to the order of the columns: J
// (m x 4) random in the columns other than p and q, D(p) in row m, D(q) in row m + 1.
vs::InteractionMatrix partitioned_form(vs::Random& r, Eigen::Index m, int p, int q, double Dp,
                                       double Dq) {
  vs::InteractionMatrix L = vs::InteractionMatrix::Zero(m + 2, 6);
  for (Eigen::Index i = 0; i < m; ++i)
    for (int j = 0; j < 6; ++j)
      if (j != p && j != q) L(i, j) = r.uniform_symmetric(100.0);
  L(m, p) = Dp;
  L(m + 1, q) = Dq;
  return L;
}

// Everything a caller reads after compute: the same path, rank, condition number, solution
// and matrix (the solution to a relative 1e-15: the fast path takes compute's steps on J's
// columns, whose other terms are exact zeros).
void expect_same_as_compute(const vs::InteractionMatrix& L, const Eigen::VectorXd& b,
                            const std::string& what) {
  vs::PseudoInverse plain, block;
  plain.compute(L);
  block.compute_partitioned(L);
  EXPECT_EQ(block.used_svd(), plain.used_svd()) << what;
  EXPECT_EQ(block.rank(), plain.rank()) << what;
  if (std::isinf(plain.condition_number())) {
    EXPECT_TRUE(std::isinf(block.condition_number())) << what;
  } else {
    EXPECT_NEAR(block.condition_number(), plain.condition_number(),
                1e-13 * plain.condition_number())
        << what;
  }
  EXPECT_EQ(block.singular_values(), plain.singular_values()) << what;
  vs::Vector6d x_plain, x_block;
  plain.solve(b, x_plain);
  block.solve(b, x_block);
  EXPECT_LE((x_block - x_plain).cwiseAbs().maxCoeff(), 1e-15 * x_plain.cwiseAbs().maxCoeff())
      << what << "\n"
      << x_block.transpose() << "\n"
      << x_plain.transpose();
  const Eigen::MatrixXd P = block.matrix(), ref = reference(L);
  EXPECT_LE((P - plain.matrix()).cwiseAbs().maxCoeff(), 1e-15 * ref.cwiseAbs().maxCoeff()) << what;
  // The reference to the accuracy of the path: kappa^2 eps on the fast one (kappa_F <= 1e4).
  const double kappa = std::isfinite(plain.condition_number()) ? plain.condition_number() : 1.0;
  const double accuracy = plain.used_svd() ? 1e-11 : 1e-11 + 10.0 * kappa * kappa * 1e-16;
  EXPECT_LE((P - ref).cwiseAbs().maxCoeff(), accuracy * ref.cwiseAbs().maxCoeff()) << what;
}
}  // namespace

// compute_partitioned: the partitioned law's A (PartitionedIbvsFeatures) for every pair of
// columns (p, q) and several row counts, against compute and against the reference
// pseudo-inverse; the fast path's condition number is compute's kappa_F.
TEST(PseudoInverse, PartitionedFormMatchesCompute) {
  vs::Random r(12);
  for (Eigen::Index m : {4, 5, 8, 20}) {
    for (int p = 0; p < 6; ++p) {
      for (int q = 0; q < 6; ++q) {
        if (p == q) continue;
        const vs::InteractionMatrix L =
            partitioned_form(r, m, p, q, r.uniform_symmetric(50.0), -(1.0 + 29.0 * r.uniform()));
        Eigen::VectorXd b(m + 2);
        for (Eigen::Index i = 0; i < m + 2; ++i) b(i) = r.uniform_symmetric(1.0);
        const std::string what =
            "m " + std::to_string(m) + " p " + std::to_string(p) + " q " + std::to_string(q);
        vs::PseudoInverse block;
        block.compute_partitioned(L);
        EXPECT_FALSE(block.used_svd()) << what;
        EXPECT_EQ(block.rank(), 6) << what;
        expect_same_as_compute(L, b, what);
      }
    }
  }
}

// The cases the fast path cannot vouch for, and matrices not of the form, take compute's path:
// the same results; bad input the same errors.
TEST(PseudoInverse, PartitionedFallsBackToCompute) {
  vs::Random r(13);
  const Eigen::Index m = 8;
  Eigen::VectorXd b(m + 2);
  for (Eigen::Index i = 0; i < m + 2; ++i) b(i) = r.uniform_symmetric(1.0);
  const vs::InteractionMatrix base = partitioned_form(r, m, 5, 2, 40.0, 40.0);
  struct Case {
    std::string name;
    vs::InteractionMatrix L;
    bool svd;  // compute takes its SVD path
  };
  std::vector<Case> cases;
  cases.push_back({"random", random_matrix(r, m + 2), false});
  vs::InteractionMatrix L = base;
  L(3, 5) = 1e-3;  // column p not zero in J's rows
  cases.push_back({"column p", L, false});
  L = base;
  L(m, 0) = 2.0;  // two entries in row m
  cases.push_back({"row m", L, false});
  L = base;
  L(m + 1, 2) = 0.0, L(m + 1, 5) = 3.0;  // rows m and m + 1 in the same column
  cases.push_back({"same column", L, true});
  L = base;
  L.col(4) = 2.0 * L.col(1) - L.col(3);  // J of rank 3: A of rank 5
  cases.push_back({"rank 5", L, true});
  L = base;
  L.col(4) = 2.0 * L.col(1) - L.col(3) + 1e-7 * L.col(0);  // kappa_F above 1e4
  cases.push_back({"ill-conditioned", L, true});
  L = base;
  L(m, 5) = 1e-2;  // D against J: kappa_F above 1e4 (its singular value above the threshold)
  cases.push_back({"small D", L, true});
  L = base * 1e125;  // entries beyond 2^400 (compute scales them)
  cases.push_back({"huge", L, false});
  L = base * 1e-125;
  cases.push_back({"tiny", L, false});
  L = base;
  L.col(0) *= 1e-123;  // one column of J below 2^-400 in norm
  cases.push_back({"tiny column", L, true});
  L = vs::InteractionMatrix::Zero(m + 2, 6);
  cases.push_back({"zero", L, true});
  for (const Case& c : cases) {
    vs::PseudoInverse plain;
    plain.compute(c.L);
    EXPECT_EQ(plain.used_svd(), c.svd) << c.name;
    expect_same_as_compute(c.L, b, c.name);
  }
  vs::PseudoInverse block;
  for (const auto& [row, col] : {std::pair<int, int>{2, 1}, {2, 5}, {m, 5}, {m + 1, 2}, {m, 0}}) {
    L = base;
    L(row, col) = std::nan("");
    EXPECT_THROW(block.compute_partitioned(L), std::invalid_argument) << row << " " << col;
    L(row, col) = std::numeric_limits<double>::infinity();
    EXPECT_THROW(block.compute_partitioned(L), std::invalid_argument) << row << " " << col;
  }
  block.compute_partitioned(base);
  vs::Vector6d x;
  EXPECT_THROW(block.solve(Eigen::VectorXd::Zero(m), x), std::invalid_argument);
  // A compute after the fast path forgets it.
  const vs::InteractionMatrix other = random_matrix(r, m + 2);
  block.compute(other);
  EXPECT_LT((block.matrix() - reference(other)).cwiseAbs().maxCoeff(), 1e-11);
}
