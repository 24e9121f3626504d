// summary.json's one writer against its one reader: what iceplan solve writes reads back
// typed, with every field the readers (export, batch) use; and a malformed file is an
// InputError naming the file and the key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "iceplan/errors.hpp"
#include "output/summary_json.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;

std::string write_summary(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "iceplan_test_summary_json";
  fs::create_directories(dir);
  const fs::path path = dir / (name + ".json");
  std::ofstream(path) << text;
  return path.string();
}

// Expects read_summary to throw InputError whose message contains every one of `parts`.
void expect_input_error(const std::string& path, const std::vector<std::string>& parts) {
  try {
    read_summary(path);
    ADD_FAILURE() << "no InputError for " << path;
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const std::string& part : parts) {
      EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
    }
  }
}

TEST(SummaryJson, WhatSolveWritesReadsBackTyped) {
  Scenario scenario = testing::small_scenario(ObjectiveKind::kQuadratic, 3, 2);
  scenario.name = "round-trip";
  scenario.targets[1].drift_north_mps = 0.5;
  scenario.geo = GeoReference{75.0, -40.0, 12.0, 150.0};
  Solution solution;
  solution.summary.status = "Solve_Succeeded";
  solution.summary.solved = true;
  solution.summary.iterations = 42;
  solution.summary.objective_value = std::numeric_limits<double>::quiet_NaN();  // written null
  solution.summary.max_constraint_violation = 1e-12;
  solution.summary.wall_time_s = 0.25;
  PlanReport report;
  report.rk4_max_position_deviation_m = 0.1;
  report.overflight_radius_m = 7.5;
  report.accel_effort = 3.0;
  report.bank_effort = 0.5;
  report.path_length_m = 300.0;
  report.targets.resize(2);
  report.targets[0] = {"t0", 1.5, 4.0, 2, 900.0, 20.0};
  report.targets[1] = {"t1", 8.0, 6.0, 0, 1200.0, 60.0};
  const std::string path =
      write_summary("solve", to_json(solve_summary(scenario, solution, report)).dump(2));

  const SummaryFile s = read_summary(path);
  EXPECT_EQ(s.path, path);
  EXPECT_FALSE(s.command.has_value());
  EXPECT_EQ(s.scenario, "round-trip");
  EXPECT_EQ(s.status, "Solve_Succeeded");
  EXPECT_EQ(s.solved, true);
  EXPECT_EQ(s.iterations, 42);
  EXPECT_FALSE(s.objective_value.has_value());
  EXPECT_EQ(s.max_constraint_violation, 1e-12);
  EXPECT_EQ(s.wall_time_s, 0.25);
  EXPECT_EQ(s.rk4_max_position_deviation_m, 0.1);
  EXPECT_EQ(s.overflight_radius_m, 7.5);
  EXPECT_EQ(s.accel_effort_m2ps4, 3.0);
  EXPECT_EQ(s.bank_effort_rad2, 0.5);
  EXPECT_EQ(s.path_length_m, 300.0);
  ASSERT_EQ(s.targets.size(), 2u);
  EXPECT_EQ(s.targets[1].target.name, scenario.targets[1].name);
  EXPECT_EQ(s.targets[1].target.north_m, scenario.targets[1].north_m);
  EXPECT_EQ(s.targets[1].target.east_m, scenario.targets[1].east_m);
  EXPECT_EQ(s.targets[1].target.drift_north_mps, 0.5);
  EXPECT_EQ(s.targets[1].target.drift_east_mps, 0.0);
  EXPECT_TRUE(s.targets[1].target.drifts());
  EXPECT_EQ(s.targets[0].min_distance_m, 1.5);
  EXPECT_EQ(s.targets[0].min_distance_t_s, 4.0);
  EXPECT_EQ(s.targets[0].overflights, 2);
  EXPECT_EQ(s.targets[0].uncertainty_integral, 900.0);
  EXPECT_EQ(s.targets[0].uncertainty_final, 20.0);
  ASSERT_TRUE(s.geo.has_value());
  EXPECT_EQ(s.geo->origin_lat_deg, 75.0);
  EXPECT_EQ(s.geo->origin_lon_deg, -40.0);
  EXPECT_EQ(s.geo->origin_alt_m, 12.0);
  EXPECT_EQ(s.geo->altitude_m, 150.0);
}

