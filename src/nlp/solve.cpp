#include "iceplan/solve.hpp"

#include <IpAlgBuilder.hpp>
#include <IpIpoptApplication.hpp>
#include <IpOrigIpoptNLP.hpp>
#include <IpSolveStatistics.hpp>
#include <IpStdAugSystemSolver.hpp>
#include <IpTNLPAdapter.hpp>
#include <IpTSymLinearSolver.hpp>

#include <chrono>
#include <sstream>

#include "iceplan/errors.hpp"
#include "kkt/kkt_solver.hpp"
#include "nlp/collocation_nlp.hpp"
#include "nlp/initial_guess.hpp"
#include "nlp/kernel_params.hpp"
#include "nlp/memory_estimate.hpp"
#include "nlp/shifted_start.hpp"
#include "nlp/target_windows.hpp"

namespace iceplan {
namespace {

struct StatusText {
  const char* name;
  const char* message;
};

// Ipopt's own names (IpReturnCodes_inc.h) and the words of its "EXIT:" line.
StatusText describe(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return {"Solve_Succeeded", "Optimal Solution Found"};
    case Ipopt::Solved_To_Acceptable_Level:
      return {"Solved_To_Acceptable_Level", "Solved To Acceptable Level"};
    case Ipopt::Infeasible_Problem_Detected:
      return {"Infeasible_Problem_Detected",
              "Converged to a point of local infeasibility. Problem may be infeasible"};
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return {"Search_Direction_Becomes_Too_Small", "Search Direction is becoming Too Small"};
    case Ipopt::Diverging_Iterates:
      return {"Diverging_Iterates", "Iterates diverging; problem might be unbounded"};
    case Ipopt::User_Requested_Stop:
      return {"User_Requested_Stop", "Stopping optimization at current point as requested by user"};
    case Ipopt::Feasible_Point_Found:
      return {"Feasible_Point_Found", "Feasible point for square problem found"};
    case Ipopt::Maximum_Iterations_Exceeded:
      return {"Maximum_Iterations_Exceeded", "Maximum Number of Iterations Exceeded"};
    case Ipopt::Restoration_Failed:
      return {"Restoration_Failed", "Restoration Failed"};
    case Ipopt::Error_In_Step_Computation:
      return {"Error_In_Step_Computation",
              "Error in step computation (regularization becomes too large?)"};
    case Ipopt::Maximum_CpuTime_Exceeded:
      return {"Maximum_CpuTime_Exceeded", "Maximum CPU time exceeded"};
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return {"Not_Enough_Degrees_Of_Freedom", "Problem has too few degrees of freedom"};
    case Ipopt::Invalid_Problem_Definition:
      return {"Invalid_Problem_Definition",
              "Problem has inconsistent variable bounds or constraint sides"};
    case Ipopt::Invalid_Option:
      return {"Invalid_Option", "Invalid option encountered"};
    case Ipopt::Invalid_Number_Detected:
      return {"Invalid_Number_Detected", "Invalid number in NLP function or derivative detected"};
    case Ipopt::Unrecoverable_Exception:
      return {"Unrecoverable_Exception", "Some uncaught Ipopt exception encountered"};
    case Ipopt::NonIpopt_Exception_Thrown:
      return {"NonIpopt_Exception_Thrown", "Unknown Exception caught in Ipopt"};
    case Ipopt::Insufficient_Memory:
      return {"Insufficient_Memory", "Not enough memory"};
    case Ipopt::Internal_Error:
      return {"Internal_Error",
              "INTERNAL ERROR: Unknown SolverReturn value - Notify IPOPT Authors"};
  }
  return {"Unknown", "Unknown Ipopt return status"};
}

void set_option(Ipopt::OptionsList& options, const IpoptOption& option, const std::string& origin) {
  bool accepted = std::visit(
      [&](const auto& value) {
        using V = std::decay_t<decltype(value)>;
        if constexpr (std::is_same_v<V, std::string>) {
          return options.SetStringValue(option.name, value);
        } else if constexpr (std::is_same_v<V, int>) {
          return options.SetIntegerValue(option.name, value);
        } else {
          return options.SetNumericValue(option.name, value);
        }
      },
      option.value);
  if (!accepted) {
    throw ScenarioError(origin, 0, 0, "solver.ipopt." + option.name,
                        "expected an Ipopt option name with a value of its type (Ipopt rejected "
                        "it; see Ipopt's option list)");
  }
}

kkt::KktSolverSettings kkt_settings(const Scenario& scenario, const SolveOptions& options) {
  kkt::KktSolverSettings settings;
  settings.factorization = scenario.solver.linear_solver == LinearSolverKind::kStructured
                               ? kkt::Factorization::kStructured
                               : kkt::Factorization::kMumps;
  settings.fail_at_factorization = options.fail_structured_factorization_at;
  // A team's stages carry three times one UAV's inequality rows (each UAV's, and the pairs'
  // separation), and their elimination cuts three UAVs' time per iteration by 27 %. One UAV
  // gains 9-14 % per iteration but its solves take another path through Ipopt's iterations;
  // measured on the field rows, F09 (zones) took 31-88 % more iterations in three of three
  // variants, so one UAV keeps the factorization its rows were validated with.
  settings.eliminate_slacks = scenario.num_uavs() > 1;
  return settings;
}

// Ipopt options a cold solve from the route start changes from Ipopt's defaults, unless the
// scenario's solver.ipopt sets them: on the field rows (scenarios/field/, bench_field.py in
// docs/benchmarks/) the monotone barrier update from a start that already flies the tour spends
// thousands of iterations where the adaptive one converges. They are put back to Ipopt's
// defaults after that solve, so that the hot starts of iceplan mpc keep their own recipe.
struct RouteStartOption {
  const char* name;
  const char* value;
  const char* ipopt_default;
};
constexpr RouteStartOption kRouteStartOptions[] = {{"mu_strategy", "adaptive", "monotone"}};

bool scenario_sets(const Scenario& scenario, const char* name) {
  for (const IpoptOption& option : scenario.solver.ipopt) {
    if (option.name == name) return true;
  }
  return false;
}

}  // namespace

