// --set key.path=value: key paths (check_key_path, parse_override in iceplan/scenario.hpp) and
// writing an override into the YAML tree before the schema reads it.
#pragma once

#include <yaml-cpp/yaml.h>

#include "iceplan/scenario.hpp"
#include "scenario/yaml_reader.hpp"

namespace iceplan {

// Writes the override into the tree as if it had been in the file, creating missing maps and
// recording in `provenance` which key paths the override set.
void apply_override(YAML::Node& root, const Override& override_value, Provenance& provenance);

}  // namespace iceplan