// Every position in degrees as well as metres for a geo-referenced scenario: the degrees a
// scenario gave come back (the loader's tangent-plane placement and summary.json's are inverses),
// and the readers still read the file.
TEST(SummaryJson, GeoReferencedPositionsAreWrittenInDegreesToo) {
  const std::string text = R"(name: in-degrees
horizon: {segments: 3, segment_length_s: 1.0}
geo: {origin_lat_deg: 75.0, origin_lon_deg: -40.0}
uav:
  start: {lat_deg: 75.0002, lon_deg: -40.0003, speed_mps: 12.0, heading_rad: 0.0}
targets:
  - {name: berg-a, lat_deg: 75.004, lon_deg: -39.99}
objective:
  kind: quadratic
  weights: {target: 1.0, accel: 1.0, bank: 1.0}
vessel: {lat_deg: 74.999, lon_deg: -40.002, speed_mps: 3.0, course_rad: 1.0}
zones:
  - {name: ship, kind: keep_out, lat_deg: 75.002, lon_deg: -40.01, radius_m: 20.0}
recovery: {radius_m: 30.0}
)";
  const Scenario scenario = load_scenario_text(text, "inline.yaml");
  Solution solution;
  solution.num_segments = 3;
  solution.mesh = Mesh::uniform(3, 1.0);
  PlanReport report;
  report.targets.resize(1);
  report.zones.resize(1);
  report.final_vessel_distance_m = 12.0;
  const nlohmann::json j = to_json(solve_summary(scenario, solution, report));

  const auto expect_degrees = [&](const nlohmann::json& object, double lat, double lon) {
    EXPECT_NEAR(object.at("lat_deg").get<double>(), lat, 1e-11) << object.dump();
    EXPECT_NEAR(object.at("lon_deg").get<double>(), lon, 1e-11) << object.dump();
    EXPECT_TRUE(object.contains("north_m") && object.contains("east_m")) << object.dump();
  };
  expect_degrees(j.at("start"), 75.0002, -40.0003);
  expect_degrees(j.at("targets").at(0), 75.004, -39.99);
  expect_degrees(j.at("vessel"), 74.999, -40.002);
  expect_degrees(j.at("zones").at(0), 75.002, -40.01);
  // The recovery point is the vessel 3 s on: 9 m along its course, north of east.
  const nlohmann::json& recovery = j.at("recovery");
  EXPECT_GT(recovery.at("lat_deg").get<double>(), 74.999);
  EXPECT_GT(recovery.at("lon_deg").get<double>(), -40.002);

  const SummaryFile back = read_summary(write_summary("in_degrees", j.dump(2)));
  ASSERT_EQ(back.targets.size(), 1u);
  EXPECT_EQ(back.targets[0].target.north_m, scenario.targets[0].north_m);

  // Without geo: metres only.
  Scenario local = scenario;
  local.geo.reset();
  const nlohmann::json plain = to_json(solve_summary(local, solution, report));
  for (const char* section : {"start", "vessel", "recovery"}) {
    EXPECT_FALSE(plain.at(section).contains("lat_deg")) << section;
  }
  EXPECT_FALSE(plain.at("targets").at(0).contains("lon_deg"));
  EXPECT_FALSE(plain.at("zones").at(0).contains("lat_deg"));
}

