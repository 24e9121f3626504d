// validate(): every value of a Scenario in its range and in step with the others, in the order a
// reader of the file meets them; a value is checked only after those it is measured against.
#include "scenario/validate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "iceplan/errors.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

// A re-planning period is a whole number of segments: 0.3 s / 0.1 s is not exactly 3 in binary,
// and a flight's length in periods is counted with the same slack.
constexpr double kMultipleTolerance = 1e-9;

double radians_to_degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

std::string index_key(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

// The uncertainty keys, as `uncertainty:`, a target and a grid spell them.
struct UncertaintyField {
  std::string_view key;
  double UncertaintyModel::*member;
  Limit limit;
};
constexpr std::array<UncertaintyField, 5> kUncertaintyFields = {{
    {"alpha", &UncertaintyModel::alpha, kUncertaintyAlpha_per_s},
    {"b", &UncertaintyModel::b, kUncertaintyB_per_s},
    {"k", &UncertaintyModel::k, kUncertaintyK_per_m},
    {"gamma", &UncertaintyModel::gamma, kUncertaintyGamma_per_s},
    {"initial", &UncertaintyModel::initial, kUncertaintyInitial},
}};

class Checker {
 public:
  explicit Checker(const SiteOf& site_of) : site_of_(site_of) {}

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    fail_at(site_of_(key), message);
  }

  // `expected` about the value at `key`, with how it reads.
  [[noreturn]] void fail_got(const std::string& key, double value,
                             const std::string& expected) const {
    const ValueSite site = site_of_(key);
    fail_at(site, expected + ", got " + got(site, value));
  }

  void number(const std::string& key, double value, const Limit& limit) const {
    if (limit.contains(value)) return;
    const ValueSite site = site_of_(key);
    fail_at(site, "expected a number" + limit.describe() + ", got " + got(site, value));
  }

  void integer(const std::string& key, int value, const Limit& limit) const {
    if (limit.contains(value)) return;
    const ValueSite site = site_of_(key);
    fail_at(site, "expected an integer" + limit.describe() + ", got " + got(site, value));
  }

  // [lower, upper], each end within `each` and lower < upper.
  void interval(const std::string& key, double lower, double upper, const Limit& each) const {
    number(index_key(key, 0), lower, each);
    number(index_key(key, 1), upper, each);
    if (lower < upper) return;
    const ValueSite site = site_of_(key);
    std::string given;  // (appended: GCC 12 warns of "[" + a string, falsely)
    if (site.written) {
      given = *site.written;
    } else {
      given.append("[").append(format_number(lower)).append(", ").append(format_number(upper));
      given.append("]");
    }
    fail_at(site, "expected [lower, upper] with lower < upper, got " + given);
  }

  // north_m and east_m of the position at `key`.
  void position(const std::string& key, double north_m, double east_m) const {
    number(key + ".north_m", north_m, kPosition_m);
    number(key + ".east_m", east_m, kPosition_m);
  }

  // How a value reads in a message: as written, or as the Scenario holds it.
  static std::string got(const ValueSite& site, double value) {
    if (site.written) return *site.written;
    return format_number(value) + (site.is_default ? " (the default)" : "");
  }

 private:
  [[noreturn]] static void fail_at(const ValueSite& site, const std::string& message) {
    throw ScenarioError(site.file, site.line, site.column, site.key, message);
  }

  const SiteOf& site_of_;
};

void check_uncertainty(const Checker& check, const std::string& parent,
                       const UncertaintyModel& model, double horizon_s) {
  for (const UncertaintyField& field : kUncertaintyFields) {
    check.number(parent + std::string(field.key), model.*field.member, field.limit);
  }
  if (model.alpha * horizon_s > kMaxUncertaintyGrowth) {
    check.fail(parent + "alpha",
               "expected alpha * the horizon (horizon.segments * horizon.segment_length_s) of at "
               "most " +
                   format_number(kMaxUncertaintyGrowth) + ", got " + format_number(model.alpha) +
                   " * " + format_number(horizon_s) +
                   " s = " + format_number(model.alpha * horizon_s) +
                   ": unobserved, the uncertainty grows as exp(alpha t) and passes what the "
                   "solver can represent");
  }
}

