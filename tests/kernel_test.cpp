// Every generated kernel against central finite differences: Jacobian of the outputs and
// Hessian of the multiplier-weighted outputs (as finite differences of the exact Jacobian),
// at seeded random points and at edge cases. A derivative outside the declared sparsity
// pattern fails the test, so the patterns are complete as well as correct.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "finite_difference.hpp"
#include "nlp/generated/objective_terms.hpp"
#include "nlp/generated/uav_defect.hpp"
#include "nlp/generated/uncertainty_defect.hpp"
#include "nlp/kernel.hpp"

namespace iceplan {
namespace {

using testing::central_jacobian;
using testing::close;

// Central differences of smooth functions at these scales agree to about 1e-8 relative;
// 1e-6 leaves room for the curvature of exp and tan without hiding a wrong term.
constexpr double kJacobianTolerance = 1e-6;
constexpr double kHessianTolerance = 1e-6;

// Random points inside each kernel's domain: speeds above stall, banks inside +-30 deg,
// positions within a few hundred metres of the targets.
struct Sampler {
  std::mt19937 rng{20121213};
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  }
};

void sample_uav_node(Sampler& s, double* node) {
  node[0] = s.uniform(-50, 250);     // N
  node[1] = s.uniform(-50, 250);     // E
  node[2] = s.uniform(11.2, 26.8);   // V
  node[3] = s.uniform(-3.2, 3.2);    // psi
  node[4] = s.uniform(-3, 3);        // a
  node[5] = s.uniform(-0.52, 0.52);  // phi
}

template <class K>
struct Case;

template <>
struct Case<generated::UavDefect> {
  static void sample(Sampler& s, double* z, double* p) {
    sample_uav_node(s, z);
    sample_uav_node(s, z + 6);
    p[0] = s.uniform(0.3, 5.0);  // T
    p[1] = s.uniform(-8, 8);     // wind
    p[2] = s.uniform(-8, 8);
  }
};

template <>
struct Case<generated::UncertaintyDefect> {
  static void sample(Sampler& s, double* z, double* p) {
    Case<generated::UavDefect>::sample(s, z, p);
    z[12] = s.uniform(0, 200);                              // U0
    z[13] = s.uniform(0, 200);                              // U1
    for (int i = 3; i < 9; ++i) p[i] = s.uniform(50, 200);  // target positions
    p[9] = s.uniform(-0.1, 0.1);                            // alpha
    p[10] = s.uniform(1, 6);                                // b
    p[11] = s.uniform(0.005, 0.06);                         // k
    p[12] = s.uniform(50, 150);                             // gamma
    p[13] = 0.01;                                           // eps
  }
};

template <>
struct Case<generated::QuadraticDistance> {
  static void sample(Sampler& s, double* z, double* p) {
    z[0] = s.uniform(-50, 250), z[1] = s.uniform(-50, 250);
    p[0] = s.uniform(50, 200), p[1] = s.uniform(50, 200), p[2] = s.uniform(0.1, 100);
  }
};

template <>
struct Case<generated::NormDistance> {
  static void sample(Sampler& s, double* z, double* p) {
    z[0] = s.uniform(-50, 250), z[1] = s.uniform(-50, 250);
    p[0] = s.uniform(50, 200), p[1] = s.uniform(50, 200), p[2] = 0.01, p[3] = s.uniform(0.1, 100);
  }
};

template <>
struct Case<generated::ExponentialDistance> {
  static void sample(Sampler& s, double* z, double* p) {
    z[0] = s.uniform(-50, 250), z[1] = s.uniform(-50, 250);
    p[0] = s.uniform(50, 200), p[1] = s.uniform(50, 200), p[2] = 0.01;
    p[3] = s.uniform(0.005, 0.05), p[4] = s.uniform(0.1, 100);
  }
};

template <>
struct Case<generated::UncertaintyLevel> {
  static void sample(Sampler& s, double* z, double* p) {
    z[0] = s.uniform(0, 200);
    p[0] = s.uniform(0.1, 100);
  }
};

template <>
struct Case<generated::InputEffort> {
  static void sample(Sampler& s, double* z, double* p) {
    z[0] = s.uniform(-3, 3), z[1] = s.uniform(-0.52, 0.52);
    p[0] = s.uniform(0.1, 120), p[1] = s.uniform(0.1, 10);
  }
};

template <class K>
class KernelTest : public ::testing::Test {
 protected:
  // Dense Jacobian of the outputs from the kernel's sparse one.
  static std::vector<std::vector<double>> dense_jacobian(const double* z, const double* p) {
    std::array<double, K::kJacNnz + 1> nz{};
    K::eval_jac(z, p, nz.data());
    std::vector<std::vector<double>> jac(K::kNumRows, std::vector<double>(K::kNumVars, 0.0));
    for (int k = 0; k < K::kJacNnz; ++k) jac[K::kJacRow[k]][K::kJacCol[k]] = nz[k];
    return jac;
  }