// The one record both ways: what either command writes reads back to a record that writes the
// same text, every part included (a multi-start rewrites its kept start's summary.json so).
TEST(SummaryJson, WhatEitherCommandWritesReadsBackToTheSameText) {
  const std::string text = R"(name: every-part
horizon: {segments: 3, segment_length_s: 1.0}
geo: {origin_lat_deg: 75.0, origin_lon_deg: -40.0}
uav:
  start: {lat_deg: 75.0002, lon_deg: -40.0003, speed_mps: 12.0, heading_rad: 0.0}
targets:
  - {name: berg-a, lat_deg: 75.004, lon_deg: -39.99, drift_north_mps: 0.25}
  - {name: berg-b, north_m: 300.0, east_m: -20.0}
objective:
  kind: uncertainty
  weights: {target: 1.0, accel: 0.5, bank: 0.25}
vessel: {lat_deg: 74.999, lon_deg: -40.002, speed_mps: 3.0, course_rad: 1.0}
zones:
  - {name: ship, kind: keep_out, lat_deg: 75.002, lon_deg: -40.01, radius_m: 20.0}
  - {name: area, kind: keep_in, north_m: 0.0, east_m: 0.0, radius_m: 5000.0}
recovery: {radius_m: 30.0, heading_rad: 1.5}
)";
  const Scenario scenario = load_scenario_text(text, "inline.yaml");
  Solution solution;
  solution.num_segments = 3;
  solution.mesh = Mesh::uniform(3, 1.0);
  solution.summary.status = "Solve_Succeeded";
  solution.summary.objective_value = std::numeric_limits<double>::quiet_NaN();
  solution.summary.coarse_solve = CoarseSolve{2, "Solve_Succeeded", 9, 14, 16, 0.05, true};
  MeshRefinement refinement;
  refinement.passes.push_back({});
  refinement.passes[0].max_deviation_m = std::numeric_limits<double>::infinity();
  refinement.stop_reason = "pass_failed";
  solution.summary.mesh_refinement = refinement;
  solution.summary.target_windows = TargetWindowsRecord{{{0.0, 2.0}, {1.0, 0.5}}, 1, 1.5, 2};
  solution.summary.required_visits = {{1, 2.0, 19.0}};
  Route route;
  route.visits.push_back({1, 20.0, 300.0, -20.0, 0.5});
  route.skipped.push_back({0, RouteExclusion::kNotSelected});
  route.tour_length_m = 400.0;
  route.length_lower_bound_m = 300.0;
  solution.route = route;
  PlanReport report;
  report.targets.resize(2);
  report.targets[0] = {"berg-a", 1.5, 4.0, 2, 900.0, 20.0};
  report.zones.resize(2);
  report.zones[0].violated = true;
  report.zones[0].min_clearance_m = -2.0;
  report.final_vessel_distance_m = 12.0;
  report.route_start_uncertainty_integral = 950.0;
  SummaryFile solve = solve_summary(scenario, solution, report);
  EXPECT_FALSE(solve.targets[0].required_visit_t_s.has_value());
  EXPECT_EQ(solve.targets[1].required_visit_t_s, 2.0);
  EXPECT_EQ(solve.targets[1].required_visit_radius_m, 19.0);
  StartOutcome start;
  start.status = "Solve_Succeeded";
  start.iterations = 12;
  solve.starts = SummaryStarts{2, 1, 0, 1.5, {start, StartOutcome{}}};
  const std::string solve_text = summary_text(solve);
  EXPECT_EQ(summary_text(parse_summary(solve_text, "solve.json")), solve_text);

  SummaryFile mpc = shared_summary(
      scenario, {5.0, 100.0, 1.0, 2.0, report.targets, report.zones, std::nullopt, 0.1, 3.0});
  mpc.command = kSummaryCommandMpc;
  MpcSettings settings;
  settings.inject_failures_at_steps = {1, 3};
  settings.reports.push_back({"berg-b", 2.0});
  mpc.mpc = settings;
  mpc.status = "Flight_Completed";
  mpc.solved = false;
  mpc.iterations = 40;
  mpc.steps = 4;
  mpc.fallbacks = SummaryFallbacks{1, 1, 2};
  mpc.solve_time_ms = SummarySolveTimes{10.0, 20.0, 30.0};
  mpc.events.push_back({1, 2.0, "solve failed"});
  const std::string mpc_text = summary_text(mpc);
  EXPECT_NE(mpc_text.find("\"command\": \"mpc\""), std::string::npos);
  EXPECT_EQ(summary_text(parse_summary(mpc_text, "mpc.json")), mpc_text);
}

TEST(SummaryJson, CoarseToFineIsWrittenOnlyWhenItRan) {
  const Scenario scenario = testing::row_b9();
  Solution solution;
  solution.num_segments = scenario.horizon.segments;
  solution.mesh = scenario.horizon.node_mesh();
  PlanReport report;
  report.targets.resize(1);
  EXPECT_FALSE(to_json(solve_summary(scenario, solution, report)).contains("coarse_to_fine"));

  solution.summary.iterations = 230;
  solution.summary.coarse_solve = CoarseSolve{15, "Solve_Succeeded", 90, 140, 160, 0.05, true};
  const nlohmann::json j = to_json(solve_summary(scenario, solution, report));
  EXPECT_EQ(j.at("iterations"), 230);
  const nlohmann::json& coarse = j.at("coarse_to_fine");
  EXPECT_EQ(coarse.at("coarse_segments"), 15);
  EXPECT_EQ(coarse.at("coarse_status"), "Solve_Succeeded");
  EXPECT_EQ(coarse.at("coarse_iterations"), 90);
  EXPECT_EQ(coarse.at("fine_iterations"), 140);
  EXPECT_EQ(coarse.at("coarse_factorizations"), 160);
  EXPECT_DOUBLE_EQ(coarse.at("coarse_wall_time_s").get<double>(), 0.05);
  EXPECT_EQ(coarse.at("fine_started_from_coarse"), true);
}

