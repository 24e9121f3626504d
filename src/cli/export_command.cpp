// `iceplan export`: a plan's output directory as a mission file for QGroundControl (.plan,
// .waypoints), QGIS (.geojson) or Google Earth (.kml).
#include <fmt/format.h>

#include <memory>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/positive_option.hpp"
#include "iceplan/errors.hpp"
#include "iceplan/export.hpp"
#include "iceplan/writers.hpp"
#include "text.hpp"

namespace iceplan::cli {

namespace {

// One mission file from one plan directory: the destination's own, or a team UAV's.
void export_one(const MissionFileDestination& destination, const GeoOverride& override_geo,
                const Thinning& thinning, const MissionOptions& options) {
  const std::string plan_directory = destination.uav.empty()
                                         ? destination.plan_directory
                                         : destination.plan_directory + "/" + destination.uav;
  const ExportPlan plan = read_plan_directory(plan_directory);
  const GeoReference geo = resolve_geo_reference(plan, override_geo);
  const GeoMission mission = make_geo_mission(plan, geo, thinning);
  const std::string path =
      write_mission_file(destination, export_text(mission, destination.format, options));
  for (const std::string& warning : export_warnings(mission, destination.format, options)) {
    fmt::print(stderr, "iceplan: warning: {}\n", warning);
  }
  fmt::print("iceplan: wrote {} ({} waypoints of {} nodes from {}; origin {}, {}, {} m above it)\n",
             path, mission.waypoints.size(), mission.num_plan_nodes, plan.path_file,
             format_number(geo.origin_lat_deg), format_number(geo.origin_lon_deg),
             format_number(geo.altitude_m));
}

}  // namespace

Command add_export_command(CLI::App& app) {
  struct Args {
    std::string directory;
    std::string format;
    std::string output;
    bool force = false;
    std::string origin;
    double altitude_m = 0.0;
    int every = 1;
    double tolerance_m = 0.0;
    double speed_step_mps = kDefaultSpeedStep_mps;
    std::string end = to_string(MissionEnd::kLoiter);
    std::string altitude_frame = to_string(AltitudeFrame::kRelative);
    double acceptance_m = kDefaultAcceptance_m;
    int max_items = static_cast<int>(kPx4MaxMissionItems);
    CLI::Option* altitude_option = nullptr;
    CLI::Option* tolerance_option = nullptr;
  };
  auto args = std::make_shared<Args>();
  CLI::App* command = app.add_subcommand(
      "export",
      "Write a plan's output directory as a QGroundControl, MAVLink, GeoJSON or KML "
      "mission");
  command
      ->add_option("OUTDIR", args->directory,
                   "A plan's output directory (iceplan solve, or iceplan mpc's flown.csv)")
      ->required();
  command
      ->add_option("--format", args->format,
                   "qgc (QGroundControl .plan) | wpl (QGC WPL 110 .waypoints) | geojson | kml")
      ->required();
  command->add_option("-o,--output", args->output,
                      "Output file (default: OUTDIR/mission.plan, .waypoints, .geojson, .kml)");
  command->add_flag("--force", args->force,
                    "Replace an existing file iceplan may not have written (-o FILE, or a "
                    "mission file in a directory that is not iceplan's)");
  CLI::Option* every = command->add_option(
      "--every", args->every, "Keep every Nth node as a waypoint (and the last; default 1)");
  args->tolerance_option = command->add_option(
      "--tolerance-m", args->tolerance_m,
      "Keep the nodes Douglas-Peucker needs to stay within D metres of the planned path");
  every->excludes(args->tolerance_option);
  command->add_option("--origin", args->origin,
                      "Local frame origin LAT,LON[,ALT] in degrees and metres, overriding "
                      "summary.json's geo");
  args->altitude_option = command->add_option("--altitude-m", args->altitude_m,
                                              "Flight altitude above the origin, overriding geo");
  command->add_option("--speed-step-mps", args->speed_step_mps,
                      "Add a change-speed item where the planned speed moves by more than this "
                      "(default 1)");
  command->add_option("--end", args->end,
                      "After the last waypoint: loiter (circle it; default) | rtl (return to "
                      "launch: home, or the recovery point as rally point)");
  command->add_option("--altitude-frame", args->altitude_frame,
                      "Waypoint altitudes: relative (above home, where the vehicle armed; "
                      "default) | amsl (origin altitude + flight altitude, above sea level)");
  command
      ->add_option("--acceptance-m", args->acceptance_m,
                   "Waypoint acceptance radius in metres (NAV_WAYPOINT param2; default 10)")
      ->check(positive_number("an acceptance radius in metres"));
  command
      ->add_option("--max-items", args->max_items,
                   "Refuse a mission of more items than the autopilot stores (default 500, PX4)")
      ->check(positive_count("mission items the autopilot stores"));
  return {command, [args] {
            const ExportFormat format = parse_export_format(args->format);
            Thinning thinning;
            thinning.every = args->every;
            if (args->tolerance_option->count() > 0) {
              if (!(args->tolerance_m > 0.0)) {
                throw InputError("--tolerance-m: expected a distance in metres > 0, got " +
                                 format_number(args->tolerance_m));
              }
              thinning.tolerance_m = args->tolerance_m;
            }
            validate_thinning(thinning);
            GeoOverride override_geo;
            if (!args->origin.empty()) parse_origin(args->origin, override_geo);
            if (args->altitude_option->count() > 0) override_geo.altitude_m = args->altitude_m;
            MissionOptions options;
            options.speed_step_mps = args->speed_step_mps;
            options.end = parse_mission_end(args->end);
            options.altitude_frame = parse_altitude_frame(args->altitude_frame);
            options.acceptance_m = args->acceptance_m;
            options.max_items = static_cast<std::size_t>(args->max_items);
            validate_mission_options(options);

            require_complete_output(args->directory);
            // A team plan (uavs:): one mission per UAV, each from its own file set.
            const std::vector<std::string> uavs = team_directories(args->directory);
            if (!uavs.empty() && !args->output.empty()) {
              throw InputError("-o " + args->output + ": " + args->directory +
                               " holds a team plan, one mission per UAV (" +
                               default_export_file_name(format, uavs.front()) +
                               ", ...); leave out -o, or export one UAV's directory (" +
                               args->directory + "/" + uavs.front() + ") with -o");
            }
            std::vector<MissionFileDestination> destinations;
            for (const std::string& uav : uavs) {
              destinations.push_back({args->directory, "", format, args->force, uav});
            }
            if (uavs.empty()) {
              destinations.push_back({args->directory, args->output, format, args->force, ""});
            }
            for (const MissionFileDestination& destination : destinations) {
              checked_mission_path(destination);  // a file in the way is bad input before any work
              if (!destination.uav.empty()) {
                require_complete_output(args->directory + "/" + destination.uav);
              }
            }
            for (const MissionFileDestination& destination : destinations) {
              export_one(destination, override_geo, thinning, options);
            }
            return kExitSolved;
          }};
}

}  // namespace iceplan::cli
