#include "route/guidance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "iceplan/dynamics.hpp"
#include "iceplan/simulate.hpp"
#include "route/dubins.hpp"
#include "route/tour.hpp"

namespace iceplan::route {
namespace {

// Inputs stay this share of their range inside the bounds, so that Ipopt starts strictly inside.
constexpr double kInteriorShare = 0.05;
// Heading and speed loops: first order, with time constants no shorter than two segments so
// that first-order hold between nodes does not make them ring.
constexpr double kHeadingGain_per_s = 0.8;
constexpr double kSpeedGain_per_s = 0.5;
constexpr double kMinLoopSegments = 2.0;
// The way home is started when the time left is this factor over the straight-line estimate
// (and a turn), plus time to settle into the loiter over the vessel. At 1.5 the start of f10
// (scenarios/field/) turned home with three routed visits left, 2 km out; at 1.2 it flies them
// and ends 2 m from the vessel (f03 34 m, f09 22 m, against 73 m and 97 m).
constexpr double kHomeTimeFactor = 1.2;
constexpr double kHomeSettle_s = 10.0;
// The approach's Dubins path turns this much wider than the guidance's bank allows.
constexpr double kApproachRadiusFactor = 1.5;
// Halvings of the approach's final straight: to a millimetre over kilometres.
constexpr int kApproachBisections = 24;
// Beyond this many approach radii of path the approach is flown at up to the cruise speed: only
// its last turns need the loiter's speed (at the loiter's speed throughout, a recovery 2 km away
// made the approach due 200 s before the end, and f10's start left five visits unflown; at 4
// radii a final turn was entered too fast, RouteStart.ComesHomeOnTheApproachHeading).
constexpr double kApproachFastRadii = 8.0;
// Keep-out circles are passed this much wider than their planning radius.
constexpr double kZoneClearanceFactor = 1.3;
// The fixed point of a segment: node j+1's input depends on the state it reaches.
constexpr int kSegmentIterations = 3;

struct Aim {
  double north_m = 0.0;
  double east_m = 0.0;
  double speed_mps = 0.0;
};

class Guide {
 public:
  Guide(const Scenario& scenario, const Route& route)
      : scenario_(scenario),
        route_(route),
        model_(planner_model(scenario)),
        beliefs_(planner_targets(scenario)) {
    const UavBounds& b = scenario.bounds;
    const double bank = guidance_bank_limit_rad(b);
    bank_lo_ = std::max(-bank, b.bank_min_rad + kInteriorShare * (b.bank_max_rad - b.bank_min_rad));
    bank_hi_ = std::min(bank, b.bank_max_rad - kInteriorShare * (b.bank_max_rad - b.bank_min_rad));
    accel_lo_ = b.accel_min_mps2 + kInteriorShare * (b.accel_max_mps2 - b.accel_min_mps2);
    accel_hi_ = b.accel_max_mps2 - kInteriorShare * (b.accel_max_mps2 - b.accel_min_mps2);
    speed_lo_ = b.speed_min_mps + kInteriorShare * (b.speed_max_mps - b.speed_min_mps);
    speed_hi_ = b.speed_max_mps - kInteriorShare * (b.speed_max_mps - b.speed_min_mps);
    const double T = scenario.horizon.segment_length_s;
    heading_gain_ = std::min(kHeadingGain_per_s, 1.0 / (kMinLoopSegments * T));
    approach_margin_s_ = std::max(kMinLoopSegments * T, 1.0 / kHeadingGain_per_s);
    // The approach is flown at about the loiter's speed (the slowest inside the bounds), with
    // room in the bank to correct.
    approach_radius_m_ = kApproachRadiusFactor * speed_lo_ * speed_lo_ /
                         (kGravity_mps2 * std::tan(std::min(-bank_lo_, bank_hi_)));
    speed_gain_ = std::min(kSpeedGain_per_s, 1.0 / (kMinLoopSegments * T));
    last_seen_s_.assign(scenario.targets.size(), -std::numeric_limits<double>::infinity());
    on_route_.assign(scenario.targets.size(), 0);
    for (const RouteVisit& v : route.visits) on_route_[static_cast<std::size_t>(v.target)] = 1;
    model_.targets.clear();  // the UAV alone: the guidance needs no uncertainty states
  }

  const ContinuousModel& model() const { return model_; }

