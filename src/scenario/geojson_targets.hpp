// Targets from GeoJSON (a scenario's targets_from:): a FeatureCollection of Point features, as
// QGIS and the ice services export iceberg positions. Each feature is one target, named by one
// of its properties, at its [longitude, latitude] placed on the planner's tangent plane.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "iceplan/scenario.hpp"

namespace iceplan {

struct GeoJsonSource {
  std::string path;                    // as errors name it
  std::string name_property = "name";  // the feature property a target is named by
};

// One target per feature, in file order, with the options of `base` (the scenario-wide
// defaults: GeoJSON has no drift or uncertainty per target). `first_use` maps every target name
// defined so far to where; each feature's name joins it, and one already there is an error.
// Throws ScenarioError naming source.path, the feature's key path (features[3].geometry, ...)
// and what was expected; a JSON syntax error with its line and column.
std::vector<Target> read_geojson_targets(const std::string& text, const GeoJsonSource& source,
                                         const GeoReference& geo, const Target& base,
                                         std::map<std::string, std::string>& first_use);

}  // namespace iceplan
