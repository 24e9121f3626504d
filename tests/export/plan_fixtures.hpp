// Plan directories for the export tests: the committed ones (tests/data/export/) and copies of
// them with the planner's zones, vessel and recovery added to summary.json, as the zone model
// writes them (docs/outputs.md).
#pragma once

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace iceplan::testing {

inline const std::filesystem::path kExportFixtures =
    std::filesystem::path(ICEPLAN_TEST_DATA_DIR) / "export";
// A real `iceplan solve` of b09 with geo set: 31 nodes from the origin (75 N, 50 W), 100 m up.
inline const std::filesystem::path kOfflinePlanDir = kExportFixtures / "b09_geo";
// An online flight: flown.csv only, a drifting target, 120 m up.
inline const std::filesystem::path kFlownPlanDir = kExportFixtures / "flown";

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A fresh, empty directory under the system temp dir, unique per name.
inline std::filesystem::path export_scratch_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("iceplan_export_mission_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The zones of the fixtures: two fixed (a keep-out circle round a ship, a keep-in area), one
// centred on the vessel (its radio range) and one drifting (an ice floe); every key as the
// planner writes it.
inline nlohmann::json fixture_zones() {
  return nlohmann::json::parse(R"([
    {"name": "ship", "kind": "keep_out", "centre": "fixed", "north_m": 300.0, "east_m": -50.0,
     "radius_m": 80.0, "margin_m": 10.0, "drift_north_mps": 0.0, "drift_east_mps": 0.0,
     "min_clearance_m": 12.5, "violated": false, "violation_m": 0.0, "violation_time_s": null},
    {"name": "area", "kind": "keep_in", "centre": "fixed", "north_m": 100.0, "east_m": 100.0,
     "radius_m": 1000.0, "margin_m": 20.0, "drift_north_mps": 0.0, "drift_east_mps": 0.0,
     "min_clearance_m": 850.0, "violated": false, "violation_m": 0.0, "violation_time_s": null},
    {"name": "radio", "kind": "keep_in", "centre": "vessel", "north_m": 0.0, "east_m": 0.0,
     "radius_m": 2000.0, "margin_m": 0.0, "drift_north_mps": 2.0, "drift_east_mps": 0.5,
     "min_clearance_m": 1700.0, "violated": false, "violation_m": 0.0, "violation_time_s": null},
    {"name": "floe", "kind": "keep_out", "centre": "fixed", "north_m": -200.0, "east_m": 200.0,
     "radius_m": 40.0, "margin_m": 5.0, "drift_north_mps": 0.1, "drift_east_mps": 0.0,
     "min_clearance_m": 150.0, "violated": false, "violation_m": 0.0, "violation_time_s": null}
  ])");
}

// A copy of the plan directory `source` whose summary.json has fixture_zones(), the vessel and
// the recovery point (120 m north, 30 m east of the origin at the end of the horizon).
inline std::filesystem::path zoned_plan_dir(const std::string& name,
                                            const std::filesystem::path& source = kOfflinePlanDir) {
  const std::filesystem::path dir = export_scratch_dir(name);
  for (const auto& entry : std::filesystem::directory_iterator(source)) {
    std::filesystem::copy_file(entry.path(), dir / entry.path().filename());
  }
  nlohmann::json summary = nlohmann::json::parse(read_text(dir / "summary.json"));
  summary["zones"] = fixture_zones();
  summary["vessel"] = {
      {"north_m", 0.0}, {"east_m", 0.0}, {"speed_mps", 2.06}, {"course_rad", 0.245}};
  summary["recovery"] = {{"radius_m", 50.0},
                         {"at_end", true},
                         {"north_m", 120.0},
                         {"east_m", 30.0},
                         {"final_distance_m", 12.0}};
  std::ofstream(dir / "summary.json") << summary.dump(2);
  return dir;
}

}  // namespace iceplan::testing
