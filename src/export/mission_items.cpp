// The MAVLink mission an autopilot flies, shared by the .plan and the WPL file: waypoints at
// the planned nodes, speed changes, the end item, all in the chosen altitude frame; and the
// checks on it an operator needs before the upload (the item limit, waypoints too close).
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "export/mission_items.hpp"
#include "iceplan/errors.hpp"
#include "iceplan/export.hpp"
#include "spelling.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

constexpr Spelling<MissionEnd> kMissionEnds[] = {
    {"loiter", MissionEnd::kLoiter},
    {"rtl", MissionEnd::kReturnToLaunch},
};
constexpr Spelling<AltitudeFrame> kAltitudeFrames[] = {
    {"relative", AltitudeFrame::kRelative},
    {"amsl", AltitudeFrame::kAmsl},
};

int mavlink_frame(AltitudeFrame frame) {
  return frame == AltitudeFrame::kAmsl ? kMavFrameGlobal : kMavFrameGlobalRelativeAlt;
}

}  // namespace

MissionEnd parse_mission_end(const std::string& text) {
  if (const std::optional<MissionEnd> end = value_of(kMissionEnds, text)) return *end;
  throw InputError(
      "--end: expected loiter (circle the last waypoint until the pilot takes over) or rtl "
      "(return to launch: home, or the recovery point when the plan has one), got '" +
      text + "'");
}

AltitudeFrame parse_altitude_frame(const std::string& text) {
  if (const std::optional<AltitudeFrame> frame = value_of(kAltitudeFrames, text)) return *frame;
  throw InputError(
      "--altitude-frame: expected relative (altitude above home, where the vehicle armed) or "
      "amsl (above mean sea level: the origin's altitude plus the flight altitude), got '" +
      text + "'");
}

const char* to_string(MissionEnd end) { return spelling_of(kMissionEnds, end); }
const char* to_string(AltitudeFrame frame) { return spelling_of(kAltitudeFrames, frame); }

void validate_mission_options(const MissionOptions& options) {
  if (!std::isfinite(options.speed_step_mps) || options.speed_step_mps < 0.0) {
    throw InputError("--speed-step-mps: expected a speed in m/s >= 0, got " +
                     format_number(options.speed_step_mps));
  }
  if (!std::isfinite(options.acceptance_m) || options.acceptance_m <= 0.0) {
    throw InputError("--acceptance-m: expected an acceptance radius in metres > 0, got " +
                     format_number(options.acceptance_m));
  }
  if (options.max_items < 1) {
    throw InputError(
        "--max-items: expected a whole number >= 1 (the mission items the autopilot "
        "stores), got " +
        std::to_string(options.max_items));
  }
}

double mission_altitude_m(const GeoReference& geo, AltitudeFrame frame) {
  return frame == AltitudeFrame::kAmsl ? geo.origin_alt_m + geo.altitude_m : geo.altitude_m;
}

std::vector<MavlinkMissionItem> mavlink_mission_items(const GeoMission& mission,
                                                      const MissionOptions& options) {
  std::vector<MavlinkMissionItem> items;
  const int frame = mavlink_frame(options.altitude_frame);
  const double altitude_m = mission_altitude_m(mission.geo, options.altitude_frame);
  // QGroundControl's SpeedSection writes (and recognises on load) exactly this form for a
  // fixed wing: frame MISSION, param1 0 = airspeed, param2 speed, param3 -1 = throttle
  // unchanged, param4 0 = absolute, params 5-7 zero (src/MissionManager/SpeedSection.cc).
  auto change_speed = [](double speed_mps) {
    MavlinkMissionItem item;
    item.command = kMavCmdDoChangeSpeed;
    item.frame = kMavFrameMission;
    item.params = {0.0, speed_mps, -1.0, 0.0, 0.0, 0.0, 0.0};
    return item;
  };
  double commanded_mps = kUnset;
  for (std::size_t w = 0; w < mission.waypoints.size(); ++w) {
    const MissionWaypoint& waypoint = mission.waypoints[w];
    MavlinkMissionItem item;
    item.command = kMavCmdNavWaypoint;
    item.frame = frame;
    // hold 0 s, the acceptance radius, pass-through 0 (fly through the waypoint), yaw unset.
    item.params = {0.0,       options.acceptance_m,           0.0,
                   kUnset,    waypoint.position.latitude_deg, waypoint.position.longitude_deg,
                   altitude_m};
    items.push_back(item);
    const bool last = w + 1 == mission.waypoints.size();
    const double speed_mps = waypoint.node.speed_mps;
    // The first change is unconditional: the .plan's cruiseSpeed only feeds QGroundControl's
    // time estimates and never reaches the vehicle.
    if (!last && (std::isnan(commanded_mps) ||
                  std::abs(speed_mps - commanded_mps) > options.speed_step_mps)) {
      items.push_back(change_speed(speed_mps));
      commanded_mps = speed_mps;
    }
  }
  MavlinkMissionItem end;
  if (options.end == MissionEnd::kLoiter) {
    // At the last waypoint, in its frame: param3 0 = the autopilot's own loiter radius
    // (PX4's NAV_LOITER_RAD), yaw unset. Without an end item PX4 loiters too, but at the
    // radius and place it chooses, and ArduPilot returns to launch.
    const MissionWaypoint& last = mission.waypoints.back();
    end.command = kMavCmdNavLoiterUnlim;
    end.frame = frame;
    end.params = {
        0.0, 0.0, 0.0, kUnset, last.position.latitude_deg, last.position.longitude_deg, altitude_m};
  } else {
    // No position: the autopilot chooses its return point (home or the nearest rally point).
    end.command = kMavCmdNavReturnToLaunch;
    end.frame = kMavFrameMission;
    end.params = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  }
  items.push_back(end);
  return items;
}

void require_within_item_limit(std::size_t num_items, std::size_t max_items) {
  if (num_items <= max_items) return;
  throw InputError("--max-items: the mission would have " + std::to_string(num_items) +
                   " items, more than " + std::to_string(max_items) +
                   " (the items the autopilot stores; PX4's are 500); nothing written. Thin the "
                   "path with --tolerance-m D (e.g. --tolerance-m 2 keeps the waypoints within "
                   "2 m of the planned path), or raise --max-items if the autopilot stores more");
}

std::optional<CloseWaypoints> waypoints_closer_than(const GeoMission& mission, double distance_m) {
  CloseWaypoints close;
  close.closest_m = std::numeric_limits<double>::infinity();
  for (std::size_t w = 0; w + 1 < mission.waypoints.size(); ++w) {
    const PlanNode& a = mission.waypoints[w].node;
    const PlanNode& b = mission.waypoints[w + 1].node;
    const double apart_m = std::hypot(b.north_m - a.north_m, b.east_m - a.east_m);
    if (apart_m >= distance_m) continue;
    ++close.pairs;
    if (apart_m < close.closest_m) {
      close.closest_m = apart_m;
      close.closest = w;
    }
  }
  if (close.pairs == 0) return std::nullopt;
  return close;
}

}  // namespace iceplan