  Input command(const Eigen::VectorXd& x, double t_s) const {
    if (phase_ == Phase::kApproach) return approach_command(x, t_s);
    const Aim aim = current_aim(x, t_s);
    const double pn = x[state::kNorth], pe = x[state::kEast];
    const double speed = x[state::kSpeed], heading = x[state::kHeading];
    const double course =
        avoid_zones(pn, pe, std::atan2(aim.east_m - pe, aim.north_m - pn), aim, t_s);
    // Wind triangle: the air heading whose ground track is the course.
    const double cross_wind =
        -model_.wind.north_mps * std::sin(course) + model_.wind.east_mps * std::cos(course);
    const double wanted = course - std::asin(std::clamp(cross_wind / speed, -0.95, 0.95));
    const double error = wrap_to_pi(wanted - heading);
    const double turn_rate = heading_gain_ * error;
    Input u;
    u.bank_rad = std::clamp(std::atan(speed * turn_rate / kGravity_mps2), bank_lo_, bank_hi_);
    u.accel_mps2 = std::clamp(speed_gain_ * (aim.speed_mps - speed), accel_lo_, accel_hi_);
    return u;
  }

  // After a segment ending at t_s in state x, with the closest approach to the current goal
  // during it: moves on to the next goal when this one is reached.
  void advance(const Eigen::VectorXd& x, double t_s, double closest_m, double end_distance_m) {
    if (phase_ == Phase::kRoute || phase_ == Phase::kRevisit) {
      const int target = goal_target();
      const double footprint =
          1.0 / scenario_.targets[static_cast<std::size_t>(target)].uncertainty.k;
      const double capture = kVisitReachShareOfFootprint * footprint;  // as the route plans
      const bool passed = closest_m <= footprint && end_distance_m > closest_m;
      if (closest_m <= capture || passed) {
        last_seen_s_[static_cast<std::size_t>(target)] = t_s;
        if (phase_ == Phase::kRoute) ++next_visit_;
        choose_goal(x, t_s);
      } else if (must_head_home(x, t_s)) {
        phase_ = Phase::kHome;
      }
    }
    // Whatever the phase: the recovery comes before further visits.
    if (phase_ != Phase::kApproach && approach_due(x, t_s)) phase_ = Phase::kApproach;
  }

  // Distance from (north, east) at t_s to the current goal.
  double goal_distance(double north, double east, double t_s) const {
    const Aim aim = goal_position(t_s);
    return std::hypot(aim.north_m - north, aim.east_m - east);
  }

  void start(const Eigen::VectorXd& x) { choose_goal(x, 0.0); }

 private:
  // kApproach: with recovery.heading_rad, the last leg, a Dubins path onto the vessel's pose at
  // the end.
  enum class Phase { kRoute, kRevisit, kHome, kApproach };

  int goal_target() const {
    return phase_ == Phase::kRoute ? route_.visits[next_visit_].target : revisit_target_;
  }

  Aim goal_position(double t_s) const {
    if (phase_ == Phase::kHome || phase_ == Phase::kApproach) {
      const Vessel& v = *scenario_.vessel;
      return {v.north_at(t_s), v.east_at(t_s), speed_lo_};
    }
    const TargetMotion& m = beliefs_[static_cast<std::size_t>(goal_target())];
    return {m.north_at(t_s), m.east_at(t_s), route_.cruise_airspeed_mps};
  }

  Aim current_aim(const Eigen::VectorXd& x, double t_s) const {
    Aim aim = goal_position(t_s);
    aim.speed_mps = std::clamp(aim.speed_mps, speed_lo_, speed_hi_);
    if (phase_ == Phase::kHome) {
      const double d = std::hypot(aim.north_m - x[state::kNorth], aim.east_m - x[state::kEast]);
      // Cruise home, slow down for the loiter once near.
      if (d > 4.0 * route_.turn_radius_m) aim.speed_mps = cruise_speed();
    }
    return aim;
  }

  double recovery_time_s() const {
    return scenario_.recovery->within_s.value_or(scenario_.horizon.segments *
                                                 scenario_.horizon.segment_length_s);
  }

  // The approach in the air frame, where the UAV flies Dubins paths at its airspeed: from the
  // pose x at t_s onto the line through the vessel's position at the recovery time along the
  // approach heading, `extra_m` before that position (the rest is flown straight).
  DubinsPath approach_path(const Eigen::VectorXd& x, double t_s, double extra_m, Pose& from) const {
    const Vessel& v = *scenario_.vessel;
    const double end_s = recovery_time_s();
    const double heading = *scenario_.recovery->heading_rad;
    const Wind& w = model_.wind;
    from = {x[state::kNorth] - w.north_mps * t_s, x[state::kEast] - w.east_mps * t_s,
            x[state::kHeading]};
    const Pose to{v.north_at(end_s) - w.north_mps * end_s - extra_m * std::cos(heading),
                  v.east_at(end_s) - w.east_mps * end_s - extra_m * std::sin(heading), heading};
    return shortest_dubins_path(from, to, approach_radius_m_);
  }

