#include "cmcl/report/published.hpp"
#include "cmcl/world/yaml_reader.hpp"

#include <map>

namespace cmcl::report {

extern const char* const kPublishedYaml;  // report/data/published.yaml, compiled in

namespace {

struct Published {
  std::map<std::pair<std::string, std::string>, PaperSuccess> table_iii;  ///< (method, environment)
  std::map<std::string, PaperBytes> bytes;
  std::map<std::string, Runtime> table_iv, micro_benchmarks;
};

/// The methods of a section, each checked against the registry.
std::vector<std::pair<std::string, world::YamlNode>> methods_of(const world::YamlNode& section) {
  std::vector<std::pair<std::string, world::YamlNode>> out;
  for (const auto& entry : section.raw()) {
    const auto name = entry.first.as<std::string>();
    const world::YamlNode node = section[name];
    if (!localization::MethodId::parse(name)) node.fail("not a method of the registry");
    out.emplace_back(name, node);
  }
  return out;
}

Runtime runtime(const world::YamlNode& node) {
  const auto v = node.as_numbers(2);
  return {v[0], v[1]};
}

Published load() {
  const world::YamlNode root = world::YamlNode::load_string(kPublishedYaml, "report/data/published.yaml");
  root.expect_unique_keys();
  root.expect_keys({"format", "version", "table_iii", "bytes_per_message", "table_iv", "micro_benchmarks"});
  if (root["format"].as_string() != "cmcl-published" || root["version"].as_int() != 1)
    root.fail("expected format cmcl-published, version 1");
  Published p;
  for (const auto& [method, row] : methods_of(root["table_iii"])) {
    for (const auto& cell : row.raw()) {
      const auto environment = cell.first.as<std::string>();
      const auto values = row[environment].elements();
      if (values.size() != 2) row[environment].fail("expected [success %, convergence s or null]");
      PaperSuccess s{values[0].as_double(0.0, 100.0), std::nullopt};
      if (!values[1].raw().IsNull()) s.convergence_s = values[1].as_double();
      p.table_iii[{method, environment}] = s;
    }
  }
  for (const auto& [method, node] : methods_of(root["bytes_per_message"])) {
    const auto values = node.elements();
    if (values.size() != 2) node.fail("expected [bytes, text]");
    p.bytes[method] = {values[0].as_double(), values[1].as_string()};
  }
  for (const auto& [method, node] : methods_of(root["table_iv"])) p.table_iv[method] = runtime(node);
  for (const auto& [method, node] : methods_of(root["micro_benchmarks"])) p.micro_benchmarks[method] = runtime(node);
  return p;
}

const Published& published() {
  static const Published p = load();
  return p;
}

template <class Map, class Key>
auto find(const Map& map, const Key& key) -> std::optional<typename Map::mapped_type> {
  const auto it = map.find(key);
  return it == map.end() ? std::nullopt : std::optional(it->second);
}

}  // namespace

std::optional<PaperSuccess> paper_success(localization::MethodId method, const std::string& environment) {
  return find(published().table_iii, std::pair{std::string(method.name()), environment});
}
std::optional<PaperBytes> paper_bytes(localization::MethodId method) { return find(published().bytes, std::string(method.name())); }
std::optional<Runtime> paper_runtime(localization::MethodId method) { return find(published().table_iv, std::string(method.name())); }
std::optional<Runtime> micro_benchmark(localization::MethodId method) {
  return find(published().micro_benchmarks, std::string(method.name()));
}

}  // namespace cmcl::report
