// A planning scenario: plain data, SI units, radians. Loaded and validated from YAML by
// load_scenario(); nothing downstream re-validates, so every invariant listed here holds
// for any Scenario that load_scenario() returns.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "iceplan/geo.hpp"  // GeoReference
#include "iceplan/mesh.hpp"

namespace iceplan {

enum class ObjectiveKind { kQuadratic, kNorm, kExponential, kUncertainty };
enum class HessianMode { kExact, kLimitedMemory };
// How Ipopt's KKT systems are factored: by stage (src/kkt/), or by MUMPS (the reference).
enum class LinearSolverKind { kStructured, kMumps };
// kRoute: the tour of src/route/ flown by its guidance law (the default for two targets or more).
enum class InitialGuessKind { kStraight, kCollocation, kRoute };
// How Ipopt scales the NLP: its own gradient-based rule, or each variable and defect row by the
// size of its quantity (src/nlp/scaling.*), with Ipopt's nlp_scaling_method=user-scaling.
enum class NlpScaling { kNone, kLayout };
enum class ZoneKind { kKeepOut, kKeepIn };
// The nodes' times: segments of segment_length_s (the thesis's), or that mesh refined until the
// flight stays within horizon.max_deviation_m of the plan (src/nlp/mesh_refinement.*).
enum class MeshKind { kUniform, kRefined };

// "quadratic", "norm", "exponential", "uncertainty": the spelling of the scenario file.
const char* to_string(ObjectiveKind kind);
const char* to_string(HessianMode mode);
const char* to_string(LinearSolverKind kind);
const char* to_string(InitialGuessKind kind);
const char* to_string(NlpScaling scaling);  // "none", "layout"
const char* to_string(ZoneKind kind);       // "keep_out", "keep_in"
const char* to_string(MeshKind kind);       // "uniform", "refined"

// dU/dt = U (alpha - b exp(-k rho)) + gamma, U(0) = initial.
struct UncertaintyModel {
  double alpha = 0.0;
  double b = 5.0;
  double k = 0.05;
  double gamma = 100.0;
  double initial = 100.0;
};

struct Target {
  std::string name;
  double north_m = 0.0;
  double east_m = 0.0;
  // Truth of the simulated world; the planner uses them only when PlannerModel says so.
  double drift_north_mps = 0.0;
  double drift_east_mps = 0.0;
  UncertaintyModel uncertainty;  // the scenario's `uncertainty:` with per-target overrides
  double exponential_k = 0.007;  // the scenario's `objective.exponential_k` unless overridden
  // False while iceplan mpc has not been told of it yet (mpc.reports): the planner's model then
  // has no observation rate for it (b = 0, planner_model) and the route leaves it out. The
  // simulated world has it all along.
  bool reported = true;

  bool drifts() const { return drift_north_mps != 0.0 || drift_east_mps != 0.0; }
};

struct UavState {
  double north_m = 0.0;
  double east_m = 0.0;
  double speed_mps = 11.2;
  double heading_rad = 0.0;
};

// A circle the UAV must stay out of (keep_out: another ship, a berg's calving area) or inside
// (keep_in: radio range, the operating area). Its centre moves at constant velocity, p0 + v t,
// as the targets do; a zone tied to the vessel (`centre: vessel`) takes the vessel's position
// and velocity, filled in by the loader. Invariant: radius_m > 0, margin_m >= 0 and, for
// keep_in, margin_m < radius_m.
struct Zone {
  std::string name;
  ZoneKind kind = ZoneKind::kKeepOut;
  bool centred_on_vessel = false;
  double north_m = 0.0;  // centre at t = 0
  double east_m = 0.0;
  double drift_north_mps = 0.0;
  double drift_east_mps = 0.0;
  double radius_m = 1.0;  // the real zone: what a violation is measured against
  double margin_m = 0.0;  // how much further the planner keeps away from its edge

  double north_at(double t_s) const { return north_m + drift_north_mps * t_s; }
  double east_at(double t_s) const { return east_m + drift_east_mps * t_s; }
  bool is_moving() const {
    return centred_on_vessel || drift_north_mps != 0.0 || drift_east_mps != 0.0;
  }
  // The circle the plan is constrained by: grown by the margin for keep_out, shrunk for keep_in.
  double planning_radius_m() const {
    return kind == ZoneKind::kKeepOut ? radius_m + margin_m : radius_m - margin_m;
  }
  // Signed distance from (north, east) at time t to the real zone's edge, positive on the
  // allowed side.
  double clearance_m(double north, double east, double t_s) const;
};

// The ship that launches and recovers the UAV, at constant velocity; course clockwise from
// north, as the UAV's heading.
struct Vessel {
  double north_m = 0.0;  // at t = 0
  double east_m = 0.0;
  double speed_mps = 0.0;
  double course_rad = 0.0;

