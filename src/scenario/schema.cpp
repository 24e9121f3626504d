// The scenario schema: the allowed keys of every section, one reader per section, and the
// spellings of the enums a scenario names. Each reader opens its map with the complete list of
// allowed keys (so unknown keys are caught before any value is read) and then reads every key
// with its type and default. What the values may be (ranges, and how they depend on each other)
// is validate.cpp's, which the loader runs on what is read here.
#include "scenario/schema.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <variant>
#include <vector>

#include "scenario/geojson_targets.hpp"
#include "scenario/position.hpp"

namespace iceplan {
namespace {

// A grid expands into rows * cols targets, each with its own NLP states: a typo such as
// `rows: 10000` should be a clear error, not an out-of-memory solve.
constexpr long long kMaxGridTargets = 10000;

constexpr Spelling<ObjectiveKind> kObjectiveKinds[] = {
    {"quadratic", ObjectiveKind::kQuadratic},
    {"norm", ObjectiveKind::kNorm},
    {"exponential", ObjectiveKind::kExponential},
    {"uncertainty", ObjectiveKind::kUncertainty},
};
constexpr Spelling<HessianMode> kHessianModes[] = {
    {"exact", HessianMode::kExact},
    {"bfgs", HessianMode::kLimitedMemory},
};
constexpr Spelling<LinearSolverKind> kLinearSolvers[] = {
    {"structured", LinearSolverKind::kStructured},
    {"mumps", LinearSolverKind::kMumps},
};
constexpr Spelling<InitialGuessKind> kInitialGuesses[] = {
    {"straight", InitialGuessKind::kStraight},
    {"collocation", InitialGuessKind::kCollocation},
    {"route", InitialGuessKind::kRoute},
};
constexpr Spelling<MeshKind> kMeshKinds[] = {
    {"uniform", MeshKind::kUniform},
    {"refined", MeshKind::kRefined},
};
constexpr Spelling<NlpScaling> kNlpScalings[] = {
    {"none", NlpScaling::kNone},
    {"layout", NlpScaling::kLayout},
};
// planner.targets / planner.wind map onto PlannerModel's flags.
constexpr Spelling<bool> kPlannerTargetModels[] = {
    {"stationary", false},
    {"constant_velocity", true},
};
constexpr Spelling<bool> kPlannerWindModels[] = {
    {"none", false},
    {"known", true},
};

template <std::size_t N, std::size_t M>
constexpr std::array<std::string_view, N + M> concat(const std::array<std::string_view, N>& a,
                                                     const std::array<std::string_view, M>& b) {
  std::array<std::string_view, N + M> out{};
  std::copy(a.begin(), a.end(), out.begin());
  std::copy(b.begin(), b.end(), out.begin() + N);
  return out;
}

constexpr std::array<std::string_view, 19> kTopKeys = {
    "name",          "horizon",      "uav",         "uavs",      "separation_m",
    "targets",       "targets_from", "uncertainty", "objective", "solver",
    "initial_guess", "output",       "wind",        "planner",   "geo",
    "mpc",           "zones",        "vessel",      "recovery"};
constexpr std::array<std::string_view, 5> kHorizonKeys = {
    "segments", "segment_length_s", "mesh", "max_deviation_m", "max_refinement_passes"};
constexpr std::array<std::string_view, 2> kUavKeys = {"start", "bounds"};
// A `uavs:` entry: a `uav:` with a name.
constexpr auto kTeamUavKeys = concat(std::array<std::string_view, 1>{"name"}, kUavKeys);
constexpr auto kStartKeys =
    concat(kPositionKeys.all(), std::array<std::string_view, 2>{"speed_mps", "heading_rad"});
constexpr std::array<std::string_view, 3> kBoundsKeys = {"speed_mps", "accel_mps2", "bank_deg"};

// The `uncertainty:` keys, which every target and grid may also override.
struct UncertaintyField {
  std::string_view key;
  double UncertaintyModel::*member;
};
constexpr std::array<UncertaintyField, 5> kUncertaintyFields = {{
    {"alpha", &UncertaintyModel::alpha},
    {"b", &UncertaintyModel::b},
    {"k", &UncertaintyModel::k},
    {"gamma", &UncertaintyModel::gamma},
    {"initial", &UncertaintyModel::initial},
}};
constexpr std::array<std::string_view, kUncertaintyFields.size()> kUncertaintyKeys = [] {
  std::array<std::string_view, kUncertaintyFields.size()> keys{};
  for (std::size_t i = 0; i < keys.size(); ++i) keys[i] = kUncertaintyFields[i].key;
  return keys;
}();
constexpr auto kPerTargetKeys =
    concat(std::array<std::string_view, 3>{"drift_north_mps", "drift_east_mps", "exponential_k"},
           kUncertaintyKeys);
// "grid" is listed so that a misspelt grid entry gets a suggestion; read_targets() handles it.
constexpr auto kTargetKeys = concat(
    concat(std::array<std::string_view, 2>{"name", "grid"}, kPositionKeys.all()), kPerTargetKeys);
constexpr auto kGridKeys =
    concat(concat(kGridOriginKeys.all(),
                  std::array<std::string_view, 4>{"rows", "cols", "spacing_m", "name_prefix"}),
           kPerTargetKeys);
// targets_from: FILE, or the map form with the property that names each feature.
constexpr std::array<std::string_view, 2> kTargetsFromKeys = {"file", "name_property"};

constexpr std::array<std::string_view, 6> kObjectiveKeys = {
    "kind", "weights", "exponential_k", "weights_by_kind", "min_bank_share", "observe_routed"};
constexpr std::array<std::string_view, 3> kWeightKeys = {"target", "accel", "bank"};
constexpr std::array<std::string_view, 11> kSolverKeys = {
    "hessian",        "linear_solver", "tol",
    "max_iter",       "max_memory_mb", "scaling",
    "coarse_to_fine", "starts",        "uncertainty_nonnegative",
    "target_windows", "ipopt"};
constexpr std::array<std::string_view, 2> kWindKeys = {"north_mps", "east_mps"};
constexpr std::array<std::string_view, 2> kPlannerKeys = {"targets", "wind"};
constexpr std::array<std::string_view, 5> kGeoKeys = {
    "origin_lat_deg", "origin_lon_deg", "origin_alt_m", "altitude_m", "uav_altitudes_m"};
constexpr std::array<std::string_view, 9> kMpcKeys = {
    "duration_s",     "replan_every_s",           "target_update_every_s",        "warm_start",
    "max_cpu_time_s", "inject_failures_at_steps", "inject_uav_failures_at_steps", "reports",
    "reroute"};
constexpr std::array<std::string_view, 2> kReportKeys = {"target", "at_s"};

constexpr auto kZoneKeys = concat(
    concat(std::array<std::string_view, 3>{"name", "kind", "centre"}, kPositionKeys.all()),
    std::array<std::string_view, 4>{"radius_m", "margin_m", "drift_north_mps", "drift_east_mps"});
constexpr auto kVesselKeys =
    concat(kPositionKeys.all(), std::array<std::string_view, 2>{"speed_mps", "course_rad"});
constexpr std::array<std::string_view, 4> kRecoveryKeys = {"radius_m", "at_end", "heading_rad",
                                                           "heading_tolerance_rad"};

constexpr Spelling<ZoneKind> kZoneKinds[] = {
    {"keep_out", ZoneKind::kKeepOut},
    {"keep_in", ZoneKind::kKeepIn},
};
// A zone's `centre:`: its own position (and drift), or the vessel's position and motion.
constexpr Spelling<bool> kZoneCentres[] = {
    {"fixed", false},
    {"vessel", true},
};

double degrees_to_radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

Horizon read_horizon(const Value& value) {
  const Map map = value.required_map(kHorizonKeys);
  Horizon horizon;
  horizon.segments = map["segments"].integer(kAnyNumber);
  horizon.segment_length_s = map["segment_length_s"].number();
  horizon.mesh = map["mesh"].choice_or(MeshKind::kRefined, kMeshKinds);
  horizon.max_deviation_m = map["max_deviation_m"].number_or(horizon.max_deviation_m);
  horizon.max_refinement_passes =
      map["max_refinement_passes"].integer_or(horizon.max_refinement_passes, kAnyNumber);
  return horizon;
}

// [lower, upper]; nullopt when absent.
std::optional<std::pair<double, double>> read_interval(const Value& value) {
  if (!value.present()) return std::nullopt;
  const std::string what = "a list [lower, upper] of two numbers";
  const std::vector<Value> ends = value.list(what);
  if (ends.size() != 2) {
    if (!value.node().IsSequence()) value.fail_expected(what);
    value.fail("expected " + what + ", got a list of " + count_of(ends.size(), "element"));
  }
  return std::make_pair(ends[0].number(), ends[1].number());
}

// `uav.start` and a `uavs:` entry's `start`.
UavState read_start(const Value& value, const std::optional<GeoReference>& geo) {
  const Map start = value.required_map(kStartKeys);
  const PlanePosition position = read_position(start, geo);
  UavState state;
  state.north_m = position.north_m;
  state.east_m = position.east_m;
  state.speed_mps = start["speed_mps"].number();
  state.heading_rad = start["heading_rad"].number();
  return state;
}

// `uav.bounds` and a `uavs:` entry's `bounds`: Table 3.1 where absent.
UavBounds read_bounds(const Value& value) {
  const Map bounds = value.map(kBoundsKeys);
  UavBounds b;
  if (const auto speed = read_interval(bounds["speed_mps"])) {
    std::tie(b.speed_min_mps, b.speed_max_mps) = *speed;
  }
  if (const auto accel = read_interval(bounds["accel_mps2"])) {
    std::tie(b.accel_min_mps2, b.accel_max_mps2) = *accel;
  }
  if (const auto bank = read_interval(bounds["bank_deg"])) {
    b.bank_min_rad = degrees_to_radians(bank->first);
    b.bank_max_rad = degrees_to_radians(bank->second);
  }
  return b;
}

void read_uav(const Value& value, Scenario& scenario) {
  const Map uav = value.required_map(kUavKeys);
  scenario.start = read_start(uav["start"], scenario.geo);
  scenario.bounds = read_bounds(uav["bounds"]);
}

// `uavs:`, each entry a named `uav:`; how many is validate()'s (2 .. kMaxTeamUavs).
std::vector<TeamUav> read_team(const Value& value, const std::optional<GeoReference>& geo) {
  const std::vector<Value> entries = value.list("a list of UAVs {name, start, bounds}");
  if (entries.empty()) {
    value.fail("expected a list of 2 to " + std::to_string(kMaxTeamUavs) +
               " UAVs {name, start, bounds}, got " + value.got());
  }
  std::vector<TeamUav> team;
  std::map<std::string, std::string> first_use;  // name -> where it was given
  for (const Value& entry : entries) {
    const Map map = entry.required_map(kTeamUavKeys);
    TeamUav uav;
    uav.name = map["name"].name();
    if (const auto [it, inserted] = first_use.emplace(uav.name, map["name"].path()); !inserted) {
      map["name"].fail("expected unique UAV names, got " + quote(uav.name) + " again (first at " +
                       it->second + ")");
    }
    uav.start = read_start(map["start"], geo);
    uav.bounds = read_bounds(map["bounds"]);
    team.push_back(std::move(uav));
  }
  return team;
}

// `uav:` or `uavs:`, exactly one; with a team, `start` and `bounds` are its first UAV's. A null
// one is not given (so that --set uav=null --set uavs=[...] turns a file into a team).
void read_uavs(const Map& top, Scenario& scenario) {
  const auto given = [&](std::string_view key) {
    return top.has(key) && !top[key].node().IsNull();
  };
  if (given("uav") && given("uavs")) {
    top["uavs"].fail_at_key("expected either uav: or uavs:, not both");
  }
  if (!given("uav") && !given("uavs")) {
    top[top.has("uavs") ? "uavs" : "uav"].fail("expected uav: (one UAV) or uavs: (a list of 2 to " +
                                               std::to_string(kMaxTeamUavs) + ")");
  }
  if (given("uav")) {
    read_uav(top["uav"], scenario);
    return;
  }
  scenario.team = read_team(top["uavs"], scenario.geo);
  scenario.start = scenario.team.front().start;
  scenario.bounds = scenario.team.front().bounds;
}

// `separation_m` and `geo.uav_altitudes_m`, which only a team (`uavs:`) has.
void read_team_options(const Map& top, Scenario& scenario) {
  if (const Value separation = top["separation_m"]; separation.present()) {
    if (scenario.team.empty()) {
      separation.fail_at_key(
          "separation_m needs uavs: (the least distance between two UAVs of a team; uav: flies "
          "one)");
    }
    scenario.separation_m = separation.number();
  }
  if (!top["geo"].present()) return;
  const Value altitudes = top["geo"].map(kGeoKeys)["uav_altitudes_m"];
  if (!altitudes.present()) return;
  if (scenario.team.empty()) {
    altitudes.fail_at_key("geo.uav_altitudes_m needs uavs: (uav: flies at geo.altitude_m)");
  }
  std::vector<std::string> names;
  for (const TeamUav& uav : scenario.team) names.push_back(uav.name);
  const Map by_name = altitudes.free_map("a map of the names of uavs: to altitudes");
  for (const auto& [name, altitude] : by_name.entries()) {
    const std::string& wanted = name;  // clang 14 captures no structured binding
    const auto uav = std::find_if(scenario.team.begin(), scenario.team.end(),
                                  [&](const TeamUav& u) { return u.name == wanted; });
    if (uav == scenario.team.end()) {
      altitude.fail_at_key("expected the name of a UAV of uavs: (" + join(names, ", ") + "), got " +
                           quote(name));
    }
    uav->altitude_m = altitude.number();
  }
}

void read_uncertainty_fields(const Map& map, UncertaintyModel& model) {
  for (const UncertaintyField& field : kUncertaintyFields) {
    model.*field.member = map[field.key].number_or(model.*field.member);
  }
}

Weights read_weights(const Value& value) {
  const Map weights = value.required_map(kWeightKeys);
  Weights result;
  result.target = weights["target"].number();
  result.accel = weights["accel"].number();
  result.bank = weights["bank"].number();
  return result;
}

void read_objective(const Value& value, Scenario& scenario) {
  const Map map = value.required_map(kObjectiveKeys);
  scenario.objective.kind = map["kind"].choice(kObjectiveKinds);
  scenario.objective.weights = read_weights(map["weights"]);
  const Map by_kind = map["weights_by_kind"].map(spellings(kObjectiveKinds));
  for (const Spelling<ObjectiveKind>& kind : kObjectiveKinds) {
    if (by_kind.has(kind.text)) {
      scenario.objective.weights_by_kind[kind.value] = read_weights(by_kind[kind.text]);
    }
  }
  scenario.exponential_k = map["exponential_k"].number_or(scenario.exponential_k);
}

// The keys a target and a grid share, read over the scenario-wide values in `base`.
Target read_target_options(const Map& map, const Target& base) {
  Target target = base;
  target.drift_north_mps = map["drift_north_mps"].number_or(target.drift_north_mps);
  target.drift_east_mps = map["drift_east_mps"].number_or(target.drift_east_mps);
  read_uncertainty_fields(map, target.uncertainty);
  target.exponential_k = map["exponential_k"].number_or(target.exponential_k);
  return target;
}

// `first_use`: target name -> where it was defined, shared with targets_from (names are unique
// across both). `entries` gains, for each target, the key path of the entry it was read from.
std::vector<Target> read_targets(const Value& value, const Target& base,
                                 const std::optional<GeoReference>& geo,
                                 std::map<std::string, std::string>& first_use,
                                 std::vector<std::string>& entries) {
  std::vector<Target> targets;
  auto add = [&](Target target, const Value& where, const Value& entry) {
    const auto [it, inserted] = first_use.emplace(target.name, where.path());
    if (!inserted) {
      where.fail("expected unique target names, got " + quote(target.name) + " again (first at " +
                 it->second + ")");
    }
    targets.push_back(std::move(target));
    entries.push_back(entry.path());
  };

  for (const Value& entry : value.list("a list of targets")) {
    const Map map = entry.map(kTargetKeys);
    if (!map.has("grid")) {
      const std::string name = map["name"].name();
      const PlanePosition position = read_position(map, geo);
      Target target = read_target_options(map, base);
      target.name = name;
      target.north_m = position.north_m;
      target.east_m = position.east_m;
      add(std::move(target), map["name"], entry);
      continue;
    }

    for (const auto& [key, other] : map.entries()) {
      if (key != "grid") other.fail("unexpected key beside 'grid': a grid's keys go inside grid:");
    }
    const Value grid_value = map["grid"];
    const Map grid = grid_value.required_map(kGridKeys);
    const PlanePosition origin = read_position(grid, geo, kGridOriginKeys);
    const int rows = grid["rows"].integer(kPositive);
    const int cols = grid["cols"].integer(kPositive);
    const double spacing_m = grid["spacing_m"].number(kPositive);
    const std::string prefix =
        grid["name_prefix"].present() ? grid["name_prefix"].name(true) : "grid";
    if (static_cast<long long>(rows) * cols > kMaxGridTargets) {
      grid_value.fail("expected at most " + std::to_string(kMaxGridTargets) +
                      " targets (rows * cols), got " + std::to_string(rows) + " * " +
                      std::to_string(cols));
    }
    const Target prototype = read_target_options(grid, base);
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        Target target = prototype;
        target.name = prefix + std::to_string(r) + "_" + std::to_string(c);
        target.north_m = origin.north_m + r * spacing_m;
        target.east_m = origin.east_m + c * spacing_m;
        add(std::move(target), grid_value, grid_value);
      }
    }
  }
  return targets;
}