struct Planner::Impl {
  SolveOptions options;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<CollocationNlp> nlp;
  // Every solve's KKT systems go through it, MUMPS included (which it counts and times).
  Ipopt::SmartPtr<kkt::KktSolver> kkt;

  Ipopt::ApplicationReturnStatus optimize(const Scenario& scenario) {
    kkt->start_solve(nlp->stage_map(), kkt_settings(scenario, options));
    // What OptimizeTNLP does, with Ipopt's linear solver replaced by ours (IpAlgBuilder.cpp
    // uses the custom aug-system solver only for linear_solver=custom).
    app->Options()->SetStringValue("linear_solver", "custom");
    Ipopt::SmartPtr<Ipopt::NLP> adapter =
        new Ipopt::TNLPAdapter(Ipopt::GetRawPtr(nlp), Ipopt::ConstPtr(app->Jnlst()));
    Ipopt::SmartPtr<Ipopt::AugSystemSolver> aug_solver =
        new Ipopt::StdAugSystemSolver(*new Ipopt::TSymLinearSolver(Ipopt::GetRawPtr(kkt), nullptr));
    Ipopt::SmartPtr<Ipopt::AlgorithmBuilder> builder = new Ipopt::AlgorithmBuilder(aug_solver);
    return app->OptimizeNLP(adapter, builder);
  }
};

