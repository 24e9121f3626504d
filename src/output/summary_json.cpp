#include "output/summary_json.hpp"

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <system_error>
#include <utility>

#include "iceplan/errors.hpp"
#include "iceplan/geo.hpp"
#include "iceplan/route.hpp"
#include "input_file.hpp"

namespace iceplan {

namespace key = summary_key;
using nlohmann::json;

// ---- Filling the record ----------------------------------------------------------------------

namespace {

std::optional<SummaryDegrees> degrees_of(const std::optional<GeoReference>& geo, double north_m,
                                         double east_m) {
  if (!geo) return std::nullopt;
  const GeoPoint point = to_geodetic(*geo, {north_m, east_m, 0.0});
  return SummaryDegrees{point.latitude_deg, point.longitude_deg};
}

}  // namespace

SummaryFile shared_summary(const Scenario& scenario, const SummaryYardstick& yardstick) {
  SummaryFile s;
  s.iceplan_version = ICEPLAN_VERSION;
  s.scenario = scenario.name;
  s.scenario_file = scenario.source_path;
  s.objective = to_string(scenario.objective.kind);
  const auto& weights = scenario.objective.weights;
  s.weights = SummaryWeights{weights.target, weights.accel, weights.bank,
                             scenario.objective.min_bank_share, std::nullopt};
  s.hessian = to_string(scenario.solver.hessian);
  s.horizon = SummaryHorizon{scenario.horizon.segments, scenario.horizon.segment_length_s, {}, {}};
  const UavState& start = scenario.start;
  s.start = SummaryStart{start.north_m, start.east_m,
                         degrees_of(scenario.geo, start.north_m, start.east_m), start.speed_mps,
                         start.heading_rad};

  s.overflight_radius_m = yardstick.overflight_radius_m;
  s.path_length_m = yardstick.path_length_m;
  s.accel_effort_m2ps4 = yardstick.accel_effort;
  s.bank_effort_rad2 = yardstick.bank_effort;
  for (std::size_t t = 0; t < scenario.targets.size(); ++t) {
    const Target& target = scenario.targets[t];
    const TargetReport& r = yardstick.targets[t];
    s.targets.push_back({target, degrees_of(scenario.geo, target.north_m, target.east_m),
                         r.min_distance_m, r.min_distance_t_s, r.overflights,
                         r.uncertainty_integral, r.uncertainty_final, r.flown_min_distance_m,
                         r.sensor_footprint_m, r.observed, std::nullopt, std::nullopt});
  }
  const FieldCounts counts = field_counts(yardstick.targets);
  SummaryFieldCounts& field = s.field.emplace();
  field.targets = static_cast<long long>(scenario.targets.size());
  field.observed = counts.observed;
  field.overflown = counts.overflown;
  field.uncertainty_integral = counts.uncertainty_integral;

  s.wind = SummaryWind{scenario.wind.north_mps, scenario.wind.east_mps};
  s.planner = SummaryPlanner{
      scenario.planner.targets_constant_velocity ? "constant_velocity" : "stationary",
      scenario.planner.wind_known ? "known" : "none"};
  s.geo = scenario.geo;
  for (std::size_t z = 0; z < scenario.zones.size(); ++z) {
    const Zone& zone = scenario.zones[z];
    const ZoneReport& r = yardstick.zones[z];
    s.zones.push_back({zone, degrees_of(scenario.geo, zone.north_m, zone.east_m), r.min_clearance_m,
                       r.min_clearance_t_s, r.planned_min_clearance_m, r.violated,
                       r.violated ? -r.min_clearance_m : 0.0,
                       r.violated ? std::optional<double>(r.min_clearance_t_s) : std::nullopt});
  }
  if (scenario.vessel) {
    const Vessel& v = *scenario.vessel;
    s.vessel = SummaryVessel{v.north_m, v.east_m, degrees_of(scenario.geo, v.north_m, v.east_m),
                             v.speed_mps, v.course_rad};
  }
  if (scenario.recovery && scenario.vessel) {
    SummaryRecovery& r = s.recovery.emplace();
    r.recovery = *scenario.recovery;
    r.at_end = true;
    r.north_m = scenario.vessel->north_at(yardstick.end_time_s);
    r.east_m = scenario.vessel->east_at(yardstick.end_time_s);
    r.degrees = degrees_of(scenario.geo, r.north_m, r.east_m);
    r.final_distance_m = yardstick.final_vessel_distance_m;
    if (scenario.recovery->heading_rad) {
      r.final_heading_error_rad = yardstick.final_heading_error_rad;
    }
  }
  return s;
}

SummaryFile solve_summary(const Scenario& scenario, const Solution& solution,
                          const PlanReport& report) {
  const SolveSummary& ss = solution.summary;
  SummaryFile s = shared_summary(
      scenario, {report.overflight_radius_m, report.path_length_m, report.accel_effort,
                 report.bank_effort, report.targets, report.zones, report.final_vessel_distance_m,
                 report.final_heading_error_rad, solution.time_s(solution.num_nodes() - 1)});
  s.initial_guess = to_string(scenario.initial_guess);
  s.weights->bank_used = ss.bank_weight;
  s.status = ss.status;
  s.status_message = ss.status_message;
  s.solved = ss.solved;
  s.iterations = ss.iterations;
  s.objective_value = ss.objective_value;
  s.max_constraint_violation = ss.max_constraint_violation;
  s.wall_time_s = ss.wall_time_s;
  s.ipopt_cpu_time_s = ss.ipopt_cpu_time_s;
  s.function_evaluation_cpu_time_s = ss.function_evaluation_cpu_time_s;
  s.evaluation_wall_time_s = ss.evaluation_wall_time_s;
  s.num_variables = ss.num_variables;
  s.num_constraints = ss.num_constraints;
  s.jacobian_nonzeros = ss.jacobian_nonzeros;
  s.hessian_nonzeros = ss.hessian_nonzeros;
  s.linear_solver = SummaryLinearSolver{ss.linear_solver,
                                        ss.structured_factorizations,
                                        ss.mumps_factorizations,
                                        ss.factorization_wall_time_s,
                                        ss.linear_solve_wall_time_s,
                                        ss.linear_solver_fell_back,
                                        ss.fallback_after_factorizations,
                                        ss.fallback_reason};
  s.coarse_to_fine = ss.coarse_solve;
  s.horizon->mesh = to_string(solution.mesh.is_uniform() ? MeshKind::kUniform : MeshKind::kRefined);
  if (!solution.mesh.is_uniform()) s.horizon->nodes = solution.num_nodes();
  s.mesh_refinement = ss.mesh_refinement;
  for (const RequiredVisit& visit : ss.required_visits) {
    if (visit.target < 0 || static_cast<std::size_t>(visit.target) >= s.targets.size()) continue;
    SummaryTarget& target = s.targets[static_cast<std::size_t>(visit.target)];
    target.required_visit_t_s = visit.time_s;
    target.required_visit_radius_m = visit.radius_m;
  }
  if (ss.target_windows) {
    const TargetWindowsRecord& w = *ss.target_windows;
    SummaryTargetWindows& windows = s.target_windows.emplace();
    for (std::size_t t = 0; t < w.spans_s.size() && t < scenario.targets.size(); ++t) {
      windows.windows.push_back({scenario.targets[t].name, w.spans_s[t].from_s, w.spans_s[t].to_s});
    }
    windows.widenings = w.widenings;
    windows.mean_targets_per_node = w.mean_targets_per_node;
    windows.max_targets_per_node = w.max_targets_per_node;
  }
  s.rk4_max_position_deviation_m = report.rk4_max_position_deviation_m;
  if (solution.route) {
    const Route& r = *solution.route;
    SummaryRoute& route = s.route.emplace();
    route.cruise_airspeed_mps = r.cruise_airspeed_mps;
    route.turn_radius_m = r.turn_radius_m;
    route.tour_length_m = r.tour_length_m;
    route.tour_time_s = r.tour_time_s;
    route.length_lower_bound_m = r.length_lower_bound_m;
    route.gap_to_bound = r.gap_to_bound();
    route.returns_to_vessel = r.returns_to_vessel;
    route.reachable_alone = r.reachable_alone;
    route.estimated_uncertainty_integral = r.estimated_uncertainty_integral;
    route.planning_time_s = r.planning_time_s;
    for (const RouteVisit& v : r.visits) {
      route.visits.push_back({scenario.targets[static_cast<std::size_t>(v.target)].name, v.time_s,
                              v.north_m, v.east_m});
    }
    for (const RouteSkip& skip : r.skipped) {
      route.skipped.push_back(
          {scenario.targets[static_cast<std::size_t>(skip.target)].name, to_string(skip.why)});
    }
    s.field->route_visits = static_cast<long long>(r.visits.size());
  }
  if (report.route_start_uncertainty_integral) {
    s.field->route_start_uncertainty_integral = *report.route_start_uncertainty_integral;
  }
  return s;
}

// ---- Writing the record ----------------------------------------------------------------------

namespace {

// An empty optional is written as null, as NaN and infinities are.
template <typename T>
json or_null(const std::optional<T>& value) {
  return value ? json(*value) : json(nullptr);
}

// A position written in metres goes into `object` in degrees too when the scenario is
// geo-referenced.
void put_degrees(json& object, const std::optional<SummaryDegrees>& degrees, const char* lat_key,
                 const char* lon_key) {
  if (!degrees) return;
  object[lat_key] = degrees->lat_deg;
  object[lon_key] = degrees->lon_deg;
}

json target_json(const SummaryTarget& t) {
  namespace k = key::target;
  const Target& target = t.target;
  json entry = {{k::kName, target.name},
                {k::kNorth_m, target.north_m},
                {k::kEast_m, target.east_m},
                {k::kDriftNorth_mps, target.drift_north_mps},
                {k::kDriftEast_mps, target.drift_east_mps},
                {k::kMinDistance_m, or_null(t.min_distance_m)},
                {k::kMinDistanceTime_s, or_null(t.min_distance_t_s)},
                {k::kOverflights, or_null(t.overflights)},
                {k::kUncertaintyIntegral, or_null(t.uncertainty_integral)},
                {k::kUncertaintyFinal, or_null(t.uncertainty_final)},
                {k::kFlownMinDistance_m, or_null(t.flown_min_distance_m)},
                {k::kSensorFootprint_m, or_null(t.sensor_footprint_m)},
                {k::kObserved, or_null(t.observed)}};
  if (t.required_visit_t_s) entry[k::kRequiredVisitTime_s] = *t.required_visit_t_s;
  if (t.required_visit_radius_m) entry[k::kRequiredVisitRadius_m] = *t.required_visit_radius_m;
  put_degrees(entry, t.degrees, k::kLat_deg, k::kLon_deg);
  return entry;
}

json zone_json(const SummaryZone& z) {
  namespace k = key::zone;
  const Zone& zone = z.zone;
  json entry = {{k::kName, zone.name},
                {k::kKind, to_string(zone.kind)},
                {k::kCentre, zone.centred_on_vessel ? k::kCentreVessel : k::kCentreFixed},
                {k::kNorth_m, zone.north_m},
                {k::kEast_m, zone.east_m},
                {k::kRadius_m, zone.radius_m},
                {k::kMargin_m, zone.margin_m},
                {k::kDriftNorth_mps, zone.drift_north_mps},
                {k::kDriftEast_mps, zone.drift_east_mps},
                {k::kMinClearance_m, or_null(z.min_clearance_m)},
                {k::kMinClearanceTime_s, or_null(z.min_clearance_t_s)},
                {k::kViolated, or_null(z.violated)},
                {k::kViolation_m, or_null(z.violation_m)},
                {k::kViolationTime_s, or_null(z.violation_time_s)},
                {k::kPlannedMinClearance_m, or_null(z.planned_min_clearance_m)}};
  put_degrees(entry, z.degrees, k::kLat_deg, k::kLon_deg);
  return entry;
}

json field_json(const SummaryFieldCounts& f) {
  namespace k = key::field;
  json j = {{k::kTargets, or_null(f.targets)},
            {k::kObserved, or_null(f.observed)},
            {k::kOverflown, or_null(f.overflown)},
            {k::kUncertaintyIntegral, or_null(f.uncertainty_integral)}};
  if (f.route_visits) j[k::kRouteVisits] = *f.route_visits;
  if (f.route_start_uncertainty_integral) {
    j[k::kRouteStartUncertaintyIntegral] = *f.route_start_uncertainty_integral;
  }
  return j;
}

json recovery_json(const SummaryRecovery& r) {
  namespace k = key::recovery;
  const Recovery& recovery = r.recovery;
  json j = {{k::kRadius_m, recovery.radius_m},
            {k::kAtEnd, or_null(r.at_end)},
            {k::kNorth_m, r.north_m},
            {k::kEast_m, r.east_m},
            {k::kFinalDistance_m, or_null(r.final_distance_m)}};
  put_degrees(j, r.degrees, k::kLat_deg, k::kLon_deg);
  if (recovery.heading_rad) {
    j[k::kHeading_rad] = *recovery.heading_rad;
    j[k::kHeadingTolerance_rad] = recovery.heading_tolerance_rad;
    j[k::kFinalHeadingError_rad] = or_null(r.final_heading_error_rad);
  }
  return j;
}

// The part both commands write.
void put_shared(json& j, const SummaryFile& s) {
  j[key::kIceplanVersion] = or_null(s.iceplan_version);
  j[key::kScenario] = or_null(s.scenario);
  j[key::kScenarioFile] = or_null(s.scenario_file);
  j[key::kObjective] = or_null(s.objective);
  j[key::kWeights] = s.weights ? json{{key::weights::kTarget, s.weights->target},
                                      {key::weights::kAccel, s.weights->accel},
                                      {key::weights::kBank, s.weights->bank},
                                      {key::weights::kMinBankShare, s.weights->min_bank_share},
                                      {key::weights::kBankUsed, or_null(s.weights->bank_used)}}
                               : json(nullptr);
  j[key::kHessian] = or_null(s.hessian);
  if (s.horizon) {
    json& h = j[key::kHorizon];
    h[key::horizon::kSegments] = s.horizon->segments;
    h[key::horizon::kSegmentLength_s] = s.horizon->segment_length_s;
    if (s.horizon->mesh) h[key::horizon::kMesh] = *s.horizon->mesh;
    if (s.horizon->nodes) h[key::horizon::kNodes] = *s.horizon->nodes;
  } else {
    j[key::kHorizon] = nullptr;
  }
  if (s.start) {
    namespace k = key::start;
    json& start = j[key::kStart];
    start = {{k::kNorth_m, s.start->north_m},
             {k::kEast_m, s.start->east_m},
             {k::kSpeed_mps, s.start->speed_mps},
             {k::kHeading_rad, s.start->heading_rad}};
    put_degrees(start, s.start->degrees, k::kLat_deg, k::kLon_deg);
  } else {
    j[key::kStart] = nullptr;
  }
  j[key::kStatus] = or_null(s.status);
  j[key::kSolved] = or_null(s.solved);
  j[key::kIterations] = or_null(s.iterations);
  j[key::kWallTime_s] = or_null(s.wall_time_s);
  j[key::kOverflightRadius_m] = or_null(s.overflight_radius_m);
  j[key::kPathLength_m] = or_null(s.path_length_m);
  j[key::kAccelEffort_m2ps4] = or_null(s.accel_effort_m2ps4);
  j[key::kBankEffort_rad2] = or_null(s.bank_effort_rad2);
  json targets = json::array();
  for (const SummaryTarget& t : s.targets) targets.push_back(target_json(t));
  j[key::kTargets] = std::move(targets);
  j[key::kField] = s.field ? field_json(*s.field) : json(nullptr);
  j[key::kWind] = s.wind ? json{{key::wind::kNorth_mps, s.wind->north_mps},
                                {key::wind::kEast_mps, s.wind->east_mps}}
                         : json(nullptr);
  j[key::kPlanner] = s.planner ? json{{key::planner::kTargets, s.planner->targets},
                                      {key::planner::kWind, s.planner->wind}}
                               : json(nullptr);
  if (s.geo) {
    j[key::kGeo] = {{key::geo::kOriginLat_deg, s.geo->origin_lat_deg},
                    {key::geo::kOriginLon_deg, s.geo->origin_lon_deg},
                    {key::geo::kOriginAlt_m, s.geo->origin_alt_m},
                    {key::geo::kAltitude_m, s.geo->altitude_m}};
  }
  if (!s.zones.empty()) {
    json zones = json::array();
    for (const SummaryZone& z : s.zones) zones.push_back(zone_json(z));
    j[key::kZones] = std::move(zones);
  }
  if (s.vessel) {
    namespace k = key::vessel;
    json& vessel = j[key::kVessel];
    vessel = {{k::kNorth_m, s.vessel->north_m},
              {k::kEast_m, s.vessel->east_m},
              {k::kSpeed_mps, s.vessel->speed_mps},
              {k::kCourse_rad, s.vessel->course_rad}};
    put_degrees(vessel, s.vessel->degrees, k::kLat_deg, k::kLon_deg);
  }
  if (s.recovery) j[key::kRecovery] = recovery_json(*s.recovery);
}

json starts_json(const SummaryStarts& starts) {
  json runs = json::array();
  for (const StartOutcome& start : starts.runs) {
    runs.push_back(json{{key::kIndex, start.index},
                        {key::kInitialGuess, start.initial_guess},
                        {key::kHeadingChange_rad, start.heading_change_rad},
                        {key::kExitCode, start.exit_code},
                        {key::kSignal, start.signal.empty() ? json() : json(start.signal)},
                        {key::kStatus, or_null(start.status)},
                        {key::kIterations, or_null(start.iterations)},
                        {key::kObjectiveValue, or_null(start.objective_value)},
                        {key::kWallTime_s, start.wall_time_s},
                        {key::kPassed, start.passed}});
  }
  return {{key::kCount, starts.count},
          {key::kJobs, starts.jobs},
          {key::kKept, starts.kept},
          {key::kWallTime_s, starts.wall_time_s},
          {key::kRuns, std::move(runs)}};
}

json route_json(const SummaryRoute& r) {
  namespace k = key::route;
  json visits = json::array(), skipped = json::array();
  for (const SummaryRoute::Visit& v : r.visits) {
    visits.push_back({{k::kName, v.name},
                      {k::kTime_s, v.t_s},
                      {key::target::kNorth_m, v.north_m},
                      {key::target::kEast_m, v.east_m}});
  }
  for (const SummaryRoute::Skip& skip : r.skipped) {
    skipped.push_back({{k::kName, skip.name}, {k::kWhy, skip.why}});
  }
  return {{k::kCruiseAirspeed_mps, r.cruise_airspeed_mps},
          {k::kTurnRadius_m, r.turn_radius_m},
          {k::kTourLength_m, r.tour_length_m},
          {k::kTourTime_s, r.tour_time_s},
          {k::kLengthLowerBound_m, r.length_lower_bound_m},
          {k::kGapToBound, r.gap_to_bound},
          {k::kReturnsToVessel, r.returns_to_vessel},
          {k::kReachableAlone, r.reachable_alone},
          {k::kEstimatedUncertaintyIntegral, r.estimated_uncertainty_integral},
          {k::kPlanningTime_s, r.planning_time_s},
          {k::kVisits, std::move(visits)},
          {k::kSkipped, std::move(skipped)}};
}

// iceplan solve's own part.
void put_solve(json& j, const SummaryFile& s) {
  j[key::kInitialGuess] = or_null(s.initial_guess);
  j[key::kStatusMessage] = or_null(s.status_message);
  j[key::kObjectiveValue] = or_null(s.objective_value);
  j[key::kMaxConstraintViolation] = or_null(s.max_constraint_violation);
  j[key::kIpoptCpuTime_s] = or_null(s.ipopt_cpu_time_s);
  j[key::kFunctionEvaluationCpuTime_s] = or_null(s.function_evaluation_cpu_time_s);
  j[key::kEvaluationWallTime_s] = or_null(s.evaluation_wall_time_s);
  j[key::kNumVariables] = or_null(s.num_variables);
  j[key::kNumConstraints] = or_null(s.num_constraints);
  j[key::kJacobianNonzeros] = or_null(s.jacobian_nonzeros);
  j[key::kHessianNonzeros] = or_null(s.hessian_nonzeros);
  if (s.linear_solver) {
    const SummaryLinearSolver& l = *s.linear_solver;
    j[key::kLinearSolver] = {{key::kLinearSolverName, l.name},
                             {key::kStructuredFactorizations, l.structured_factorizations},
                             {key::kMumpsFactorizations, l.mumps_factorizations},
                             {key::kFactorizationWallTime_s, l.factorization_wall_time_s},
                             {key::kLinearSolveWallTime_s, l.solve_wall_time_s},
                             {key::kFellBackToMumps, l.fell_back_to_mumps},
                             {key::kFallbackAfterFactorizations, l.fallback_after_factorizations},
                             {key::kFallbackReason, l.fallback_reason}};
  } else {
    j[key::kLinearSolver] = nullptr;
  }
  j[key::kRk4MaxPositionDeviation_m] = or_null(s.rk4_max_position_deviation_m);
  if (s.coarse_to_fine) {
    const CoarseSolve& c = *s.coarse_to_fine;
    j[key::kCoarseToFine] = {{key::kCoarseSegments, c.segments},
                             {key::kCoarseStatus, c.status},
                             {key::kCoarseIterations, c.iterations},
                             {key::kFineIterations, c.fine_iterations},
                             {key::kCoarseFactorizations, c.factorizations},
                             {key::kCoarseWallTime_s, c.wall_time_s},
                             {key::kFineStartedFromCoarse, c.fine_started_from_coarse}};
  }
  if (s.mesh_refinement) {
    namespace mr = key::mesh_refinement;
    const MeshRefinement& m = *s.mesh_refinement;
    json passes = json::array();
    for (const MeshPass& p : m.passes) {
      passes.push_back({{mr::kKind, p.kind},
                        {mr::kSegments, p.segments},
                        {mr::kShortest_s, p.shortest_s},
                        {mr::kLongest_s, p.longest_s},
                        {mr::kStatus, p.status},
                        {mr::kIterations, p.iterations},
                        {mr::kWallTime_s, p.wall_time_s},
                        {mr::kMaxDeviation_m, p.max_deviation_m},
                        {mr::kWorstSegmentError_m, p.worst_segment_error_m}});
    }
    j[mr::kObject] = {{mr::kTolerance_m, m.tolerance_m},          {mr::kMaxPasses, m.max_passes},
                      {mr::kWithinTolerance, m.within_tolerance}, {mr::kStopReason, m.stop_reason},
                      {mr::kReturnedPass, m.returned_pass},       {mr::kPasses, std::move(passes)}};
  }
  if (s.target_windows) {
    namespace tw = key::target_windows;
    const SummaryTargetWindows& w = *s.target_windows;
    json windows = json::array();
    for (const SummaryTargetWindows::Window& window : w.windows) {
      windows.push_back(
          {{tw::kTarget, window.target}, {tw::kFrom_s, window.from_s}, {tw::kTo_s, window.to_s}});
    }
    j[tw::kObject] = {{tw::kWindows, std::move(windows)},
                      {tw::kWidenings, w.widenings},
                      {tw::kMeanTargetsPerNode, w.mean_targets_per_node},
                      {tw::kMaxTargetsPerNode, w.max_targets_per_node}};
  }
  if (s.route) j[key::kRoute] = route_json(*s.route);
  if (s.starts) j[key::kStarts] = starts_json(*s.starts);
}

// iceplan mpc's own part.
void put_mpc(json& j, const SummaryFile& s) {
  j[key::kCommand] = or_null(s.command);
  if (s.mpc) {
    namespace k = key::mpc;
    const MpcSettings& mpc = *s.mpc;
    json reports = json::array();
    for (const LateReport& report : mpc.reports) {
      reports.push_back({{k::kReportTarget, report.target}, {k::kReportAt_s, report.at_s}});
    }
    j[key::kMpc] = {{k::kDuration_s, mpc.duration_s},
                    {k::kReplanEvery_s, mpc.replan_every_s},
                    {k::kTargetUpdateEvery_s, mpc.target_update_every_s},
                    {k::kWarmStart, mpc.warm_start},
                    {k::kMaxCpuTime_s, mpc.max_cpu_time_s},
                    {k::kInjectFailuresAtSteps, mpc.inject_failures_at_steps},
                    {k::kReroute, mpc.reroute},
                    {k::kReports, std::move(reports)}};
  } else {
    j[key::kMpc] = nullptr;
  }
  j[key::kSteps] = or_null(s.steps);
  j[key::kFlownDuration_s] = or_null(s.flown_duration_s);
  j[key::kFailures] = or_null(s.failures);
  j[key::kFailedAttempts] = or_null(s.failed_attempts);
  j[key::kRetries] = or_null(s.retries);
  j[key::kFallbacks] = s.fallbacks
                           ? json{{key::fallbacks::kPreviousPlan, s.fallbacks->previous_plan},
                                  {key::fallbacks::kStraightLevel, s.fallbacks->straight_level},
                                  {key::fallbacks::kTotal, s.fallbacks->total}}
                           : json(nullptr);
  j[key::kWarmSteps] = or_null(s.warm_steps);
  j[key::kReroutes] = or_null(s.reroutes);
  j[key::kSolveTime_ms] = s.solve_time_ms
                              ? json{{key::solve_time::kMedian, s.solve_time_ms->median_ms},
                                     {key::solve_time::kP95, s.solve_time_ms->p95_ms},
                                     {key::solve_time::kMax, s.solve_time_ms->max_ms}}
                              : json(nullptr);
  j[key::kIterationsMedian] = or_null(s.iterations_median);
  json events = json::array();
  for (const SummaryEvent& e : s.events) {
    events.push_back(
        {{key::event::kStep, e.step}, {key::event::kTime_s, e.t_s}, {key::event::kEvent, e.event}});
  }
  j[key::kEvents] = std::move(events);
}

}  // namespace

json to_json(const SummaryFile& summary) {
  json j = json::object();
  put_shared(j, summary);
  if (summary.is_mpc()) {
    put_mpc(j, summary);
  } else {
    put_solve(j, summary);
  }
  return j;
}

std::string summary_text(const SummaryFile& summary) { return to_json(summary).dump(2) + "\n"; }

namespace {

// team_summary.json of `directory`, checked for what its readers rely on; nullopt when absent.
std::optional<json> read_team_json(const std::string& directory) {
  const std::string path = directory + "/" + kTeamSummaryFileName;
  std::error_code missing;
  if (!std::filesystem::exists(path, missing)) return std::nullopt;
  const FileText file = read_regular_file(path, kMaxPlanFileBytes);
  if (!file.ok()) throw InputError(path + ": " + file.problem);
  json j = json::parse(file.text, nullptr, false);
  const auto bad = [&](const std::string& what) {
    return InputError(path + ": expected " + what + " (iceplan solve writes it with uavs:)");
  };
  if (j.is_discarded() || !j.is_object()) throw bad("a JSON object");
  const auto team = j.find(team_key::kTeam);
  if (team == j.end() || !team->is_object()) throw bad("a team object");
  for (const char* key : {team_key::kObserved, team_key::kOverflown, team_key::kTargets}) {
    if (!team->contains(key) || !(*team)[key].is_number_integer()) {
      throw bad(std::string("team.") + key + " a whole number");
    }
  }
  if (!team->contains(team_key::kUncertaintyIntegral) ||
      !(*team)[team_key::kUncertaintyIntegral].is_number()) {
    throw bad("team.uncertainty_integral a number");
  }
  const auto uavs = j.find(team_key::kUavs);
  if (uavs == j.end() || !uavs->is_array() || uavs->empty()) throw bad("a non-empty uavs list");
  for (const json& entry : *uavs) {
    const auto dir = entry.is_object() ? entry.find(team_key::kDirectory) : entry.end();
    if (dir == entry.end() || !dir->is_string() || dir->get<std::string>().empty() ||
        dir->get<std::string>().find('/') != std::string::npos ||
        dir->get<std::string>().find("..") != std::string::npos) {
      throw bad("every uavs entry's directory a name within the plan directory");
    }
  }
  return j;
}

}  // namespace

std::vector<std::string> team_directories(const std::string& directory) {
  const std::optional<json> j = read_team_json(directory);
  std::vector<std::string> directories;
  if (!j) return directories;
  for (const json& entry : (*j)[team_key::kUavs]) {
    directories.push_back(entry[team_key::kDirectory].get<std::string>());
  }
  return directories;
}

SummaryRead read_team_run_summary(const std::string& directory) {
  SummaryRead read;
  std::optional<json> j;
  try {
    j = read_team_json(directory);
  } catch (const InputError& e) {
    read.problem = e.what();
    return read;
  }
  if (!j) return read;
  const std::string first = (*j)[team_key::kUavs].front()[team_key::kDirectory];
  read = read_summary_if_present(directory + "/" + first + "/" + kSummaryFileName);
  if (!read.summary) {
    if (read.problem.empty()) read.problem = directory + "/" + first + ": no " + kSummaryFileName;
    return read;
  }
  SummaryFile& s = *read.summary;
  const json& team = (*j)[team_key::kTeam];
  const auto number = [](const json& value) -> std::optional<double> {
    return value.is_number() ? std::optional<double>(value.get<double>()) : std::nullopt;
  };
  if ((*j)[team_key::kStatus].is_string()) s.status = (*j)[team_key::kStatus].get<std::string>();
  if ((*j)[team_key::kSolved].is_boolean()) s.solved = (*j)[team_key::kSolved].get<bool>();
  if ((*j)[team_key::kIterations].is_number_integer()) {
    s.iterations = (*j)[team_key::kIterations].get<long long>();
  }
  s.wall_time_s = number((*j)[team_key::kWallTime_s]);
  SummaryFieldCounts field = s.field.value_or(SummaryFieldCounts{});
  field.observed = team[team_key::kObserved].get<long long>();
  field.overflown = team[team_key::kOverflown].get<long long>();
  field.targets = team[team_key::kTargets].get<long long>();
  field.uncertainty_integral = team[team_key::kUncertaintyIntegral].get<double>();
  field.route_start_uncertainty_integral =
      team.contains(team_key::kRouteStartUncertaintyIntegral)
          ? number(team[team_key::kRouteStartUncertaintyIntegral])
          : std::nullopt;
  long long visits = 0;
  double path_m = 0.0;
  for (const json& uav : (*j)[team_key::kUavs]) {
    if (uav.contains(team_key::kRouteVisits) && uav[team_key::kRouteVisits].is_number_integer()) {
      visits += uav[team_key::kRouteVisits].get<long long>();
    }
    if (uav.contains(team_key::kPathLength_m) && uav[team_key::kPathLength_m].is_number()) {
      path_m += uav[team_key::kPathLength_m].get<double>();
    }
  }
  field.route_visits = visits;
  s.field = field;
  s.path_length_m = path_m;
  if (team.contains(team_key::kRk4MaxPositionDeviation_m)) {
    s.rk4_max_position_deviation_m = number(team[team_key::kRk4MaxPositionDeviation_m]);
  }
  return read;
}

json team_uav_entry(const TeamUavEntry& uav) {
  namespace k = team_key;
  json entry;
  entry[k::kName] = uav.name;
  entry[k::kDirectory] = uav.name;
  entry[k::kObserved] = uav.observed;
  entry[k::kOverflown] = uav.overflown;
  entry[k::kPathLength_m] = uav.path_length_m;
  if (uav.plan) {
    entry[k::kRk4MaxPositionDeviation_m] = uav.plan->rk4_max_position_deviation_m;
    entry[k::kRouteVisits] = or_null(uav.plan->route_visits);
  }
  if (uav.flight) {
    entry[k::kFallbacksPreviousPlan] = uav.flight->fallbacks_previous_plan;
    entry[k::kFallbacksStraightLevel] = uav.flight->fallbacks_straight_level;
    entry[k::kPlansLost] = uav.flight->plans_lost;
  }
  return entry;
}

std::string team_summary_text(const Scenario& scenario, const Solution& solution,
                              const TeamReport& report) {
  namespace k = team_key;
  json j;
  j[k::kScenario] = scenario.name;
  j[k::kStatus] = solution.summary.status;
  j[k::kSolved] = solution.summary.solved;
  j[k::kIterations] = solution.summary.iterations;
  j[k::kObjectiveValue] = solution.summary.objective_value;
  j[k::kWallTime_s] = solution.summary.wall_time_s;
  j[k::kSeparation_m] = scenario.separation_m;
  json uavs = json::array();
  for (std::size_t uav = 0; uav < report.uavs.size(); ++uav) {
    const PlanReport& own = report.uavs[uav];
    const std::optional<Route>& route = solution.team[uav].route;
    const TeamUavEntry::Plan plan{own.rk4_max_position_deviation_m,
                                  route ? std::optional(route->visits.size()) : std::nullopt};
    uavs.push_back(team_uav_entry({scenario.team[uav].name, own.observed, own.overflown,
                                   own.path_length_m, plan, std::nullopt}));
  }
  j[k::kUavs] = std::move(uavs);
  put_team_yardstick(j, scenario, report);
  return j.dump(2) + "\n";
}

void put_team_yardstick(nlohmann::json& j, const Scenario& scenario, const TeamReport& report) {
  namespace k = team_key;
  const auto names_of = [&](const std::vector<int>& uavs) {
    json names = json::array();
    for (const int uav : uavs) names.push_back(scenario.team[static_cast<std::size_t>(uav)].name);
    return names;
  };
  json team;
  team[k::kObserved] = report.observed;
  team[k::kOverflown] = report.overflown;
  team[k::kTargets] = report.targets.size();
  team[k::kUncertaintyIntegral] = report.uncertainty_integral;
  team[k::kRouteStartUncertaintyIntegral] = or_null(report.route_start_uncertainty_integral);
  team[k::kMinSeparation_m] = report.min_separation_m;
  team[k::kMinSeparationTime_s] = report.min_separation_t_s;
  team[k::kSeparationViolated] = report.separation_violated;
  team[k::kRk4MaxPositionDeviation_m] = report.rk4_max_position_deviation_m;
  j[k::kTeam] = std::move(team);
  json targets = json::array();
  for (const TeamTargetReport& t : report.targets) {
    json entry;
    entry[k::kName] = t.name;
    entry[k::kObservedBy] = names_of(t.observed_by);
    entry[k::kOverflownBy] = names_of(t.overflown_by);
    json distances;
    for (std::size_t uav = 0; uav < t.flown_min_distance_m.size(); ++uav) {
      distances[scenario.team[uav].name] = t.flown_min_distance_m[uav];
    }
    entry[k::kFlownMinDistance_m] = std::move(distances);
    entry[k::kUncertaintyIntegral] = t.uncertainty_integral;
    entry[k::kUncertaintyFinal] = t.uncertainty_final;
    targets.push_back(std::move(entry));
  }
  j[k::kTargets] = std::move(targets);
}

// ---- Reading it back -------------------------------------------------------------------------

namespace {

// Typed access to one summary.json, every error naming the file and the key's path; `where`
// is the path of `object` inside the file ("" at the top, "targets[0]", "geo").
class SummaryReader {
 public:
  explicit SummaryReader(std::string file) : file_(std::move(file)) {}