// `targets_from: FILE` or `{file: FILE, name_property: P}`: the targets of a GeoJSON file, FILE
// relative to the scenario file's directory (also when --set gives it: overrides read as if
// written in the file).
std::vector<Target> read_targets_from(const Value& value, const Target& base,
                                      const std::optional<GeoReference>& geo,
                                      std::map<std::string, std::string>& first_use) {
  const bool map_form = value.node().IsMap();
  Value file = value;
  GeoJsonSource source;
  if (map_form) {
    const Map map = value.map(kTargetsFromKeys);
    file = map["file"];
    source.name_property = map["name_property"].text_or(source.name_property, "a property name");
  }
  const std::string name = file.text(map_form ? "a GeoJSON file name"
                                              : "a GeoJSON file name, or a map with keys " +
                                                    join(kTargetsFromKeys, ", "));
  if (!geo) {
    value.fail(
        "targets_from needs a geo: origin to place the GeoJSON's latitudes and longitudes: add "
        "geo: {origin_lat_deg: ..., origin_lon_deg: ...}");
  }
  const std::filesystem::path scenario_dir =
      std::filesystem::path(value.provenance().file()).parent_path();
  source.path = (scenario_dir / std::filesystem::path(name)).lexically_normal().string();
  std::string text;
  try {
    text = read_input_file(source.path);
  } catch (const ScenarioError& error) {
    file.fail("cannot read " + quote(source.path) + ": " + error.expected());
  }
  return read_geojson_targets(text, source, *geo, base, first_use);
}

