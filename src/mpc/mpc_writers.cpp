#include "iceplan/mpc.hpp"

#include <string>
#include <vector>

#include "iceplan/team.hpp"
#include "iceplan/writers.hpp"
#include "output/csv.hpp"
#include "output/csv_schema.hpp"
#include "output/summary_json.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

namespace schema = csv_schema;
namespace column = csv_schema::column;

std::string path_csv(const Scenario& scenario, const Trajectory& path) {
  std::vector<std::string> columns = schema::then(
      schema::then({column::kTime_s}, schema::uav_state_columns()), schema::input_columns());
  for (const Target& t : scenario.targets) {
    columns.push_back(schema::target_north_column(t.name));
    columns.push_back(schema::target_east_column(t.name));
    columns.push_back(schema::uncertainty_column(t.name));
  }
  std::string out = csv_line(columns);
  for (std::size_t k = 0; k < path.t_s.size(); ++k) {
    const auto r = static_cast<Eigen::Index>(k);
    std::vector<std::string> cells = {format_number(path.t_s[k])};
    for (int i = 0; i < state::kNumUav; ++i) cells.push_back(format_number(path.states(r, i)));
    cells.push_back(format_number(path.inputs(r, input::kAccel)));
    cells.push_back(format_number(path.inputs(r, input::kBank)));
    for (std::size_t t = 0; t < scenario.targets.size(); ++t) {
      const auto c = static_cast<Eigen::Index>(t);
      cells.push_back(format_number(path.targets(r, 2 * c)));
      cells.push_back(format_number(path.targets(r, 2 * c + 1)));
      cells.push_back(format_number(path.states(r, state::kNumUav + c)));
    }
    out += csv_line(cells);
  }
  return out;
}

std::string plans_csv(const Scenario& scenario, const MpcResult& result) {
  const int modelled = scenario.num_modelled_targets();
  std::vector<std::string> columns =
      schema::then(schema::then({column::kPlan, column::kStep, column::kNode, column::kTime_s},
                                schema::uav_state_columns()),
                   schema::input_columns());
  for (int t = 0; t < modelled; ++t) {
    columns.push_back(schema::uncertainty_column(scenario.targets[t].name));
  }
  std::string out = csv_line(columns);
  const double T = scenario.horizon.segment_length_s;
  for (std::size_t p = 0; p < result.plans.size(); ++p) {
    const MpcPlan& plan = result.plans[p];
    for (Eigen::Index j = 0; j < plan.solution.states.rows(); ++j) {
      std::vector<std::string> cells = {
          std::to_string(p), std::to_string(plan.step), std::to_string(j),
          format_number(plan.start_time_s + static_cast<double>(j) * T)};
      for (int i = 0; i < state::kNumUav; ++i)
        cells.push_back(format_number(plan.solution.states(j, i)));
      cells.push_back(format_number(plan.solution.inputs(j, input::kAccel)));
      cells.push_back(format_number(plan.solution.inputs(j, input::kBank)));
      for (int t = 0; t < modelled; ++t) {
        cells.push_back(format_number(plan.solution.states(j, state::uncertainty(t))));
      }
      out += csv_line(cells);
    }
  }
  return out;
}

std::string log_csv(const MpcResult& result, bool with_cold) {
  std::vector<std::string> columns = {
      column::kStep,     column::kTime_s,     column::kStatus,       column::kSolved,
      column::kAttempts, column::kIterations, column::kSolveWall_ms, column::kWarmStart,
      column::kRetried,  column::kFallback,   column::kFlownPlan};
  if (with_cold) {
    columns.insert(columns.end(),
                   {column::kColdStatus, column::kColdIterations, column::kColdSolveWall_ms});
  }
  std::string out = csv_line(columns);
  const auto flag = [](bool value) { return std::string(value ? "1" : "0"); };
  for (const MpcStep& s : result.log) {
    std::vector<std::string> cells = {std::to_string(s.step),
                                      format_number(s.t_s),
                                      s.status,
                                      flag(s.solved),
                                      std::to_string(s.attempts),
                                      std::to_string(s.iterations),
                                      format_number(s.solve_wall_ms),
                                      flag(s.warm_start),
                                      flag(s.retried),
                                      to_string(s.fallback),
                                      std::to_string(s.flown_plan)};
    if (with_cold) {
      // Steps that were not hot-started have no cold twin: empty fields.
      const bool twin = s.cold_iterations >= 0;
      cells.push_back(twin ? s.cold_status : "");
      cells.push_back(twin ? std::to_string(s.cold_iterations) : "");
      cells.push_back(twin ? format_number(s.cold_solve_wall_ms) : "");
    }
    out += csv_line(cells);
  }
  return out;
}