Planner::Planner(const Scenario& scenario, SolveOptions options) : impl_(new Impl) {
  require_memory_within_limit(scenario);  // before the NLP allocates anything
  impl_->options = std::move(options);
  impl_->nlp = new CollocationNlp(scenario);
  impl_->kkt = new kkt::KktSolver(kkt_settings(scenario, impl_->options));
  impl_->app = IpoptApplicationFactory();
  std::istringstream no_options_file;  // never read a stray ipopt.opt from the working directory
  if (impl_->app->Initialize(no_options_file) != Ipopt::Solve_Succeeded) {
    throw SolveError("Ipopt could not be initialised");
  }
  Ipopt::OptionsList& o = *impl_->app->Options();
  o.SetNumericValue("tol", scenario.solver.tol);
  o.SetIntegerValue("max_iter", scenario.solver.max_iter);
  o.SetStringValue("hessian_approximation",
                   scenario.solver.hessian == HessianMode::kExact ? "exact" : "limited-memory");
  if (scenario.solver.scaling == NlpScaling::kLayout) {
    o.SetStringValue("nlp_scaling_method", "user-scaling");
  }
  if (!impl_->options.print_log) {
    o.SetIntegerValue("print_level", 0);
    o.SetStringValue("sb", "yes");
  }
  const std::string origin = scenario.source_path.empty() ? "<scenario>" : scenario.source_path;
  for (const IpoptOption& option : scenario.solver.ipopt) set_option(o, option, origin);
  for (const IpoptOption& option : impl_->options.extra_ipopt_options) {
    set_option(o, option, "<solve options>");
  }
  // Ipopt opens output_file only in Initialize(), before these options existed.
  std::string output_file;
  if (o.GetStringValue("output_file", output_file, "") && !output_file.empty()) {
    Ipopt::Index level = 5;
    o.GetIntegerValue("file_print_level", level, "");
    if (!impl_->app->OpenOutputFile(output_file, static_cast<Ipopt::EJournalLevel>(level))) {
      throw ScenarioError(origin, 0, 0, "solver.ipopt.output_file",
                          "expected a writable file path, got '" + output_file + "'");
    }
  }
}

Planner::~Planner() = default;

