// Online path planning (thesis 2.5, 3.7, 4.10, 4.11): a receding-horizon NMPC loop against a
// simulated world. Every replan period the planner solves from the plant's measured state
// (uncertainty states included) with the target positions it has heard so far; the plant flies
// the plan's inputs through the true model (wind, drifting targets) for one replan period.
// Re-solves are hot-started from the previous plan shifted in time. A solve that fails, is
// infeasible or overruns its CPU budget never stops the flight: one cold retry if budget remains,
// else the rest of the last good plan, else straight and level flight.
//
// A team (uavs:) is re-planned together, every UAV from its own measured state on the shared
// uncertainty. Fallbacks are per UAV: each flies the rest of the plan it last received. A UAV
// that misses the team's new plan (mpc.inject_uav_failures_at_steps: its uplink failed) flies
// its previous one, and the others fly the new plan only if the two together keep the
// separation in the planner's model; else they keep their previous plans too, which were made
// together.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "iceplan/report.hpp"
#include "iceplan/scenario.hpp"
#include "iceplan/simulate.hpp"
#include "iceplan/solution.hpp"
#include "iceplan/solve.hpp"
#include "iceplan/team.hpp"

namespace iceplan {

// What a step flew when its own solve gave no plan.
enum class Fallback {
  kNone,           // the step's own plan
  kPreviousPlan,   // the remaining inputs of the last good plan (zero beyond its horizon)
  kStraightLevel,  // no plan left: a = 0, phi = 0
};
const char* to_string(Fallback fallback);  // "none", "previous_plan", "straight_level"

// How re-solves are hot-started: the shift (Planner::shifted_start, ShiftGuess in solve.hpp)
// and the Ipopt options of a warm-started solve. Each option has the value a cold solve uses, so
// that options set for a warm solve never leak into the next cold one (the Ipopt application is
// shared).
struct WarmStartRecipe {
  struct Option {
    IpoptOption warm;
    IpoptOption cold;  // Ipopt's default, or the scenario's own solver.ipopt value
  };
  ShiftGuess guess = ShiftGuess::kCopy;
  bool multipliers = true;        // shift the multipliers too (warm_start_init_point = yes)
  double interior_margin = 1e-8;  // clamp of the shifted guess inside its bounds (relative)
  std::vector<Option> options;
};

// The recipe measured on Ipopt 3.11 (see src/mpc/warm_start.cpp), with cold values taken from
// `scenario`.
WarmStartRecipe default_warm_start_recipe(const Scenario& scenario);

// The p-quantile (0 <= p <= 1) of `values`, linear between order statistics; 0 when empty.
// MpcSummary's medians and p95s, and the hot-start benchmark's.
double percentile(std::vector<double> values, double p);

// What one UAV of a team flew at a step.
struct MpcUavStep {
  Fallback fallback = Fallback::kNone;
  int flown_plan = -1;     // index into MpcResult::plans; -1: none
  bool plan_lost = false;  // the step's plan did not reach it (inject_uav_failures_at_steps)
};

// One row of mpc_log.csv.
struct MpcStep {
  int step = 0;
  double t_s = 0.0;                // flight time at which the solve starts
  std::string status = "Not_Run";  // the last attempt's Ipopt status, or Injected_Failure
  bool solved = false;
  int attempts = 0;            // Ipopt calls (0 when a failure was injected)
  int iterations = 0;          // summed over attempts
  double solve_wall_ms = 0.0;  // summed over attempts
  bool warm_start = false;     // the first attempt was hot-started
  bool retried = false;        // a cold retry ran after a failed warm attempt
  bool rerouted = false;       // solved cold from a new route, the beliefs having changed
  Fallback fallback = Fallback::kNone;
  int flown_plan = -1;  // index into MpcResult::plans of the plan flown; -1: none
  std::string event;    // what went wrong and what was done, "" when nothing did
  // A team's: what each UAV flew. fallback and flown_plan above are then the team's: none when
  // every UAV flew the step's plan, else the worst UAV's fallback; the first UAV's plan.
  std::vector<MpcUavStep> uavs;
  // MpcOptions::compare_cold: the same solve from a cold start (not flown).
  std::string cold_status;
  int cold_iterations = -1;
  double cold_solve_wall_ms = -1.0;
};

// A plan the planner produced (failed solves produce none): the step's Solution, its node j at
// flight time start_time_s + the mesh's time of node j. Only the last good plan keeps its
// primal-dual point (Solution::z and the multipliers), for the next hot start.
struct MpcPlan {
  int step = 0;               // the step that solved it
  double start_time_s = 0.0;  // flight time of its node 0
  Solution solution;
};

// The offline plan's yardstick (report.hpp), here over the flown samples and to each target's
// true position: min distance and when, overflights, int U dt over the flight, final U.
using MpcTargetSummary = TargetReport;

struct MpcSummary {
  int steps = 0;
  double duration_s = 0.0;
  int failed_steps = 0;     // steps whose solve gave no plan (injected failures included)
  int failed_attempts = 0;  // Ipopt calls that did not converge (rescued by a retry or not)
  int retries = 0;
  int fallbacks_previous_plan = 0;
  int fallbacks_straight_level = 0;
  int warm_steps = 0;
  int reroutes = 0;  // steps solved cold from a new route (mpc.reroute)
  // Over the steps that called Ipopt (wall time summed over a step's attempts).
  double solve_ms_median = 0.0;
  double solve_ms_p95 = 0.0;
  double solve_ms_max = 0.0;
  double iterations_median = 0.0;
  long total_iterations = 0;
  double overflight_radius_m = 5.0;
  // The offline yardstick's path and effort terms, over the flight: the length of the flown
  // path, and sum a^2, sum phi^2 of the inputs flown at the node times (every T), so that a
  // flight and a plan of the same horizon score on one scale.
  double path_length_m = 0.0;
  double accel_effort = 0.0;
  double bank_effort = 0.0;
  std::vector<MpcTargetSummary> targets;
  std::vector<ZoneReport> zones;                  // along the flight, to each zone's real edge
  std::optional<double> final_vessel_distance_m;  // from the flight's end to the vessel then
  std::optional<double> final_heading_error_rad;  // with recovery.heading_rad
};

// The plant's flight sampled every RK4 step (T/10): time, state (N, E, V, psi, then U of every
// target in the true model), the input applied from that time on, each target's true position.
// With a team the solve counts of MpcSummary are the team's and its path, effort, targets and
// zones the first UAV's; uav_result has each UAV's.
struct MpcResult {
  Trajectory flown;
  Trajectory open_loop;  // the first step's inputs flown open loop over its whole horizon
  std::vector<MpcPlan> plans;
  std::vector<MpcStep> log;
  MpcSummary summary;
  // A team's (Scenario::team): every UAV's flown and open-loop paths (columns as flown's, U the
  // team's; the first UAV's also above) and the team's yardstick along the flights (who observed
  // and overflew each target, the separation kept). Empty for one UAV.
  struct UavFlight {
    Trajectory flown;
    Trajectory open_loop;
  };
  std::vector<UavFlight> team;
  std::optional<TeamReport> team_report;
};

struct MpcOptions {
  bool print_ipopt_log = false;
  // Also solve every hot-started step cold from the same state (not flown): paired iteration
  // and time counts in the log for comparing cold against warm on one flight.
  bool compare_cold = false;
  // Replaces default_warm_start_recipe() (experiments, benchmarks).
  std::optional<WarmStartRecipe> recipe;
  // Tests of the retry path: at these steps the warm attempt fails without calling Ipopt.
  std::vector<int> fail_warm_attempt_at_steps;
  // Ipopt options of every re-solve (the steps after the first plan, retries and cold twins
  // included), after the recipe's: fault campaigns make real solver failures with them (a tiny
  // max_iter) once a good first plan is in hand.
  std::vector<IpoptOption> resolve_ipopt_options;
  // Called after every step (progress lines of the CLI).
  std::function<void(const MpcStep&)> on_step;
};

// Flies scenario.mpc of a validated scenario (require_mpc_section() first). Throws only for
// set-up problems (ScenarioError for a bad Ipopt option); solver failures are logged steps.
MpcResult run_mpc(const Scenario& scenario, const MpcOptions& options = {});

// UAV `uav`'s flight of a team's result as a one-UAV result of uav_scenario(scenario, uav): its
// paths, its part of every plan, the log with its own fallbacks, and its summary (the
// uncertainty is the team's). A one-UAV result is its own view.
MpcResult uav_result(const Scenario& scenario, const MpcResult& result, int uav);

// The files of `iceplan mpc` (docs/outputs.md, "Online planning"; src/mpc/mpc_writers.cpp):
// flown.csv, open_loop.csv, plans.csv, mpc_log.csv and summary.json, with round-trip numbers.
// Columns of flown.csv and open_loop.csv: t_s,north_m,east_m,speed_mps,heading_rad,
// accel_mps2,bank_rad, then per target <name>_north_m,<name>_east_m,U_<name>.
std::vector<std::pair<std::string, std::string>> mpc_output_files(const Scenario& scenario,
                                                                  const MpcResult& result);

// A team's flight: each UAV's one-UAV file set (mpc_output_files of its uav_result) into
// <directory>/<name>/, then team_summary.json (docs/outputs.md) into <directory>, last.
void write_team_mpc_outputs(const std::string& directory, const Scenario& scenario,
                            const MpcResult& result);

}  // namespace iceplan