  double velocity_north_mps() const;
  double velocity_east_mps() const;
  double north_at(double t_s) const { return north_m + velocity_north_mps() * t_s; }
  double east_at(double t_s) const { return east_m + velocity_east_mps() * t_s; }
};

// The plan ends within radius_m of the vessel's position at the end of the horizon.
struct Recovery {
  double radius_m = 50.0;  // > 0
  // The approach heading (air heading at the end, 0 = north): the last leg lines up with it, and
  // the plan's last heading lies within heading_tolerance_rad of it (any whole number of turns
  // away, the one nearest the start's). Empty: any heading.
  std::optional<double> heading_rad;
  double heading_tolerance_rad = 0.26;  // 15 degrees
  // Set by the online planner when the flight ends within the horizon: the plan is then to be
  // within radius_m of the vessel this long after its start (the node nearest it) instead.
  std::optional<double> within_s;
};

// Thesis Table 3.1. Invariant: every min < max.
struct UavBounds {
  double speed_min_mps = 11.2;
  double speed_max_mps = 26.8;
  double accel_min_mps2 = -3.0;
  double accel_max_mps2 = 3.0;
  double bank_min_rad = -0.52359877559829882;  // -30 deg
  double bank_max_rad = 0.52359877559829882;
};

// Several UAVs in one field (`uavs:`) is at most this many: the NLP's team kernels are
// generated for 2 .. kMaxTeamUavs (codegen/model.py).
inline constexpr int kMaxTeamUavs = 3;

// One UAV of a team (`uavs:` entry): `uav:` is a team of one, named "uav".
struct TeamUav {
  std::string name;  // unique within the team; a file-name stem (mission_<name>.plan)
  UavState start;
  UavBounds bounds;  // Table 3.1 unless the entry says
  // `geo.uav_altitudes_m.<name>`: this UAV's flight altitude in the exports; empty: geo's.
  std::optional<double> altitude_m;
};

struct Horizon {
  int segments = 30;              // S > 0
  double segment_length_s = 1.0;  // T > 0
  // The loader makes kRefined the default; scenarios built in code say.
  MeshKind mesh = MeshKind::kUniform;
  double max_deviation_m = 1.0;   // > 0: the flown deviation a refined mesh is refined to
  int max_refinement_passes = 3;  // >= 0: solves after the first on a refined mesh
  // Set by mesh refinement, never by a scenario file: the node times of a refined pass (the
  // horizon's segments + 1 of them, from 0 to the horizon's end). Empty: S segments of T.
  std::vector<double> refined_node_times_s;

