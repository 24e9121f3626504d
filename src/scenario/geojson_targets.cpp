#include "scenario/geojson_targets.hpp"

#include <algorithm>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

#include "iceplan/errors.hpp"
#include "iceplan/geo.hpp"
#include "scenario/position.hpp"
#include "scenario/yaml_reader.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

using nlohmann::json;

// How a JSON value reads in a message: 'Point', 12.5, an object, null.
std::string got(const json& value) {
  if (value.is_string()) return quote(value.get<std::string>());
  if (value.is_object()) return value.empty() ? "an empty object" : "an object";
  if (value.is_array()) return value.empty() ? "an empty array" : "an array";
  return value.dump();
}

// The 1-based line and column of byte `offset` (0-based) of `text`.
FilePosition position_at(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const auto line_start = text.rfind('\n', offset == 0 ? std::string::npos : offset - 1);
  FilePosition position;
  position.line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
  const std::size_t column_start = line_start == std::string::npos ? 0 : line_start + 1;
  position.column = 1 + static_cast<int>(offset - column_start);
  return position;
}

// nlohmann's message without its "[json.exception.parse_error.101] parse error at line 3,
// column 5: " prefix: the position is the error's own.
std::string parse_message(std::string_view what) {
  for (const std::string_view lead : {std::string_view("column "), std::string_view("] ")}) {
    if (const auto at = what.find(lead); at != std::string_view::npos) {
      const auto colon = what.find(": ", at);
      if (colon != std::string_view::npos) return std::string(what.substr(colon + 2));
    }
  }
  return std::string(what);
}

json parse(const std::string& text, const std::string& path) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& error) {
    // `byte` counts the characters read, the offending one included.
    const FilePosition at = position_at(text, error.byte == 0 ? 0 : error.byte - 1);
    throw ScenarioError(path, at.line, at.column, "",
                        "invalid JSON: " + parse_message(error.what()));
  } catch (const json::exception& error) {  // a number too large for a double
    throw ScenarioError(path, 0, 0, "", "invalid JSON: " + parse_message(error.what()));
  }
}