// Ipopt has string, integer and numeric options; the YAML type says which one is meant.
std::variant<std::string, int, double> read_ipopt_value(const Value& value) {
  if (!value.node().IsScalar()) {
    value.fail_expected("a single option value (a string, an integer or a number)");
  }
  const ScalarValue scalar = classify(value.node());
  switch (scalar.kind) {
    case ScalarKind::kInt:
      if (scalar.integer < std::numeric_limits<int>::min() ||
          scalar.integer > std::numeric_limits<int>::max()) {
        value.fail_expected("an integer option within the range of int");
      }
      return static_cast<int>(scalar.integer);
    case ScalarKind::kFloat:
      if (!std::isfinite(scalar.number)) value.fail_expected("a finite number");
      return scalar.number;
    case ScalarKind::kBool:  // Ipopt's yes/no options
      return std::string(scalar.boolean ? "yes" : "no");
    case ScalarKind::kNull:
    case ScalarKind::kString:
      break;
  }
  return value.node().Scalar();
}

SolverSettings read_solver(const Value& value) {
  const Map map = value.map(kSolverKeys);
  SolverSettings solver;
  solver.hessian = map["hessian"].choice_or(solver.hessian, kHessianModes);
  solver.linear_solver = map["linear_solver"].choice_or(solver.linear_solver, kLinearSolvers);
  solver.tol = map["tol"].number_or(solver.tol);
  solver.max_iter = map["max_iter"].integer_or(solver.max_iter, kAnyNumber);
  solver.max_memory_mb = map["max_memory_mb"].integer_or(solver.max_memory_mb, kAnyNumber);
  solver.scaling = map["scaling"].choice_or(solver.scaling, kNlpScalings);
  solver.coarse_to_fine = map["coarse_to_fine"].boolean_or(solver.coarse_to_fine);
  solver.starts = map["starts"].integer_or(solver.starts, kAnyNumber);
  solver.uncertainty_nonnegative =
      map["uncertainty_nonnegative"].boolean_or(solver.uncertainty_nonnegative);
  solver.target_windows = map["target_windows"].boolean_or(true);
  const Map ipopt = map["ipopt"].free_map("a map of Ipopt option names to values");
  for (const auto& [name, option] : ipopt.entries()) {
    solver.ipopt.push_back(IpoptOption{name, read_ipopt_value(option)});
    const auto* text = std::get_if<std::string>(&solver.ipopt.back().value);
    if (name == "mehrotra_algorithm" && text != nullptr && *text == "yes") {
      // Ipopt 3.11.9 dereferences a null pointer (the affine step it never computed) when a
      // solve with it enters the restoration phase: measured, an iceplan mpc flight crashed.
      option.fail_expected(
          "no: mehrotra_algorithm is meant for LPs and convex QPs, and Ipopt 3.11.9 crashes in "
          "its restoration phase with it");
    }
  }
  return solver;
}