void check_horizon(const Checker& check, const Horizon& horizon) {
  check.integer("horizon.segments", horizon.segments, kSegments);
  check.number("horizon.segment_length_s", horizon.segment_length_s, kSegmentLength_s);
  check.number("horizon.max_deviation_m", horizon.max_deviation_m, kMaxDeviation_m);
  check.integer("horizon.max_refinement_passes", horizon.max_refinement_passes, kRefinementPasses);
  const double horizon_s = horizon.segments * horizon.segment_length_s;
  if (horizon_s > kMaxHorizon_s) {
    check.fail("horizon.segments",
               "expected a horizon (horizon.segments * horizon.segment_length_s) of at most " +
                   format_number(kMaxHorizon_s) + " s, got " + std::to_string(horizon.segments) +
                   " * " + format_number(horizon.segment_length_s) +
                   " s = " + format_number(horizon_s) + " s");
  }
}

// A UAV of the scenario as the file names it: `uav`, or `uavs[i]` of a team.
struct UavEntry {
  std::string key;
  const UavState* start;
  const UavBounds* bounds;
};

std::vector<UavEntry> uav_entries(const Scenario& scenario) {
  if (scenario.team.empty()) return {{"uav", &scenario.start, &scenario.bounds}};
  std::vector<UavEntry> entries;
  for (std::size_t i = 0; i < scenario.team.size(); ++i) {
    entries.push_back({index_key("uavs", i), &scenario.team[i].start, &scenario.team[i].bounds});
  }
  return entries;
}

// One UAV's bounds and start, at `key` (uav, uavs[1]).
void check_uav(const Checker& check, const UavState& start, const UavBounds& b,
               const std::string& key) {
  const std::string speed_key = key + ".bounds.speed_mps";
  check.interval(speed_key, b.speed_min_mps, b.speed_max_mps, kAirspeed_mps);
  check.interval(key + ".bounds.accel_mps2", b.accel_min_mps2, b.accel_max_mps2,
                 kAcceleration_mps2);
  check.interval(key + ".bounds.bank_deg", radians_to_degrees(b.bank_min_rad),
                 radians_to_degrees(b.bank_max_rad), kBank_deg);

  check.position(key + ".start", start.north_m, start.east_m);
  // The start is node 0 of the NLP, whose speed is bounded: outside the bounds is infeasible.
  if (start.speed_mps < b.speed_min_mps || start.speed_mps > b.speed_max_mps) {
    check.fail_got(key + ".start.speed_mps", start.speed_mps,
                   "expected a speed within " + speed_key + " [" + format_number(b.speed_min_mps) +
                       ", " + format_number(b.speed_max_mps) + "]");
  }
  check.number(key + ".start.heading_rad", start.heading_rad, kAngle_rad);
}

bool same_start_and_bounds(const Scenario& scenario, const TeamUav& first) {
  const UavState& a = scenario.start;
  const UavState& b = first.start;
  const UavBounds& p = scenario.bounds;
  const UavBounds& q = first.bounds;
  return a.north_m == b.north_m && a.east_m == b.east_m && a.speed_mps == b.speed_mps &&
         a.heading_rad == b.heading_rad && p.speed_min_mps == q.speed_min_mps &&
         p.speed_max_mps == q.speed_max_mps && p.accel_min_mps2 == q.accel_min_mps2 &&
         p.accel_max_mps2 == q.accel_max_mps2 && p.bank_min_rad == q.bank_min_rad &&
         p.bank_max_rad == q.bank_max_rad;
}