TEST(SummaryJson, AbsentKeysAreEmptyAndDefaultsApply) {
  const SummaryFile s = read_summary(write_summary(
      "sparse", R"({"command": "mpc", "targets": [{"name": "a", "north_m": 1, "east_m": 2}],
                    "geo": {"origin_lat_deg": 70, "origin_lon_deg": 10}})"));
  EXPECT_EQ(s.command, "mpc");
  EXPECT_FALSE(s.scenario.has_value());
  EXPECT_FALSE(s.status.has_value());
  EXPECT_FALSE(s.iterations.has_value());
  ASSERT_EQ(s.targets.size(), 1u);
  EXPECT_EQ(s.targets[0].target.drift_east_mps, 0.0);
  EXPECT_FALSE(s.targets[0].target.drifts());
  EXPECT_FALSE(s.targets[0].overflights.has_value());
  ASSERT_TRUE(s.geo.has_value());
  EXPECT_EQ(s.geo->altitude_m, GeoReference{}.altitude_m);
}

TEST(SummaryJson, MalformedFilesNameTheFileAndTheKey) {
  expect_input_error("/nonexistent/summary.json", {"/nonexistent/summary.json", "missing"});
  const std::string cut = write_summary("cut", R"({"scenario": )");
  expect_input_error(cut, {cut, "not valid JSON"});
  const std::string array = write_summary("array", "[]");
  expect_input_error(array, {array, "expected a JSON object"});
  const std::string solved = write_summary("solved", R"({"solved": "yes"})");
  expect_input_error(solved, {solved, "solved: expected true or false, got \"yes\""});
  const std::string iterations = write_summary("iterations", R"({"iterations": 1.5})");
  expect_input_error(iterations, {iterations, "iterations: expected an integer"});
  const std::string effort = write_summary("effort", R"({"accel_effort_m2ps4": "big"})");
  expect_input_error(effort, {effort, "accel_effort_m2ps4: expected a number"});
  const std::string targets = write_summary("targets", R"({"targets": {}})");
  expect_input_error(targets, {targets, "targets: expected an array"});
  const std::string unnamed = write_summary("unnamed", R"({"targets": [{"north_m": 1}]})");
  expect_input_error(unnamed, {unnamed, "targets[0]: expected an object with a name"});
  const std::string position = write_summary(
      "position", R"({"targets": [{"name": "a", "north_m": 1, "east_m": 2}, {"name": "b"}]})");
  expect_input_error(position, {position, "targets[1].north_m: expected a number, it is missing"});
  const std::string geo = write_summary("geo", R"({"geo": {"origin_lat_deg": 70}})");
  expect_input_error(geo, {geo, "geo.origin_lon_deg: expected a number, it is missing"});
}

// The field yardstick's counts, which a batch's table shows (targets_observed, route_visits).
TEST(SummaryJson, FieldCountsReadBackTyped) {
  const SummaryFile routed = read_summary(write_summary(
      "field", R"({"field": {"observed": 3, "overflown": 2, "targets": 5, "route_visits": 4}})"));
  ASSERT_TRUE(routed.field.has_value());
  EXPECT_EQ(routed.field->observed, 3);
  EXPECT_EQ(routed.field->route_visits, 4);
  const SummaryFile straight =
      read_summary(write_summary("field_no_route", R"({"field": {"observed": 0}})"));
  ASSERT_TRUE(straight.field.has_value());
  EXPECT_EQ(straight.field->observed, 0);
  EXPECT_FALSE(straight.field->route_visits.has_value());
  EXPECT_FALSE(read_summary(write_summary("no_field", "{}")).field.has_value());
  const std::string fraction = write_summary("field_fraction", R"({"field": {"observed": 1.5}})");
  expect_input_error(fraction, {fraction, "field.observed: expected an integer"});
}