Solution Planner::solve(const Scenario& scenario, const WarmStart* warm,
                        const std::vector<IpoptOption>& per_solve_options) {
  CollocationNlp& nlp = *impl_->nlp;
  nlp.update(scenario);
  const Layout& layout = nlp.layout();
  Ipopt::OptionsList& o = *impl_->app->Options();
  // A cold start is made once: Ipopt's starting point, and the point reported when Ipopt stops
  // before it has one of its own.
  std::optional<Route> route;
  std::vector<Route> team_routes;  // a team's, one per UAV
  Eigen::VectorXd cold_start;
  if (warm == nullptr) {
    const bool routed =
        impl_->options.start_index == 0 && scenario.initial_guess == InitialGuessKind::kRoute;
    if (layout.num_uavs() > 1 && routed) {
      team_routes = plan_team_routes(scenario);
      cold_start = team_route_guess(scenario, layout, team_routes);
    } else {
      if (routed) route = plan_route(scenario);
      cold_start =
          initial_guess(scenario, layout, impl_->options.start_index, route ? &*route : nullptr);
    }
  }
  const bool route_start = route.has_value() || !team_routes.empty();
  const Eigen::VectorXd& start_z = warm != nullptr ? warm->z : cold_start;
  if (warm != nullptr && warm->constraint_multipliers.size() > 0) {
    nlp.set_starting_point(warm->z, warm->constraint_multipliers, warm->lower_bound_multipliers,
                           warm->upper_bound_multipliers);
    o.SetStringValue("warm_start_init_point", "yes");
  } else {
    nlp.set_starting_point(start_z);
    o.SetStringValue("warm_start_init_point", "no");
  }
  if (route_start) {
    for (const RouteStartOption& option : kRouteStartOptions) {
      if (!scenario_sets(scenario, option.name)) o.SetStringValue(option.name, option.value);
    }
  }
  for (const IpoptOption& option : per_solve_options) set_option(o, option, "<solve options>");

  nlp.reset_evaluation_timer();
  const auto start = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus status = impl_->optimize(scenario);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (route_start) {
    for (const RouteStartOption& option : kRouteStartOptions) {
      if (!scenario_sets(scenario, option.name))
        o.SetStringValue(option.name, option.ipopt_default);
    }
  }

  Solution solution;
  if (route) {
    solution.route = std::move(route);
    solution.route_start_inputs = layout.inputs_of(cold_start);
    solution.route_start_mesh = scenario.horizon.node_mesh();
  }
  solution.num_segments = layout.num_segments();
  solution.mesh = scenario.horizon.node_mesh();
  SolveSummary& summary = solution.summary;
  const StatusText text = describe(status);
  summary.status = text.name;
  summary.status_message = text.message;
  summary.bank_weight = effective_bank_weight(scenario);
  summary.solved = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  summary.wall_time_s = wall_s;
  summary.evaluation_wall_time_s = nlp.evaluation_wall_time_s();
  summary.num_variables = layout.num_variables();
  summary.num_constraints = layout.num_constraints();
  summary.jacobian_nonzeros = static_cast<int>(nlp.sparsity().jacobian_rows.size());
  summary.hessian_nonzeros = static_cast<int>(nlp.sparsity().hessian_rows.size());
  const kkt::KktSolverRecord& kkt = impl_->kkt->record();
  summary.linear_solver = to_string(scenario.solver.linear_solver);
  summary.structured_factorizations = kkt.structured_factorizations;
  summary.mumps_factorizations = kkt.mumps_factorizations;
  summary.factorization_wall_time_s = kkt.factor_wall_s;
  summary.linear_solve_wall_time_s = kkt.solve_wall_s;
  summary.linear_solver_fell_back =
      scenario.solver.linear_solver == LinearSolverKind::kStructured && kkt.fell_back;
  summary.fallback_after_factorizations = kkt.fallback_after_factorizations;
  summary.fallback_reason = kkt.fallback_reason;
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = impl_->app->Statistics();
  if (Ipopt::IsValid(stats)) {
    summary.iterations = stats->IterationCount();
    double fn_cpu_s = 0.0;
    if (auto* orig =
            dynamic_cast<Ipopt::OrigIpoptNLP*>(Ipopt::GetRawPtr(impl_->app->IpoptNLPObject()))) {
      fn_cpu_s = orig->TotalFunctionEvaluationCpuTime();
    }
    summary.function_evaluation_cpu_time_s = fn_cpu_s;
    summary.ipopt_cpu_time_s = stats->TotalCpuTime() - fn_cpu_s;
  }

  const CollocationNlp::Result& result = nlp.result();
  if (result.z.size() == layout.num_variables()) {
    solution.z = result.z;
    solution.constraint_multipliers = result.constraint_multipliers;
    solution.lower_bound_multipliers = result.lower_bound_multipliers;
    solution.upper_bound_multipliers = result.upper_bound_multipliers;
    summary.objective_value = result.objective_value;
    summary.max_constraint_violation = nlp.max_constraint_violation(result.g);
  } else {
    // Ipopt stopped before it had a point (invalid option, setup failure): report the start.
    solution.z = start_z;
  }
  solution.states = full_states(scenario, layout, solution.z);
  solution.inputs = layout.inputs_of(solution.z);
  if (layout.num_uavs() > 1) {
    std::vector<Eigen::MatrixXd> states = uav_full_states(scenario, layout, solution.z);
    for (int uav = 0; uav < layout.num_uavs(); ++uav) {
      UavPlan part;
      part.name = scenario.team[static_cast<std::size_t>(uav)].name;
      part.states = std::move(states[static_cast<std::size_t>(uav)]);
      part.inputs = layout.inputs_of(solution.z, uav);
      if (!team_routes.empty()) {
        part.route = team_routes[static_cast<std::size_t>(uav)];
        part.route_start_inputs = layout.inputs_of(cold_start, uav);
      }
      solution.team.push_back(std::move(part));
    }
    if (!team_routes.empty()) {
      solution.route = solution.team.front().route;
      solution.route_start_inputs = solution.team.front().route_start_inputs;
      solution.route_start_mesh = scenario.horizon.node_mesh();
    }
  }
  return solution;
}

WarmStart Planner::shifted_start(const Solution& previous, int elapsed_nodes, const Scenario& next,
                                 const ShiftSettings& settings) const {
  return shift_plan(*impl_->nlp, previous, elapsed_nodes, next, settings);
}

const Layout& Planner::layout() const { return impl_->nlp->layout(); }

}  // namespace iceplan
