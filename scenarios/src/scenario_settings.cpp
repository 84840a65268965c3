#include "scenario_settings.hpp"
#include "cmcl/core/input_error.hpp"
#include "cmcl/world/yaml_reader.hpp"

#include <charconv>
#include <optional>
#include <sstream>

namespace cmcl::scenarios {

void apply_setting(YAML::Node root, const Setting& setting, const std::string& file) {
  const auto fail = [&](const std::string& problem) { throw cmcl::InputError(file, setting.key, problem); };
  YAML::Node value = world::YamlNode::load_value(setting.value, file, setting.key);
  if (!value || value.IsNull()) fail("expected a value after '='");
  // A scalar without a position: messages about it name the key, not a line of the file.
  if (value.IsScalar()) value = YAML::Node(value.Scalar());
  std::vector<std::string> segments;
  std::stringstream key(setting.key);
  for (std::string segment; std::getline(key, segment, '.');) segments.push_back(segment);
  if (segments.empty() || setting.key.back() == '.') fail("expected a key path like robots[*].lidar.beams");
  std::vector<YAML::Node> at{root};
  std::string path;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const std::string& segment = segments[k];
    const bool last = k + 1 == segments.size();
    const auto bracket = segment.find('[');
    const std::string name = segment.substr(0, bracket);
    std::optional<std::string> selector;
    if (bracket != std::string::npos) {
      if (segment.back() != ']' || bracket + 2 >= segment.size()) fail("expected name[index] or name[*], got '" + segment + "'");
      selector = segment.substr(bracket + 1, segment.size() - bracket - 2);
    }
    if (!is_name(name)) fail("expected a key path like robots[*].lidar.beams");
    path += (path.empty() ? "" : ".") + name;
    std::vector<YAML::Node> next;
    for (YAML::Node& node : at) {
      if (!node.IsMap()) fail("'" + path + "' is inside something that is not a map");
      if (!selector) {
        if (last) {
          node[name] = value;
        } else {
          if (!node[name]) node[name] = YAML::Node(YAML::NodeType::Map);
          next.push_back(node[name]);
        }
        continue;
      }
      YAML::Node list = node[name];
      if (!list || !list.IsSequence()) fail("'" + path + "' is not a list in the file");
      std::size_t first = 0, end = list.size();
      if (*selector != "*") {
        const auto [ptr, ec] = std::from_chars(selector->data(), selector->data() + selector->size(), first);
        if (ec != std::errc() || ptr != selector->data() + selector->size() || first >= list.size()) {
          fail("expected an index below " + std::to_string(list.size()) + " or *, got '" + *selector + "'");
        }
        end = first + 1;
      }
      for (std::size_t i = first; i < end; ++i) {
        if (last) {
          list[i] = value;
        } else {
          next.push_back(list[i]);
        }
      }
    }
    at = std::move(next);
  }
}

}  // namespace cmcl::scenarios
