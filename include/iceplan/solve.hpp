// Scenario -> Solution: builds the collocation NLP once and solves it with Ipopt (MUMPS).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "iceplan/scenario.hpp"
#include "iceplan/solution.hpp"

namespace iceplan {

struct SolveOptions {
  bool print_log = true;  // Ipopt's banner and iteration log on stdout
  // Applied after the scenario's own solver settings (tests use derivative_test etc.).
  std::vector<IpoptOption> extra_ipopt_options;
  // Tests only: the structured linear solver treats its factorization number N (1-based) as
  // inaccurate and hands the rest of the solve to MUMPS (0: never).
  int fail_structured_factorization_at = 0;
};

// A warm start: the primal point and, optionally, the multipliers of a previous solve in
// this NLP's layout (see mpc.hpp for the shift).
struct WarmStart {
  Eigen::VectorXd z;
  Eigen::VectorXd constraint_multipliers;  // empty: primal-only warm start
  Eigen::VectorXd lower_bound_multipliers;
  Eigen::VectorXd upper_bound_multipliers;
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

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One cold solve.
Solution solve(const Scenario& scenario, const SolveOptions& options = {});

}  // namespace iceplan
