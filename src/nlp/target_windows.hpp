// Targets modelled only where they matter (solver.target_windows). A target's uncertainty U is a
// state of the NLP only on the nodes of its window: where the UAV comes near enough for
// beta = b exp(-k rho) to change U. Outside, U follows the closed form of dU/dt = alpha U + gamma
// (beta = 0): before the window from U(0), fixing U at the window's first node; after it from U at
// the window's last node, so that the objective's terms there are linear in that one variable.
// The stage blocks then hold only the targets whose window covers their node, and the cost of an
// iteration grows with the targets modelled at a time, not with all of them.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "iceplan/scenario.hpp"
#include "iceplan/solution.hpp"
#include "nlp/layout.hpp"

namespace iceplan {

// beta below this along the flight outside a window (per second of horizon: beta H < 1e-3)
// changes U there by less than a thousandth over the whole horizon.
inline constexpr double kWindowBetaTolerance = 1e-3;
// A window reaches this far beyond the nodes where beta exceeds the tolerance, so that a plan
// that moves its passes a little stays inside it.
inline constexpr double kWindowPadding_s = 10.0;

// The largest uncertainty a target observed in its window [first_s, last_s] may have at the
// window's end: what remains of its uncertainty at the window's start after a pass at the
// sensor footprint 1/k at top_speed_mps (exp(-2 K1(1) b / (k V)), K1 the modified Bessel
// function), plus all the growth of the window without observation. A pass within 1/k at any
// speed up to top_speed_mps meets it; a flight that keeps away does not.
double observation_bound(const UncertaintyModel& model, double first_s, double last_s,
                         double top_speed_mps);

// The windows as node ranges of the scenario's mesh, from scenario.uncertainty_windows_s (empty:
// no windows, every target on every node).
std::vector<NodeWindow> node_windows(const Scenario& scenario);

// The time spans (seconds) where `states` (one row per node of the mesh: N, E, ...) bring the
// UAV near each target: where beta (planner's beliefs of the target's motion) exceeds
// kWindowBetaTolerance / horizon, padded by kWindowPadding_s; merged into one span per target.
// A target never near gets an empty span.
std::vector<TimeSpan> spans_from_flight(const Scenario& scenario, const Mesh& mesh,
                                        const Eigen::MatrixXd& states);
// A team's: near any of the UAVs' flights (one states matrix per UAV).
std::vector<TimeSpan> spans_from_flights(const Scenario& scenario, const Mesh& mesh,
                                         const std::vector<Eigen::MatrixXd>& states);

// The targets whose beta exceeds the tolerance on a node outside their window, along `states`
// (typically the RK4 flight of a plan at its nodes), and the span each then needs: its window
// widened to cover those nodes (padded). Empty when every window held.
struct WindowWidening {
  std::vector<int> targets;
  std::vector<TimeSpan> spans;  // all targets' spans, the widened ones widened
};
WindowWidening widen_windows(const Scenario& scenario, const Mesh& mesh,
                             const Eigen::MatrixXd& states);
// A team's: near any of the UAVs' flights.
WindowWidening widen_windows(const Scenario& scenario, const Mesh& mesh,
                             const std::vector<Eigen::MatrixXd>& states);

// The record of `scenario`'s windows (spans, targets modelled per node); widenings = 0.
TargetWindowsRecord windows_record(const Scenario& scenario);

// The model's full state at every node (rows: N, E, V, psi, U_0 .. U_{K-1}) of a z of `layout`:
// the uncertainties outside their windows from the closed form.
Eigen::MatrixXd full_states(const Scenario& scenario, const Layout& layout,
                            const Eigen::VectorXd& z);
// The same for every UAV of the layout: each UAV's N, E, V, psi with the shared U columns.
std::vector<Eigen::MatrixXd> uav_full_states(const Scenario& scenario, const Layout& layout,
                                             const Eigen::VectorXd& z);

}  // namespace iceplan