  // Absent and null alike: the writer turns NaN and infinities into null.
  const nlohmann::json* member(const nlohmann::json& object, const char* name) const {
    const auto it = object.find(name);
    return it == object.end() || it->is_null() ? nullptr : &*it;
  }

  std::optional<double> number(const nlohmann::json& object, const char* name,
                               const std::string& where) const {
    const nlohmann::json* value = member(object, name);
    if (value == nullptr) return std::nullopt;
    if (!value->is_number()) throw wrong(where, name, "a number", *value);
    return value->get<double>();
  }

  double required_number(const nlohmann::json& object, const char* name,
                         const std::string& where) const {
    const auto it = object.find(name);
    if (it == object.end()) throw missing(where, name, "a number");
    if (!it->is_number()) throw wrong(where, name, "a number", *it);
    return it->get<double>();
  }

  std::optional<long long> integer(const nlohmann::json& object, const char* name,
                                   const std::string& where) const {
    const nlohmann::json* value = member(object, name);
    if (value == nullptr) return std::nullopt;
    if (!value->is_number_integer()) throw wrong(where, name, "an integer", *value);
    return value->get<long long>();
  }

  // A number that must also satisfy `in_range` (described by `expected`, e.g. "a number > 0").
  double required_number_where(const nlohmann::json& object, const char* name,
                               const std::string& where, bool (*in_range)(double),
                               const char* expected) const {
    const auto it = object.find(name);
    if (it == object.end()) throw missing(where, name, expected);
    if (!it->is_number() || !in_range(it->get<double>())) throw wrong(where, name, expected, *it);
    return it->get<double>();
  }

