// Every generated kernel against central finite differences: Jacobian of the outputs and
// Hessian of the multiplier-weighted outputs (as finite differences of the exact Jacobian),
// at seeded random points and at edge cases. A derivative outside the declared sparsity
// pattern fails the test, so the patterns are complete as well as correct.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "iceplan/dynamics.hpp"
#include "nlp/generated/kernel_list.hpp"
#include "nlp/kernel.hpp"
#include "support/finite_difference.hpp"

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

double sample_uav_entry(Sampler& s, const UavLocal& entry) {
  if (entry.is_input) {
    return entry.index == input::kAccel ? s.uniform(-3, 3) : s.uniform(-0.52, 0.52);
  }
  switch (entry.index) {
    case state::kSpeed:
      return s.uniform(11.2, 26.8);
    case state::kHeading:
      return s.uniform(-3.2, 3.2);
    default:  // north, east
      return s.uniform(-50, 250);
  }
}

// The two nodes' UAV entries, the segment length and the wind of a segment kernel.
template <class K>
void sample_segment(Sampler& s, double* z, double* p) {
  for (const UavLocal& entry : segment_uav_locals<K>()) z[entry.local] = sample_uav_entry(s, entry);
  p[K::kParamSegmentLength] = s.uniform(0.3, 5.0);
  p[K::kParamWindNorth] = s.uniform(-8, 8);
  p[K::kParamWindEast] = s.uniform(-8, 8);
}

template <class K>
struct Case;

template <>
struct Case<generated::UavDefect> {
  static void sample(Sampler& s, double* z, double* p) {
    sample_segment<generated::UavDefect>(s, z, p);
  }
};

template <>
struct Case<generated::UncertaintyDefect> {
  using K = generated::UncertaintyDefect;
  static void sample(Sampler& s, double* z, double* p) {
    sample_segment<K>(s, z, p);
    sample_target(s, z, p);
  }
  // The uncertainty entries and target parameters, the same names in a team's kernel.
  template <class Team = K>
  static void sample_target(Sampler& s, double* z, double* p) {
    z[Team::kLocalUncertainty0] = s.uniform(0, 200);
    z[Team::kLocalUncertainty1] = s.uniform(0, 200);
    for (int target_position :
         {Team::kParamTargetNorth0, Team::kParamTargetEast0, Team::kParamTargetNorthMid,
          Team::kParamTargetEastMid, Team::kParamTargetNorth1, Team::kParamTargetEast1}) {
      p[target_position] = s.uniform(50, 200);
    }
    p[Team::kParamAlpha] = s.uniform(-0.1, 0.1);
    p[Team::kParamB] = s.uniform(1, 6);
    p[Team::kParamK] = s.uniform(0.005, 0.06);
    p[Team::kParamGamma] = s.uniform(50, 150);
    p[Team::kParamSmoothing] = 0.01;
  }
};

// Every UAV's 12 segment locals of a team kernel (UAV u's kUavStride * u after UAV 0's).
template <class K>
void sample_team_segment(Sampler& s, double* z, double* p) {
  sample_segment<K>(s, z, p);
  for (int uav = 1; uav < K::kNumUavs; ++uav) {
    for (const UavLocal& entry : segment_uav_locals<K>()) {
      z[entry.local + uav * K::kUavStride] = sample_uav_entry(s, entry);
    }
  }
}

template <class K>
struct TeamUncertaintyCase {
  static void sample(Sampler& s, double* z, double* p) {
    sample_team_segment<K>(s, z, p);
    Case<generated::UncertaintyDefect>::sample_target<K>(s, z, p);
  }
};
template <>
struct Case<generated::UncertaintyDefect2Uavs>
    : TeamUncertaintyCase<generated::UncertaintyDefect2Uavs> {};
template <>
struct Case<generated::UncertaintyDefect3Uavs>
    : TeamUncertaintyCase<generated::UncertaintyDefect3Uavs> {};

// Two UAVs about as far apart as the separation: pairs fall on both sides of it.
template <>
struct Case<generated::SeparationAtNode> {
  using K = generated::SeparationAtNode;
  static void sample(Sampler& s, double* z, double* p) {
    for (int local : {K::kLocalNorth, K::kLocalEast, K::kLocalNorthUav1, K::kLocalEastUav1}) {
      z[local] = s.uniform(-50, 250);
    }
    const double separation = s.uniform(20, 150);
    p[K::kParamInverseRadiusSquared] = 1.0 / (separation * separation);
  }
};

template <>
struct Case<generated::SeparationAtMidpoint> {
  using K = generated::SeparationAtMidpoint;
  static void sample(Sampler& s, double* z, double* p) {
    sample_team_segment<K>(s, z, p);
    const double separation = s.uniform(20, 150);
    p[K::kParamInverseRadiusSquared] = 1.0 / (separation * separation);
  }
};

// The UAV's and the target's positions of a distance term.
template <class K>
void sample_positions(Sampler& s, double* z, double* p) {
  z[K::kLocalNorth] = s.uniform(-50, 250);
  z[K::kLocalEast] = s.uniform(-50, 250);
  p[K::kParamTargetNorth] = s.uniform(50, 200);
  p[K::kParamTargetEast] = s.uniform(50, 200);
}

template <>
struct Case<generated::QuadraticDistance> {
  using K = generated::QuadraticDistance;
  static void sample(Sampler& s, double* z, double* p) {
    sample_positions<K>(s, z, p);
    p[K::kParamWeight] = s.uniform(0.1, 100);
  }
};