SummaryFile mpc_summary(const Scenario& scenario, const MpcResult& result) {
  const MpcSummary& m = result.summary;
  double solve_s = 0.0;
  for (const MpcStep& step : result.log) solve_s += 1e-3 * step.solve_wall_ms;
  SummaryFile s = shared_summary(
      scenario, {m.overflight_radius_m, m.path_length_m, m.accel_effort, m.bank_effort, m.targets,
                 m.zones, m.final_vessel_distance_m, m.final_heading_error_rad, m.duration_s});
  s.command = kSummaryCommandMpc;
  s.mpc = *scenario.mpc;
  // The flight always completes; "solved" says whether every step had its own plan.
  s.status = "Flight_Completed";
  s.solved = m.failed_steps == 0;
  s.steps = m.steps;
  s.flown_duration_s = m.duration_s;
  s.failures = m.failed_steps;
  s.failed_attempts = m.failed_attempts;
  s.retries = m.retries;
  s.fallbacks = SummaryFallbacks{m.fallbacks_previous_plan, m.fallbacks_straight_level,
                                 m.fallbacks_previous_plan + m.fallbacks_straight_level};
  s.warm_steps = m.warm_steps;
  s.reroutes = m.reroutes;
  s.solve_time_ms = SummarySolveTimes{m.solve_ms_median, m.solve_ms_p95, m.solve_ms_max};
  s.iterations_median = m.iterations_median;
  s.iterations = m.total_iterations;  // summed over the flight
  s.wall_time_s = solve_s;            // solve wall time summed over the flight
  for (const MpcStep& step : result.log) {
    if (!step.event.empty()) s.events.push_back({step.step, step.t_s, step.event});
  }
  return s;
}

std::string team_mpc_summary_text(const Scenario& scenario, const MpcResult& result,
                                  const std::vector<MpcResult>& views) {
  namespace k = team_key;
  const MpcSummary& m = result.summary;
  double solve_s = 0.0;
  for (const MpcStep& step : result.log) solve_s += 1e-3 * step.solve_wall_ms;
  nlohmann::json j;
  j[k::kScenario] = scenario.name;
  j[k::kCommand] = kSummaryCommandMpc;
  j[k::kStatus] = "Flight_Completed";
  j[k::kSolved] = m.failed_steps == 0;
  j[k::kSteps] = m.steps;
  j[k::kFailures] = m.failed_steps;
  j[k::kIterations] = m.total_iterations;
  j[k::kWallTime_s] = solve_s;
  j[k::kSeparation_m] = scenario.separation_m;
  nlohmann::json injected = nlohmann::json::object();
  for (const MpcSettings::UavFailures& f : scenario.mpc->inject_uav_failures_at_steps) {
    injected[f.uav] = f.steps;
  }
  j[k::kInjectUavFailuresAtSteps] = std::move(injected);
  nlohmann::json uavs = nlohmann::json::array();
  for (std::size_t uav = 0; uav < views.size(); ++uav) {
    const MpcSummary& own = views[uav].summary;
    const FieldCounts counts = field_counts(own.targets);
    int lost = 0;
    for (const MpcStep& step : result.log) lost += step.uavs.at(uav).plan_lost ? 1 : 0;
    const TeamUavEntry::Flight flight{own.fallbacks_previous_plan, own.fallbacks_straight_level,
                                      lost};
    uavs.push_back(team_uav_entry({scenario.team[uav].name, counts.observed, counts.overflown,
                                   own.path_length_m, std::nullopt, flight}));
  }
  j[k::kUavs] = std::move(uavs);
  put_team_yardstick(j, scenario, *result.team_report);
  return j.dump(2) + "\n";
}

}  // namespace

void write_team_mpc_outputs(const std::string& directory, const Scenario& scenario,
                            const MpcResult& result) {
  if (scenario.team.empty() || !result.team_report) {
    throw std::invalid_argument("write_team_mpc_outputs: expected a team's flight");
  }
  const OutputDirectory team(directory);
  std::vector<MpcResult> views;
  for (int uav = 0; uav < scenario.num_uavs(); ++uav) {
    views.push_back(uav_result(scenario, result, uav));
    OutputDirectory(directory + "/" + scenario.team[static_cast<std::size_t>(uav)].name)
        .write_files(mpc_output_files(uav_scenario(scenario, uav), views.back()));
  }
  team.write_files({{kTeamSummaryFileName, team_mpc_summary_text(scenario, result, views)}});
}

std::vector<std::pair<std::string, std::string>> mpc_output_files(const Scenario& scenario,
                                                                  const MpcResult& result) {
  bool with_cold = false;
  for (const MpcStep& s : result.log) with_cold = with_cold || s.cold_iterations >= 0;
  return {{schema::kFlownFile, path_csv(scenario, result.flown)},
          {schema::kOpenLoopFile, path_csv(scenario, result.open_loop)},
          {schema::kPlansFile, plans_csv(scenario, result)},
          {schema::kMpcLogFile, log_csv(result, with_cold)},
          {kSummaryFileName, summary_text(mpc_summary(scenario, result))}};
}

}  // namespace iceplan
