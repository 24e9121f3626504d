// Scenario -> Solution: builds the collocation NLP once and solves it with Ipopt, whose KKT
// systems the structured block-tridiagonal LDLT of src/kkt/ factors by stage (MUMPS is the
// reference and the fallback; solver.linear_solver: mumps uses it alone).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "iceplan/scenario.hpp"
#include "iceplan/solution.hpp"

namespace iceplan {

class Layout;  // src/nlp/layout.hpp

struct SolveOptions {
  bool print_log = true;  // Ipopt's banner and iteration log on stdout
  // Applied after the scenario's own solver settings (tests use derivative_test etc.).
  std::vector<IpoptOption> extra_ipopt_options;
  // Tests only: the structured linear solver treats its factorization number N (1-based) as
  // inaccurate and hands the rest of the solve to MUMPS (0: never).
  int fail_structured_factorization_at = 0;
  // Which start of a multi-start a cold solve makes: 0 the scenario's initial guess, 1 .. 16
  // a differently shaped one (a turn to another heading first, src/nlp/initial_guess.hpp).
  int start_index = 0;
};

// A warm start: the primal point and, optionally, the multipliers of a previous solve in
// this NLP's layout (Planner::shifted_start makes one from a previous plan).
struct WarmStart {
  Eigen::VectorXd z;
  Eigen::VectorXd constraint_multipliers;  // empty: primal-only warm start
  Eigen::VectorXd lower_bound_multipliers;
  Eigen::VectorXd upper_bound_multipliers;
};

// How the primal guess of a hot start is made from the previous plan.
enum class ShiftGuess {
  kCopy,       // the previous plan's later nodes as they are (node 0 alone moves)
  kTranslate,  // the same, north/east moved by (measured - planned) at node 0: the UAV
               // kinematics are translation-invariant, so its defects stay as solved
  kRollout,    // the shifted inputs flown by RK4 from the measured state in the planner's
               // model: every defect, uncertainty included, near zero
};

// What a hot start shifts, and how (Planner::shifted_start).
struct ShiftSettings {
  ShiftGuess primal = ShiftGuess::kCopy;  // how nodes 1..S are made
  // Every bounded value of the guess is put at least this far inside its bounds (relative to
  // max(1, |bound|), and never past the middle of the range): Ipopt then has nothing to push.
  double interior_margin = 1e-8;
  // Shift the multipliers along with the primal point (Ipopt's warm_start_init_point); false
  // gives a primal-only warm start (empty multiplier vectors).
  bool multipliers = true;
};

// Holds the NLP (sparsity, workspaces) and the Ipopt application across solves of
// scenarios of one shape: same segment count, target count and objective kind. Only
// parameters (start state, target positions, weights) and bounds may change between solves.
class Planner {
 public:
  Planner(const Scenario& scenario, SolveOptions options = {});
  ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  // Solves from scenario.start with scenario's targets. Without a warm start the initial
  // point is scenario.initial_guess. Throws SolveError if Ipopt cannot be set up (e.g. an
  // invalid option); a solve that does not converge returns its status in the Summary.
  Solution solve(const Scenario& scenario, const WarmStart* warm = nullptr,
                 const std::vector<IpoptOption>& per_solve_options = {});

  // The hot start of a receding-horizon re-solve (thesis 3.9.1 / 4.11) of `next` in this
  // Planner's NLP: `previous` (a plan of this shape) shifted by the elapsed_nodes segments
  // (0 .. S) flown since it was solved. `next`'s start state and each modelled target's
  // uncertainty.initial are the measured plant state, its targets the latest beliefs.
  //   nodes j = 1 .. S - e     the previous plan's node j + e (inputs unchanged; states as
  //                            settings.primal says)
  //   nodes j > S - e          straight flight from node S - e: the one rollout with zero
  //                            inputs in the planner's model of `next`, uncertainty included
  //   node 0                   states = the measured state exactly (they are fixed by bounds);
  //                            inputs = the previous plan's node e
  // then clamped strictly inside the NLP's own bounds for `next`. Multipliers: segment s and
  // node j take the previous segment s + e / node j + e; the tail repeats the last ones.
  // Throws std::invalid_argument for a plan or scenario of another shape or e out of range.
  WarmStart shifted_start(const Solution& previous, int elapsed_nodes, const Scenario& next,
                          const ShiftSettings& settings = {}) const;

  // Where this Planner's NLP keeps each value (the scenario's own segment and target counts).
  const Layout& layout() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The offline solve, as iceplan solve makes it, in passes (src/nlp/passes.cpp, the one place
// that re-solves):
//   1. solver.coarse_to_fine (with at least kMinCoarseToFineSegments segments): the scenario on
//      a grid of half as many segments, cold;
//   2. the scenario's own grid: cold, or from 1's plan interpolated (from the initial guess
//      when 1 failed), by `planner` when given (a Planner of this scenario), else its own;
//   3. horizon.mesh: refined: while the RK4 flight of the plan leaves it by more than
//      horizon.max_deviation_m, up to horizon.max_refinement_passes more solves, each on the
//      mesh before it with segments split (src/nlp/mesh_refinement.*), started from that plan
//      interpolated. A pass that fails ends refinement with the last solved plan.
// The summary totals every pass; summary.coarse_solve and summary.mesh_refinement record them.
Solution solve(const Scenario& scenario, const SolveOptions& options = {},
               Planner* planner = nullptr);

}  // namespace iceplan
