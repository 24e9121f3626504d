// libFuzzer target: the plan-directory reader and the four exporters. The input is a plan
// directory as sections, each opened by a line "#file NAME" (summary.json, waypoints.csv,
// inputs.csv, uncertainty.csv, flown.csv: written into a scratch directory, the others
// removed) or "#origin" (its first line is given as --origin). A directory that reads is
// geo-referenced, thinned three ways and written in every format.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "iceplan/export.hpp"

namespace {

constexpr std::array<const char*, 5> kPlanFiles = {"summary.json", "waypoints.csv", "inputs.csv",
                                                   "uncertainty.csv", "flown.csv"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace iceplan;
  namespace fs = std::filesystem;
  const fs::path dir = fuzz::scratch_directory() / "plan";
  fs::create_directories(dir);
  for (const char* file : kPlanFiles) fs::remove(dir / file);
  std::string origin;
  for (const fuzz::Section& section : fuzz::sections_of(fuzz::text_of(data, size), "#")) {
    if (section.name == "origin") origin = section.body.substr(0, section.body.find('\n'));
    for (const char* file : kPlanFiles) {
      if (section.name == std::string("file ") + file) fuzz::write_text(dir / file, section.body);
    }
  }
  fuzz::expect_only_input_errors([&] {
    GeoOverride geo_override;
    if (!origin.empty()) parse_origin(origin, geo_override);
    const ExportPlan plan = read_plan_directory(dir.string());
    if (!plan.geo && !geo_override.origin_lat_deg) {
      geo_override.origin_lat_deg = 75.0;
      geo_override.origin_lon_deg = -50.0;
    }
    const GeoReference geo = resolve_geo_reference(plan, geo_override);
    // The default mission, and the other end action and altitude frame.
    MissionOptions other;
    other.end = MissionEnd::kReturnToLaunch;
    other.altitude_frame = AltitudeFrame::kAmsl;
    for (const Thinning& thinning : {Thinning{1, 0.0}, Thinning{3, 0.0}, Thinning{1, 2.5}}) {
      const GeoMission mission = make_geo_mission(plan, geo, thinning);
      for (const ExportFormat format : {ExportFormat::kQgcPlan, ExportFormat::kWaypointFile,
                                        ExportFormat::kGeoJson, ExportFormat::kKml}) {
        for (const MissionOptions& options : {MissionOptions{}, other}) {
          export_text(mission, format, options);
        }
      }
    }
  });
  return 0;
}
