#include "output/summary_json.hpp"

namespace iceplan {

nlohmann::json scenario_summary_json(const Scenario& scenario) {
  nlohmann::json j;
  j["iceplan_version"] = ICEPLAN_VERSION;
  j["scenario"] = scenario.name;
  j["scenario_file"] = scenario.source_path;
  j["objective"] = to_string(scenario.objective.kind);
  j["weights"] = {{"target", scenario.objective.weights.target},
                  {"accel", scenario.objective.weights.accel},
                  {"bank", scenario.objective.weights.bank}};
  j["hessian"] = to_string(scenario.solver.hessian);
  j["horizon"] = {{"segments", scenario.horizon.segments},
                  {"segment_length_s", scenario.horizon.segment_length_s}};
  j["start"] = {{"north_m", scenario.start.north_m},
                {"east_m", scenario.start.east_m},
                {"speed_mps", scenario.start.speed_mps},
                {"heading_rad", scenario.start.heading_rad}};
  return j;
}

void add_targets_and_world_json(nlohmann::json& j, const Scenario& scenario,
                                const std::vector<TargetReport>& reports) {
  nlohmann::json targets = nlohmann::json::array();
  for (std::size_t t = 0; t < scenario.targets.size(); ++t) {
    const Target& target = scenario.targets[t];
    const TargetReport& r = reports[t];
    targets.push_back({{"name", target.name},
                       {"north_m", target.north_m},
                       {"east_m", target.east_m},
                       {"drift_north_mps", target.drift_north_mps},
                       {"drift_east_mps", target.drift_east_mps},
                       {"min_distance_m", r.min_distance_m},
                       {"min_distance_t_s", r.min_distance_t_s},
                       {"overflights", r.overflights},
                       {"uncertainty_integral", r.uncertainty_integral},
                       {"uncertainty_final", r.uncertainty_final}});
  }
  j["targets"] = targets;
  j["wind"] = {{"north_mps", scenario.wind.north_mps}, {"east_mps", scenario.wind.east_mps}};
  j["planner"] = {
      {"targets", scenario.planner.targets_constant_velocity ? "constant_velocity" : "stationary"},
      {"wind", scenario.planner.wind_known ? "known" : "none"}};
  if (scenario.geo) {
    j["geo"] = {{"origin_lat_deg", scenario.geo->origin_lat_deg},
                {"origin_lon_deg", scenario.geo->origin_lon_deg},
                {"origin_alt_m", scenario.geo->origin_alt_m},
                {"altitude_m", scenario.geo->altitude_m}};
  }
}

}  // namespace iceplan