  std::string required_text(const nlohmann::json& object, const char* name,
                            const std::string& where) const {
    const auto it = object.find(name);
    if (it == object.end()) throw missing(where, name, "a string");
    if (!it->is_string()) throw wrong(where, name, "a string", *it);
    return it->get<std::string>();
  }

  // One of `choices` (keys as spelt in the file), as its value.
  template <typename E, std::size_t N>
  E required_choice(const nlohmann::json& object, const char* name, const std::string& where,
                    const std::pair<const char*, E> (&choices)[N]) const {
    std::string expected;
    for (std::size_t i = 0; i < N; ++i) {
      expected +=
          std::string(i == 0 ? "" : (i + 1 == N ? " or " : ", ")) + '"' + choices[i].first + '"';
    }
    const auto it = object.find(name);
    if (it == object.end()) throw missing(where, name, expected.c_str());
    if (it->is_string()) {
      for (const auto& [text, value] : choices) {
        if (it->get<std::string>() == text) return value;
      }
    }
    throw wrong(where, name, expected.c_str(), *it);
  }

  std::optional<std::string> text(const nlohmann::json& object, const char* name,
                                  const std::string& where) const {
    const nlohmann::json* value = member(object, name);
    if (value == nullptr) return std::nullopt;
    if (!value->is_string()) throw wrong(where, name, "a string", *value);
    return value->get<std::string>();
  }

