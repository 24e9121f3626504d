// The lines both `solve` and `mpc` print about zones and the recovery: a crew reads these first.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <vector>

#include "cli/fixed.hpp"
#include "iceplan/report.hpp"
#include "iceplan/scenario.hpp"
#include "text.hpp"

namespace iceplan::cli {

inline void print_zone_lines(const Scenario& scenario, const std::vector<ZoneReport>& zones,
                             std::optional<double> final_vessel_distance_m,
                             std::optional<double> final_heading_error_rad) {
  for (std::size_t z = 0; z < zones.size(); ++z) {
    const ZoneReport& r = zones[z];
    const char* kind = to_string(scenario.zones[z].kind);
    if (r.violated) {
      fmt::print("  {:<11} VIOLATED ({}): the flown path is {} m past its edge at t = {} s\n",
                 r.name, kind, fixed(-r.min_clearance_m, 2), fixed(r.min_clearance_t_s, 1));
    } else {
      fmt::print("  {:<11} {} clear by {} m (closest at t = {} s)\n", r.name, kind,
                 fixed(r.min_clearance_m, 2), fixed(r.min_clearance_t_s, 1));
    }
  }
  if (final_vessel_distance_m) {
    if (scenario.recovery) {
      const bool inside =
          *final_vessel_distance_m <= scenario.recovery->radius_m + kRecoveryTolerance_m;
      fmt::print("  recovery    ends {} m from the vessel ({} the {} m recovery radius)\n",
                 fixed(*final_vessel_distance_m, 2), inside ? "within" : "OUTSIDE",
                 format_number(scenario.recovery->radius_m));
      if (final_heading_error_rad) {
        const double tolerance = scenario.recovery->heading_tolerance_rad;
        fmt::print("  approach    heading {} deg off {} deg ({} the {} deg tolerance)\n",
                   fixed(*final_heading_error_rad * 180.0 / M_PI, 1),
                   fixed(*scenario.recovery->heading_rad * 180.0 / M_PI, 1),
                   *final_heading_error_rad <= tolerance + kApproachHeadingSlack_rad ? "within"
                                                                                     : "OUTSIDE",
                   fixed(tolerance * 180.0 / M_PI, 1));
      }
    } else {
      fmt::print("  vessel      ends {} m from the vessel\n", fixed(*final_vessel_distance_m, 2));
    }
  }
}

}  // namespace iceplan::cli
