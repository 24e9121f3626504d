// What an operator should know before flying an exported file: what the file leaves out and
// what the autopilot may fly otherwise than planned. The CLI prints these on stderr; the file is
// written all the same.
#include <fmt/format.h>

#include <string>
#include <vector>

#include "export/mission_items.hpp"
#include "iceplan/export.hpp"
#include "text.hpp"

namespace iceplan {

std::vector<std::string> export_warnings(const GeoMission& mission, ExportFormat format,
                                         const MissionOptions& options) {
  std::vector<std::string> warnings;
  if (carries_mission_items(format)) {
    if (const auto close = waypoints_closer_than(mission, options.acceptance_m)) {
      const std::size_t w = close->closest;
      warnings.push_back(fmt::format(
          "{} of consecutive waypoints closer than the acceptance radius ({} m, --acceptance-m): "
          "the autopilot may count both reached at once; closest: waypoints {} and {} (nodes {} "
          "and {}), {:.2f} m apart. Thin with --tolerance-m or lower --acceptance-m",
          count_of(close->pairs, "pair"), format_number(options.acceptance_m), w, w + 1,
          mission.waypoints[w].node_index, mission.waypoints[w + 1].node_index, close->closest_m));
    }
  }
  if (format == ExportFormat::kQgcPlan) {
    for (const MissionZone& placed : mission.zones) {
      const Zone& zone = placed.zone;
      if (!zone.is_moving()) continue;
      const std::string how = zone.centred_on_vessel
                                  ? "moves with the vessel"
                                  : fmt::format("drifts ({} m/s north, {} m/s east)",
                                                format_number(zone.drift_north_mps),
                                                format_number(zone.drift_east_mps));
      warnings.push_back("zone '" + zone.name + "' " + how +
                         ": left out of the geofence, which is fixed (the GeoJSON and KML "
                         "exports draw it)");
    }
  }
  if (format == ExportFormat::kWaypointFile && (!mission.zones.empty() || mission.recovery)) {
    std::string left_out = count_of(mission.zones.size(), "zone");
    if (mission.recovery) left_out += " and the recovery point";
    std::string note = "a WPL file carries no geofence or rally point: " + left_out +
                       " left out (--format qgc writes them)";
    if (mission.recovery && options.end == MissionEnd::kReturnToLaunch) {
      note += "; --end rtl returns to home, not to the recovery point";
    }
    warnings.push_back(note);
  }
  return warnings;
}

}  // namespace iceplan