template <>
struct Case<generated::NormDistance> {
  using K = generated::NormDistance;
  static void sample(Sampler& s, double* z, double* p) {
    sample_positions<K>(s, z, p);
    p[K::kParamSmoothing] = 0.01;
    p[K::kParamWeight] = s.uniform(0.1, 100);
  }
};

template <>
struct Case<generated::ExponentialDistance> {
  using K = generated::ExponentialDistance;
  static void sample(Sampler& s, double* z, double* p) {
    sample_positions<K>(s, z, p);
    p[K::kParamSmoothing] = 0.01;
    p[K::kParamK] = s.uniform(0.005, 0.05);
    p[K::kParamWeight] = s.uniform(0.1, 100);
  }
};

template <>
struct Case<generated::UncertaintyLevel> {
  using K = generated::UncertaintyLevel;
  static void sample(Sampler& s, double* z, double* p) {
    z[K::kLocalUncertainty] = s.uniform(0, 200);
    p[K::kParamWeight] = s.uniform(0.1, 100);
  }
};

// A zone about as large as the sampled positions' spread, its centre among them: points fall on
// both sides of its edge.
template <class K>
void sample_zone(Sampler& s, double* p) {
  p[K::kParamCentreNorth] = s.uniform(0, 200);
  p[K::kParamCentreEast] = s.uniform(0, 200);
  const double radius = s.uniform(20, 150);
  p[K::kParamInverseRadiusSquared] = 1.0 / (radius * radius);
}

template <>
struct Case<generated::ZoneAtNode> {
  using K = generated::ZoneAtNode;
  static void sample(Sampler& s, double* z, double* p) {
    z[K::kLocalNorth] = s.uniform(-50, 250);
    z[K::kLocalEast] = s.uniform(-50, 250);
    sample_zone<K>(s, p);
  }
};

template <>
struct Case<generated::ZoneAtMidpoint> {
  using K = generated::ZoneAtMidpoint;
  static void sample(Sampler& s, double* z, double* p) {
    sample_segment<K>(s, z, p);
    sample_zone<K>(s, p);
  }
};

template <>
struct Case<generated::InputEffort> {
  using K = generated::InputEffort;
  static void sample(Sampler& s, double* z, double* p) {
    z[K::kLocalAccel] = s.uniform(-3, 3);
    z[K::kLocalBank] = s.uniform(-0.52, 0.52);
    p[K::kParamWeightAccel] = s.uniform(0.1, 120);
    p[K::kParamWeightBank] = s.uniform(0.1, 10);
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

// Every kernel the generator lists: a new kernel without a Case does not compile.
template <class List>
struct AsTestTypes;
template <class... K>
struct AsTestTypes<generated::KernelList<K...>> {
  using type = ::testing::Types<K...>;
};
using AllKernels = AsTestTypes<generated::AllKernels>::type;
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
  constexpr bool kSegment = requires { K::kLocalHeading1; };
  constexpr bool kSegmentTarget = requires { K::kParamTargetNorthMid; };
  constexpr bool kNodeTarget = requires { K::kParamTargetNorth; };
  if constexpr (kSegment) {
    // Level flight due north: psi = 0, phi = 0 at both nodes.
    z[K::kLocalHeading0] = z[K::kLocalHeading1] = 0.0;
    z[K::kLocalBank0] = z[K::kLocalBank1] = 0.0;
  }
  if constexpr (kSegmentTarget) {
    // Target directly overhead at both nodes and the collocation point.
    p[K::kParamTargetNorth0] = p[K::kParamTargetNorthMid] = p[K::kParamTargetNorth1] =
        z[K::kLocalNorth0];
    p[K::kParamTargetEast0] = p[K::kParamTargetEastMid] = p[K::kParamTargetEast1] =
        z[K::kLocalEast0];
    z[K::kLocalNorth1] = z[K::kLocalNorth0], z[K::kLocalEast1] = z[K::kLocalEast0];
  }
  if constexpr (kSegment && requires { K::kUavStride; }) {
    // Every UAV of a team kernel flies UAV 0's level segment: all of them over one target.
    for (int uav = 1; uav < K::kNumUavs; ++uav) {
      for (const UavLocal& entry : segment_uav_locals<K>()) {
        z[entry.local + uav * K::kUavStride] = z[entry.local];
      }
    }
  }
  if constexpr (kNodeTarget) {
    // The UAV exactly over the target: only the eps smoothing keeps the Hessian finite.
    z[K::kLocalNorth] = p[K::kParamTargetNorth], z[K::kLocalEast] = p[K::kParamTargetEast];
  }
  // Over a target the curvature lives on the scale of eps = 1 cm: step well below it.
  constexpr bool kOverTarget = kSegmentTarget || kNodeTarget;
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
  // uncertainty defect has no Jacobian entries in the input columns.
  using K = generated::UncertaintyDefect;
  std::array<bool, K::kNumVars> used{};
  for (int c : K::kJacCol) used[c] = true;
  std::array<bool, K::kNumVars> expected{};
  expected.fill(true);
  for (int input : {K::kLocalAccel0, K::kLocalBank0, K::kLocalAccel1, K::kLocalBank1}) {
    expected[input] = false;
  }
  EXPECT_EQ(used, expected);
}

}  // namespace
}  // namespace iceplan
