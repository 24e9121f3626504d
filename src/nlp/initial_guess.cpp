#include "nlp/initial_guess.hpp"

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "iceplan/dynamics.hpp"
#include "iceplan/simulate.hpp"
#include "iceplan/team.hpp"
#include "nlp/kernel.hpp"
#include "nlp/kernel_params.hpp"
#include "route/guidance.hpp"

namespace iceplan {
namespace {

constexpr int kMaxNewtonIterations = 30;
constexpr double kNewtonTolerance = 1e-12;  // on max |defect|, well below the 1e-9 promised

// Writes the n states of node j of z.
void set_node_states(const Layout& layout, int node, const Eigen::VectorXd& x, Eigen::VectorXd& z) {
  layout.set_node_states(node, x, z);
}

// Kernel K's local tuple for nodes s (x0) and s+1 (x1) with zero inputs.
template <class K>
std::array<double, K::kNumVars> zero_input_locals(const Eigen::VectorXd& x0,
                                                  const Eigen::VectorXd& x1) {
  std::array<double, K::kNumVars> local{};
  for (const UavLocal& entry : segment_uav_locals<K>()) {
    if (!entry.is_input) local[entry.local] = (entry.node == 0 ? x0 : x1)[entry.index];
  }
  return local;
}

// The UAV state of node s+1 (model order) that entry `local` of K's tuple is, or -1.
template <class K>
int node1_uav_state(int local) {
  for (const UavLocal& entry : segment_uav_locals<K>()) {
    if (entry.local == local && entry.node == 1 && !entry.is_input) return entry.index;
  }
  return -1;
}

// The Hermite-Simpson defect of segment s with zero inputs, as a function of node s+1's
// states, and its Jacobian with respect to them, from the generated kernels.
struct SegmentDefect {
  const Layout& layout;
  const KernelParameters& params;
  int segment;