  std::optional<bool> flag(const nlohmann::json& object, const char* name,
                           const std::string& where) const {
    const nlohmann::json* value = member(object, name);
    if (value == nullptr) return std::nullopt;
    if (!value->is_boolean()) throw wrong(where, name, "true or false", *value);
    return value->get<bool>();
  }

  // A plain number of the record: null (NaN or an infinity when written) reads as NaN, which
  // writes back as null; absent as 0.
  double plain_number(const nlohmann::json& object, const char* name,
                      const std::string& where) const {
    const auto it = object.find(name);
    if (it == object.end()) return 0.0;
    if (it->is_null()) return std::numeric_limits<double>::quiet_NaN();
    return number(object, name, where).value_or(0.0);
  }

  long long plain_integer(const nlohmann::json& object, const char* name,
                          const std::string& where) const {
    return integer(object, name, where).value_or(0);
  }

  bool plain_flag(const nlohmann::json& object, const char* name, const std::string& where) const {
    return flag(object, name, where).value_or(false);
  }

  std::string plain_text(const nlohmann::json& object, const char* name,
                         const std::string& where) const {
    return text(object, name, where).value_or("");
  }

  // The member `name` when it is an object (nullptr when absent or null), and its path.
  const nlohmann::json* object(const nlohmann::json& parent, const char* name,
                               const std::string& where) const {
    const nlohmann::json* value = member(parent, name);
    if (value != nullptr && !value->is_object()) throw wrong(where, name, "an object", *value);
    return value;
  }

