#include "output/summary_json.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>

#include "iceplan/errors.hpp"
#include "iceplan/geo.hpp"
#include "iceplan/route.hpp"
#include "input_file.hpp"

namespace iceplan {

namespace key = summary_key;

namespace {

struct DegreeKeys {
  const char* lat_deg;
  const char* lon_deg;
};

// A position written in metres goes into `object` in degrees too when the scenario is
// geo-referenced: the point of the tangent plane, as the exporters place it.
void add_degrees(nlohmann::json& object, const std::optional<GeoReference>& geo, double north_m,
                 double east_m, const DegreeKeys& keys) {
  if (!geo) return;
  const GeoPoint point = to_geodetic(*geo, {north_m, east_m, 0.0});
  object[keys.lat_deg] = point.latitude_deg;
  object[keys.lon_deg] = point.longitude_deg;
}

}  // namespace

nlohmann::json shared_summary_json(const Scenario& scenario, const SummaryYardstick& yardstick) {
  nlohmann::json j;
  j[key::kIceplanVersion] = ICEPLAN_VERSION;
  j[key::kScenario] = scenario.name;
  j[key::kScenarioFile] = scenario.source_path;
  j[key::kObjective] = to_string(scenario.objective.kind);
  j[key::kWeights] = {{key::weights::kTarget, scenario.objective.weights.target},
                      {key::weights::kAccel, scenario.objective.weights.accel},
                      {key::weights::kBank, scenario.objective.weights.bank}};
  j[key::kHessian] = to_string(scenario.solver.hessian);
  j[key::kHorizon] = {{key::horizon::kSegments, scenario.horizon.segments},
                      {key::horizon::kSegmentLength_s, scenario.horizon.segment_length_s}};
  j[key::kStart] = {{key::start::kNorth_m, scenario.start.north_m},
                    {key::start::kEast_m, scenario.start.east_m},
                    {key::start::kSpeed_mps, scenario.start.speed_mps},
                    {key::start::kHeading_rad, scenario.start.heading_rad}};
  add_degrees(j[key::kStart], scenario.geo, scenario.start.north_m, scenario.start.east_m,
              {key::start::kLat_deg, key::start::kLon_deg});

  j[key::kOverflightRadius_m] = yardstick.overflight_radius_m;
  j[key::kPathLength_m] = yardstick.path_length_m;
  j[key::kAccelEffort_m2ps4] = yardstick.accel_effort;
  j[key::kBankEffort_rad2] = yardstick.bank_effort;
  nlohmann::json targets = nlohmann::json::array();
  for (std::size_t t = 0; t < scenario.targets.size(); ++t) {
    const Target& target = scenario.targets[t];
    const TargetReport& r = yardstick.targets[t];
    nlohmann::json entry = {{key::target::kName, target.name},
                            {key::target::kNorth_m, target.north_m},
                            {key::target::kEast_m, target.east_m},
                            {key::target::kDriftNorth_mps, target.drift_north_mps},
                            {key::target::kDriftEast_mps, target.drift_east_mps},
                            {key::target::kMinDistance_m, r.min_distance_m},
                            {key::target::kMinDistanceTime_s, r.min_distance_t_s},
                            {key::target::kOverflights, r.overflights},
                            {key::target::kUncertaintyIntegral, r.uncertainty_integral},
                            {key::target::kUncertaintyFinal, r.uncertainty_final},
                            {key::target::kFlownMinDistance_m, r.flown_min_distance_m},
                            {key::target::kSensorFootprint_m, r.sensor_footprint_m},
                            {key::target::kObserved, r.observed}};
    add_degrees(entry, scenario.geo, target.north_m, target.east_m,
                {key::target::kLat_deg, key::target::kLon_deg});
    targets.push_back(std::move(entry));
  }
  j[key::kTargets] = targets;
  const FieldCounts counts = field_counts(yardstick.targets);
  j[key::kField] = {{key::field::kTargets, scenario.targets.size()},
                    {key::field::kObserved, counts.observed},
                    {key::field::kOverflown, counts.overflown},
                    {key::field::kUncertaintyIntegral, counts.uncertainty_integral}};

  j[key::kWind] = {{key::wind::kNorth_mps, scenario.wind.north_mps},
                   {key::wind::kEast_mps, scenario.wind.east_mps}};
  j[key::kPlanner] = {
      {key::planner::kTargets,
       scenario.planner.targets_constant_velocity ? "constant_velocity" : "stationary"},
      {key::planner::kWind, scenario.planner.wind_known ? "known" : "none"}};
  if (scenario.geo) {
    j[key::kGeo] = {{key::geo::kOriginLat_deg, scenario.geo->origin_lat_deg},
                    {key::geo::kOriginLon_deg, scenario.geo->origin_lon_deg},
                    {key::geo::kOriginAlt_m, scenario.geo->origin_alt_m},
                    {key::geo::kAltitude_m, scenario.geo->altitude_m}};
  }
  if (!scenario.zones.empty()) {
    nlohmann::json zones = nlohmann::json::array();
    for (std::size_t z = 0; z < scenario.zones.size(); ++z) {
      const Zone& zone = scenario.zones[z];
      const ZoneReport& r = yardstick.zones[z];
      const double violation_m = r.violated ? -r.min_clearance_m : 0.0;
      nlohmann::json entry = {
          {key::zone::kName, zone.name},
          {key::zone::kKind, to_string(zone.kind)},
          {key::zone::kCentre,
           zone.centred_on_vessel ? key::zone::kCentreVessel : key::zone::kCentreFixed},
          {key::zone::kNorth_m, zone.north_m},
          {key::zone::kEast_m, zone.east_m},
          {key::zone::kRadius_m, zone.radius_m},
          {key::zone::kMargin_m, zone.margin_m},
          {key::zone::kDriftNorth_mps, zone.drift_north_mps},
          {key::zone::kDriftEast_mps, zone.drift_east_mps},
          {key::zone::kMinClearance_m, r.min_clearance_m},
          {key::zone::kMinClearanceTime_s, r.min_clearance_t_s},
          {key::zone::kViolated, r.violated},
          {key::zone::kViolation_m, violation_m},
          {key::zone::kViolationTime_s,
           r.violated ? nlohmann::json(r.min_clearance_t_s) : nlohmann::json(nullptr)},
          {key::zone::kPlannedMinClearance_m, r.planned_min_clearance_m}};
      add_degrees(entry, scenario.geo, zone.north_m, zone.east_m,
                  {key::zone::kLat_deg, key::zone::kLon_deg});
      zones.push_back(std::move(entry));
    }
    j[key::kZones] = zones;
  }
  if (scenario.vessel) {
    j[key::kVessel] = {{key::vessel::kNorth_m, scenario.vessel->north_m},
                       {key::vessel::kEast_m, scenario.vessel->east_m},
                       {key::vessel::kSpeed_mps, scenario.vessel->speed_mps},
                       {key::vessel::kCourse_rad, scenario.vessel->course_rad}};
    add_degrees(j[key::kVessel], scenario.geo, scenario.vessel->north_m, scenario.vessel->east_m,
                {key::vessel::kLat_deg, key::vessel::kLon_deg});
  }
  if (scenario.recovery && scenario.vessel) {
    const double north_m = scenario.vessel->north_at(yardstick.end_time_s);
    const double east_m = scenario.vessel->east_at(yardstick.end_time_s);
    j[key::kRecovery] = {
        {key::recovery::kRadius_m, scenario.recovery->radius_m},
        {key::recovery::kAtEnd, true},
        {key::recovery::kNorth_m, north_m},
        {key::recovery::kEast_m, east_m},
        {key::recovery::kFinalDistance_m, yardstick.final_vessel_distance_m
                                              ? nlohmann::json(*yardstick.final_vessel_distance_m)
                                              : nlohmann::json(nullptr)}};
    add_degrees(j[key::kRecovery], scenario.geo, north_m, east_m,
                {key::recovery::kLat_deg, key::recovery::kLon_deg});
    if (scenario.recovery->heading_rad) {
      nlohmann::json& r = j[key::kRecovery];
      r[key::recovery::kHeading_rad] = *scenario.recovery->heading_rad;
      r[key::recovery::kHeadingTolerance_rad] = scenario.recovery->heading_tolerance_rad;
      r[key::recovery::kFinalHeadingError_rad] =
          yardstick.final_heading_error_rad ? nlohmann::json(*yardstick.final_heading_error_rad)
                                            : nlohmann::json(nullptr);
    }
  }
  return j;
}

nlohmann::json solve_summary_json(const Scenario& scenario, const Solution& solution,
                                  const PlanReport& report) {
  const SolveSummary& s = solution.summary;
  nlohmann::json j = shared_summary_json(
      scenario, {report.overflight_radius_m, report.path_length_m, report.accel_effort,
                 report.bank_effort, report.targets, report.zones, report.final_vessel_distance_m,
                 report.final_heading_error_rad, solution.time_s(solution.num_nodes() - 1)});
  j[key::kInitialGuess] = to_string(scenario.initial_guess);
  j[key::kStatus] = s.status;
  j[key::kStatusMessage] = s.status_message;
  j[key::kSolved] = s.solved;
  j[key::kIterations] = s.iterations;
  j[key::kObjectiveValue] = s.objective_value;
  j[key::kMaxConstraintViolation] = s.max_constraint_violation;
  j[key::kWallTime_s] = s.wall_time_s;
  j[key::kIpoptCpuTime_s] = s.ipopt_cpu_time_s;
  j[key::kFunctionEvaluationCpuTime_s] = s.function_evaluation_cpu_time_s;
  j[key::kEvaluationWallTime_s] = s.evaluation_wall_time_s;
  j[key::kNumVariables] = s.num_variables;
  j[key::kNumConstraints] = s.num_constraints;
  j[key::kJacobianNonzeros] = s.jacobian_nonzeros;
  j[key::kHessianNonzeros] = s.hessian_nonzeros;
  j[key::kLinearSolver] = {{key::kLinearSolverName, s.linear_solver},
                           {key::kStructuredFactorizations, s.structured_factorizations},
                           {key::kMumpsFactorizations, s.mumps_factorizations},
                           {key::kFactorizationWallTime_s, s.factorization_wall_time_s},
                           {key::kLinearSolveWallTime_s, s.linear_solve_wall_time_s},
                           {key::kFellBackToMumps, s.linear_solver_fell_back},
                           {key::kFallbackAfterFactorizations, s.fallback_after_factorizations},
                           {key::kFallbackReason, s.fallback_reason}};
  if (s.coarse_solve) {
    const CoarseSolve& c = *s.coarse_solve;
    j[key::kCoarseToFine] = {{key::kCoarseSegments, c.segments},
                             {key::kCoarseStatus, c.status},
                             {key::kCoarseIterations, c.iterations},
                             {key::kFineIterations, c.fine_iterations},
                             {key::kCoarseFactorizations, c.factorizations},
                             {key::kCoarseWallTime_s, c.wall_time_s},
                             {key::kFineStartedFromCoarse, c.fine_started_from_coarse}};
  }
  j[key::kHorizon][key::horizon::kMesh] =
      to_string(solution.mesh.is_uniform() ? MeshKind::kUniform : MeshKind::kRefined);
  if (!solution.mesh.is_uniform()) j[key::kHorizon][key::horizon::kNodes] = solution.num_nodes();
  if (s.mesh_refinement) {
    namespace mr = key::mesh_refinement;
    const MeshRefinement& m = *s.mesh_refinement;
    nlohmann::json passes = nlohmann::json::array();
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
                      {mr::kReturnedPass, m.returned_pass},       {mr::kPasses, passes}};
  }
  if (s.target_windows) {
    namespace tw = key::target_windows;
    const TargetWindowsRecord& w = *s.target_windows;
    nlohmann::json windows = nlohmann::json::array();
    for (std::size_t t = 0; t < w.spans_s.size() && t < scenario.targets.size(); ++t) {
      windows.push_back({{tw::kTarget, scenario.targets[t].name},
                         {tw::kFrom_s, w.spans_s[t].from_s},
                         {tw::kTo_s, w.spans_s[t].to_s}});
    }
    j[tw::kObject] = {{tw::kWindows, windows},
                      {tw::kWidenings, w.widenings},
                      {tw::kMeanTargetsPerNode, w.mean_targets_per_node},
                      {tw::kMaxTargetsPerNode, w.max_targets_per_node}};
  }
  j[key::kRk4MaxPositionDeviation_m] = report.rk4_max_position_deviation_m;
  if (solution.route) {
    const Route& r = *solution.route;
    nlohmann::json visits = nlohmann::json::array(), skipped = nlohmann::json::array();
    for (const RouteVisit& v : r.visits) {
      visits.push_back(
          {{key::route::kName, scenario.targets[static_cast<std::size_t>(v.target)].name},
           {key::route::kTime_s, v.time_s},
           {key::target::kNorth_m, v.north_m},
           {key::target::kEast_m, v.east_m}});
    }
    for (const RouteSkip& skip : r.skipped) {
      skipped.push_back(
          {{key::route::kName, scenario.targets[static_cast<std::size_t>(skip.target)].name},
           {key::route::kWhy, to_string(skip.why)}});
    }
    j[key::kRoute] = {{key::route::kCruiseAirspeed_mps, r.cruise_airspeed_mps},
                      {key::route::kTurnRadius_m, r.turn_radius_m},
                      {key::route::kTourLength_m, r.tour_length_m},
                      {key::route::kTourTime_s, r.tour_time_s},
                      {key::route::kLengthLowerBound_m, r.length_lower_bound_m},
                      {key::route::kGapToBound, r.gap_to_bound()},
                      {key::route::kReturnsToVessel, r.returns_to_vessel},
                      {key::route::kReachableAlone, r.reachable_alone},
                      {key::route::kEstimatedUncertaintyIntegral, r.estimated_uncertainty_integral},
                      {key::route::kPlanningTime_s, r.planning_time_s},
                      {key::route::kVisits, visits},
                      {key::route::kSkipped, skipped}};
    j[key::kField][key::field::kRouteVisits] = r.visits.size();
  }
  if (report.route_start_uncertainty_integral) {
    j[key::kField][key::field::kRouteStartUncertaintyIntegral] =
        *report.route_start_uncertainty_integral;
  }
  return j;
}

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

  InputError error(const std::string& where, const std::string& what) const {
    return InputError(file_ + ": " + (where.empty() ? "" : where + ": ") + what);
  }

 private:
  static std::string path(const std::string& where, const char* name) {
    return where.empty() ? name : where + "." + name;
  }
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