// A batch's run may have written no summary.json (it crashed, or never started): absent is
// neither a summary nor a problem; a damaged one is a problem naming the file.
TEST(SummaryJson, ASummaryThatMayBeAbsentIsReadOrSaysWhatIsWrong) {
  const SummaryRead absent = read_summary_if_present("/nonexistent/summary.json");
  EXPECT_FALSE(absent.summary.has_value());
  EXPECT_EQ(absent.problem, "");
  const SummaryRead read =
      read_summary_if_present(write_summary("present", R"({"status": "Solve_Succeeded"})"));
  ASSERT_TRUE(read.summary.has_value());
  EXPECT_EQ(read.summary->status, "Solve_Succeeded");
  EXPECT_EQ(read.problem, "");
  const std::string cut = write_summary("present_cut", R"({"status": )");
  const SummaryRead damaged = read_summary_if_present(cut);
  EXPECT_FALSE(damaged.summary.has_value());
  EXPECT_NE(damaged.problem.find(cut + ": not valid JSON"), std::string::npos) << damaged.problem;
}

// The planner's zones and vessel recovery, as docs/outputs.md has them.
constexpr const char* kZonesSummary = R"({
  "zones": [
    {"name": "ship", "kind": "keep_out", "centre": "fixed", "north_m": 300.0, "east_m": -50.0,
     "radius_m": 80.0, "margin_m": 10.0, "drift_north_mps": 0.0, "drift_east_mps": 0.0,
     "min_clearance_m": 12.5, "violated": false, "violation_m": 0.0, "violation_time_s": null},
    {"name": "radio", "kind": "keep_in", "centre": "vessel", "north_m": 0.0, "east_m": 0.0,
     "radius_m": 2000.0, "margin_m": 0.0, "drift_north_mps": 2.0, "drift_east_mps": 0.5}
  ],
  "vessel": {"north_m": 0.0, "east_m": 0.0, "speed_mps": 2.06, "course_rad": 0.245},
  "recovery": {"radius_m": 50.0, "at_end": true, "north_m": 120.0, "east_m": 30.0,
               "final_distance_m": 12.0}
})";

TEST(SummaryJson, ZonesVesselAndRecoveryReadBackTyped) {
  const SummaryFile s = read_summary(write_summary("zones", kZonesSummary));
  ASSERT_EQ(s.zones.size(), 2u);
  const SummaryZone& ship = s.zones[0];
  EXPECT_EQ(ship.zone.name, "ship");
  EXPECT_EQ(ship.zone.kind, ZoneKind::kKeepOut);
  EXPECT_FALSE(ship.zone.centred_on_vessel);
  EXPECT_EQ(ship.zone.north_m, 300.0);
  EXPECT_EQ(ship.zone.east_m, -50.0);
  EXPECT_EQ(ship.zone.radius_m, 80.0);
  EXPECT_EQ(ship.zone.margin_m, 10.0);
  EXPECT_EQ(ship.min_clearance_m, 12.5);
  EXPECT_EQ(ship.violated, false);
  EXPECT_EQ(ship.violation_m, 0.0);
  EXPECT_FALSE(ship.violation_time_s.has_value());  // null: never violated
  const SummaryZone& radio = s.zones[1];
  EXPECT_EQ(radio.zone.kind, ZoneKind::kKeepIn);
  EXPECT_TRUE(radio.zone.centred_on_vessel);
  EXPECT_EQ(radio.zone.drift_north_mps, 2.0);
  EXPECT_EQ(radio.zone.drift_east_mps, 0.5);
  EXPECT_FALSE(radio.min_clearance_m.has_value());
  ASSERT_TRUE(s.vessel.has_value());
  EXPECT_EQ(s.vessel->speed_mps, 2.06);
  EXPECT_EQ(s.vessel->course_rad, 0.245);
  ASSERT_TRUE(s.recovery.has_value());
  EXPECT_EQ(s.recovery->recovery.radius_m, 50.0);
  EXPECT_FALSE(s.recovery->recovery.heading_rad.has_value());
  EXPECT_EQ(s.recovery->at_end, true);
  EXPECT_EQ(s.recovery->north_m, 120.0);
  EXPECT_EQ(s.recovery->east_m, 30.0);
  EXPECT_EQ(s.recovery->final_distance_m, 12.0);

  // A plan of before zones has none of the three.
  const SummaryFile old = read_summary(write_summary("no_zones", R"({"scenario": "old"})"));
  EXPECT_TRUE(old.zones.empty());
  EXPECT_FALSE(old.vessel.has_value());
  EXPECT_FALSE(old.recovery.has_value());
}

