// What the export tests share: the committed plan directories (tests/data/export/), copies of
// them with the planner's zones, vessel and recovery added to summary.json as the zone model
// writes them (docs/outputs.md), and the check of an InputError's message.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "iceplan/errors.hpp"

namespace iceplan::testing {

inline const std::filesystem::path kExportFixtures =
    std::filesystem::path(ICEPLAN_TEST_DATA_DIR) / "export";
// A real `iceplan solve` of b09 with geo set: 31 nodes from the origin (75 N, 50 W), 100 m up.
inline const std::filesystem::path kOfflinePlanDir = kExportFixtures / "b09_geo";
// An online flight: flown.csv only, a drifting target, 120 m up.
inline const std::filesystem::path kFlownPlanDir = kExportFixtures / "flown";
// A real `iceplan solve` of field row f02 with geo set: horizon.mesh: refined split its 60
// segments of 2 s into 119 of 0.5 to 2 s (120 nodes at their own t_s).
inline const std::filesystem::path kRefinedPlanDir = kExportFixtures / "f02_refined";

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

// The zones, vessel and recovery the fixtures add to a plan (tests/data/export/
// zones_vessel_recovery.json, also read by ogr2ogr_conversions.sh): two fixed zones (a
// keep-out circle round a ship, a keep-in area), one centred on the vessel (its radio range)
// and one drifting (an ice floe); the recovery point 120 m north, 30 m east of the origin.
inline const std::filesystem::path kZonesFixture = kExportFixtures / "zones_vessel_recovery.json";

// A copy of the plan directory `source` with kZonesFixture's keys added to its summary.json.
inline std::filesystem::path zoned_plan_dir(const std::string& name,
                                            const std::filesystem::path& source = kOfflinePlanDir) {
  const std::filesystem::path dir = export_scratch_dir(name);
  for (const auto& entry : std::filesystem::directory_iterator(source)) {
    std::filesystem::copy_file(entry.path(), dir / entry.path().filename());
  }
  nlohmann::json summary = nlohmann::json::parse(read_text(dir / "summary.json"));
  summary.update(nlohmann::json::parse(read_text(kZonesFixture)));
  std::ofstream(dir / "summary.json") << summary.dump(2);
  return dir;
}

// Expects `call` to throw InputError whose message contains every one of `parts`.
template <typename Call>
inline void expect_input_error(Call call, const std::vector<std::string>& parts) {
  try {
    call();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const std::string& part : parts) {
      EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
    }
  }
}

}  // namespace iceplan::testing