// `uav:`, or the team of `uavs:` with its separation_m and geo.uav_altitudes_m.
void check_uavs(const Checker& check, const Scenario& scenario) {
  if (scenario.team.empty()) {
    check_uav(check, scenario.start, scenario.bounds, "uav");
    if (scenario.separation_m != 0.0) {
      check.fail_got("separation_m", scenario.separation_m,
                     "separation_m needs uavs: (the least distance between two UAVs of a team; "
                     "uav: flies one)");
    }
    return;
  }
  const std::size_t size = scenario.team.size();
  if (size == 1) {
    check.fail("uavs", "expected 2 to " + std::to_string(kMaxTeamUavs) +
                           " UAVs, got 1: one UAV is written uav: {start, bounds}, without a "
                           "name");
  }
  if (!kTeamSize.contains(static_cast<double>(size))) {
    check.fail("uavs", "expected at most " + std::to_string(kMaxTeamUavs) +
                           " UAVs (kMaxTeamUavs: the NLP's team kernels are generated for 2 to " +
                           std::to_string(kMaxTeamUavs) + "), got " + std::to_string(size));
  }
  if (!same_start_and_bounds(scenario, scenario.team.front())) {
    check.fail("uavs[0]",
               "expected the scenario's start and bounds to be those of uavs[0] (a Scenario with "
               "a team holds its first UAV's start and bounds in start and bounds)");
  }
  for (const UavEntry& uav : uav_entries(scenario)) {
    check_uav(check, *uav.start, *uav.bounds, uav.key);
  }
  check.number("separation_m", scenario.separation_m, kSeparation_m);
  for (const TeamUav& uav : scenario.team) {
    if (!uav.altitude_m) continue;
    const std::string key = "geo.uav_altitudes_m." + uav.name;
    if (!scenario.geo) {
      check.fail(key, "expected a geo: section for a UAV's altitude (geo.uav_altitudes_m)");
    }
    check.number(key, *uav.altitude_m, kFlightAltitude_m);
  }
}

void check_objective(const Checker& check, const Scenario& scenario) {
  if (!scenario.team.empty() && scenario.objective.kind != ObjectiveKind::kUncertainty) {
    check.fail("objective.kind",
               std::string("with several UAVs (uavs:) the distance objectives have no assignment "
                           "of UAVs to targets; use objective.kind: uncertainty, whose "
                           "observations add over the UAVs (got ") +
                   to_string(scenario.objective.kind) + ")");
  }
  const auto weights = [&](const std::string& parent, const Weights& w) {
    check.number(parent + ".target", w.target, kWeight);
    check.number(parent + ".accel", w.accel, kWeight);
    check.number(parent + ".bank", w.bank, kWeight);
  };
  weights("objective.weights", scenario.objective.weights);
  for (const auto& [kind, w] : scenario.objective.weights_by_kind) {
    weights(std::string("objective.weights_by_kind.") + to_string(kind), w);
  }
  check.number("objective.exponential_k", scenario.exponential_k, kExponentialK_per_m);
  check.number("objective.min_bank_share", scenario.objective.min_bank_share, kShare);
}

void check_targets(const Checker& check, const Scenario& scenario, double horizon_s) {
  for (std::size_t i = 0; i < scenario.targets.size(); ++i) {
    const Target& target = scenario.targets[i];
    const std::string key = index_key("targets", i);
    check.position(key, target.north_m, target.east_m);
    check.number(key + ".drift_north_mps", target.drift_north_mps, kDrift_mps);
    check.number(key + ".drift_east_mps", target.drift_east_mps, kDrift_mps);
    check_uncertainty(check, key + ".", target.uncertainty, horizon_s);
    check.number(key + ".exponential_k", target.exponential_k, kExponentialK_per_m);
  }
}

void check_solver(const Checker& check, const Scenario& scenario) {
  const SolverSettings& solver = scenario.solver;
  check.number("solver.tol", solver.tol, kSolverTolerance);
  check.integer("solver.max_iter", solver.max_iter, kSolverMaxIterations);
  check.integer("solver.max_memory_mb", solver.max_memory_mb, kSolverMemory_mb);
  check.integer("solver.starts", solver.starts, kSolverStarts);
  if (!scenario.team.empty() && solver.starts > 1) {
    check.fail_got("solver.starts", solver.starts,
                   "expected 1 with several UAVs (uavs:): a multi-start is for one UAV");
  }
}