SummaryTarget read_target(const SummaryReader& in, const nlohmann::json& entry,
                          const std::string& where) {
  const nlohmann::json* name = entry.is_object() ? in.member(entry, key::target::kName) : nullptr;
  if (name == nullptr || !name->is_string()) {
    throw in.error(where, "expected an object with a name");
  }
  SummaryTarget t;
  t.name = name->get<std::string>();
  t.north_m = in.required_number(entry, key::target::kNorth_m, where);
  t.east_m = in.required_number(entry, key::target::kEast_m, where);
  t.drift_north_mps = in.number(entry, key::target::kDriftNorth_mps, where).value_or(0.0);
  t.drift_east_mps = in.number(entry, key::target::kDriftEast_mps, where).value_or(0.0);
  t.min_distance_m = in.number(entry, key::target::kMinDistance_m, where);
  t.min_distance_t_s = in.number(entry, key::target::kMinDistanceTime_s, where);
  t.overflights = in.integer(entry, key::target::kOverflights, where);
  t.uncertainty_integral = in.number(entry, key::target::kUncertaintyIntegral, where);
  t.uncertainty_final = in.number(entry, key::target::kUncertaintyFinal, where);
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
  z.min_clearance_m = in.number(entry, zone::kMinClearance_m, where);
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
  const std::string where = key::kVessel;
  if (!object.is_object()) throw in.error(where, "expected an object, got " + object.dump());
  SummaryVessel v;
  v.north_m = in.required_number(object, key::vessel::kNorth_m, where);
  v.east_m = in.required_number(object, key::vessel::kEast_m, where);
  v.speed_mps = in.required_number_where(object, key::vessel::kSpeed_mps, where, is_not_negative,
                                         "a speed in m/s >= 0");
  v.course_rad = in.required_number(object, key::vessel::kCourse_rad, where);
  return v;
}