  void evaluate(const Eigen::VectorXd& x0, const Eigen::VectorXd& x1, Eigen::VectorXd& d,
                Eigen::MatrixXd& jac) const {
    using generated::UavDefect;
    using generated::UncertaintyDefect;
    const int n = layout.num_states();
    d.resize(n);
    jac.setZero(n, n);
    const auto uav_local = zero_input_locals<UavDefect>(x0, x1);
    double uav_jac[UavDefect::kJacNnz];
    UavDefect::eval(uav_local.data(), params.uav(segment), d.data());
    UavDefect::eval_jac(uav_local.data(), params.uav(segment), uav_jac);
    for (int k = 0; k < UavDefect::kJacNnz; ++k) {
      const int col = node1_uav_state<UavDefect>(UavDefect::kJacCol[k]);
      if (col >= 0) jac(UavDefect::kJacRow[k], col) = uav_jac[k];
    }
    auto target_local = zero_input_locals<UncertaintyDefect>(x0, x1);
    for (int t = 0; t < layout.num_modelled_targets(); ++t) {
      const int row = Layout::kNumUavStates + t;
      target_local[UncertaintyDefect::kLocalUncertainty0] = x0[row];
      target_local[UncertaintyDefect::kLocalUncertainty1] = x1[row];
      double target_jac[UncertaintyDefect::kJacNnz];
      UncertaintyDefect::eval(target_local.data(), params.target(segment, t), &d[row]);
      UncertaintyDefect::eval_jac(target_local.data(), params.target(segment, t), target_jac);
      for (int k = 0; k < UncertaintyDefect::kJacNnz; ++k) {
        const int local = UncertaintyDefect::kJacCol[k];
        const int col = node1_uav_state<UncertaintyDefect>(local);
        if (col >= 0) jac(row, col) = target_jac[k];
        if (local == UncertaintyDefect::kLocalUncertainty1) jac(row, row) = target_jac[k];
      }
    }
  }
};

// How far onto the allowed side of a zone's planning circle a guessed node is moved: a start
// on the edge would put Ipopt's first iterate on an active constraint for no reason.
constexpr double kKeepOutGuessFactor = 1.1;
constexpr double kKeepInGuessFactor = 0.9;

// Moves every node (after the fixed start) that lies on the forbidden side of a zone to the
// allowed side. Out of a keep-out circle a node moves sideways, across its own heading, onto
// the grown circle (to the side it already leans to, left when it is dead centre): a straight
// flight through the circle becomes a detour around it, where a start deep inside would leave
// Ipopt to find the way out along gradients that point radially (and vanish at the centre), and
// a radial push would pile the nodes up fore and aft of the circle. Into a keep-in circle a node
// moves radially.
void move_nodes_out_of_zones(const Scenario& scenario, const Layout& layout, Eigen::VectorXd& z) {
  const Mesh mesh = scenario.horizon.node_mesh();
  for (const Zone& zone : scenario.zones) {
    const bool keep_out = zone.kind == ZoneKind::kKeepOut;
    const double target_radius =
        zone.planning_radius_m() * (keep_out ? kKeepOutGuessFactor : kKeepInGuessFactor);
    for (int uav = 0; uav < layout.num_uavs(); ++uav) {
      for (int j = 1; j < layout.num_nodes(); ++j) {
        double& north = z[layout.uav_state(j, uav, Layout::kNorth)];
        double& east = z[layout.uav_state(j, uav, Layout::kEast)];
        const double cn = zone.north_at(mesh.time_s(j)), ce = zone.east_at(mesh.time_s(j));
        const double dn = north - cn, de = east - ce;
        const double d = std::hypot(dn, de);
        if (keep_out ? d >= target_radius : d <= target_radius) continue;
        if (!keep_out) {
          north = cn + target_radius * dn / d;
          east = ce + target_radius * de / d;
          continue;
        }
        const double heading = z[layout.uav_state(j, uav, Layout::kHeading)];
        const double un = std::cos(heading), ue = std::sin(heading);
        const double along = dn * un + de * ue;
        const double across = -dn * ue + de * un;  // > 0: right of the heading
        const double side = across > 0.0 ? 1.0 : -1.0;
        const double reach =
            std::sqrt(std::max(0.0, target_radius * target_radius - along * along));
        north = cn + along * un - side * reach * ue;
        east = ce + along * ue + side * reach * un;
      }
    }
  }
}

// A team's: every UAV's inputs (one row [a, phi] per node each) flown by fly_team, the shared
// uncertainty along all of them.
Eigen::VectorXd team_rollout_guess(const Scenario& scenario, const Layout& layout,
                                   const std::vector<Eigen::MatrixXd>& inputs) {
  const std::vector<Trajectory> flights = fly_team(scenario, inputs, scenario.horizon.node_mesh());
  std::vector<Eigen::MatrixXd> states;
  for (const Trajectory& flight : flights) {
    states.push_back(states_at_nodes(flight, layout.num_nodes()));
  }
  return layout.point(states, inputs);
}

// Node-wise inputs (one row [a, phi] per node) flown by the one rollout from the start state:
// the states and the inputs of z.
Eigen::VectorXd rollout_guess(const Scenario& scenario, const Layout& layout,
                              const Eigen::MatrixXd& inputs) {
  if (layout.num_uavs() > 1) {  // every UAV flies the same inputs
    return team_rollout_guess(
        scenario, layout,
        std::vector<Eigen::MatrixXd>(static_cast<std::size_t>(layout.num_uavs()), inputs));
  }
  const Trajectory flown =
      simulate_inputs(planner_model(scenario), start_state(scenario, layout.num_modelled_targets()),
                      inputs, scenario.horizon.node_mesh());
  return layout.point(states_at_nodes(flown, layout.num_nodes()), inputs);
}

// Each modelled target's uncertainty at nodes 1..S made to satisfy its Hermite-Simpson defect
// exactly, node by node from node 0, along the UAV states and inputs already in z. The rollout's
// U is the RK4 flight's, and at b T of a few the collocation's U differs from it by more than
// the rest of the start's defects together (438 on f09's first pass, the UAV rows 0.04): Ipopt's
// first iterations then spend themselves on feasibility. The defect is linear in U at node s+1,
// so two evaluations of the generated kernel give its root. A root below 0 (at b T = 10, where a
// segment enters a footprint and the collocation point overshoots) is clamped to the bound.
template <class UncertaintyDefect>
void make_uncertainty_consistent(const KernelParameters& params, const Layout& layout,
                                 Eigen::VectorXd& z) {
  for (int s = 0; s < layout.num_segments(); ++s) {
    for (const int t : layout.segment_targets(s)) {
      const Locals<UncertaintyDefect> where =
          layout.uncertainty_defect_locals<UncertaintyDefect>(s, t);
      auto local = gather<UncertaintyDefect>(where, z.data());
      double at_zero = 0.0, at_one = 0.0;
      local[UncertaintyDefect::kLocalUncertainty1] = 0.0;
      UncertaintyDefect::eval(local.data(), params.target(s, t), &at_zero);
      local[UncertaintyDefect::kLocalUncertainty1] = 1.0;
      UncertaintyDefect::eval(local.data(), params.target(s, t), &at_one);
      const double slope = at_one - at_zero;
      if (slope == 0.0 || !std::isfinite(slope)) continue;
      z[where[UncertaintyDefect::kLocalUncertainty1]] = std::max(0.0, -at_zero / slope);
    }
  }
}

void make_uncertainty_consistent(const Scenario& scenario, const Layout& layout,
                                 Eigen::VectorXd& z) {
  const KernelParameters params(scenario, layout);
  with_uncertainty_kernel(layout.num_uavs(), [&](auto kernel) {
    make_uncertainty_consistent<typename decltype(kernel)::type>(params, layout, z);
  });
}

}  // namespace

Eigen::VectorXd straight_flight_guess(const Scenario& scenario, const Layout& layout) {
  return rollout_guess(scenario, layout,
                       Eigen::MatrixXd::Zero(layout.num_nodes(), Layout::kNumInputs));
}

Eigen::VectorXd turn_then_straight_guess(const Scenario& scenario, const Layout& layout,
                                         double heading_change_rad) {
  const double bank =
      heading_change_rad >= 0.0 ? scenario.bounds.bank_max_rad : scenario.bounds.bank_min_rad;
  // The turn lasts tau segments at the start speed's turn rate. Under first-order hold, node
  // weights w = 1 for nodes 0 .. m-1, f at node m and 0 after integrate to m - 0.5 + f
  // segments of full bank.
  const double turn_rate = kGravity_mps2 * std::abs(std::tan(bank)) / scenario.start.speed_mps;
  const double tau = std::abs(heading_change_rad) / turn_rate / scenario.horizon.segment_length_s;
  Eigen::MatrixXd inputs = Eigen::MatrixXd::Zero(layout.num_nodes(), Layout::kNumInputs);
  if (tau < 0.5) {
    inputs(0, Layout::kBank) = 2.0 * tau * bank;
  } else {
    const int m = static_cast<int>(std::floor(tau + 0.5));
    for (int j = 0; j < std::min(m, layout.num_nodes()); ++j) inputs(j, Layout::kBank) = bank;
    if (m < layout.num_nodes()) inputs(m, Layout::kBank) = (tau + 0.5 - m) * bank;
  }
  return rollout_guess(scenario, layout, inputs);
}

double alternative_start_heading_change_rad(int start_index) {
  if (start_index < 1 || start_index > kMaxAlternativeStarts) {
    throw std::invalid_argument("alternative start " + std::to_string(start_index) +
                                " is not in 1 .. " + std::to_string(kMaxAlternativeStarts));
  }
  constexpr int kEighthsOfHalfTurn[] = {4, 8, 2, 6, 1, 3, 5, 7};  // coarsest first
  const double magnitude = kEighthsOfHalfTurn[(start_index - 1) / 2] * M_PI / 8.0;
  return start_index % 2 == 1 ? magnitude : -magnitude;
}

Eigen::VectorXd collocation_guess(const Scenario& scenario, const Layout& layout) {
  const ContinuousModel model = planner_model(scenario);
  const KernelParameters params(scenario, layout);
  const Mesh mesh = scenario.horizon.node_mesh();
  const Input level{};
  Eigen::VectorXd z = Eigen::VectorXd::Zero(layout.num_variables());
  Eigen::VectorXd x0 = start_state(scenario, layout.num_modelled_targets());
  set_node_states(layout, 0, x0, z);
  Eigen::VectorXd d;
  Eigen::MatrixXd jac;
  for (int s = 0; s < layout.num_segments(); ++s) {
    // Predict with one RK4 step, then Newton on the segment's defect (thesis eq. 2.41).
    Eigen::VectorXd x1 = rk4_step(model, mesh.time_s(s), mesh.length_s(s), x0, level, level);
    const SegmentDefect defect{layout, params, s};
    for (int iteration = 0; iteration < kMaxNewtonIterations; ++iteration) {
      defect.evaluate(x0, x1, d, jac);
      if (d.cwiseAbs().maxCoeff() < kNewtonTolerance) break;
      x1 -= jac.partialPivLu().solve(d);
    }
    set_node_states(layout, s + 1, x1, z);
    x0 = x1;
  }
  return z;
}

Eigen::VectorXd route_guess(const Scenario& scenario, const Layout& layout, const Route& route) {
  return rollout_guess(scenario, layout, route::guided_inputs(scenario, route));
}

Eigen::VectorXd team_route_guess(const Scenario& scenario, const Layout& layout,
                                 const std::vector<Route>& routes) {
  std::vector<Eigen::MatrixXd> inputs;
  for (int uav = 0; uav < layout.num_uavs(); ++uav) {
    inputs.push_back(route::guided_inputs(uav_scenario(scenario, uav),
                                          routes.at(static_cast<std::size_t>(uav))));
  }
  Eigen::VectorXd z = team_rollout_guess(scenario, layout, inputs);
  move_nodes_out_of_zones(scenario, layout, z);
  make_uncertainty_consistent(scenario, layout, z);
  return z;
}

Eigen::VectorXd initial_guess(const Scenario& scenario, const Layout& layout, int start_index,
                              const Route* route) {
  if (!scenario.horizon.refined_node_times_s.empty() || !layout.full()) {
    // The guidance law and the turn are flown on a uniform grid of the full model; a refined or
    // windowed pass starts from the plan before it (src/nlp/passes.*).
    throw std::invalid_argument(
        "initial_guess: a refined mesh or a windowed NLP has no initial guess of its own");
  }
  Eigen::VectorXd z;
  if (start_index != 0) {
    z = turn_then_straight_guess(scenario, layout,
                                 alternative_start_heading_change_rad(start_index));
  } else if (scenario.initial_guess == InitialGuessKind::kCollocation && layout.num_uavs() == 1) {
    z = collocation_guess(scenario, layout);
  } else if (scenario.initial_guess == InitialGuessKind::kRoute && layout.num_uavs() > 1) {
    return team_route_guess(scenario, layout, plan_team_routes(scenario));
  } else if (scenario.initial_guess == InitialGuessKind::kRoute) {
    z = route_guess(scenario, layout, route != nullptr ? *route : plan_route(scenario));
  } else {
    z = straight_flight_guess(scenario, layout);
  }
  move_nodes_out_of_zones(scenario, layout, z);
  // The route start is the one promised feasible; the thesis's starts stay as published.
  if (start_index == 0 && scenario.initial_guess == InitialGuessKind::kRoute) {
    make_uncertainty_consistent(scenario, layout, z);
  }
  return z;
}

}  // namespace iceplan
