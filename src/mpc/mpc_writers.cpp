#include "iceplan/mpc.hpp"

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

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

nlohmann::json summary_json(const Scenario& scenario, const MpcResult& result) {
  namespace key = summary_key;
  const MpcSummary& s = result.summary;
  const MpcSettings& mpc = *scenario.mpc;
  double solve_s = 0.0;
  for (const MpcStep& step : result.log) solve_s += 1e-3 * step.solve_wall_ms;
  nlohmann::json j = shared_summary_json(
      scenario, {s.overflight_radius_m, s.path_length_m, s.accel_effort, s.bank_effort, s.targets,
                 s.zones, s.final_vessel_distance_m, s.final_heading_error_rad, s.duration_s});
  j[key::kCommand] = "mpc";
  j[key::kMpc] = {{key::mpc::kDuration_s, mpc.duration_s},
                  {key::mpc::kReplanEvery_s, mpc.replan_every_s},
                  {key::mpc::kTargetUpdateEvery_s, mpc.target_update_every_s},
                  {key::mpc::kWarmStart, mpc.warm_start},
                  {key::mpc::kMaxCpuTime_s, mpc.max_cpu_time_s},
                  {key::mpc::kInjectFailuresAtSteps, mpc.inject_failures_at_steps},
                  {key::mpc::kReroute, mpc.reroute}};
  nlohmann::json reports = nlohmann::json::array();
  for (const LateReport& report : mpc.reports) {
    reports.push_back(
        {{key::mpc::kReportTarget, report.target}, {key::mpc::kReportAt_s, report.at_s}});
  }
  j[key::kMpc][key::mpc::kReports] = reports;
  // The flight always completes; "solved" says whether every step had its own plan.
  j[key::kStatus] = "Flight_Completed";
  j[key::kSolved] = s.failed_steps == 0;
  j[key::kSteps] = s.steps;
  j[key::kFlownDuration_s] = s.duration_s;
  j[key::kFailures] = s.failed_steps;
  j[key::kFailedAttempts] = s.failed_attempts;
  j[key::kRetries] = s.retries;
  j[key::kFallbacks] = {
      {key::fallbacks::kPreviousPlan, s.fallbacks_previous_plan},
      {key::fallbacks::kStraightLevel, s.fallbacks_straight_level},
      {key::fallbacks::kTotal, s.fallbacks_previous_plan + s.fallbacks_straight_level}};
  j[key::kWarmSteps] = s.warm_steps;
  j[key::kReroutes] = s.reroutes;
  j[key::kSolveTime_ms] = {{key::solve_time::kMedian, s.solve_ms_median},
                           {key::solve_time::kP95, s.solve_ms_p95},
                           {key::solve_time::kMax, s.solve_ms_max}};
  j[key::kIterationsMedian] = s.iterations_median;
  j[key::kIterations] = s.total_iterations;  // summed over the flight
  j[key::kWallTime_s] = solve_s;             // solve wall time summed over the flight
  nlohmann::json events = nlohmann::json::array();
  for (const MpcStep& step : result.log) {
    if (!step.event.empty()) {
      events.push_back({{key::event::kStep, step.step},
                        {key::event::kTime_s, step.t_s},
                        {key::event::kEvent, step.event}});
    }
  }
  j[key::kEvents] = events;
  return j;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> mpc_output_files(const Scenario& scenario,
                                                                  const MpcResult& result) {
  bool with_cold = false;
  for (const MpcStep& s : result.log) with_cold = with_cold || s.cold_iterations >= 0;
  return {{schema::kFlownFile, path_csv(scenario, result.flown)},
          {schema::kOpenLoopFile, path_csv(scenario, result.open_loop)},
          {schema::kPlansFile, plans_csv(scenario, result)},
          {schema::kMpcLogFile, log_csv(result, with_cold)},
          {kSummaryFileName, summary_json(scenario, result).dump(2) + "\n"}};
}

}  // namespace iceplan