  // Checks one point; returns the number of entries compared.
  static int check_point(const std::vector<double>& z, const std::vector<double>& p,
                         const std::vector<double>& lambda,
                         double step = testing::kFirstDerivativeStep) {
    int compared = 0;
    auto outputs = [&](const double* zz, double* out) { K::eval(zz, p.data(), out); };
    const auto fd_jac = central_jacobian(outputs, z, K::kNumRows, step);
    const auto jac = dense_jacobian(z.data(), p.data());
    for (int r = 0; r < K::kNumRows; ++r) {
      for (int c = 0; c < K::kNumVars; ++c, ++compared) {
        EXPECT_TRUE(close(jac[r][c], fd_jac[r][c], kJacobianTolerance))
            << K::kName << " d out[" << r << "] / d z[" << c << "]: generated " << jac[r][c]
            << ", finite difference " << fd_jac[r][c];
      }
    }
    // Hessian of lambda . outputs = Jacobian of lambda . Jacobian rows.
    auto weighted_gradient = [&](const double* zz, double* grad) {
      const auto j = dense_jacobian(zz, p.data());
      for (int c = 0; c < K::kNumVars; ++c) {
        grad[c] = 0.0;
        for (int r = 0; r < K::kNumRows; ++r) grad[c] += lambda[r] * j[r][c];
      }
    };
    const auto fd_hess = central_jacobian(weighted_gradient, z, K::kNumVars, step);
    std::vector<std::vector<double>> hess(K::kNumVars, std::vector<double>(K::kNumVars, 0.0));
    std::array<double, K::kHessNnz + 1> nz{};
    K::eval_hess(z.data(), p.data(), lambda.data(), nz.data());
    for (int k = 0; k < K::kHessNnz; ++k) {
      EXPECT_GE(K::kHessRow[k], K::kHessCol[k]) << K::kName << ": entry above the diagonal";
      hess[K::kHessRow[k]][K::kHessCol[k]] = nz[k];
    }
    for (int r = 0; r < K::kNumVars; ++r) {
      for (int c = 0; c <= r; ++c, ++compared) {
        EXPECT_TRUE(close(hess[r][c], fd_hess[r][c], kHessianTolerance))
            << K::kName << " d2 / d z[" << r << "] d z[" << c << "]: generated " << hess[r][c]
            << ", finite difference " << fd_hess[r][c];
      }
    }
    return compared;
  }
};

using AllKernels = ::testing::Types<generated::UavDefect, generated::UncertaintyDefect,
                                    generated::QuadraticDistance, generated::NormDistance,
                                    generated::ExponentialDistance, generated::UncertaintyLevel,
                                    generated::InputEffort>;
TYPED_TEST_SUITE(KernelTest, AllKernels);

TYPED_TEST(KernelTest, DerivativesMatchFiniteDifferencesAtRandomPoints) {
  using K = TypeParam;
  static_assert(Kernel<K>);
  Sampler sampler;
  for (int trial = 0; trial < 25; ++trial) {
    std::vector<double> z(K::kNumVars), p(K::kNumParams), lambda(K::kNumRows);
    Case<K>::sample(sampler, z.data(), p.data());
    for (double& l : lambda) l = sampler.uniform(-2, 2);
    EXPECT_GT(this->check_point(z, p, lambda), 0);
  }
}

TYPED_TEST(KernelTest, DerivativesMatchAtEdgeCases) {
  using K = TypeParam;
  Sampler sampler;
  std::vector<double> z(K::kNumVars), p(K::kNumParams), lambda(K::kNumRows, 1.0);
  Case<K>::sample(sampler, z.data(), p.data());
  if constexpr (K::kNumVars >= 12) {
    // Level flight due north: psi = 0, phi = 0 at both nodes.
    z[3] = z[9] = 0.0;
    z[5] = z[11] = 0.0;
  }
  if constexpr (K::kNumVars == 14) {
    // Target directly overhead at both nodes and the collocation point.
    p[3] = p[5] = p[7] = z[0];
    p[4] = p[6] = p[8] = z[1];
    z[6] = z[0], z[7] = z[1];
  }
  if constexpr (K::kNumVars == 2 && K::kNumParams >= 3) {
    // The UAV exactly over the target: only the eps smoothing keeps the Hessian finite.
    z[0] = p[0], z[1] = p[1];
  }
  // Over a target the curvature lives on the scale of eps = 1 cm: step well below it.
  constexpr bool kOverTarget = K::kNumVars == 14 || (K::kNumVars == 2 && K::kNumParams >= 3);
  const double step = kOverTarget ? 1e-8 : testing::kFirstDerivativeStep;
  EXPECT_GT(this->check_point(z, p, lambda, step), 0);
}

TYPED_TEST(KernelTest, SparsityPatternHasNoDuplicates) {
  using K = TypeParam;
  for (int a = 0; a < K::kJacNnz; ++a) {
    for (int b = a + 1; b < K::kJacNnz; ++b) {
      EXPECT_FALSE(K::kJacRow[a] == K::kJacRow[b] && K::kJacCol[a] == K::kJacCol[b]);
    }
  }
  for (int a = 0; a < K::kHessNnz; ++a) {
    for (int b = a + 1; b < K::kHessNnz; ++b) {
      EXPECT_FALSE(K::kHessRow[a] == K::kHessRow[b] && K::kHessCol[a] == K::kHessCol[b]);
    }
  }
}

TEST(UncertaintyDefectPattern, DependsOnPositionsSpeedsHeadingsAndItsOwnUncertainty) {
  // The collocation point's N_c, E_c involve V and psi but neither a nor phi, so the
  // uncertainty defect has no Jacobian entries in the input columns (4, 5, 10, 11).
  std::array<bool, 14> used{};
  for (int c : generated::UncertaintyDefect::kJacCol) used[c] = true;
  const std::array<bool, 14> expected{true, true, true, true,  false, false, true,
                                      true, true, true, false, false, true,  true};
  EXPECT_EQ(used, expected);
}

}  // namespace
}  // namespace iceplan