  // Time to turn onto the approach: with the same slack as the way home (an early start is
  // flown off on a longer final straight, see approach_command).
  bool approach_due(const Eigen::VectorXd& x, double t_s) const {
    if (!recovering() || !scenario_.recovery->heading_rad) return false;
    Pose from;
    const double length_m = approach_path(x, t_s, 0.0, from).length_m();
    const double slow_m = std::min(length_m, kApproachFastRadii * approach_radius_m_);
    const double needed_s = (length_m - slow_m) / cruise_speed() + slow_m / speed_lo_;
    return recovery_time_s() - t_s <= kHomeTimeFactor * needed_s + kHomeSettle_s;
  }

  // Steer along the approach path (its heading a segment's flight further on), with the final
  // straight lengthened so that at the loiter's speed it ends at the recovery time.
  Input approach_command(const Eigen::VectorXd& x, double t_s) const {
    Pose from;
    const double time_left_s = std::max(recovery_time_s() - t_s, 0.0);
    const double budget_m = time_left_s * speed_lo_;
    DubinsPath path = approach_path(x, t_s, 0.0, from);
    double extra_m = 0.0;
    if (path.length_m() < budget_m) {  // early: the largest extension that still fits
      double lo = 0.0, hi = budget_m;
      for (int i = 0; i < kApproachBisections; ++i) {
        const double mid = 0.5 * (lo + hi);
        (approach_path(x, t_s, mid, from).length_m() + mid <= budget_m ? lo : hi) = mid;
      }
      extra_m = lo;
      path = approach_path(x, t_s, extra_m, from);
    }
    const double speed = x[state::kSpeed];
    double turn_rate = 0.0;
    if (path.length_m() > time_left_s * speed_hi_) {
      // Past the vessel's pose (the next path would loop back round) or too late to fly it:
      // hold the approach heading.
      turn_rate = heading_gain_ * wrap_to_pi(*scenario_.recovery->heading_rad - x[state::kHeading]);
    } else {
      const double look_ahead_m = speed * scenario_.horizon.segment_length_s;
      const double wanted = pose_along(from, path, look_ahead_m).heading_rad;
      turn_rate = wrap_to_pi(wanted - x[state::kHeading]) * speed / look_ahead_m;
    }
    // Near the end no faster than the speed whose turns the approach radius allows.
    const double top_speed =
        path.length_m() > kApproachFastRadii * approach_radius_m_
            ? speed_hi_
            : std::min(speed_hi_, std::sqrt(kApproachRadiusFactor) * speed_lo_);
    const double aim_speed =
        std::clamp((path.length_m() + extra_m) / std::max(time_left_s, approach_margin_s_),
                   speed_lo_, top_speed);
    Input u;
    u.bank_rad = std::clamp(std::atan(speed * turn_rate / kGravity_mps2), bank_lo_, bank_hi_);
    u.accel_mps2 = std::clamp(speed_gain_ * (aim_speed - speed), accel_lo_, accel_hi_);
    return u;
  }

  double cruise_speed() const {
    return std::clamp(route_.cruise_airspeed_mps, speed_lo_, speed_hi_);
  }

  bool recovering() const { return scenario_.recovery.has_value() && scenario_.vessel.has_value(); }

  // With recovery: the time left is only just enough to fly home at the cruise speed.
  bool must_head_home(const Eigen::VectorXd& x, double t_s) const {
    if (!recovering()) return false;
    const double horizon_s = scenario_.horizon.duration_s();
    const Vessel& v = *scenario_.vessel;
    const double d =
        std::hypot(v.north_at(t_s) - x[state::kNorth], v.east_at(t_s) - x[state::kEast]);
    const double needed =
        kHomeTimeFactor * (d + M_PI * route_.turn_radius_m) / route_.cruise_airspeed_mps +
        kHomeSettle_s;
    return horizon_s - t_s < needed;
  }

  void choose_goal(const Eigen::VectorXd& x, double t_s) {
    if (must_head_home(x, t_s)) {
      phase_ = Phase::kHome;
      return;
    }
    if (next_visit_ < route_.visits.size()) {
      phase_ = Phase::kRoute;
      return;
    }
    // The planned tour is done: revisit the target on it unseen for longest (not the one just
    // left), or go home.
    int best = -1;
    for (std::size_t t = 0; t < on_route_.size(); ++t) {
      if (!on_route_[t] || last_seen_s_[t] >= t_s) continue;
      if (best < 0 || last_seen_s_[t] < last_seen_s_[static_cast<std::size_t>(best)])
        best = static_cast<int>(t);
    }
    if (best < 0) {  // one target on the tour (or none, when recovering): circle it
      phase_ = route_.visits.empty() ? Phase::kHome : Phase::kRevisit;
      if (!route_.visits.empty()) revisit_target_ = route_.visits.back().target;
      return;
    }
    phase_ = Phase::kRevisit;
    revisit_target_ = best;
  }