Wind read_wind(const Value& value) {
  const Map map = value.map(kWindKeys);
  Wind wind;
  wind.north_mps = map["north_mps"].number_or(wind.north_mps);
  wind.east_mps = map["east_mps"].number_or(wind.east_mps);
  return wind;
}

PlannerModel read_planner(const Value& value) {
  const Map map = value.map(kPlannerKeys);
  PlannerModel planner;
  planner.targets_constant_velocity =
      map["targets"].choice_or(planner.targets_constant_velocity, kPlannerTargetModels);
  planner.wind_known = map["wind"].choice_or(planner.wind_known, kPlannerWindModels);
  return planner;
}

GeoReference read_geo(const Value& value) {
  const Map map = value.map(kGeoKeys);
  GeoReference geo;
  geo.origin_lat_deg = map["origin_lat_deg"].number(kLatitudeRange);
  geo.origin_lon_deg = map["origin_lon_deg"].number(kLongitudeRange);
  // The origin is checked as it is read: positions in degrees are placed about it.
  geo.origin_alt_m = map["origin_alt_m"].number_or(geo.origin_alt_m, kOriginAltitude_m);
  geo.altitude_m = map["altitude_m"].number_or(geo.altitude_m);
  return geo;
}

Vessel read_vessel(const Value& value, const std::optional<GeoReference>& geo) {
  const Map map = value.required_map(kVesselKeys);
  Vessel vessel;
  const PlanePosition position = read_position(map, geo);
  vessel.north_m = position.north_m;
  vessel.east_m = position.east_m;
  vessel.speed_mps = map["speed_mps"].number_or(vessel.speed_mps);
  vessel.course_rad = map["course_rad"].number_or(vessel.course_rad);
  return vessel;
}

