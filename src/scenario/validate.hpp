// The values of a Scenario checked, once for every command: each quantity against its range
// (the constants below, each with its reason) and against the quantities it depends on (a
// start speed within the speed bounds, a re-planning period in whole segments, a failure
// injected at a step of the flight). load_scenario() runs it, so `iceplan check`, `solve`, `mpc`
// and every run of a batch refuse the same scenarios; code that builds a Scenario runs it
// through iceplan::validate(). The loader (schema.cpp) checks the form: keys, types, enums,
// names, lists, a grid's shape, and the geo origin it places positions about.
#pragma once

#include <cmath>
#include <functional>
#include <optional>
#include <string>

#include "iceplan/scenario.hpp"
#include "scenario/limit.hpp"

namespace iceplan {

// ------------------------------------------------------------------------------------------
// The ranges. Keys in metres, seconds, m/s as the scenario file spells them.

// The horizon. A segment from a millisecond (a fast control loop) to ten minutes (a long leg):
// below, the collocation's Jacobian is as ill-conditioned as 1e-300 s (Restoration_Failed);
// above, the UAV flies kilometres between collocation points and Hermite-Simpson misses the turns.
inline constexpr Limit kSegmentLength_s = closed(1e-3, 600.0);
// At least one segment; how many fit is the memory estimate's to say (solver.max_memory_mb,
// measured with the targets and zones), together with the horizon's length below.
inline constexpr Limit kSegments = closed(1.0, kInf);
// segments * segment_length_s: a day, longer than any small UAV stays up (the thesis: 15 s to
// 5 min; online planning re-plans over a horizon of minutes).
inline constexpr double kMaxHorizon_s = 86400.0;
// Mesh refinement: a tolerance from a millimetre (RK4 itself is far below it at T / 10) to 10 km
// (beyond, the check means nothing); at most 10 passes (each at least doubles the segments it
// splits: 10 are 1000 times as many, past any memory the solve is allowed).
inline constexpr Limit kMaxDeviation_m = closed(1e-3, 1e4);
inline constexpr Limit kRefinementPasses = closed(0.0, 10.0);

// The UAV (thesis Table 3.1: 11.2 to 26.8 m/s, +-3 m/s^2, +-30 deg). Airspeed, of the bounds and
// the start alike: a fixed wing stalls long before 1 m/s (and the turn rate g tan(phi) / V
// grows without bound as V -> 0); beyond 150 m/s (540 km/h) it is a jet, not the small UAV
// of this point-mass model (1e300: the plan "solved" as if there were no top speed).
inline constexpr Limit kAirspeed_mps = closed(1.0, 150.0);
// Along-track acceleration: +-5 g is beyond what a small airframe's thrust and drag give.
inline constexpr Limit kAcceleration_mps2 = closed(-50.0, 50.0);
// Bank: +-90 deg is a knife edge, where the turn rate g tan(phi) / V blows up.
inline constexpr Limit kBank_deg = open(-90.0, 90.0);
// A heading or a course, clockwise from north: any angle of a few turns; beyond 1000 rad (159
// turns) no heading is meant, and the NLP's heading variable loses the digits of its turn rate.
inline constexpr Limit kAngle_rad = closed(-1000.0, 1000.0);

// A team (`uavs:`): two UAVs at least (one is `uav:`), kMaxTeamUavs at most (the NLP's team
// kernels are generated for 2 .. kMaxTeamUavs, codegen/model.py).
inline constexpr Limit kTeamSize = closed(2.0, kMaxTeamUavs);
// separation_m, the least distance between two UAVs of a team: from none to a kilometre. A small
// UAV's wingspan, its GPS error and a gust's push between two nodes ask for tens of metres;
// a kilometre no longer keeps two UAVs apart but divides the field between them, which the
// shared uncertainty already does, and two UAVs launched from one deck would spend minutes of
// the horizon parting to it (separation_radius_m grows at half the rate the bounds allow).
inline constexpr Limit kSeparation_m = closed(0.0, 1000.0);

// Every position (north and east of the origin: the UAV's start, a target, a zone's centre, the
// vessel) within a survey extent of 1000 km: beyond a small UAV's range from its ship, and where
// the flat tangent plane is already 78 km off the sea surface (docs/usage.md, positions).
inline constexpr Limit kPosition_m = closed(-1.0e6, 1.0e6);
// The geo: origin. Latitude and longitude as the world has them; the origin's height above the
// WGS84 ellipsoid from the deepest dry land (-430 m) to above Everest (8849 m), the sea surface
// lying within 110 m of the ellipsoid; the flight's altitude above the origin from the surface to
// 20 km, above any small UAV's ceiling (for geo.altitude_m and each of geo.uav_altitudes_m). (The
// loader checks the latitude and longitude itself, as it reads them: it places positions given in
// degrees about them.)
inline constexpr Limit kLatitudeRange = closed(-90.0, 90.0);
inline constexpr Limit kLongitudeRange = closed(-180.0, 180.0);
inline constexpr Limit kOriginAltitude_m = closed(-500.0, 9000.0);
inline constexpr Limit kFlightAltitude_m = closed(0.0, 20000.0);

// The world at sea. Wind, each component of the air's velocity over the ground: a category-5
// hurricane's sustained wind passes 70 m/s; no UAV this size flies in a third of it, but a study
// may ask (1e300: Diverging_Iterates).
inline constexpr Limit kWind_mps = closed(-75.0, 75.0);
// A vessel's speed: an icebreaker makes 8 m/s, a fast ferry 20; 25 m/s (49 kn) is beyond any ship
// that launches a UAV in ice (1e300: a 300-digit distance printed).
inline constexpr Limit kVesselSpeed_mps = closed(0.0, 25.0);
// A target's or a zone's drift, each component: icebergs drift at up to 1 m/s and sea ice at 1.5,
// the strongest currents run at 2.5; a zone on another ship moves as fast as a vessel may
// (kVesselSpeed_mps), and a zone on the vessel does (1e300: Invalid_Number_Detected).
inline constexpr Limit kDrift_mps = closed(-25.0, 25.0);

// Zones. A radius from a buoy's centimetres (not 0: a point is no zone) to the survey extent; a
// margin from none to the survey extent (and, for keep_in, below the radius).
inline constexpr Limit kZoneRadius_m = positive_up_to(1.0e6);
inline constexpr Limit kZoneMargin_m = closed(0.0, 1.0e6);
// The recovery: within a net's or a deck's metres of the vessel (below a metre is finer than the
// RK4 re-simulation checks a plan) up to 100 km, beyond which it is no recovery.
inline constexpr Limit kRecoveryRadius_m = closed(1.0, 1.0e5);
// Below a hundredth of a radian the approach is a line no guidance holds in gusts; above pi it
// allows every heading.
inline constexpr Limit kHeadingTolerance_rad = closed(0.01, M_PI);

// The uncertainty model, dU/dt = U (alpha - b exp(-k rho)) + gamma (thesis 4.9: alpha 0 to 0.1,
// b 5, k 0.02 to 0.05, gamma 50 to 150, initial 100). U is in the thesis's arbitrary units.
// alpha, 1/s: at |alpha| = 1 the uncertainty changes e-fold every second unobserved.
inline constexpr Limit kUncertaintyAlpha_per_s = closed(-1.0, 1.0);
// b, 1/s: the observation's rate overhead; 100 is 20 times the thesis's.
inline constexpr Limit kUncertaintyB_per_s = closed(0.0, 100.0);
// k, 1/m: 1/k is the distance over which observation fades e-fold: from 10 cm; 0 sees all alike.
inline constexpr Limit kUncertaintyK_per_m = closed(0.0, 10.0);
// gamma, U/s: the uncertainty added every second: not below 0 (U would go negative, which no
// uncertainty does) and 100 times the thesis's at most (1e300: Diverging_Iterates).
inline constexpr Limit kUncertaintyGamma_per_s = closed(0.0, 1.0e4);
// initial, U: from certainty (0) to 10^4 times the thesis's 100.
inline constexpr Limit kUncertaintyInitial = closed(0.0, 1.0e6);
// alpha times the horizon (segments * segment_length_s) at most: unobserved, U grows as
// exp(alpha t), and U(0) e^30 (up to 1e19) already nears Ipopt's diverging-iterates limit, 1e20.
inline constexpr double kMaxUncertaintyGrowth = 30.0;

// The objective. Weights: the thesis's are 0.1 to 120, its terms (squared distances) up to 1e4;
// beyond 1e6 one term makes the others vanish below the solver's tolerance. exponential_k, 1/m:
// 1/k is the distance over which exp(-k d) fades e-fold, from 10 cm (the thesis: 0.007, 140 m).
inline constexpr Limit kWeight = closed(0.0, 1.0e6);
// A share of an objective term: a fraction.
inline constexpr Limit kShare = closed(0.0, 1.0);
inline constexpr Limit kExponentialK_per_m = positive_up_to(10.0);

// The solver's settings (not quantities: what Ipopt and the memory estimate accept).
inline constexpr Limit kSolverTolerance = kPositive;
inline constexpr Limit kSolverMaxIterations = kNonNegative;
// Beyond a TiB the estimate's row count would pass int indices (src/nlp/layout.hpp).
inline constexpr Limit kSolverMemory_mb = closed(1.0, 1024.0 * 1024.0);
inline constexpr Limit kSolverStarts = closed(1.0, kMaxSolverStarts);

// Online planning (mpc:). A flight of a day at most (kMaxHorizon_s's reason); a re-planning
// period, a target-position update period and a per-solve CPU budget from a millisecond's tick:
// an hour per solve is no longer online planning.
inline constexpr Limit kFlightDuration_s = positive_up_to(kMaxHorizon_s);
inline constexpr Limit kMpcPeriod_s = closed(1e-3, kMaxHorizon_s);
inline constexpr Limit kSolveCpuTime_s = closed(1e-3, 3600.0);

// ------------------------------------------------------------------------------------------

// Where a value of the Scenario was given, for the message about it.
struct ValueSite {
  std::string file;  // the scenario file, "--set" (kOverrideSource) or "<scenario>"
  int line = 0;      // 1-based; 0 when unknown (a --set value, a Scenario built in code)
  int column = 0;
  std::string key;                     // the key path as the file spells it
  std::optional<std::string> written;  // the value as written; nullopt when not written
  bool is_default = false;             // not written: the default applies
};

// The site of a key path of the Scenario: "horizon.segments", "uav.bounds.bank_deg[0]",
// "targets[3].drift_north_mps" (3 indexes scenario.targets, after grids are expanded).
using SiteOf = std::function<ValueSite(const std::string& key)>;

// Throws ScenarioError at the first value out of its range or at odds with another, naming the
// site's file, line and column, the key, the value and the range.
void validate(const Scenario& scenario, const SiteOf& site_of);

// The online flight's re-planning: every mpc.replan_every_s rounded to whole segments from t = 0
// until mpc.duration_s, the last period cut short: `count` periods of `period_s`.
struct ReplanSchedule {
  double period_s = 0.0;
  int count = 0;
};
ReplanSchedule replan_schedule(const Horizon& horizon, const MpcSettings& mpc);

}  // namespace iceplan
