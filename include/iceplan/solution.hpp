// What a solve returns: the plan at the nodes, Ipopt's multipliers (for warm starts) and a
// Summary that says how the solve went. A failed solve is a Solution too, never an exception.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "iceplan/mesh.hpp"
#include "iceplan/route_types.hpp"
#include "iceplan/scenario.hpp"  // TimeSpan, RequiredVisit

namespace iceplan {

// The first solve of `solver.coarse_to_fine`, on the coarse grid (src/nlp/coarse_to_fine.*).
struct CoarseSolve {
  int segments = 0;
  std::string status;
  int iterations = 0;
  int fine_iterations = 0;  // the fine solve's own
  int factorizations = 0;
  double wall_time_s = 0.0;
  bool fine_started_from_coarse = false;  // false: the coarse solve failed, the fine one started
                                          // from the initial guess
};

// One solve of horizon.mesh: refined (src/nlp/passes.*): the first on the horizon's uniform
// mesh, each later one on the mesh before it with the segments split whose share of the flown
// deviation was largest.
struct MeshPass {
  // first: the horizon's own mesh; refined: split segments; windows: the same mesh, re-solved
  // with wider target windows (solver.target_windows); refined+windows: both in one solve.
  std::string kind = "first";
  int segments = 0;
  double shortest_s = 0.0;  // segment lengths
  double longest_s = 0.0;
  std::string status;
  int iterations = 0;
  double wall_time_s = 0.0;
  // The RK4 flight of this pass's plan against its nodes (planner's model), and the largest
  // local error: one segment flown from its own node.
  double max_deviation_m = 0.0;
  double worst_segment_error_m = 0.0;
};

struct MeshRefinement {
  double tolerance_m = 0.0;  // horizon.max_deviation_m
  int max_passes = 0;        // horizon.max_refinement_passes
  std::vector<MeshPass> passes;
  bool within_tolerance = false;  // the returned plan's flight
  // Why refinement stopped: within_tolerance | max_passes | pass_failed (the plan returned is
  // the last solved one) | memory (the refined NLP would exceed solver.max_memory_mb).
  std::string stop_reason;
  int returned_pass = 0;  // index into passes of the plan returned
};

// solver.target_windows (src/nlp/target_windows.hpp): where each target was modelled.
struct TargetWindowsRecord {
  std::vector<TimeSpan> spans_s;       // per modelled target, the returned plan's window
  int widenings = 0;                   // re-solves after the plan's flight left a window
  double mean_targets_per_node = 0.0;  // modelled at a node of the returned NLP
  int max_targets_per_node = 0;
};

struct SolveSummary {
  std::string status = "Not_Run";  // Ipopt's ApplicationReturnStatus name, e.g. Solve_Succeeded
  std::string status_message;      // Ipopt's words, e.g. "Optimal Solution Found"
  bool solved = false;             // optimal or acceptable
  int iterations = 0;
  double objective_value = 0.0;
  double max_constraint_violation = 0.0;  // max |g| at the returned point
  double bank_weight = 0.0;               // the bank weight the NLP used (effective_bank_weight)
  double wall_time_s = 0.0;               // OptimizeTNLP, measured around the call
  double ipopt_cpu_time_s = 0.0;          // Ipopt's CPU time without function evaluations
  double function_evaluation_cpu_time_s = 0.0;  // as Ipopt reports it
  double evaluation_wall_time_s = 0.0;          // wall time inside our callbacks (own timer)
  int num_variables = 0;
  int num_constraints = 0;
  int jacobian_nonzeros = 0;
  int hessian_nonzeros = 0;
  // The linear algebra of the solve (src/kkt/): which factorization, how often, how long.
  std::string linear_solver = "structured";  // the scenario's choice: structured | mumps
  int structured_factorizations = 0;
  int mumps_factorizations = 0;
  double factorization_wall_time_s = 0.0;  // factorizations (and MUMPS's first solve with each)
  double linear_solve_wall_time_s = 0.0;   // back-substitutions and refinement
  bool linear_solver_fell_back = false;    // structured handed (part of) the solve to MUMPS
  int fallback_after_factorizations = 0;
  std::string fallback_reason;
  // With solver.coarse_to_fine or horizon.mesh: refined the counts and times above are totals
  // over every solve.
  std::optional<CoarseSolve> coarse_solve;
  std::optional<MeshRefinement> mesh_refinement;
  std::optional<TargetWindowsRecord> target_windows;
  std::vector<RequiredVisit> required_visits;  // the returned plan's visit rows
};

// One UAV's part of a team plan (Scenario::team): its states and inputs at the nodes, with the
// columns of Solution::states (its N, E, V, psi, then the team's shared U_0 .. U_{K-1}), and the
// tour its start flew.
struct UavPlan {
  std::string name;
  Eigen::MatrixXd states;
  Eigen::MatrixXd inputs;
  std::optional<Route> route;
  Eigen::MatrixXd route_start_inputs;
};

struct Solution {
  int num_segments = 0;
  Mesh mesh;               // the nodes' times: uniform, or refined (horizon.mesh: refined)
  Eigen::MatrixXd states;  // (S + 1) x n: N, E, V, psi, U_0 .. U_{K-1}
  Eigen::MatrixXd inputs;  // (S + 1) x 2: a, phi
  // The full primal-dual point, for warm starts.
  Eigen::VectorXd z;
  Eigen::VectorXd constraint_multipliers;
  Eigen::VectorXd lower_bound_multipliers;
  Eigen::VectorXd upper_bound_multipliers;
  SolveSummary summary;
  // The tour the start flew (initial_guess: route, a cold solve).
  std::optional<Route> route;
  Eigen::MatrixXd route_start_inputs;  // the inputs of that start, one row per node of
  Mesh route_start_mesh;               // the first pass's mesh; empty otherwise
  // A team's plan: every UAV's part, the first's also in states, inputs and route above
  // (uav_solution, iceplan/team.hpp, makes each a one-UAV Solution). Empty for one UAV.
  std::vector<UavPlan> team;

  int num_nodes() const { return num_segments + 1; }
  double time_s(int node) const { return mesh.time_s(node); }
};

}  // namespace iceplan