Recovery read_recovery(const Value& value) {
  const Map map = value.required_map(kRecoveryKeys);
  Recovery recovery;
  recovery.radius_m = map["radius_m"].number();
  if (map["heading_rad"].present()) recovery.heading_rad = map["heading_rad"].number();
  const Value tolerance = map["heading_tolerance_rad"];
  if (tolerance.present() && !recovery.heading_rad) {
    tolerance.fail(
        "expected recovery.heading_rad beside it: a tolerance needs an approach heading");
  }
  recovery.heading_tolerance_rad = tolerance.number_or(recovery.heading_tolerance_rad);
  const Value at_end = map["at_end"];
  if (!at_end.boolean_or(true)) {
    at_end.fail("expected true: recovery is planned at the end of the horizon (at_end: true)");
  }
  return recovery;
}

// Zones are read after the vessel: a zone on the vessel takes its motion.
std::vector<Zone> read_zones(const Value& value, const Scenario& scenario) {
  std::vector<Zone> zones;
  std::map<std::string, std::string> first_use;
  for (const Value& entry : value.list("a list of zones")) {
    const Map map = entry.map(kZoneKeys);
    Zone zone;
    zone.name = map["name"].name();
    if (const auto [it, inserted] = first_use.emplace(zone.name, map["name"].path()); !inserted) {
      map["name"].fail("expected unique zone names, got " + quote(zone.name) + " again (first at " +
                       it->second + ")");
    }
    zone.kind = map["kind"].choice(kZoneKinds);
    const Value centre = map["centre"];
    zone.centred_on_vessel = centre.choice_or(false, kZoneCentres);
    if (zone.centred_on_vessel) {
      if (!scenario.vessel) centre.fail("expected a `vessel:` section for a zone centred on it");
      for (const std::string_view key :
           concat(kPositionKeys.all(),
                  std::array<std::string_view, 2>{"drift_north_mps", "drift_east_mps"})) {
        if (map.has(key)) map[key].fail_at_key("unexpected for a zone centred on the vessel");
      }
      zone.north_m = scenario.vessel->north_m;
      zone.east_m = scenario.vessel->east_m;
      zone.drift_north_mps = scenario.vessel->velocity_north_mps();
      zone.drift_east_mps = scenario.vessel->velocity_east_mps();
    } else {
      const PlanePosition position = read_position(map, scenario.geo);
      zone.north_m = position.north_m;
      zone.east_m = position.east_m;
      zone.drift_north_mps = map["drift_north_mps"].number_or(0.0);
      zone.drift_east_mps = map["drift_east_mps"].number_or(0.0);
    }
    zone.radius_m = map["radius_m"].number();
    zone.margin_m = map["margin_m"].number_or(0.0);
    zones.push_back(std::move(zone));
  }
  return zones;
}