SummaryRecovery read_recovery(const SummaryReader& in, const nlohmann::json& object) {
  const std::string where = key::kRecovery;
  if (!object.is_object()) throw in.error(where, "expected an object, got " + object.dump());
  SummaryRecovery r;
  r.radius_m = in.required_number_where(object, key::recovery::kRadius_m, where, is_positive,
                                        "a radius in metres > 0");
  r.at_end = in.flag(object, key::recovery::kAtEnd, where);
  r.north_m = in.required_number(object, key::recovery::kNorth_m, where);
  r.east_m = in.required_number(object, key::recovery::kEast_m, where);
  r.final_distance_m = in.number(object, key::recovery::kFinalDistance_m, where);
  r.heading_rad = in.number(object, key::recovery::kHeading_rad, where);
  r.final_heading_error_rad = in.number(object, key::recovery::kFinalHeadingError_rad, where);
  return r;
}

}  // namespace

std::string summary_with_starts(const std::string& summary_text,
                                const std::vector<StartOutcome>& starts, int kept, int jobs,
                                double wall_time_s) {
  nlohmann::json j = nlohmann::json::parse(summary_text);
  nlohmann::json runs = nlohmann::json::array();
  for (const StartOutcome& start : starts) {
    const auto or_null = [](const auto& optional) {
      return optional ? nlohmann::json(*optional) : nlohmann::json();
    };
    runs.push_back(nlohmann::json{
        {key::kIndex, start.index},
        {key::kInitialGuess, start.initial_guess},
        {key::kHeadingChange_rad, start.heading_change_rad},
        {key::kExitCode, start.exit_code},
        {key::kSignal, start.signal.empty() ? nlohmann::json() : nlohmann::json(start.signal)},
        {key::kStatus, or_null(start.status)},
        {key::kIterations, or_null(start.iterations)},
        {key::kObjectiveValue, or_null(start.objective_value)},
        {key::kWallTime_s, start.wall_time_s},
        {key::kPassed, start.passed}});
  }
  j[key::kStarts] = {{key::kCount, starts.size()},
                     {key::kJobs, jobs},
                     {key::kKept, kept},
                     {key::kWallTime_s, wall_time_s},
                     {key::kRuns, runs}};
  return j.dump(2) + "\n";
}

