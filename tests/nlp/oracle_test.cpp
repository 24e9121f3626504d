// The generated defects against a Hermite-Simpson defect written by hand from the plain
// dynamics (dynamics.hpp), and against exact solutions of the model: straight flight
// (defect zero to rounding) and a steady turn (defect shrinking with T^4).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "iceplan/dynamics.hpp"
#include "nlp/generated/uav_defect.hpp"
#include "nlp/generated/uncertainty_defect.hpp"

namespace iceplan {
namespace {

struct Node {
  Eigen::VectorXd x;  // N, E, V, psi, U
  Input u;
};

// d = f(x_c, u_c) - xdot_c, docs/formulation.md, from the plain model.
Eigen::VectorXd hand_written_defect(const ContinuousModel& model, double t0, double T,
                                    const Node& a, const Node& b) {
  const Eigen::VectorXd f0 = rates(model, t0, a.x, a.u);
  const Eigen::VectorXd f1 = rates(model, t0 + T, b.x, b.u);
  const Eigen::VectorXd xc = 0.5 * (a.x + b.x) + (T / 8.0) * (f0 - f1);
  const Input uc{0.5 * (a.u.accel_mps2 + b.u.accel_mps2), 0.5 * (a.u.bank_rad + b.u.bank_rad)};
  const Eigen::VectorXd xdot_c = (1.5 / T) * (b.x - a.x) - 0.25 * (f0 + f1);
  return rates(model, t0 + 0.5 * T, xc, uc) - xdot_c;
}

// Generated defects (UAV rows + one target row) for the same two nodes.
Eigen::VectorXd generated_defect(const ContinuousModel& model, double t0, double T, const Node& a,
                                 const Node& b) {
  double z[14] = {a.x[0], a.x[1], a.x[2], a.x[3],         a.u.accel_mps2, a.u.bank_rad, b.x[0],
                  b.x[1], b.x[2], b.x[3], b.u.accel_mps2, b.u.bank_rad,   a.x[4],       b.x[4]};
  const double p_uav[3] = {T, model.wind.north_mps, model.wind.east_mps};
  const TargetMotion& tg = model.targets[0];
  const UncertaintyModel& c = tg.uncertainty;
  const double tc = t0 + 0.5 * T, t1 = t0 + T;
  const double p_target[14] = {T,
                               model.wind.north_mps,
                               model.wind.east_mps,
                               tg.north_at(t0),
                               tg.east_at(t0),
                               tg.north_at(tc),
                               tg.east_at(tc),
                               tg.north_at(t1),
                               tg.east_at(t1),
                               c.alpha,
                               c.b,
                               c.k,
                               c.gamma,
                               kDistanceSmoothing_m};
  Eigen::VectorXd d(5);
  generated::UavDefect::eval(z, p_uav, d.data());
  generated::UncertaintyDefect::eval(z, p_target, d.data() + 4);
  return d;
}

ContinuousModel drifting_target_in_wind() {
  ContinuousModel model;
  model.wind = {-5.0, 2.0};
  TargetMotion target;
  target.north_m = 120.0;
  target.east_m = 80.0;
  target.velocity_north_mps = 1.5;
  target.velocity_east_mps = -0.7;
  target.uncertainty = {0.01, 5.0, 0.03, 100.0, 100.0};
  model.targets.push_back(target);
  return model;
}

TEST(Oracle, GeneratedDefectsEqualHandWrittenHermiteSimpson) {
  const ContinuousModel model = drifting_target_in_wind();
  std::mt19937 rng(3);
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  for (int trial = 0; trial < 50; ++trial) {
    Node a, b;
    for (Node* n : {&a, &b}) {
      n->x.resize(5);
      n->x << uniform(0, 200), uniform(0, 200), uniform(11.2, 26.8), uniform(-3, 3),
          uniform(0, 150);
      n->u = {uniform(-3, 3), uniform(-0.5, 0.5)};
    }
    const double t0 = uniform(0, 30), T = uniform(0.5, 5);
    const Eigen::VectorXd expected = hand_written_defect(model, t0, T, a, b);
    const Eigen::VectorXd actual = generated_defect(model, t0, T, a, b);
    for (int i = 0; i < 5; ++i) {
      EXPECT_NEAR(actual[i], expected[i], 1e-9 * std::max(1.0, std::abs(expected[i])))
          << "row " << i << " trial " << trial;
    }
  }
}

TEST(Oracle, StraightFlightAtConstantSpeedHasZeroUavDefect) {
  ContinuousModel model = drifting_target_in_wind();
  const double V = 17.0, psi = 0.7, T = 2.0;
  Node a, b;
  a.x.resize(5);
  b.x.resize(5);
  a.x << 10.0, 20.0, V, psi, 0.0;
  // Ground velocity = air velocity along psi plus the wind.
  b.x << 10.0 + T * (V * std::cos(psi) + model.wind.north_mps),
      20.0 + T * (V * std::sin(psi) + model.wind.east_mps), V, psi, 0.0;
  const Eigen::VectorXd d = generated_defect(model, 0.0, T, a, b);
  for (int i = 0; i < 4; ++i) EXPECT_LT(std::abs(d[i]), 1e-10) << "row " << i;
}

// A steady turn (constant V and bank) is an exact circle; the HS defect of the exact
// nodes is the method's local error, O(T^4): halving T divides it by about 16.
TEST(Oracle, SteadyTurnDefectIsFourthOrderInSegmentLength) {
  ContinuousModel model;  // no wind, no targets needed for the UAV rows
  model.targets.push_back(TargetMotion{});
  const double V = 15.0, bank = 0.4, psi0 = 0.3;
  const double omega = kGravity_mps2 * std::tan(bank) / V;
  const double radius = V / omega;
  auto exact = [&](double t) {
    Node n;
    n.x.resize(5);
    const double psi = psi0 + omega * t;
    n.x << radius * (std::sin(psi) - std::sin(psi0)), -radius * (std::cos(psi) - std::cos(psi0)), V,
        psi, 0.0;
    n.u = {0.0, bank};
    return n;
  };
  double previous = 0.0;
  for (double T : {2.0, 1.0, 0.5, 0.25}) {
    const Eigen::VectorXd d = generated_defect(model, 0.0, T, exact(0.0), exact(T));
    const double size = std::hypot(d[0], d[1]);
    if (previous > 0.0) {
      const double ratio = previous / size;
      EXPECT_NEAR(ratio, 16.0, 1.0) << "T = " << T;
    }
    previous = size;
  }
}

}  // namespace
}  // namespace iceplan