MpcSettings read_mpc(const Value& value) {
  const Map map = value.map(kMpcKeys);
  MpcSettings mpc;
  mpc.duration_s = map["duration_s"].number_or(mpc.duration_s);
  mpc.replan_every_s = map["replan_every_s"].number_or(mpc.replan_every_s);
  mpc.target_update_every_s = map["target_update_every_s"].number_or(mpc.target_update_every_s);
  mpc.warm_start = map["warm_start"].boolean_or(mpc.warm_start);
  mpc.max_cpu_time_s = map["max_cpu_time_s"].number_or(mpc.max_cpu_time_s);
  for (const Value& step : map["inject_failures_at_steps"].list("a list of solve indices >= 0")) {
    mpc.inject_failures_at_steps.push_back(step.integer(kAnyNumber));
  }
  const Value per_uav = map["inject_uav_failures_at_steps"];
  if (per_uav.present()) {
    const Map by_name = per_uav.free_map("a map of the names of uavs: to lists of solve indices");
    for (const auto& [name, steps] : by_name.entries()) {
      MpcSettings::UavFailures failures{name, {}};
      for (const Value& step : steps.list("a list of solve indices >= 0")) {
        failures.steps.push_back(step.integer(kAnyNumber));
      }
      mpc.inject_uav_failures_at_steps.push_back(std::move(failures));
    }
  }
  for (const Value& entry : map["reports"].list("a list of {target, at_s}")) {
    const Map report = entry.required_map(kReportKeys);
    mpc.reports.push_back({report["target"].name(), report["at_s"].number()});
  }
  mpc.reroute = map["reroute"].boolean_or(mpc.reroute);
  return mpc;
}

}  // namespace

