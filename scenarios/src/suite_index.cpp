#include "cmcl/scenarios/suite_index.hpp"
#include "cmcl/world/yaml_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <set>

namespace cmcl::scenarios {

std::vector<std::string> read_suite_index(const std::string& path) {
  const world::YamlNode root = world::YamlNode::load_file(path);
  if (!root.is_map() || !root.has("scenarios")) {
    const bool scenario_file = root.is_map() && root.has("robots");
    root.fail(std::string("expected an index: a map with a 'scenarios' list of scenario files") +
              (scenario_file ? " (this is a scenario file; give its folder, or an index listing it)" : ""));
  }
  root.expect_unique_keys();
  root.expect_keys({"scenarios"});
  const world::YamlNode list = root["scenarios"];
  if (!list.is_sequence()) list.fail("expected a list of scenario files");
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::vector<std::string> files;
  std::set<std::string> seen;
  for (const auto& entry : list.elements()) {
    if (!entry.is_scalar() || entry.as_string().empty()) entry.fail("expected the path of a scenario file");
    const std::string file = (folder / entry.as_string()).lexically_normal().string();
    if (!seen.insert(file).second) entry.fail("the file " + entry.as_string() + " is listed twice");
    files.push_back((folder / entry.as_string()).string());
  }
  return files;
}

std::string suite_index_yaml(const std::vector<std::string>& comment, const std::vector<std::string>& files) {
  std::string text;
  for (auto line : comment) {
    std::replace(line.begin(), line.end(), '\n', ' ');  // a comment is one line
    text += "# " + line + "\n";
  }
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "scenarios" << YAML::Value << YAML::BeginSeq;
  for (const auto& file : files) out << file;
  out << YAML::EndSeq << YAML::EndMap;
  return text + out.c_str() + "\n";
}

}  // namespace cmcl::scenarios
