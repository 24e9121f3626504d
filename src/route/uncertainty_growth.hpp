// The uncertainty model dU/dt = U (alpha - beta) + gamma where the UAV is far from a target
// (beta = b exp(-k rho) ~ 0): its closed form, and what an overflight removes.
#pragma once

#include <cmath>

#include "iceplan/scenario.hpp"

namespace iceplan::route {

// U(t) from U(0) = u0 with beta = 0.
inline double free_uncertainty(const UncertaintyModel& m, double u0, double t_s) {
  if (std::abs(m.alpha) < 1e-12) return u0 + m.gamma * t_s;
  const double steady = m.gamma / m.alpha;
  return (u0 + steady) * std::exp(m.alpha * t_s) - steady;
}

// int_0^t U dt from U(0) = u0 with beta = 0.
inline double free_uncertainty_integral(const UncertaintyModel& m, double u0, double t_s) {
  if (std::abs(m.alpha) < 1e-12) return u0 * t_s + 0.5 * m.gamma * t_s * t_s;
  const double steady = m.gamma / m.alpha;
  return (u0 + steady) * std::expm1(m.alpha * t_s) / m.alpha - steady * t_s;
}

// A straight pass over the target at speed V integrates beta to 2 b / (k V): U is multiplied by
// exp(-2 b / (k V)) (the growth during the pass neglected).
inline double pass_factor(const UncertaintyModel& m, double speed_mps) {
  return std::exp(-2.0 * m.b / (m.k * speed_mps));
}

// int_0^H U dt when the target is passed over once at visit_s (< 0: never).
inline double estimated_uncertainty_integral(const UncertaintyModel& m, double horizon_s,
                                             double visit_s, double speed_mps) {
  if (visit_s < 0.0 || visit_s > horizon_s) {
    return free_uncertainty_integral(m, m.initial, horizon_s);
  }
  const double before = free_uncertainty_integral(m, m.initial, visit_s);
  const double after_pass = free_uncertainty(m, m.initial, visit_s) * pass_factor(m, speed_mps);
  return before + free_uncertainty_integral(m, after_pass, horizon_s - visit_s);
}

}  // namespace iceplan::route