  // The course to fly from (pn, pe) towards the aim, bent onto the tangent of a keep-out circle
  // that the straight line would cross.
  double avoid_zones(double pn, double pe, double course, const Aim& aim, double t_s) const {
    for (const Zone& zone : scenario_.zones) {
      if (zone.kind != ZoneKind::kKeepOut) continue;
      const double radius = kZoneClearanceFactor * zone.planning_radius_m();
      const double cn = zone.north_at(t_s) - pn, ce = zone.east_at(t_s) - pe;
      const double an = aim.north_m - pn, ae = aim.east_m - pe;
      const double aim_distance = std::hypot(an, ae);
      const double centre_distance = std::hypot(cn, ce);
      if (aim_distance <= 0.0) continue;
      const double along = (cn * an + ce * ae) / aim_distance;
      const double off = std::abs(cn * ae - ce * an) / aim_distance;
      const bool crosses = along > 0.0 && along < aim_distance + radius && off < radius;
      if (!crosses && centre_distance >= radius) continue;
      const double side = (cn * ae - ce * an) >= 0.0 ? 1.0 : -1.0;  // aim left or right of centre
      const double to_centre = std::atan2(ce, cn);
      if (centre_distance <= radius) {
        course = to_centre + side * (0.5 * M_PI + 0.3);
      } else {
        course = to_centre + side * std::asin(radius / centre_distance);
      }
    }
    return course;
  }

  const Scenario& scenario_;
  const Route& route_;
  ContinuousModel model_;
  std::vector<TargetMotion> beliefs_;
  double bank_lo_, bank_hi_, accel_lo_, accel_hi_, speed_lo_, speed_hi_;
  double heading_gain_, speed_gain_;
  double approach_margin_s_;  // the approach's slack in time
  double approach_radius_m_;
  Phase phase_ = Phase::kRoute;
  std::size_t next_visit_ = 0;
  int revisit_target_ = -1;
  std::vector<double> last_seen_s_;
  std::vector<char> on_route_;
};

}  // namespace

Eigen::MatrixXd guided_inputs(const Scenario& scenario, const Route& route) {
  const int segments = scenario.horizon.segments;
  const double T = scenario.horizon.segment_length_s;
  Eigen::MatrixXd inputs = Eigen::MatrixXd::Zero(segments + 1, input::kCount);
  const bool recovering = scenario.recovery.has_value() && scenario.vessel.has_value();
  if (route.visits.empty() && !recovering) return inputs;  // nothing to fly to: straight flight
  Guide guide(scenario, route);
  const FirstOrderHoldFlight flight(guide.model(), inputs, T, segments * T);
  Eigen::VectorXd x(state::kNumUav);
  x << scenario.start.north_m, scenario.start.east_m, scenario.start.speed_mps,
      scenario.start.heading_rad;
  guide.start(x);
  auto set_input = [&](int node, const Input& u) {
    inputs(node, input::kAccel) = u.accel_mps2;
    inputs(node, input::kBank) = u.bank_rad;
  };
  set_input(0, guide.command(x, 0.0));
  for (int s = 0; s < segments; ++s) {
    Eigen::VectorXd end = x;
    double closest = std::numeric_limits<double>::infinity();
    inputs.row(s + 1) = inputs.row(s);
    for (int iteration = 0; iteration <= kSegmentIterations; ++iteration) {
      end = x;
      closest = guide.goal_distance(end[state::kNorth], end[state::kEast], s * T);
      for (int k = s * kSimulationSubsteps; k < (s + 1) * kSimulationSubsteps; ++k) {
        end = flight.step(k, end);
        closest = std::min(closest, guide.goal_distance(end[state::kNorth], end[state::kEast],
                                                        flight.time_s(k + 1)));
      }
      if (iteration < kSegmentIterations) set_input(s + 1, guide.command(end, (s + 1) * T));
    }
    guide.advance(end, (s + 1) * T, closest,
                  guide.goal_distance(end[state::kNorth], end[state::kEast], (s + 1) * T));
    // Node s+1's input was chosen for the goal before; the next segment starts from the new one.
    x = end;
  }
  return inputs;
}

}  // namespace iceplan::route
