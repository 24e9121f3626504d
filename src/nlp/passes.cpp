// The offline solve in passes (iceplan/solve.hpp says which): the one place that re-solves.
#include <chrono>
#include <string>

#include "iceplan/solve.hpp"
#include "nlp/coarse_to_fine.hpp"
#include "nlp/layout.hpp"
#include "nlp/memory_estimate.hpp"
#include "nlp/mesh_refinement.hpp"
#include "nlp/plan_interpolation.hpp"

namespace iceplan {
namespace {

// `later`'s summary made the total over both solves: counts and times.
void add_totals(const SolveSummary& earlier, SolveSummary& later) {
  later.iterations += earlier.iterations;
  later.structured_factorizations += earlier.structured_factorizations;
  later.mumps_factorizations += earlier.mumps_factorizations;
  later.wall_time_s += earlier.wall_time_s;
  later.ipopt_cpu_time_s += earlier.ipopt_cpu_time_s;
  later.function_evaluation_cpu_time_s += earlier.function_evaluation_cpu_time_s;
  later.evaluation_wall_time_s += earlier.evaluation_wall_time_s;
  later.factorization_wall_time_s += earlier.factorization_wall_time_s;
  later.linear_solve_wall_time_s += earlier.linear_solve_wall_time_s;
}

// Passes 1 and 2: the scenario on its own grid, from the coarse grid's plan when asked.
Solution solve_own_grid(const Scenario& scenario, const SolveOptions& options, Planner* planner) {
  std::unique_ptr<Planner> own;
  const auto own_planner = [&]() -> Planner& {
    if (planner != nullptr) return *planner;
    own = std::make_unique<Planner>(scenario, options);
    return *own;
  };
  if (!scenario.solver.coarse_to_fine || scenario.horizon.segments < kMinCoarseToFineSegments) {
    return own_planner().solve(scenario);
  }
  const Scenario coarse = coarse_scenario(scenario);
  const Solution coarse_plan = Planner(coarse, options).solve(coarse);
  const bool from_coarse = coarse_plan.summary.solved;
  Planner& fine_planner = own_planner();
  WarmStart start;
  if (from_coarse) start.z = interpolate_plan(coarse, coarse_plan, scenario, fine_planner.layout());
  Solution fine = fine_planner.solve(scenario, from_coarse ? &start : nullptr);
  fine.summary.coarse_solve =
      coarse_solve_record(coarse, coarse_plan.summary, fine.summary.iterations, from_coarse);
  add_totals(coarse_plan.summary, fine.summary);
  if (!fine.route && coarse_plan.route) {  // the route was flown by the coarse solve's start
    fine.route = coarse_plan.route;
    fine.route_start_inputs = coarse_plan.route_start_inputs;
    fine.route_start_mesh = coarse_plan.route_start_mesh;
  }
  return fine;
}

MeshPass mesh_pass(const Scenario& scenario, const Solution& plan, const SolveSummary& own) {
  MeshPass pass;
  pass.segments = plan.num_segments;
  pass.shortest_s = plan.mesh.shortest_s();
  pass.longest_s = plan.mesh.longest_s();
  pass.status = own.status;
  pass.iterations = own.iterations;
  pass.wall_time_s = own.wall_time_s;
  pass.max_deviation_m = flown_deviation_m(scenario, plan);
  for (const SegmentError& e : segment_errors(scenario, plan)) {
    pass.worst_segment_error_m = std::max(pass.worst_segment_error_m, e.position_m);
  }
  return pass;
}

Scenario on_mesh(const Scenario& scenario, const Mesh& mesh) {
  Scenario refined = scenario;
  refined.horizon.segments = mesh.num_segments();
  refined.horizon.refined_node_times_s = mesh.node_times_s();
  return refined;
}

// A refined pass starts near the optimum of the pass before, from its primal point alone: the
// adaptive barrier update finds the small barrier parameter such a point needs, where the
// monotone one would start at mu_init = 0.1 and push the point off it. Measured against the
// pass's multipliers carried over (defects', zones' and bounds', warm_start_init_point with
// mu_init 1 and pushes of 1e-9, the online planner's recipe): f02 25 against 44 iterations,
// f04 128 against 158, B4 60 against 232 (docs/benchmarks/2026-12-23-mesh-refinement.md).
std::vector<IpoptOption> refined_pass_options(const Scenario& scenario) {
  for (const IpoptOption& option : scenario.solver.ipopt) {
    if (option.name == "mu_strategy") return {};
  }
  return {IpoptOption{"mu_strategy", std::string("adaptive")}};
}

// Pass 3: mesh refinement, from `plan` (pass 2's).
Solution refine(const Scenario& scenario, const SolveOptions& options, Solution plan) {
  MeshRefinement refinement;
  refinement.tolerance_m = scenario.horizon.max_deviation_m;
  refinement.max_passes = scenario.horizon.max_refinement_passes;
  SolveSummary totals = plan.summary;
  Scenario current = scenario;
  Solution best = std::move(plan);
  refinement.passes.push_back(mesh_pass(current, best, best.summary));
  while (true) {
    const MeshPass& last = refinement.passes.back();
    if (!best.summary.solved) {
      refinement.stop_reason = "pass_failed";
      break;
    }
    if (last.max_deviation_m <= refinement.tolerance_m) {
      refinement.within_tolerance = true;
      refinement.stop_reason = "within_tolerance";
      break;
    }
    if (static_cast<int>(refinement.passes.size()) > refinement.max_passes) {
      refinement.stop_reason = "max_passes";
      break;
    }
    const std::vector<int> pieces = refinement_pieces(segment_errors(current, best),
                                                      last.max_deviation_m, refinement.tolerance_m);
    const Scenario next = on_mesh(scenario, best.mesh.split(pieces));
    if (!memory_within_limit(next)) {
      refinement.stop_reason = "memory";
      break;
    }
    Planner planner(next, options);
    WarmStart start;
    start.z = interpolate_plan(current, best, next, planner.layout());
    Solution refined = planner.solve(next, &start, refined_pass_options(scenario));
    add_totals(refined.summary, totals);
    refinement.passes.push_back(mesh_pass(next, refined, refined.summary));
    if (!refined.summary.solved) {
      refinement.stop_reason = "pass_failed";
      break;
    }
    refined.route = std::move(best.route);
    refined.route_start_inputs = std::move(best.route_start_inputs);
    refined.route_start_mesh = best.route_start_mesh;
    best = std::move(refined);
    current = next;
    refinement.returned_pass = static_cast<int>(refinement.passes.size()) - 1;
  }
  // The returned plan's own record, with the counts and times of every pass.
  SolveSummary summary = best.summary;
  summary.iterations = totals.iterations;
  summary.structured_factorizations = totals.structured_factorizations;
  summary.mumps_factorizations = totals.mumps_factorizations;
  summary.wall_time_s = totals.wall_time_s;
  summary.ipopt_cpu_time_s = totals.ipopt_cpu_time_s;
  summary.function_evaluation_cpu_time_s = totals.function_evaluation_cpu_time_s;
  summary.evaluation_wall_time_s = totals.evaluation_wall_time_s;
  summary.factorization_wall_time_s = totals.factorization_wall_time_s;
  summary.linear_solve_wall_time_s = totals.linear_solve_wall_time_s;
  summary.coarse_solve = totals.coarse_solve;
  summary.mesh_refinement = std::move(refinement);
  best.summary = std::move(summary);
  return best;
}

}  // namespace

Solution solve(const Scenario& scenario, const SolveOptions& options, Planner* planner) {
  Solution plan = solve_own_grid(scenario, options, planner);
  if (scenario.horizon.mesh != MeshKind::kRefined) return plan;
  return refine(scenario, options, std::move(plan));
}

}  // namespace iceplan
