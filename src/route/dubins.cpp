#include "route/dubins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace iceplan::route {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

double mod2pi(double angle) {
  const double wrapped = angle - kTwoPi * std::floor(angle / kTwoPi);
  return wrapped >= kTwoPi ? 0.0 : wrapped;
}

// +1 for a positive (heading-increasing) arc, -1 for a negative one, 0 for a straight piece.
std::array<int, 3> turns_of(DubinsWord word) {
  switch (word) {
    case DubinsWord::kPSP:
      return {1, 0, 1};
    case DubinsWord::kNSN:
      return {-1, 0, -1};
    case DubinsWord::kPSN:
      return {1, 0, -1};
    case DubinsWord::kNSP:
      return {-1, 0, 1};
    case DubinsWord::kNPN:
      return {-1, 1, -1};
    case DubinsWord::kPNP:
      return {1, -1, 1};
  }
  return {0, 0, 0};
}

Pose advance(const Pose& pose, int turn, double length_m, double radius_m) {
  Pose next = pose;
  if (turn == 0) {
    next.north_m += length_m * std::cos(pose.heading_rad);
    next.east_m += length_m * std::sin(pose.heading_rad);
    return next;
  }
  next.heading_rad = pose.heading_rad + turn * length_m / radius_m;
  next.north_m += turn * radius_m * (std::sin(next.heading_rad) - std::sin(pose.heading_rad));
  next.east_m += turn * radius_m * (std::cos(pose.heading_rad) - std::cos(next.heading_rad));
  return next;
}

// A turn of `turn` (+-1) then a straight line to the point, or nothing when the point lies
// inside that turn's circle.
bool turn_then_straight(const Pose& from, int turn, double north_m, double east_m, double radius_m,
                        PointPath& path) {
  const double centre_north = from.north_m - turn * radius_m * std::sin(from.heading_rad);
  const double centre_east = from.east_m + turn * radius_m * std::cos(from.heading_rad);
  const double vn = north_m - centre_north, ve = east_m - centre_east;
  const double centre_distance = std::hypot(vn, ve);
  if (centre_distance < radius_m) return false;
  const double straight = std::sqrt(centre_distance * centre_distance - radius_m * radius_m);
  const double tangent_heading = std::atan2(ve, vn) + turn * std::atan2(radius_m, straight);
  double arc = mod2pi(turn * (tangent_heading - from.heading_rad));
  if (arc > kTwoPi - 1e-12) arc = 0.0;
  path.length_m = radius_m * arc + straight;
  path.arrival_heading_rad = from.heading_rad + turn * arc;
  path.final_straight_m = straight;
  return true;
}

}  // namespace

double wrap_to_pi(double angle_rad) { return mod2pi(angle_rad + M_PI) - M_PI; }

DubinsPath shortest_dubins_path(const Pose& from, const Pose& to, double radius_m) {
  const double dn = to.north_m - from.north_m, de = to.east_m - from.east_m;
  const double d = std::hypot(dn, de) / radius_m;
  const double theta = d > 0.0 ? mod2pi(std::atan2(de, dn)) : 0.0;
  const double alpha = mod2pi(from.heading_rad - theta);
  const double beta = mod2pi(to.heading_rad - theta);
  const double sa = std::sin(alpha), sb = std::sin(beta);
  const double ca = std::cos(alpha), cb = std::cos(beta);
  const double c_ab = std::cos(alpha - beta);

  DubinsPath best;
  best.radius_m = radius_m;
  double best_length = std::numeric_limits<double>::infinity();
  auto consider = [&](DubinsWord word, double t, double p, double q) {
    const double length = t + p + q;
    if (length < best_length) {
      best_length = length;
      best.word = word;
      best.piece_m = {t * radius_m, p * radius_m, q * radius_m};
    }
  };
  // Shkel and Lumelsky's closed forms, as in Walker's dubins.c, over normalised lengths.
  if (const double p_sq = 2.0 + d * d - 2.0 * c_ab + 2.0 * d * (sa - sb); p_sq >= 0.0) {
    const double tmp = std::atan2(cb - ca, d + sa - sb);
    consider(DubinsWord::kPSP, mod2pi(tmp - alpha), std::sqrt(p_sq), mod2pi(beta - tmp));
  }
  if (const double p_sq = 2.0 + d * d - 2.0 * c_ab + 2.0 * d * (sb - sa); p_sq >= 0.0) {
    const double tmp = std::atan2(ca - cb, d - sa + sb);
    consider(DubinsWord::kNSN, mod2pi(alpha - tmp), std::sqrt(p_sq), mod2pi(tmp - beta));
  }
  if (const double p_sq = -2.0 + d * d + 2.0 * c_ab + 2.0 * d * (sa + sb); p_sq >= 0.0) {
    const double p = std::sqrt(p_sq);
    const double tmp = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
    consider(DubinsWord::kPSN, mod2pi(tmp - alpha), p, mod2pi(tmp - beta));
  }
  if (const double p_sq = -2.0 + d * d + 2.0 * c_ab - 2.0 * d * (sa + sb); p_sq >= 0.0) {
    const double p = std::sqrt(p_sq);
    const double tmp = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
    consider(DubinsWord::kNSP, mod2pi(alpha - tmp), p, mod2pi(beta - tmp));
  }
  if (const double tmp = (6.0 - d * d + 2.0 * c_ab + 2.0 * d * (sa - sb)) / 8.0;
      std::abs(tmp) <= 1.0) {
    const double phi = std::atan2(ca - cb, d - sa + sb);
    const double p = mod2pi(kTwoPi - std::acos(tmp));
    const double t = mod2pi(alpha - phi + mod2pi(p / 2.0));
    consider(DubinsWord::kNPN, t, p, mod2pi(alpha - beta - t + mod2pi(p)));
  }
  if (const double tmp = (6.0 - d * d + 2.0 * c_ab + 2.0 * d * (sb - sa)) / 8.0;
      std::abs(tmp) <= 1.0) {
    const double phi = std::atan2(ca - cb, d + sa - sb);
    const double p = mod2pi(kTwoPi - std::acos(tmp));
    const double t = mod2pi(-alpha - phi + p / 2.0);
    consider(DubinsWord::kPNP, t, p, mod2pi(mod2pi(beta) - alpha - t + mod2pi(p)));
  }
  return best;
}