namespace {

bool exists(const std::string& path) {
  std::error_code missing;
  return std::filesystem::exists(path, missing);
}

SummaryFieldCounts read_field_counts(const SummaryReader& in, const nlohmann::json& object) {
  const std::string where = key::kField;
  if (!object.is_object()) throw in.error(where, "expected an object, got " + object.dump());
  return {in.integer(object, key::field::kObserved, where),
          in.integer(object, key::field::kRouteVisits, where)};
}

// The summary.json at `path`, which exists.
SummaryFile read_existing_summary(const std::string& path) {
  const FileText file = read_regular_file(path, kMaxPlanFileBytes);
  if (!file.ok()) throw InputError("'" + path + "': " + file.problem);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(file.text);
  } catch (const nlohmann::json::exception& e) {  // syntax, and numbers out of range
    throw InputError(path + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw InputError(path + ": expected a JSON object");

  const SummaryReader in(path);
  const std::string top;
  SummaryFile s;
  s.path = path;
  s.command = in.text(j, key::kCommand, top);
  s.scenario = in.text(j, key::kScenario, top);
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
      s.targets.push_back(read_target(in, (*targets)[i],
                                      std::string(key::kTargets) + "[" + std::to_string(i) + "]"));
    }
  }
  if (const nlohmann::json* field = in.member(j, key::kField)) {
    s.field = read_field_counts(in, *field);
  }
  if (const nlohmann::json* geo = in.member(j, key::kGeo)) s.geo = read_geo(in, *geo);
  if (const nlohmann::json* zones = in.member(j, key::kZones)) {
    if (!zones->is_array()) throw in.error(key::kZones, "expected an array");
    for (std::size_t i = 0; i < zones->size(); ++i) {
      s.zones.push_back(
          read_zone(in, (*zones)[i], std::string(key::kZones) + "[" + std::to_string(i) + "]"));
    }
  }
  if (const nlohmann::json* vessel = in.member(j, key::kVessel)) {
    s.vessel = read_vessel(in, *vessel);
  }
  if (const nlohmann::json* recovery = in.member(j, key::kRecovery)) {
    s.recovery = read_recovery(in, *recovery);
  }
  return s;
}

}  // namespace

SummaryFile read_summary(const std::string& path) {
  if (!exists(path)) {
    throw InputError("'" + path +
                     "' is missing: the output directory is partial or not iceplan's "
                     "(iceplan solve and iceplan mpc write it)");
  }
  return read_existing_summary(path);
}

SummaryRead read_summary_if_present(const std::string& path) {
  if (!exists(path)) return {};
  try {
    return {read_existing_summary(path), ""};
  } catch (const InputError& e) {
    return {std::nullopt, e.what()};
  }
}

}  // namespace iceplan
