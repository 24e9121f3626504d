// Shortest paths of a vehicle with a minimum turn radius (Dubins 1957), in a plane with x north
// and y east and the heading measured from x towards y, as the UAV's. A "positive" turn
// increases the heading (a right bank); Dubins's L and R words are P and N here.
#pragma once

#include <array>

namespace iceplan::route {

struct Pose {
  double north_m = 0.0;
  double east_m = 0.0;
  double heading_rad = 0.0;
};

enum class DubinsWord { kPSP, kNSN, kPSN, kNSP, kNPN, kPNP };

// A path of three pieces: arc, straight (or arc for NPN / PNP), arc; lengths in metres.
struct DubinsPath {
  DubinsWord word = DubinsWord::kPSP;
  std::array<double, 3> piece_m{};
  double radius_m = 0.0;
  double length_m() const { return piece_m[0] + piece_m[1] + piece_m[2]; }
};

// The shortest of the six words from `from` to `to` (radius > 0).
DubinsPath shortest_dubins_path(const Pose& from, const Pose& to, double radius_m);

// The pose `distance_m` along `path` from `from` (clamped to its length).
Pose pose_along(const Pose& from, const DubinsPath& path, double distance_m);

// The shortest path from a pose to a point with a free final heading (Bui, Boissonnat, Soueres
// and Laumond 1994: a turn then a straight line, or two turns when the point lies inside both
// turn circles). Returns the length and the heading on arrival.
struct PointPath {
  double length_m = 0.0;
  double arrival_heading_rad = 0.0;
  double final_straight_m = 0.0;  // the straight line it ends with
};
PointPath shortest_path_to_point(const Pose& from, double north_m, double east_m, double radius_m);

double wrap_to_pi(double angle_rad);

}  // namespace iceplan::route