Scenario read_scenario(const Value& root, std::vector<std::string>* target_entries) {
  const Map top = root.map(kTopKeys);
  Scenario scenario;
  // First: every position may be given in degrees about its origin.
  if (top["geo"].present()) scenario.geo = read_geo(top["geo"]);
  scenario.name = top["name"].name();
  scenario.horizon = read_horizon(top["horizon"]);
  read_uavs(top, scenario);
  read_team_options(top, scenario);
  read_uncertainty_fields(top["uncertainty"].map(kUncertaintyKeys), scenario.uncertainty);
  read_objective(top["objective"], scenario);

  Target base;
  base.uncertainty = scenario.uncertainty;
  base.exponential_k = scenario.exponential_k;
  const Value targets = top["targets"];
  std::map<std::string, std::string> target_names;  // -> where each was defined
  std::vector<std::string> entries;
  scenario.targets = read_targets(targets, base, scenario.geo, target_names, entries);
  if (const Value targets_from = top["targets_from"]; targets_from.present()) {
    for (Target& target : read_targets_from(targets_from, base, scenario.geo, target_names)) {
      scenario.targets.push_back(std::move(target));
      entries.push_back(targets_from.path());
    }
  }
  if (target_entries != nullptr) *target_entries = std::move(entries);
  // Every objective kind measures the UAV against targets: without one there is no problem.
  if (scenario.targets.empty()) {
    targets.fail(std::string("expected at least one target (objective.kind ") +
                 to_string(scenario.objective.kind) + " is defined by distances to targets)");
  }

  scenario.solver = read_solver(top["solver"]);
  // Two targets or more make an order of visits to choose: the route decides it.
  const InitialGuessKind default_guess =
      scenario.targets.size() >= 2 ? InitialGuessKind::kRoute : InitialGuessKind::kStraight;
  scenario.initial_guess = top["initial_guess"].choice_or(default_guess, kInitialGuesses);
  // After initial_guess: the field's default goes with the route start.
  scenario.objective.min_bank_share =
      top["objective"].map(kObjectiveKeys)["min_bank_share"].number_or(
          scenario.initial_guess == InitialGuessKind::kRoute ? kFieldMinBankShare : 0.0);
  scenario.objective.observe_routed =
      top["objective"].map(kObjectiveKeys)["observe_routed"].boolean_or(scenario.initial_guess ==
                                                                        InitialGuessKind::kRoute);
  scenario.output_dir = top["output"].text_or("out/" + scenario.name, "an output directory path");
  scenario.wind = read_wind(top["wind"]);
  scenario.planner = read_planner(top["planner"]);
  if (top["mpc"].present()) scenario.mpc = read_mpc(top["mpc"]);
  if (top["vessel"].present()) scenario.vessel = read_vessel(top["vessel"], scenario.geo);
  if (top["recovery"].present()) {
    scenario.recovery = read_recovery(top["recovery"]);
  }
  scenario.zones = read_zones(top["zones"], scenario);
  return scenario;
}

