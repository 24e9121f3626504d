// What the exported files must be for the programs that read them, checked structurally: the
// .plan as QGroundControl's loader requires, GeoJSON as RFC 7946 defines it. Shared by the
// export tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace iceplan::testing {

inline bool is_integer(const nlohmann::json& value) {
  return value.is_number_integer() || value.is_number_unsigned();
}

// The checks QGroundControl's loader makes (PlanMasterController::_loadPlanJson,
// MissionController::_loadJsonMissionFileV2, MissionItem::load, SimpleMissionItem::load,
// GeoFenceController::load with QGCFenceCircle/QGCMapCircle::loadFromJson, and
// RallyPointController::load), plus what QGroundControl itself always writes.
inline void expect_loadable_by_qgroundcontrol(const nlohmann::json& plan) {
  ASSERT_TRUE(plan.is_object());
  EXPECT_EQ(plan.at("fileType"), "Plan");
  EXPECT_TRUE(is_integer(plan.at("version")));
  EXPECT_EQ(plan.at("version"), 1);
  EXPECT_TRUE(plan.at("groundStation").is_string());

  const nlohmann::json& fence = plan.at("geoFence");
  EXPECT_TRUE(is_integer(fence.at("version")));
  EXPECT_EQ(fence.at("version"), 2);
  EXPECT_TRUE(fence.at("polygons").is_array());
  ASSERT_TRUE(fence.at("circles").is_array());
  for (const nlohmann::json& circle : fence.at("circles")) {
    ASSERT_TRUE(circle.is_object());
    EXPECT_TRUE(circle.at("inclusion").is_boolean());
    EXPECT_TRUE(is_integer(circle.at("version")));
    EXPECT_EQ(circle.at("version"), 1);
    const nlohmann::json& shape = circle.at("circle");
    ASSERT_TRUE(shape.is_object());
    EXPECT_TRUE(shape.at("radius").is_number());
    const nlohmann::json& center = shape.at("center");  // [lat, lon]: saved without altitude
    ASSERT_TRUE(center.is_array());
    ASSERT_EQ(center.size(), 2u);
    EXPECT_LE(std::abs(center[0].get<double>()), 90.0);
    EXPECT_LE(std::abs(center[1].get<double>()), 180.0);
  }
  const nlohmann::json& rally = plan.at("rallyPoints");
  EXPECT_TRUE(is_integer(rally.at("version")));
  EXPECT_EQ(rally.at("version"), 2);
  ASSERT_TRUE(rally.at("points").is_array());
  for (const nlohmann::json& point : rally.at("points")) {
    ASSERT_TRUE(point.is_array());
    ASSERT_EQ(point.size(), 3u);  // version 2: [lat, lon, altitude relative to home]
    for (const auto& value : point) EXPECT_TRUE(value.is_number());
  }

  const nlohmann::json& mission = plan.at("mission");
  EXPECT_EQ(mission.at("version"), 2);
  EXPECT_EQ(mission.at("firmwareType"), 12);  // MAV_AUTOPILOT_PX4
  EXPECT_EQ(mission.at("vehicleType"), 1);    // MAV_TYPE_FIXED_WING
  EXPECT_TRUE(mission.at("cruiseSpeed").is_number());
  EXPECT_TRUE(mission.at("hoverSpeed").is_number());
  EXPECT_TRUE(is_integer(mission.at("globalPlanAltitudeMode")));
  const nlohmann::json& home = mission.at("plannedHomePosition");
  ASSERT_TRUE(home.is_array());
  ASSERT_EQ(home.size(), 3u);
  for (const auto& value : home) EXPECT_TRUE(value.is_number());
  const nlohmann::json& items = mission.at("items");
  ASSERT_TRUE(items.is_array());
  ASSERT_FALSE(items.empty());
  int expected_jump_id = 1;
  for (const nlohmann::json& item : items) {
    EXPECT_EQ(item.at("type"), "SimpleItem");
    EXPECT_TRUE(item.at("autoContinue").is_boolean());
    EXPECT_TRUE(is_integer(item.at("command")));
    EXPECT_TRUE(is_integer(item.at("frame")));
    EXPECT_EQ(item.at("doJumpId"), expected_jump_id++);
    const nlohmann::json& params = item.at("params");
    ASSERT_TRUE(params.is_array());
    ASSERT_EQ(params.size(), 7u);
    for (const auto& value : params) EXPECT_TRUE(value.is_number() || value.is_null());
    if (item.at("command") == 16 || item.at("command") == 17) {  // items with a position
      // MAV_FRAME_GLOBAL_RELATIVE_ALT is AltitudeModeRelative (1), MAV_FRAME_GLOBAL
      // AltitudeModeAbsolute (2), as the plan-wide mode says.
      EXPECT_EQ(item.at("frame"), item.at("AltitudeMode") == 1 ? 3 : 0);
      EXPECT_TRUE(item.at("AltitudeMode") == 1 || item.at("AltitudeMode") == 2);
      EXPECT_EQ(item.at("AltitudeMode"), mission.at("globalPlanAltitudeMode"));
      EXPECT_TRUE(item.at("Altitude").is_number());
      EXPECT_TRUE(item.contains("AMSLAltAboveTerrain"));
      EXPECT_EQ(item.at("Altitude"), params[6]);
      for (int p : {4, 5}) EXPECT_TRUE(params[p].is_number());
    }
  }
}