Pose pose_along(const Pose& from, const DubinsPath& path, double distance_m) {
  const std::array<int, 3> turns = turns_of(path.word);
  Pose pose = from;
  double left = std::clamp(distance_m, 0.0, path.length_m());
  for (int piece = 0; piece < 3; ++piece) {
    const double length = std::min(left, path.piece_m[piece]);
    pose = advance(pose, turns[piece], length, path.radius_m);
    left -= length;
  }
  return pose;
}

PointPath shortest_path_to_point(const Pose& from, double north_m, double east_m, double radius_m) {
  PointPath best{std::numeric_limits<double>::infinity(), from.heading_rad, 0.0};
  bool inside_a_circle = false;
  for (int turn : {1, -1}) {
    PointPath path;
    if (turn_then_straight(from, turn, north_m, east_m, radius_m, path)) {
      if (path.length_m < best.length_m) best = path;
    } else {
      inside_a_circle = true;
    }
  }
  if (!inside_a_circle) return best;
  // Two turns: a first arc of `first` one way, then a turn the other way and the straight line.
  // No closed form is needed this close to the start: a scan of the first arc, refined.
  constexpr int kScanSteps = 90;
  for (int first : {1, -1}) {
    auto length_after = [&](double arc_rad) {
      const Pose turned = advance(from, first, arc_rad * radius_m, radius_m);
      PointPath rest;
      if (!turn_then_straight(turned, -first, north_m, east_m, radius_m, rest)) {
        return std::numeric_limits<double>::infinity();
      }
      return arc_rad * radius_m + rest.length_m;
    };
    double best_arc = -1.0, best_length = std::numeric_limits<double>::infinity();
    for (int step = 1; step < kScanSteps; ++step) {
      const double arc = kTwoPi * step / kScanSteps;
      const double length = length_after(arc);
      if (length < best_length) best_length = length, best_arc = arc;
    }
    if (best_arc < 0.0) continue;
    // Golden section on the bracket; the optimum often lies where the point meets the second
    // circle, next to arcs with no path at all, so the best arc seen is kept.
    auto evaluate = [&](double arc) {
      const double length = length_after(arc);
      if (length < best_length) best_length = length, best_arc = arc;
      return length;
    };
    double lo = best_arc - kTwoPi / kScanSteps, hi = best_arc + kTwoPi / kScanSteps;
    for (int iteration = 0; iteration < 40; ++iteration) {
      const double a = hi - 0.618033988749895 * (hi - lo), b = lo + 0.618033988749895 * (hi - lo);
      if (evaluate(a) < evaluate(b)) {
        hi = b;
      } else {
        lo = a;
      }
    }
    if (best_length < best.length_m) {
      const Pose turned = advance(from, first, best_arc * radius_m, radius_m);
      PointPath rest;
      turn_then_straight(turned, -first, north_m, east_m, radius_m, rest);
      best = {best_length, rest.arrival_heading_rad, rest.final_straight_m};
    }
  }
  return best;
}

}  // namespace iceplan::route
