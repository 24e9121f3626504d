// The geometry of zones and the vessel: what the scenario's plain data means in metres. Here,
// in the lowest stage that uses it: the loader gives a zone centred on the vessel the vessel's
// velocity, and validation keeps the start out of (or in) every zone.
#include <cmath>

#include "iceplan/scenario.hpp"

namespace iceplan {

double Zone::clearance_m(double north, double east, double t_s) const {
  const double from_centre = std::hypot(north - north_at(t_s), east - east_at(t_s));
  return kind == ZoneKind::kKeepOut ? from_centre - radius_m : radius_m - from_centre;
}

double Vessel::velocity_north_mps() const { return speed_mps * std::cos(course_rad); }
double Vessel::velocity_east_mps() const { return speed_mps * std::sin(course_rad); }

}  // namespace iceplan