  Mesh node_mesh() const;
  double duration_s() const {
    return refined_node_times_s.empty() ? segments * segment_length_s : refined_node_times_s.back();
  }
};

// A span of plan time [from_s, to_s]; empty when to_s <= from_s.
struct TimeSpan {
  double from_s = 0.0;
  double to_s = -1.0;
  bool empty() const { return to_s <= from_s; }
};

// objective.observe_routed: a routed target to be within radius_m of its believed position at
// the node nearest time_s (the plan's closest approach), a visit row of the NLP.
struct RequiredVisit {
  int target = 0;  // index into scenario.targets
  double time_s = 0.0;
  double radius_m = 0.0;
  int uav = 0;  // which UAV of a team (Scenario::team) makes the visit
};

struct Weights {
  double target = 1.0;  // W_T
  double accel = 1.0;   // W_a
  double bank = 1.0;    // W_r
};

// The thesis's typical weights per objective kind: chapter 4.8.3 for quadratic (10, 120, 5),
// norm (10, 100, 1) and exponential (100, 1, 1); chapter 4.9 with 4 targets for uncertainty
// (10, 1, 0.1). docs/formulation.md rows B6-B8 and B13.
Weights thesis_typical_weights(ObjectiveKind kind);
std::map<ObjectiveKind, Weights> thesis_weights_by_kind();  // every kind

// objective.min_bank_share's default with initial_guess: route (docs/solver.md: on the field
// rows f06, f08 and f09 stop at 3000 iterations without it; with 0.03 all ten end Optimal).
inline constexpr double kFieldMinBankShare = 0.03;

struct Objective {
  ObjectiveKind kind = ObjectiveKind::kUncertainty;
  Weights weights;
  // `objective.weights_by_kind`: the weights to use when this scenario is switched to another
  // kind (iceplan batch's objective axis). Holds every kind; a kind the file does not list
  // keeps thesis_typical_weights(). Not used by a plain solve.
  std::map<ObjectiveKind, Weights> weights_by_kind = thesis_weights_by_kind();
  // `objective.min_bank_share`, for the uncertainty objective: the NLP's bank weight is raised
  // to the one at which banking at the bound throughout costs this share of the target term of
  // a flight that observes nothing (effective_bank_weight, src/nlp/kernel_params.hpp). Over a
  // field of minutes the thesis's weights leave the bank free: the plan weaves from bound to
  // bound between nodes and Ipopt does not converge. 0 keeps the weight as given, as the
  // thesis; the loader's default is kFieldMinBankShare with the route start (the field's
  // pipeline) and 0 otherwise.
  double min_bank_share = 0.0;
  // `objective.observe_routed`, for the uncertainty objective with the route start and target
  // windows: every target the route visits must be observed in its window, as a bound on its
  // uncertainty at the window's end (observation_bound, src/nlp/target_windows.hpp). Without it
  // the objective may trade a routed berg for time at the next. The loader's default is true
  // with the route start and false otherwise.
  bool observe_routed = false;
};

// One Ipopt option passed verbatim: Ipopt has string, integer and numeric options.
struct IpoptOption {
  std::string name;
  std::variant<std::string, int, double> value;
};

// `solver.starts` is at most this: a multi-start beyond it costs more than it has been seen to
// find (docs/benchmarks/2026-12-16-multi-start.md).
inline constexpr int kMaxSolverStarts = 16;

struct SolverSettings {
  HessianMode hessian = HessianMode::kExact;
  LinearSolverKind linear_solver = LinearSolverKind::kStructured;
  double tol = 1e-8;
  int max_iter = 3000;
  int max_memory_mb = 2048;  // the NLP's estimated memory (src/nlp/memory_estimate) must fit
  NlpScaling scaling = NlpScaling::kNone;
  // An offline solve first solves the scenario on a grid of half as many segments over the same
  // horizon and starts from that plan interpolated (src/nlp/coarse_to_fine.*); iceplan mpc's
  // solves ignore it (hot starts are their own).
  bool coarse_to_fine = false;
  std::vector<IpoptOption> ipopt;  // in file order; applied after the settings above
  // iceplan solve: this many differently shaped starts, solved in parallel child processes, the
  // best plan kept (1 .. kMaxSolverStarts; 1 is a single solve).
  int starts = 1;
  // U >= 0 as a bound on every uncertainty state: U is an uncertainty, and without the bound a
  // long horizon lets the NLP drive it negative (objective -1e9). The thesis had no bound; its
  // files pin false.
  bool uncertainty_nonnegative = true;
  // iceplan solve with the uncertainty objective: each target modelled only in its window
  // (src/nlp/target_windows.hpp), the cost of an iteration linear in the targets. The loader's
  // default is true; scenarios built in code say, and the thesis files pin false.
  bool target_windows = false;
};

// Air velocity over ground, added to the position rates.
struct Wind {
  double north_mps = 0.0;
  double east_mps = 0.0;
};

// What the planner's own model assumes (the thesis planned with stationary / none).
struct PlannerModel {
  bool targets_constant_velocity = false;  // `targets: constant_velocity`
  bool wind_known = false;                 // `wind: known`
};

// A target that the radar reports only during the flight: unknown to the planner before at_s.
struct LateReport {
  std::string target;  // a name in targets
  double at_s = 0.0;   // flight time, within the flight
};

struct MpcSettings {
  double duration_s = 30.0;
  double replan_every_s = 2.0;  // a positive multiple of segment_length_s, <= the horizon
  double target_update_every_s = 1.0;
  bool warm_start = true;
  double max_cpu_time_s = 1.0;  // per re-solve (Ipopt max_cpu_time); the first plan, made
                                // before take-off, has no budget
  std::vector<int> inject_failures_at_steps;  // fault injection for tests: these solves fail
  // Fault injection for a team (uavs:): at these steps the team's new plan does not reach the
  // UAV named (its uplink failed), which flies its previous plan on (iceplan/mpc.hpp).
  struct UavFailures {
    std::string uav;
    std::vector<int> steps;
  };
  std::vector<UavFailures> inject_uav_failures_at_steps;