inline std::vector<nlohmann::json> items_with_command(const nlohmann::json& plan, int command) {
  std::vector<nlohmann::json> found;
  for (const nlohmann::json& item : plan["mission"]["items"]) {
    if (item["command"] == command) found.push_back(item);
  }
  return found;
}

// RFC 7946: a FeatureCollection of Features, each with a geometry of the right type and
// [longitude, latitude] positions, and a properties object.
inline void expect_valid_geojson(const nlohmann::json& doc) {
  ASSERT_EQ(doc.at("type"), "FeatureCollection");
  ASSERT_TRUE(doc.at("features").is_array());
  auto expect_position = [](const nlohmann::json& position) {
    ASSERT_TRUE(position.is_array());
    ASSERT_EQ(position.size(), 2u);
    EXPECT_GE(position[0].get<double>(), -180.0);
    EXPECT_LE(position[0].get<double>(), 180.0);
    EXPECT_GE(position[1].get<double>(), -90.0);
    EXPECT_LE(position[1].get<double>(), 90.0);
  };
  for (const nlohmann::json& feature : doc["features"]) {
    EXPECT_EQ(feature.at("type"), "Feature");
    ASSERT_TRUE(feature.at("properties").is_object());
    const nlohmann::json& geometry = feature.at("geometry");
    const nlohmann::json& coordinates = geometry.at("coordinates");
    if (geometry.at("type") == "Point") {
      expect_position(coordinates);
    } else if (geometry.at("type") == "Polygon") {
      // Linear rings (§3.1.6): closed, at least four positions; the exterior one first.
      ASSERT_GE(coordinates.size(), 1u);
      for (const auto& ring : coordinates) {
        ASSERT_GE(ring.size(), 4u);
        EXPECT_EQ(ring.front(), ring.back());
        for (const auto& position : ring) expect_position(position);
      }
    } else {
      ASSERT_EQ(geometry.at("type"), "LineString");
      ASSERT_GE(coordinates.size(), 2u);
      for (const auto& position : coordinates) expect_position(position);
    }
  }
}

inline std::vector<nlohmann::json> features_of_kind(const nlohmann::json& doc,
                                                    const std::string& kind) {
  std::vector<nlohmann::json> found;
  for (const nlohmann::json& feature : doc["features"]) {
    if (feature["properties"]["kind"] == kind) found.push_back(feature);
  }
  return found;
}

inline std::size_t occurrences(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

}  // namespace iceplan::testing