// The approach heading reads back into the scenario's Recovery; its tolerance is written only
// beside it, and a file without the tolerance has Recovery's default.
TEST(SummaryJson, RecoveryHeadingReadsBackIntoTheScenariosRecovery) {
  const SummaryFile s = read_summary(write_summary("heading", R"({"recovery": {
      "radius_m": 50.0, "north_m": 1.0, "east_m": 2.0, "heading_rad": 3.0,
      "heading_tolerance_rad": 0.2, "final_heading_error_rad": 0.05}})"));
  ASSERT_TRUE(s.recovery.has_value());
  EXPECT_EQ(s.recovery->recovery.heading_rad, 3.0);
  EXPECT_EQ(s.recovery->recovery.heading_tolerance_rad, 0.2);
  EXPECT_EQ(s.recovery->final_heading_error_rad, 0.05);

  const SummaryFile untold = read_summary(write_summary("heading_alone", R"({"recovery": {
      "radius_m": 50.0, "north_m": 1.0, "east_m": 2.0, "heading_rad": 3.0}})"));
  ASSERT_TRUE(untold.recovery.has_value());
  EXPECT_EQ(untold.recovery->recovery.heading_tolerance_rad, Recovery{}.heading_tolerance_rad);

  SummaryFile any_heading = s;
  any_heading.recovery->recovery.heading_rad.reset();
  const nlohmann::json written = to_json(any_heading).at("recovery");
  EXPECT_FALSE(written.contains("heading_rad"));
  EXPECT_FALSE(written.contains("heading_tolerance_rad"));
  EXPECT_FALSE(written.contains("final_heading_error_rad"));
}

TEST(SummaryJson, MalformedZonesNameTheZoneAndTheKey) {
  struct Case {
    const char* name;
    std::string text;
    std::string expected;
  };
  const std::string ok = R"("name": "z", "kind": "keep_out", "centre": "fixed", "north_m": 1,
                            "east_m": 2)";
  const std::vector<Case> cases = {
      {"zones_object", R"({"zones": {}})", "zones: expected an array"},
      {"zone_number", R"({"zones": [3]})", "zones[0]: expected an object (a zone), got 3"},
      {"zone_kind", R"({"zones": [{"name": "z", "kind": "keep_away", "centre": "fixed",
                      "north_m": 1, "east_m": 2, "radius_m": 5}]})",
       R"(zones[0].kind: expected "keep_out" or "keep_in", got "keep_away")"},
      {"zone_centre", R"({"zones": [{"name": "z", "kind": "keep_in", "centre": 1,
                        "north_m": 1, "east_m": 2, "radius_m": 5}]})",
       R"(zones[0].centre: expected "fixed" or "vessel", got 1)"},
      {"zone_name", R"({"zones": [{"kind": "keep_in"}]})",
       "zones[0].name: expected a string, it is missing"},
      {"zone_radius_zero", (R"({"zones": [{)" + ok + R"(, "radius_m": 0}]})"),
       "zones[0].radius_m: expected a radius in metres > 0, got 0"},
      {"zone_radius_missing", (R"({"zones": [{)" + ok + R"(}]})"),
       "zones[0].radius_m: expected a radius in metres > 0, it is missing"},
      {"zone_margin", (R"({"zones": [{)" + ok + R"(, "radius_m": 5, "margin_m": -1}]})"),
       "zones[0].margin_m: expected a margin in metres >= 0, got -1"},
      {"zone_drift", (R"({"zones": [{)" + ok + R"(, "radius_m": 5, "drift_east_mps": "x"}]})"),
       "zones[0].drift_east_mps: expected a number"},
      {"zone_violated", (R"({"zones": [{)" + ok + R"(, "radius_m": 5, "violated": 0}]})"),
       "zones[0].violated: expected true or false"},
      {"vessel", R"({"vessel": [1, 2]})", "vessel: expected an object"},
      {"vessel_speed", R"({"vessel": {"north_m": 0, "east_m": 0, "speed_mps": -2,
                         "course_rad": 0}})",
       "vessel.speed_mps: expected a speed in m/s >= 0, got -2"},
      {"recovery_radius", R"({"recovery": {"radius_m": -5, "north_m": 0, "east_m": 0}})",
       "recovery.radius_m: expected a radius in metres > 0, got -5"},
      {"recovery_position", R"({"recovery": {"radius_m": 5, "north_m": 0}})",
       "recovery.east_m: expected a number, it is missing"},
      {"recovery_at_end", R"({"recovery": {"radius_m": 5, "north_m": 0, "east_m": 0,
                            "at_end": "yes"}})",
       "recovery.at_end: expected true or false"},
  };
  for (const Case& c : cases) {
    const std::string path = write_summary(c.name, c.text);
    expect_input_error(path, {path, c.expected});
  }
}

}  // namespace
}  // namespace iceplan
