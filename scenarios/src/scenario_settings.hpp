#pragma once
/// `--set KEY=VALUE` applied to a scenario file's YAML tree before it is read
/// (docs/cli.md, "Settings and sweeps").

#include "cmcl/scenarios/scenario_io.hpp"

#include <yaml-cpp/yaml.h>

#include <string>

namespace cmcl::scenarios {

/// Sets `setting` in the YAML tree `root` of `file`: segments `name`, `name[i]` or `name[*]`
/// separated by dots; maps missing on the way are created. Throws cmcl::InputError naming the
/// file and the key.
void apply_setting(YAML::Node root, const Setting& setting, const std::string& file);

}  // namespace cmcl::scenarios