  std::vector<LateReport> reports;
  // Re-route when the beliefs change: a re-plan after a late report, or after a target moved
  // more than a few sensor footprints from where the last route had it, is solved cold from a
  // new route (with initial_guess: route) instead of hot from the previous plan.
  bool reroute = true;
};

struct Scenario {
  std::string name;
  std::string source_path;  // the file it was loaded from ("" when built in code)
  Horizon horizon;
  // The (first) UAV: `uav:`, or `uavs:`' first entry (team[0].start and .bounds).
  UavState start;
  UavBounds bounds;
  // `uavs:`, 2 .. kMaxTeamUavs UAVs planned together on the shared uncertainty; empty with
  // `uav:`. Invariant: team[0]'s start and bounds are `start` and `bounds`.
  std::vector<TeamUav> team;
  // `separation_m` (with `uavs:`): the least horizontal distance between any two UAVs at every
  // node and collocation point. Two UAVs that start closer (a shared launch point) are held
  // to a distance that grows from theirs as fast as the bounds let two UAVs part, at half that
  // rate (separation_radius_m, src/nlp/kernel_params.hpp), up to separation_m. 0: none.
  double separation_m = 0.0;
  std::vector<Target> targets;   // unique names
  UncertaintyModel uncertainty;  // scenario-wide defaults (already applied to each target)
  Objective objective;
  double exponential_k = 0.007;  // scenario-wide default (already applied to each target)
  SolverSettings solver;
  // The loader makes kRoute the default for two targets or more; scenarios built in code say.
  InitialGuessKind initial_guess = InitialGuessKind::kStraight;
  std::string output_dir;  // default "out/<name>"
  Wind wind;
  PlannerModel planner;
  std::optional<GeoReference> geo;
  std::optional<MpcSettings> mpc;
  std::vector<Zone> zones;  // unique names
  std::optional<Vessel> vessel;
  std::optional<Recovery> recovery;  // requires a vessel
  // Set by the offline solve's passes (src/nlp/passes.cpp) with solver.target_windows, never by
  // a scenario file: each modelled target's window, the time in which its uncertainty is a state
  // of the NLP (src/nlp/target_windows.hpp). Empty: every target over the whole horizon.
  std::vector<TimeSpan> uncertainty_windows_s;
  // Set by the offline solve's passes with objective.observe_routed, never by a scenario file:
  // the route's visits, which visit rows hold within their footprint (required_visits); and
  // those of them whose uncertainty at the end of their window is bounded by observation_bound
  // (src/nlp/target_windows.hpp): the ones the route start passes within 2/k.
  std::vector<int> observed_targets;
  std::vector<int> uncertainty_bounded_targets;
  // Set by the offline solve's passes with objective.observe_routed, never by a scenario file:
  // the visit rows of the NLP (src/nlp/layout.hpp).
  std::vector<RequiredVisit> required_visits;
  // Set by iceplan mpc's beliefs, never by a scenario file: the flight ends this long after the
  // plan's time 0, so the route need not plan visits past it. Empty: the horizon's end.
  std::optional<double> flight_left_s;

  // The number of uncertainty states K in the NLP: one per target for the uncertainty
  // objective, none otherwise.
  // 1 with `uav:`, team.size() with `uavs:`.
  int num_uavs() const { return team.empty() ? 1 : static_cast<int>(team.size()); }

  int num_modelled_targets() const {
    return objective.kind == ObjectiveKind::kUncertainty ? static_cast<int>(targets.size()) : 0;
  }
};

// "--set key.path=value" as given on the command line.
struct Override {
  std::string key_path;  // e.g. "horizon.segments", "solver.ipopt.print_level"
  std::string value;     // parsed as a YAML scalar or flow collection
};

// Throws ScenarioError when `key_path` is not of the form horizon.segments or
// targets[0].north_m (whether the key exists is the loader's to say).
void check_key_path(const std::string& key_path);

// Parses "key.path=value"; throws ScenarioError naming the malformed text.
Override parse_override(const std::string& text);

// Loads, applies the overrides (each as if it had been written in the file at that key
// path) and validates. Throws ScenarioError on the first problem found.
Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides = {});

// A scenario file's text (ScenarioError naming the file when it cannot be read), for callers
// that load one file under many overrides (a sweep) and read it once.
std::string read_scenario_file(const std::string& path);

// The same from YAML text; `origin` names the source in error messages.
Scenario load_scenario_text(const std::string& yaml_text, const std::string& origin,
                            const std::vector<Override>& overrides = {});

// Every value of `scenario` in its range and in step with the others (the ranges and their
// reasons: src/scenario/validate.hpp); ScenarioError naming the file, key, value and range.
// load_scenario() has run it; code that builds or changes a Scenario runs it itself.
void validate(const Scenario& scenario);

// What flying a scenario online (iceplan mpc, run_mpc) needs beyond validate(): an mpc: section;
// ScenarioError at key mpc otherwise.
void require_mpc_section(const Scenario& scenario);

}  // namespace iceplan