void check_geo(const Checker& check, const GeoReference& geo) {
  check.number("geo.origin_lat_deg", geo.origin_lat_deg, kLatitudeRange);
  check.number("geo.origin_lon_deg", geo.origin_lon_deg, kLongitudeRange);
  check.number("geo.origin_alt_m", geo.origin_alt_m, kOriginAltitude_m);
  check.number("geo.altitude_m", geo.altitude_m, kFlightAltitude_m);
}

// Each late report names a target of the scenario, once, at a time within the flight.
void check_reports(const Checker& check, const Scenario& scenario, const MpcSettings& mpc) {
  for (std::size_t i = 0; i < mpc.reports.size(); ++i) {
    const LateReport& report = mpc.reports[i];
    const std::string key = index_key("mpc.reports", i);
    const bool known = std::any_of(scenario.targets.begin(), scenario.targets.end(),
                                   [&](const Target& t) { return t.name == report.target; });
    if (!known) {
      check.fail(key + ".target", "expected the name of a target, got " + quote(report.target));
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (mpc.reports[j].target == report.target) {
        check.fail(key + ".target", "expected one report per target, got " + quote(report.target) +
                                        " again (first at " + index_key("mpc.reports", j) + ")");
      }
    }
    check.number(key + ".at_s", report.at_s, closed(0.0, mpc.duration_s));
  }
}

void check_mpc(const Checker& check, const Horizon& horizon, const MpcSettings& mpc) {
  check.number("mpc.duration_s", mpc.duration_s, kFlightDuration_s);
  check.number("mpc.replan_every_s", mpc.replan_every_s, kMpcPeriod_s);
  // The plant flies whole segments of each plan, and never past its end.
  const double segment_s = horizon.segment_length_s;
  const double steps = std::round(mpc.replan_every_s / segment_s);
  if (steps < 1.0 ||
      std::abs(mpc.replan_every_s - steps * segment_s) > kMultipleTolerance * mpc.replan_every_s) {
    check.fail_got(
        "mpc.replan_every_s", mpc.replan_every_s,
        "expected a multiple of horizon.segment_length_s (" + format_number(segment_s) + " s)");
  }
  const double horizon_s = horizon.segments * segment_s;
  if (mpc.replan_every_s > horizon_s * (1.0 + kMultipleTolerance)) {
    check.fail_got("mpc.replan_every_s", mpc.replan_every_s,
                   "expected at most the planning horizon of " + format_number(horizon_s) +
                       " s (horizon.segments * horizon.segment_length_s)");
  }
  check.number("mpc.target_update_every_s", mpc.target_update_every_s, kMpcPeriod_s);
  check.number("mpc.max_cpu_time_s", mpc.max_cpu_time_s, kSolveCpuTime_s);

  const ReplanSchedule schedule = replan_schedule(horizon, mpc);
  const Limit steps_of_flight = closed(0.0, schedule.count - 1);
  for (std::size_t i = 0; i < mpc.inject_failures_at_steps.size(); ++i) {
    const int step = mpc.inject_failures_at_steps[i];
    if (steps_of_flight.contains(step)) continue;
    check.fail_got(index_key("mpc.inject_failures_at_steps", i), step,
                   "expected a step of this flight, 0 to " + std::to_string(schedule.count - 1) +
                       " (" + std::to_string(schedule.count) + " steps: duration_s " +
                       format_number(mpc.duration_s) + " re-planned every " +
                       format_number(schedule.period_s) + " s)");
  }
}

// mpc.inject_uav_failures_at_steps names UAVs of the team and steps of the flight.
void check_uav_failures(const Checker& check, const Scenario& scenario) {
  const MpcSettings& mpc = *scenario.mpc;
  if (mpc.inject_uav_failures_at_steps.empty()) return;
  if (scenario.team.empty()) {
    check.fail("mpc.inject_uav_failures_at_steps",
               "needs uavs: (a UAV of a team that misses a plan; with uav: use "
               "mpc.inject_failures_at_steps)");
  }
  std::vector<std::string> names;
  for (const TeamUav& uav : scenario.team) names.push_back(uav.name);
  const int count = replan_schedule(scenario.horizon, mpc).count;
  for (const MpcSettings::UavFailures& failures : mpc.inject_uav_failures_at_steps) {
    const std::string key = "mpc.inject_uav_failures_at_steps." + failures.uav;
    if (std::find(names.begin(), names.end(), failures.uav) == names.end()) {
      check.fail(key, "expected the name of a UAV of uavs: (" + join(names, ", ") + "), got " +
                          quote(failures.uav));
    }
    for (std::size_t i = 0; i < failures.steps.size(); ++i) {
      const int step = failures.steps[i];
      if (step >= 0 && step < count) continue;
      check.fail_got(index_key(key, i), step,
                     "expected a step of this flight, 0 to " + std::to_string(count - 1));
    }
  }
}