  const nlohmann::json* array(const nlohmann::json& parent, const char* name,
                              const std::string& where) const {
    const nlohmann::json* value = member(parent, name);
    if (value != nullptr && !value->is_array()) throw wrong(where, name, "an array", *value);
    return value;
  }

  static std::string path(const std::string& where, const char* name) {
    return where.empty() ? name : where + "." + name;
  }

  InputError error(const std::string& where, const std::string& what) const {
    return InputError(file_ + ": " + (where.empty() ? "" : where + ": ") + what);
  }

 private:
  InputError missing(const std::string& where, const char* name, const char* expected) const {
    return InputError(file_ + ": " + path(where, name) + ": expected " + expected +
                      ", it is missing");
  }
  InputError wrong(const std::string& where, const char* name, const char* expected,
                   const nlohmann::json& got) const {
    return InputError(file_ + ": " + path(where, name) + ": expected " + expected + ", got " +
                      got.dump());
  }

  std::string file_;
};

std::string indexed(const char* name, std::size_t i) {
  return std::string(name) + "[" + std::to_string(i) + "]";
}

std::optional<SummaryDegrees> read_degrees(const SummaryReader& in, const nlohmann::json& object,
                                           const std::string& where, const char* lat_key,
                                           const char* lon_key) {
  const std::optional<double> lat = in.number(object, lat_key, where);
  const std::optional<double> lon = in.number(object, lon_key, where);
  if (!lat || !lon) return std::nullopt;
  return SummaryDegrees{*lat, *lon};
}

SummaryTarget read_target(const SummaryReader& in, const nlohmann::json& entry,
                          const std::string& where) {
  namespace k = key::target;
  const nlohmann::json* name = entry.is_object() ? in.member(entry, k::kName) : nullptr;
  if (name == nullptr || !name->is_string()) {
    throw in.error(where, "expected an object with a name");
  }
  SummaryTarget t;
  Target& target = t.target;
  target.name = name->get<std::string>();
  target.north_m = in.required_number(entry, k::kNorth_m, where);
  target.east_m = in.required_number(entry, k::kEast_m, where);
  t.degrees = read_degrees(in, entry, where, k::kLat_deg, k::kLon_deg);
  target.drift_north_mps = in.number(entry, k::kDriftNorth_mps, where).value_or(0.0);
  target.drift_east_mps = in.number(entry, k::kDriftEast_mps, where).value_or(0.0);
  t.min_distance_m = in.number(entry, k::kMinDistance_m, where);
  t.min_distance_t_s = in.number(entry, k::kMinDistanceTime_s, where);
  t.overflights = in.integer(entry, k::kOverflights, where);
  t.uncertainty_integral = in.number(entry, k::kUncertaintyIntegral, where);
  t.uncertainty_final = in.number(entry, k::kUncertaintyFinal, where);
  t.flown_min_distance_m = in.number(entry, k::kFlownMinDistance_m, where);
  t.sensor_footprint_m = in.number(entry, k::kSensorFootprint_m, where);
  t.observed = in.flag(entry, k::kObserved, where);
  t.required_visit_t_s = in.number(entry, k::kRequiredVisitTime_s, where);
  t.required_visit_radius_m = in.number(entry, k::kRequiredVisitRadius_m, where);
  return t;
}

GeoReference read_geo(const SummaryReader& in, const nlohmann::json& object) {
  const std::string where = key::kGeo;
  if (!object.is_object()) throw in.error(where, "expected an object");
  GeoReference geo;
  geo.origin_lat_deg = in.required_number(object, key::geo::kOriginLat_deg, where);
  geo.origin_lon_deg = in.required_number(object, key::geo::kOriginLon_deg, where);
  geo.origin_alt_m = in.number(object, key::geo::kOriginAlt_m, where).value_or(geo.origin_alt_m);
  geo.altitude_m = in.number(object, key::geo::kAltitude_m, where).value_or(geo.altitude_m);
  return geo;
}

bool is_positive(double value) { return value > 0.0; }
bool is_not_negative(double value) { return value >= 0.0; }

// The vessel's zones and recovery (docs/outputs.md), written by the planner's zone model.
SummaryZone read_zone(const SummaryReader& in, const nlohmann::json& entry,
                      const std::string& where) {
  namespace zone = key::zone;
  static constexpr std::pair<const char*, ZoneKind> kKinds[] = {
      {zone::kKeepOut, ZoneKind::kKeepOut}, {zone::kKeepIn, ZoneKind::kKeepIn}};
  static constexpr std::pair<const char*, bool> kCentredOnVessel[] = {{zone::kCentreFixed, false},
                                                                      {zone::kCentreVessel, true}};
  if (!entry.is_object()) throw in.error(where, "expected an object (a zone), got " + entry.dump());
  SummaryZone z;
  Zone& circle = z.zone;
  circle.name = in.required_text(entry, zone::kName, where);
  circle.kind = in.required_choice(entry, zone::kKind, where, kKinds);
  circle.centred_on_vessel = in.required_choice(entry, zone::kCentre, where, kCentredOnVessel);
  circle.north_m = in.required_number(entry, zone::kNorth_m, where);
  circle.east_m = in.required_number(entry, zone::kEast_m, where);
  circle.radius_m = in.required_number_where(entry, zone::kRadius_m, where, is_positive,
                                             "a radius in metres > 0");
  circle.margin_m = 0.0;
  if (in.member(entry, zone::kMargin_m) != nullptr) {
    circle.margin_m = in.required_number_where(entry, zone::kMargin_m, where, is_not_negative,
                                               "a margin in metres >= 0");
  }
  circle.drift_north_mps = in.number(entry, zone::kDriftNorth_mps, where).value_or(0.0);
  circle.drift_east_mps = in.number(entry, zone::kDriftEast_mps, where).value_or(0.0);
  z.degrees = read_degrees(in, entry, where, zone::kLat_deg, zone::kLon_deg);
  z.min_clearance_m = in.number(entry, zone::kMinClearance_m, where);
  z.min_clearance_t_s = in.number(entry, zone::kMinClearanceTime_s, where);
  z.planned_min_clearance_m = in.number(entry, zone::kPlannedMinClearance_m, where);
  z.violated = in.flag(entry, zone::kViolated, where);
  z.violation_m = in.number(entry, zone::kViolation_m, where);
  z.violation_time_s = in.number(entry, zone::kViolationTime_s, where);
  return z;
}

SummaryHorizon read_horizon(const SummaryReader& in, const nlohmann::json& object) {
  const std::string where = key::kHorizon;
  if (!object.is_object()) throw in.error(where, "expected an object, got " + object.dump());
  SummaryHorizon h;
  const std::optional<long long> segments = in.integer(object, key::horizon::kSegments, where);
  if (!segments || *segments < 1) {
    throw in.error(where, std::string(key::horizon::kSegments) + ": expected an integer >= 1");
  }
  h.segments = *segments;
  h.segment_length_s = in.required_number_where(object, key::horizon::kSegmentLength_s, where,
                                                is_positive, "a duration in seconds > 0");
  h.mesh = in.text(object, key::horizon::kMesh, where);
  if (object.contains(key::horizon::kNodes)) {
    const std::optional<long long> nodes = in.integer(object, key::horizon::kNodes, where);
    if (!nodes || *nodes < 2) {
      throw in.error(where, std::string(key::horizon::kNodes) + ": expected an integer >= 2");
    }
    h.nodes = nodes;
  }
  return h;
}

SummaryVessel read_vessel(const SummaryReader& in, const nlohmann::json& object) {
  namespace k = key::vessel;
  const std::string where = key::kVessel;
  if (!object.is_object()) throw in.error(where, "expected an object, got " + object.dump());
  SummaryVessel v;
  v.north_m = in.required_number(object, k::kNorth_m, where);
  v.east_m = in.required_number(object, k::kEast_m, where);
  v.degrees = read_degrees(in, object, where, k::kLat_deg, k::kLon_deg);
  v.speed_mps = in.required_number_where(object, k::kSpeed_mps, where, is_not_negative,
                                         "a speed in m/s >= 0");
  v.course_rad = in.required_number(object, k::kCourse_rad, where);
  return v;
}

SummaryRecovery read_recovery(const SummaryReader& in, const nlohmann::json& object) {
  namespace k = key::recovery;
  const std::string where = key::kRecovery;
  if (!object.is_object()) throw in.error(where, "expected an object, got " + object.dump());
  SummaryRecovery r;
  Recovery& recovery = r.recovery;
  recovery.radius_m =
      in.required_number_where(object, k::kRadius_m, where, is_positive, "a radius in metres > 0");
  r.at_end = in.flag(object, k::kAtEnd, where);
  r.north_m = in.required_number(object, k::kNorth_m, where);
  r.east_m = in.required_number(object, k::kEast_m, where);
  r.degrees = read_degrees(in, object, where, k::kLat_deg, k::kLon_deg);
  r.final_distance_m = in.number(object, k::kFinalDistance_m, where);
  recovery.heading_rad = in.number(object, k::kHeading_rad, where);
  // Absent: Recovery's default. Null (a NaN when written) reads as NaN, which writes back null.
  if (object.contains(k::kHeadingTolerance_rad)) {
    recovery.heading_tolerance_rad = in.plain_number(object, k::kHeadingTolerance_rad, where);
  }
  r.final_heading_error_rad = in.number(object, k::kFinalHeadingError_rad, where);
  return r;
}

SummaryFieldCounts read_field_counts(const SummaryReader& in, const nlohmann::json& object) {
  namespace k = key::field;
  const std::string where = key::kField;
  if (!object.is_object()) throw in.error(where, "expected an object, got " + object.dump());
  SummaryFieldCounts f;
  f.observed = in.integer(object, k::kObserved, where);
  f.route_visits = in.integer(object, k::kRouteVisits, where);
  f.targets = in.integer(object, k::kTargets, where);
  f.overflown = in.integer(object, k::kOverflown, where);
  f.uncertainty_integral = in.number(object, k::kUncertaintyIntegral, where);
  f.route_start_uncertainty_integral = in.number(object, k::kRouteStartUncertaintyIntegral, where);
  return f;
}

// The shared objects without a reader of their own.
void read_shared_objects(const SummaryReader& in, const nlohmann::json& j, SummaryFile& s) {
  const std::string top;
  if (const nlohmann::json* w = in.object(j, key::kWeights, top)) {
    const std::string where = key::kWeights;
    s.weights = SummaryWeights{in.plain_number(*w, key::weights::kTarget, where),
                               in.plain_number(*w, key::weights::kAccel, where),
                               in.plain_number(*w, key::weights::kBank, where),
                               in.plain_number(*w, key::weights::kMinBankShare, where),
                               in.number(*w, key::weights::kBankUsed, where)};
  }
  if (const nlohmann::json* start = in.object(j, key::kStart, top)) {
    namespace k = key::start;
    const std::string where = key::kStart;
    s.start = SummaryStart{in.plain_number(*start, k::kNorth_m, where),
                           in.plain_number(*start, k::kEast_m, where),
                           read_degrees(in, *start, where, k::kLat_deg, k::kLon_deg),
                           in.plain_number(*start, k::kSpeed_mps, where),
                           in.plain_number(*start, k::kHeading_rad, where)};
  }
  if (const nlohmann::json* wind = in.object(j, key::kWind, top)) {
    const std::string where = key::kWind;
    s.wind = SummaryWind{in.plain_number(*wind, key::wind::kNorth_mps, where),
                         in.plain_number(*wind, key::wind::kEast_mps, where)};
  }
  if (const nlohmann::json* planner = in.object(j, key::kPlanner, top)) {
    const std::string where = key::kPlanner;
    s.planner = SummaryPlanner{in.plain_text(*planner, key::planner::kTargets, where),
                               in.plain_text(*planner, key::planner::kWind, where)};
  }
}

void read_solve_part(const SummaryReader& in, const nlohmann::json& j, SummaryFile& s) {
  const std::string top;
  s.initial_guess = in.text(j, key::kInitialGuess, top);
  s.status_message = in.text(j, key::kStatusMessage, top);
  s.ipopt_cpu_time_s = in.number(j, key::kIpoptCpuTime_s, top);
  s.function_evaluation_cpu_time_s = in.number(j, key::kFunctionEvaluationCpuTime_s, top);
  s.evaluation_wall_time_s = in.number(j, key::kEvaluationWallTime_s, top);
  s.num_variables = in.integer(j, key::kNumVariables, top);
  s.num_constraints = in.integer(j, key::kNumConstraints, top);
  s.jacobian_nonzeros = in.integer(j, key::kJacobianNonzeros, top);
  s.hessian_nonzeros = in.integer(j, key::kHessianNonzeros, top);
  if (const nlohmann::json* l = in.object(j, key::kLinearSolver, top)) {
    const std::string where = key::kLinearSolver;
    s.linear_solver =
        SummaryLinearSolver{in.plain_text(*l, key::kLinearSolverName, where),
                            in.plain_integer(*l, key::kStructuredFactorizations, where),
                            in.plain_integer(*l, key::kMumpsFactorizations, where),
                            in.plain_number(*l, key::kFactorizationWallTime_s, where),
                            in.plain_number(*l, key::kLinearSolveWallTime_s, where),
                            in.plain_flag(*l, key::kFellBackToMumps, where),
                            in.plain_integer(*l, key::kFallbackAfterFactorizations, where),
                            in.plain_text(*l, key::kFallbackReason, where)};
  }
  if (const nlohmann::json* c = in.object(j, key::kCoarseToFine, top)) {
    const std::string where = key::kCoarseToFine;
    CoarseSolve& coarse = s.coarse_to_fine.emplace();
    coarse.segments = static_cast<int>(in.plain_integer(*c, key::kCoarseSegments, where));
    coarse.status = in.plain_text(*c, key::kCoarseStatus, where);
    coarse.iterations = static_cast<int>(in.plain_integer(*c, key::kCoarseIterations, where));
    coarse.fine_iterations = static_cast<int>(in.plain_integer(*c, key::kFineIterations, where));
    coarse.factorizations =
        static_cast<int>(in.plain_integer(*c, key::kCoarseFactorizations, where));
    coarse.wall_time_s = in.plain_number(*c, key::kCoarseWallTime_s, where);
    coarse.fine_started_from_coarse = in.plain_flag(*c, key::kFineStartedFromCoarse, where);
  }
  namespace mr = key::mesh_refinement;
  if (const nlohmann::json* m = in.object(j, mr::kObject, top)) {
    const std::string where = mr::kObject;
    MeshRefinement& refinement = s.mesh_refinement.emplace();
    refinement.tolerance_m = in.plain_number(*m, mr::kTolerance_m, where);
    refinement.max_passes = static_cast<int>(in.plain_integer(*m, mr::kMaxPasses, where));
    refinement.within_tolerance = in.plain_flag(*m, mr::kWithinTolerance, where);
    refinement.stop_reason = in.plain_text(*m, mr::kStopReason, where);
    refinement.returned_pass = static_cast<int>(in.plain_integer(*m, mr::kReturnedPass, where));
    if (const nlohmann::json* passes = in.array(*m, mr::kPasses, where)) {
      for (std::size_t i = 0; i < passes->size(); ++i) {
        const nlohmann::json& p = (*passes)[i];
        const std::string at = where + "." + indexed(mr::kPasses, i);
        if (!p.is_object()) throw in.error(at, "expected an object, got " + p.dump());
        MeshPass& pass = refinement.passes.emplace_back();
        pass.kind = in.plain_text(p, mr::kKind, at);
        pass.segments = static_cast<int>(in.plain_integer(p, mr::kSegments, at));
        pass.shortest_s = in.plain_number(p, mr::kShortest_s, at);
        pass.longest_s = in.plain_number(p, mr::kLongest_s, at);
        pass.status = in.plain_text(p, mr::kStatus, at);
        pass.iterations = static_cast<int>(in.plain_integer(p, mr::kIterations, at));
        pass.wall_time_s = in.plain_number(p, mr::kWallTime_s, at);
        pass.max_deviation_m = in.plain_number(p, mr::kMaxDeviation_m, at);
        pass.worst_segment_error_m = in.plain_number(p, mr::kWorstSegmentError_m, at);
      }
    }
  }
  namespace tw = key::target_windows;
  if (const nlohmann::json* w = in.object(j, tw::kObject, top)) {
    const std::string where = tw::kObject;
    SummaryTargetWindows& windows = s.target_windows.emplace();
    if (const nlohmann::json* list = in.array(*w, tw::kWindows, where)) {
      for (std::size_t i = 0; i < list->size(); ++i) {
        const nlohmann::json& entry = (*list)[i];
        const std::string at = where + "." + indexed(tw::kWindows, i);
        if (!entry.is_object()) throw in.error(at, "expected an object, got " + entry.dump());
        windows.windows.push_back({in.plain_text(entry, tw::kTarget, at),
                                   in.plain_number(entry, tw::kFrom_s, at),
                                   in.plain_number(entry, tw::kTo_s, at)});
      }
    }
    windows.widenings = in.plain_integer(*w, tw::kWidenings, where);
    windows.mean_targets_per_node = in.plain_number(*w, tw::kMeanTargetsPerNode, where);
    windows.max_targets_per_node = in.plain_integer(*w, tw::kMaxTargetsPerNode, where);
  }
  if (const nlohmann::json* r = in.object(j, key::kRoute, top)) {
    namespace k = key::route;
    const std::string where = key::kRoute;
    SummaryRoute& route = s.route.emplace();
    route.cruise_airspeed_mps = in.plain_number(*r, k::kCruiseAirspeed_mps, where);
    route.turn_radius_m = in.plain_number(*r, k::kTurnRadius_m, where);
    route.tour_length_m = in.plain_number(*r, k::kTourLength_m, where);
    route.tour_time_s = in.plain_number(*r, k::kTourTime_s, where);
    route.length_lower_bound_m = in.plain_number(*r, k::kLengthLowerBound_m, where);
    route.gap_to_bound = in.plain_number(*r, k::kGapToBound, where);
    route.returns_to_vessel = in.plain_flag(*r, k::kReturnsToVessel, where);
    route.reachable_alone = in.plain_integer(*r, k::kReachableAlone, where);
    route.estimated_uncertainty_integral =
        in.plain_number(*r, k::kEstimatedUncertaintyIntegral, where);
    route.planning_time_s = in.plain_number(*r, k::kPlanningTime_s, where);
    if (const nlohmann::json* visits = in.array(*r, k::kVisits, where)) {
      for (std::size_t i = 0; i < visits->size(); ++i) {
        const nlohmann::json& v = (*visits)[i];
        const std::string at = where + "." + indexed(k::kVisits, i);
        if (!v.is_object()) throw in.error(at, "expected an object, got " + v.dump());
        route.visits.push_back({in.plain_text(v, k::kName, at), in.plain_number(v, k::kTime_s, at),
                                in.plain_number(v, key::target::kNorth_m, at),
                                in.plain_number(v, key::target::kEast_m, at)});
      }
    }
    if (const nlohmann::json* skipped = in.array(*r, k::kSkipped, where)) {
      for (std::size_t i = 0; i < skipped->size(); ++i) {
        const nlohmann::json& v = (*skipped)[i];
        const std::string at = where + "." + indexed(k::kSkipped, i);
        if (!v.is_object()) throw in.error(at, "expected an object, got " + v.dump());
        route.skipped.push_back({in.plain_text(v, k::kName, at), in.plain_text(v, k::kWhy, at)});
      }
    }
  }
  if (const nlohmann::json* st = in.object(j, key::kStarts, top)) {
    const std::string where = key::kStarts;
    SummaryStarts& starts = s.starts.emplace();
    starts.count = in.plain_integer(*st, key::kCount, where);
    starts.jobs = in.plain_integer(*st, key::kJobs, where);
    starts.kept = in.plain_integer(*st, key::kKept, where);
    starts.wall_time_s = in.plain_number(*st, key::kWallTime_s, where);
    if (const nlohmann::json* runs = in.array(*st, key::kRuns, where)) {
      for (std::size_t i = 0; i < runs->size(); ++i) {
        const nlohmann::json& r = (*runs)[i];
        const std::string at = where + "." + indexed(key::kRuns, i);
        if (!r.is_object()) throw in.error(at, "expected an object, got " + r.dump());
        StartOutcome& run = starts.runs.emplace_back();
        run.index = static_cast<int>(in.plain_integer(r, key::kIndex, at));
        run.initial_guess = in.plain_text(r, key::kInitialGuess, at);
        run.heading_change_rad = in.plain_number(r, key::kHeadingChange_rad, at);
        run.exit_code = static_cast<int>(in.plain_integer(r, key::kExitCode, at));
        run.signal = in.plain_text(r, key::kSignal, at);
        run.status = in.text(r, key::kStatus, at);
        run.iterations = in.integer(r, key::kIterations, at);
        run.objective_value = in.number(r, key::kObjectiveValue, at);
        run.wall_time_s = in.plain_number(r, key::kWallTime_s, at);
        run.passed = in.plain_flag(r, key::kPassed, at);
      }
    }
  }
}

void read_mpc_part(const SummaryReader& in, const nlohmann::json& j, SummaryFile& s) {
  const std::string top;
  if (const nlohmann::json* m = in.object(j, key::kMpc, top)) {
    namespace k = key::mpc;
    const std::string where = key::kMpc;
    MpcSettings& mpc = s.mpc.emplace();
    mpc.duration_s = in.plain_number(*m, k::kDuration_s, where);
    mpc.replan_every_s = in.plain_number(*m, k::kReplanEvery_s, where);
    mpc.target_update_every_s = in.plain_number(*m, k::kTargetUpdateEvery_s, where);
    mpc.warm_start = in.plain_flag(*m, k::kWarmStart, where);
    mpc.max_cpu_time_s = in.plain_number(*m, k::kMaxCpuTime_s, where);
    mpc.reroute = in.plain_flag(*m, k::kReroute, where);
    if (const nlohmann::json* steps = in.array(*m, k::kInjectFailuresAtSteps, where)) {
      for (const nlohmann::json& step : *steps) {
        if (!step.is_number_integer()) {
          throw in.error(SummaryReader::path(where, k::kInjectFailuresAtSteps),
                         "expected integers, got " + step.dump());
        }
        mpc.inject_failures_at_steps.push_back(step.get<int>());
      }
    }
    if (const nlohmann::json* reports = in.array(*m, k::kReports, where)) {
      for (std::size_t i = 0; i < reports->size(); ++i) {
        const nlohmann::json& r = (*reports)[i];
        const std::string at = where + "." + indexed(k::kReports, i);
        if (!r.is_object()) throw in.error(at, "expected an object, got " + r.dump());
        mpc.reports.push_back(
            {in.plain_text(r, k::kReportTarget, at), in.plain_number(r, k::kReportAt_s, at)});
      }
    }
  }
  s.steps = in.integer(j, key::kSteps, top);
  s.failures = in.integer(j, key::kFailures, top);
  s.failed_attempts = in.integer(j, key::kFailedAttempts, top);
  s.retries = in.integer(j, key::kRetries, top);
  if (const nlohmann::json* f = in.object(j, key::kFallbacks, top)) {
    namespace k = key::fallbacks;
    const std::string where = key::kFallbacks;
    s.fallbacks = SummaryFallbacks{in.plain_integer(*f, k::kPreviousPlan, where),
                                   in.plain_integer(*f, k::kStraightLevel, where),
                                   in.plain_integer(*f, k::kTotal, where)};
  }
  s.warm_steps = in.integer(j, key::kWarmSteps, top);
  s.reroutes = in.integer(j, key::kReroutes, top);
  if (const nlohmann::json* t = in.object(j, key::kSolveTime_ms, top)) {
    namespace k = key::solve_time;
    const std::string where = key::kSolveTime_ms;
    s.solve_time_ms =
        SummarySolveTimes{in.plain_number(*t, k::kMedian, where),
                          in.plain_number(*t, k::kP95, where), in.plain_number(*t, k::kMax, where)};
  }
  s.iterations_median = in.number(j, key::kIterationsMedian, top);
  if (const nlohmann::json* events = in.array(j, key::kEvents, top)) {
    for (std::size_t i = 0; i < events->size(); ++i) {
      const nlohmann::json& e = (*events)[i];
      const std::string at = indexed(key::kEvents, i);
      if (!e.is_object()) throw in.error(at, "expected an object, got " + e.dump());
      s.events.push_back({in.plain_integer(e, key::event::kStep, at),
                          in.plain_number(e, key::event::kTime_s, at),
                          in.plain_text(e, key::event::kEvent, at)});
    }
  }
}

bool exists(const std::string& path) {
  std::error_code missing;
  return std::filesystem::exists(path, missing);
}

}  // namespace

SummaryFile parse_summary(const std::string& text, const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // syntax, and numbers out of range
    throw InputError(path + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw InputError(path + ": expected a JSON object");

  const SummaryReader in(path);
  const std::string top;
  SummaryFile s;
  s.path = path;
  s.iceplan_version = in.text(j, key::kIceplanVersion, top);
  s.scenario = in.text(j, key::kScenario, top);
  s.scenario_file = in.text(j, key::kScenarioFile, top);
  s.objective = in.text(j, key::kObjective, top);
  s.hessian = in.text(j, key::kHessian, top);
  s.command = in.text(j, key::kCommand, top);
  s.status = in.text(j, key::kStatus, top);
  s.solved = in.flag(j, key::kSolved, top);
  s.iterations = in.integer(j, key::kIterations, top);
  s.objective_value = in.number(j, key::kObjectiveValue, top);
  s.max_constraint_violation = in.number(j, key::kMaxConstraintViolation, top);
  s.wall_time_s = in.number(j, key::kWallTime_s, top);
  s.rk4_max_position_deviation_m = in.number(j, key::kRk4MaxPositionDeviation_m, top);
  s.accel_effort_m2ps4 = in.number(j, key::kAccelEffort_m2ps4, top);
  s.bank_effort_rad2 = in.number(j, key::kBankEffort_rad2, top);
  s.path_length_m = in.number(j, key::kPathLength_m, top);
  s.overflight_radius_m = in.number(j, key::kOverflightRadius_m, top);
  if (const nlohmann::json* horizon = in.member(j, key::kHorizon)) {
    s.horizon = read_horizon(in, *horizon);
  }
  s.flown_duration_s = in.number(j, key::kFlownDuration_s, top);
  if (const nlohmann::json* targets = in.member(j, key::kTargets)) {
    if (!targets->is_array()) throw in.error(key::kTargets, "expected an array");
    for (std::size_t i = 0; i < targets->size(); ++i) {
      s.targets.push_back(read_target(in, (*targets)[i], indexed(key::kTargets, i)));
    }
  }
  if (const nlohmann::json* field = in.member(j, key::kField)) {
    s.field = read_field_counts(in, *field);
  }
  if (const nlohmann::json* geo = in.member(j, key::kGeo)) s.geo = read_geo(in, *geo);
  if (const nlohmann::json* zones = in.member(j, key::kZones)) {
    if (!zones->is_array()) throw in.error(key::kZones, "expected an array");
    for (std::size_t i = 0; i < zones->size(); ++i) {
      s.zones.push_back(read_zone(in, (*zones)[i], indexed(key::kZones, i)));
    }
  }
  if (const nlohmann::json* vessel = in.member(j, key::kVessel)) {
    s.vessel = read_vessel(in, *vessel);
  }
  if (const nlohmann::json* recovery = in.member(j, key::kRecovery)) {
    s.recovery = read_recovery(in, *recovery);
  }
  read_shared_objects(in, j, s);
  if (s.is_mpc()) {
    read_mpc_part(in, j, s);
  } else {
    read_solve_part(in, j, s);
  }
  return s;
}

SummaryFile read_summary(const std::string& path) {
  if (!exists(path)) {
    throw InputError("'" + path +
                     "' is missing: the output directory is partial or not iceplan's "
                     "(iceplan solve and iceplan mpc write it)");
  }
  const FileText file = read_regular_file(path, kMaxPlanFileBytes);
  if (!file.ok()) throw InputError("'" + path + "': " + file.problem);
  return parse_summary(file.text, path);
}

SummaryRead read_summary_if_present(const std::string& path) {
  if (!exists(path)) return {};
  try {
    return {read_summary(path), ""};
  } catch (const InputError& e) {
    return {std::nullopt, e.what()};
  }
}

}  // namespace iceplan