Weights thesis_typical_weights(ObjectiveKind kind) {
  switch (kind) {
    case ObjectiveKind::kQuadratic:
      return {10.0, 120.0, 5.0};
    case ObjectiveKind::kNorm:
      return {10.0, 100.0, 1.0};
    case ObjectiveKind::kExponential:
      return {100.0, 1.0, 1.0};
    case ObjectiveKind::kUncertainty:
      break;
  }
  return {10.0, 1.0, 0.1};
}

std::map<ObjectiveKind, Weights> thesis_weights_by_kind() {
  std::map<ObjectiveKind, Weights> table;
  for (const Spelling<ObjectiveKind>& kind : kObjectiveKinds) {
    table[kind.value] = thesis_typical_weights(kind.value);
  }
  return table;
}

const char* to_string(ObjectiveKind kind) { return spelling_of(kObjectiveKinds, kind); }
const char* to_string(HessianMode mode) { return spelling_of(kHessianModes, mode); }
const char* to_string(LinearSolverKind kind) { return spelling_of(kLinearSolvers, kind); }
const char* to_string(InitialGuessKind kind) { return spelling_of(kInitialGuesses, kind); }
const char* to_string(NlpScaling scaling) { return spelling_of(kNlpScalings, scaling); }
const char* to_string(ZoneKind kind) { return spelling_of(kZoneKinds, kind); }
const char* to_string(MeshKind kind) { return spelling_of(kMeshKinds, kind); }

std::span<const Spelling<ObjectiveKind>> objective_kind_spellings() { return kObjectiveKinds; }

}  // namespace iceplan