void check_vessel(const Checker& check, const Vessel& vessel) {
  check.position("vessel", vessel.north_m, vessel.east_m);
  check.number("vessel.speed_mps", vessel.speed_mps, kVesselSpeed_mps);
  check.number("vessel.course_rad", vessel.course_rad, kAngle_rad);
}

// A start on the forbidden side of a zone is bad input: node 0 is fixed, so the NLP could only
// report it as infeasible, or not at all.
void check_zones(const Checker& check, const Scenario& scenario) {
  for (std::size_t z = 0; z < scenario.zones.size(); ++z) {
    const Zone& zone = scenario.zones[z];
    const std::string key = index_key("zones", z);
    check.position(key, zone.north_m, zone.east_m);
    check.number(key + ".drift_north_mps", zone.drift_north_mps, kDrift_mps);
    check.number(key + ".drift_east_mps", zone.drift_east_mps, kDrift_mps);
    check.number(key + ".radius_m", zone.radius_m, kZoneRadius_m);
    check.number(key + ".margin_m", zone.margin_m, kZoneMargin_m);
    if (zone.kind == ZoneKind::kKeepIn && zone.margin_m >= zone.radius_m) {
      check.fail_got(
          key + ".margin_m", zone.margin_m,
          "expected a margin below the keep-in radius of " + format_number(zone.radius_m) + " m");
    }
    for (const UavEntry& uav : uav_entries(scenario)) {
      const double from_centre =
          std::hypot(uav.start->north_m - zone.north_m, uav.start->east_m - zone.east_m);
      const double planned = zone.planning_radius_m();
      const bool start_forbidden =
          zone.kind == ZoneKind::kKeepOut ? from_centre < planned : from_centre > planned;
      if (!start_forbidden) continue;
      check.fail(key, "the UAV's start (" + uav.key + ".start) is " + format_number(from_centre) +
                          " m from the centre of zone " + quote(zone.name) + ", " +
                          (zone.kind == ZoneKind::kKeepOut ? "inside" : "outside") + " its " +
                          to_string(zone.kind) + " radius of " + format_number(planned) +
                          " m (radius_m + margin_m for keep_out, radius_m - margin_m for keep_in)");
    }
  }
}

// The plan must end within recovery.radius_m of the vessel and on the allowed side of every zone:
// a recovery circle wholly on a zone's forbidden side (the vessel sailing into a rig's keep-out
// circle, a keep-in circle the vessel leaves) is a plan no solver can find.
void check_recovery_reachable(const Checker& check, const Scenario& scenario, double end_s) {
  const Vessel& vessel = *scenario.vessel;
  const double r = scenario.recovery->radius_m;
  const double north = vessel.north_at(end_s), east = vessel.east_at(end_s);
  for (std::size_t z = 0; z < scenario.zones.size(); ++z) {
    const Zone& zone = scenario.zones[z];
    // Every point of the recovery circle is at most r nearer the allowed side than its centre.
    if (zone.clearance_m(north, east, end_s) + r > zone.margin_m) continue;
    const bool keep_out = zone.kind == ZoneKind::kKeepOut;
    check.fail(index_key("zones", z),
               "the recovery circle (recovery.radius_m " + format_number(r) +
                   " m about the vessel at the end of the flight, t = " + format_number(end_s) +
                   " s, at north " + format_number(std::round(north)) + " m, east " +
                   format_number(std::round(east)) + " m) lies wholly " +
                   (keep_out ? "inside" : "outside") + " zone " + quote(zone.name) + "'s " +
                   to_string(zone.kind) + " radius of " + format_number(zone.planning_radius_m()) +
                   " m: no plan can be both recovered and " + (keep_out ? "clear of" : "within") +
                   " it; move the zone, the vessel's course or the recovery");
  }
}

}  // namespace

