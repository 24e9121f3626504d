// The MAVLink mission items shared by the .plan and the WPL file (src/export/mission_items.cpp):
// the MAVLink numbers iceplan writes, the items an autopilot flies, and the checks on them an
// operator needs before the upload.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "iceplan/export.hpp"
#include "iceplan/geo.hpp"

namespace iceplan {

inline constexpr int kMavCmdNavWaypoint = 16;         // MAV_CMD_NAV_WAYPOINT
inline constexpr int kMavCmdNavLoiterUnlim = 17;      // MAV_CMD_NAV_LOITER_UNLIM
inline constexpr int kMavCmdNavReturnToLaunch = 20;   // MAV_CMD_NAV_RETURN_TO_LAUNCH
inline constexpr int kMavCmdDoChangeSpeed = 178;      // MAV_CMD_DO_CHANGE_SPEED
inline constexpr int kMavFrameGlobal = 0;             // MAV_FRAME_GLOBAL (AMSL altitude)
inline constexpr int kMavFrameMission = 2;            // MAV_FRAME_MISSION (not a position)
inline constexpr int kMavFrameGlobalRelativeAlt = 3;  // altitude above home
inline constexpr int kMavTypeFixedWing = 1;           // MAV_TYPE_FIXED_WING
inline constexpr int kMavAutopilotPx4 = 12;           // MAV_AUTOPILOT_PX4

struct MavlinkMissionItem {
  int command = kMavCmdNavWaypoint;
  int frame = kMavFrameGlobalRelativeAlt;
  std::array<double, 7> params{};  // param1..4, x = lat, y = lon, z = alt; NaN = unset
  bool auto_continue = true;
};

// One NAV_WAYPOINT per mission waypoint (the first is the start; param2 the acceptance radius),
// and a DO_CHANGE_SPEED to the planned speed after the first waypoint and after every later one
// whose planned speed differs from the last commanded by more than speed_step_mps (the last
// waypoint gets none). A DO item takes effect when the preceding waypoint is reached. Last,
// the end item: NAV_LOITER_UNLIM at the last waypoint, or NAV_RETURN_TO_LAUNCH. Positions
// are in options.altitude_frame.
std::vector<MavlinkMissionItem> mavlink_mission_items(const GeoMission& mission,
                                                      const MissionOptions& options);

// The altitude the waypoints carry in `frame`.
double mission_altitude_m(const GeoReference& geo, AltitudeFrame frame);

// InputError, before anything is written, when the mission has more than max_items items:
// the message states the count and suggests --tolerance-m.
void require_within_item_limit(std::size_t num_items, std::size_t max_items);

// Consecutive waypoints closer than a distance (on the plan's north/east plane): an autopilot
// counts both as reached at once, and may skip the second.
struct CloseWaypoints {
  std::size_t pairs = 0;    // how many consecutive pairs are closer
  std::size_t closest = 0;  // the closest pair: waypoints closest and closest + 1 (0-based)
  double closest_m = 0.0;   // their distance
};
std::optional<CloseWaypoints> waypoints_closer_than(const GeoMission& mission, double distance_m);

}  // namespace iceplan