class FeatureReader {
 public:
  FeatureReader(const GeoJsonSource& source, const GeoReference& geo)
      : source_(source), geo_(geo) {}

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw ScenarioError(source_.path, 0, 0, key, message);
  }

  // The features array of the collection.
  const json& features(const json& document) const {
    if (!document.is_object()) {
      fail("", "expected a GeoJSON FeatureCollection object, got " + got(document));
    }
    const auto type = document.find("type");
    if (type == document.end() || *type != "FeatureCollection") {
      fail("type", std::string("expected \"FeatureCollection\" (targets_from reads a "
                               "FeatureCollection of Point features), got ") +
                       (type == document.end() ? "nothing" : got(*type)));
    }
    const auto features = document.find("features");
    if (features == document.end() || !features->is_array()) {
      fail("features", "expected an array of features, got " +
                           (features == document.end() ? std::string("nothing") : got(*features)));
    }
    return *features;
  }

  // Feature `index`: its name and where it lies on the plane, over `base`.
  Target target(const json& feature, std::size_t index, const Target& base) const {
    const std::string key = index_path("features", index);
    if (!feature.is_object()) fail(key, "expected a Feature object, got " + got(feature));
    const auto type = feature.find("type");
    if (type == feature.end() || *type != "Feature") {
      fail(join_path(key, "type"),
           "expected \"Feature\", got " +
               (type == feature.end() ? std::string("nothing") : got(*type)));
    }
    Target target = base;
    target.name = name(feature, key);
    const LocalPoint point = position(feature, key);
    target.north_m = point.north_m;
    target.east_m = point.east_m;
    return target;
  }

  std::string name_path(std::size_t index) const {
    return join_path(join_path(index_path("features", index), "properties"), source_.name_property);
  }

 private:
  std::string name(const json& feature, const std::string& key) const {
    const std::string path = join_path(join_path(key, "properties"), source_.name_property);
    const std::string what = std::string("a string property ") + quote(source_.name_property) +
                             " naming the target (" + kNameRule + ")";
    const auto properties = feature.find("properties");
    if (properties == feature.end() || !properties->is_object()) {
      fail(path, "expected " + what + ", got no properties");
    }
    const auto value = properties->find(source_.name_property);
    if (value == properties->end()) fail(path, "expected " + what + ", got nothing");
    if (!value->is_string() || !is_valid_name(value->get<std::string>())) {
      fail(path, "expected " + what + ", got " + got(*value));
    }
    return value->get<std::string>();
  }

  LocalPoint position(const json& feature, const std::string& key) const {
    const std::string geometry_path = join_path(key, "geometry");
    const auto geometry = feature.find("geometry");
    if (geometry == feature.end() || !geometry->is_object()) {
      fail(geometry_path,
           "expected a Point geometry, got " +
               (geometry == feature.end() ? std::string("nothing") : got(*geometry)));
    }
    const auto type = geometry->find("type");
    if (type == geometry->end() || *type != "Point") {
      fail(join_path(geometry_path, "type"),
           "expected \"Point\" (a target is a point), got " +
               (type == geometry->end() ? std::string("nothing") : got(*type)));
    }
    const std::string path = join_path(geometry_path, "coordinates");
    const auto coordinates = geometry->find("coordinates");
    const std::string what = "[longitude, latitude] or [longitude, latitude, altitude] in degrees";
    if (coordinates == geometry->end() || !coordinates->is_array() || coordinates->size() < 2 ||
        coordinates->size() > 3) {
      fail(path, "expected " + what + ", got " +
                     (coordinates == geometry->end() ? std::string("nothing") : got(*coordinates)));
    }
    for (std::size_t i = 0; i < coordinates->size(); ++i) {
      if (!(*coordinates)[i].is_number()) {
        fail(index_path(path, i),
             "expected a number (" + what + "), got " + got((*coordinates)[i]));
      }
    }
    // GeoJSON's order is longitude first (RFC 7946), the other way round from lat_deg/lon_deg.
    const double longitude_deg = (*coordinates)[0].get<double>();
    const double latitude_deg = (*coordinates)[1].get<double>();
    if (!kLongitudeRange.contains(longitude_deg)) {
      fail(index_path(path, 0), "expected a longitude" + kLongitudeRange.describe() +
                                    " (GeoJSON puts longitude first), got " +
                                    format_number(longitude_deg));
    }
    if (!kLatitudeRange.contains(latitude_deg)) {
      fail(index_path(path, 1), "expected a latitude" + kLatitudeRange.describe() +
                                    " (GeoJSON puts latitude second), got " +
                                    format_number(latitude_deg));
    }
    if (const auto problem = distance_problem(geo_, latitude_deg, longitude_deg)) {
      fail(path, *problem);
    }
    return tangent_plane_position(geo_, latitude_deg, longitude_deg);
  }

  const GeoJsonSource& source_;
  const GeoReference& geo_;
};

}  // namespace

std::vector<Target> read_geojson_targets(const std::string& text, const GeoJsonSource& source,
                                         const GeoReference& geo, const Target& base,
                                         std::map<std::string, std::string>& first_use) {
  const json document = parse(text, source.path);
  const FeatureReader reader(source, geo);
  const json& features = reader.features(document);
  std::vector<Target> targets;
  for (std::size_t i = 0; i < features.size(); ++i) {
    Target target = reader.target(features[i], i, base);
    const std::string where = source.path + ": " + reader.name_path(i);
    if (const auto [it, inserted] = first_use.emplace(target.name, where); !inserted) {
      reader.fail(reader.name_path(i), "expected unique target names, got " + quote(target.name) +
                                           " again (first at " + it->second + ")");
    }
    targets.push_back(std::move(target));
  }
  return targets;
}

}  // namespace iceplan