ReplanSchedule replan_schedule(const Horizon& horizon, const MpcSettings& mpc) {
  ReplanSchedule schedule;
  schedule.period_s =
      static_cast<double>(std::lround(mpc.replan_every_s / horizon.segment_length_s)) *
      horizon.segment_length_s;
  schedule.count = std::max(
      1, static_cast<int>(std::ceil(mpc.duration_s / schedule.period_s - kMultipleTolerance)));
  return schedule;
}

void validate(const Scenario& scenario, const SiteOf& site_of) {
  const Checker check(site_of);
  // First what the others are measured against: the horizon, the origin, the UAV's bounds.
  check_horizon(check, scenario.horizon);
  const double horizon_s = scenario.horizon.segments * scenario.horizon.segment_length_s;
  if (scenario.geo) check_geo(check, *scenario.geo);
  check_uavs(check, scenario);
  check_uncertainty(check, "uncertainty.", scenario.uncertainty, horizon_s);
  check_objective(check, scenario);
  check_targets(check, scenario, horizon_s);
  check_solver(check, scenario);
  check.number("wind.north_mps", scenario.wind.north_mps, kWind_mps);
  check.number("wind.east_mps", scenario.wind.east_mps, kWind_mps);
  if (scenario.mpc) {
    check_mpc(check, scenario.horizon, *scenario.mpc);
    check_uav_failures(check, scenario);
    check_reports(check, scenario, *scenario.mpc);
  }
  if (scenario.vessel) check_vessel(check, *scenario.vessel);
  if (scenario.recovery) {
    if (!scenario.vessel) {
      check.fail("recovery",
                 "expected a `vessel:` section to recover at (recovery needs a vessel)");
    }
    check.number("recovery.radius_m", scenario.recovery->radius_m, kRecoveryRadius_m);
    if (scenario.recovery->heading_rad) {
      check.number("recovery.heading_rad", *scenario.recovery->heading_rad, kAngle_rad);
      check.number("recovery.heading_tolerance_rad", scenario.recovery->heading_tolerance_rad,
                   kHeadingTolerance_rad);
    }
  }
  check_zones(check, scenario);
  if (scenario.recovery && scenario.vessel) {
    check_recovery_reachable(check, scenario, scenario.mpc ? scenario.mpc->duration_s : horizon_s);
  }
  if (scenario.recovery && scenario.team.size() >= 2 && scenario.separation_m > 0.0) {
    // Every UAV ends inside the recovery circle, each pair separation_m apart: two fit at most 2 r
    // apart, three at most sqrt(3) r (an equilateral triangle on the circle).
    const double r = scenario.recovery->radius_m;
    const double widest = scenario.team.size() == 2 ? 2.0 * r : std::sqrt(3.0) * r;
    if (scenario.separation_m > widest) {
      check.fail("separation_m",
                 "expected at most " + format_number(widest) +
                     " m: " + std::to_string(scenario.team.size()) +
                     " UAVs cannot all end inside the recovery circle (recovery.radius_m " +
                     format_number(r) + ") that far apart, got " +
                     format_number(scenario.separation_m));
    }
  }
}

void validate(const Scenario& scenario) {
  const std::string file = scenario.source_path.empty() ? "<scenario>" : scenario.source_path;
  validate(scenario, [&](const std::string& key) {
    ValueSite site;
    site.file = file;
    site.key = key;
    return site;
  });
}

void require_mpc_section(const Scenario& scenario) {
  if (scenario.mpc) return;
  const std::string file = scenario.source_path.empty() ? "<scenario>" : scenario.source_path;
  throw ScenarioError(file, 0, 0, "mpc",
                      "expected an mpc: section to fly the scenario online (add one: "
                      "docs/usage.md, online planning; or give --set mpc.duration_s=30)");
}

}  // namespace iceplan
