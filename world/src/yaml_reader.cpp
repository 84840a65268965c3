#include "cmcl/world/yaml_reader.hpp"

#include <yaml-cpp/anchor.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace cmcl::world {

namespace {

constexpr std::uintmax_t kMaxYamlBytes = 16u << 20;  ///< a building's world file is far smaller
constexpr std::size_t kMaxYamlNodes = 1000000;

/// A pass over the parser's events before anything is built: one document, no anchors or aliases
/// (they let a few bytes expand exponentially), a bounded number of nodes.
class StructureCheck final : public YAML::EventHandler {
 public:
  explicit StructureCheck(const std::string& file) : file_(file) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { node(mark, anchor); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    throw InputError(file_, mark.line + 1, "", "YAML aliases (*name) are not accepted: write the value out");
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string&) override { node(mark, anchor); }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    node(mark, anchor);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    node(mark, anchor);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (anchor != YAML::NullAnchor)
      throw InputError(file_, mark.line + 1, "", "YAML anchors (&name) are not accepted: write the value out");
    if (++nodes_ > kMaxYamlNodes) {
      throw InputError(file_, mark.line + 1, "", "more than " + std::to_string(kMaxYamlNodes) + " YAML values, the limit of a file");
    }
  }

  const std::string& file_;
  std::size_t nodes_ = 0;
};

void check_structure(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  StructureCheck check(file);
  parser.HandleNextDocument(check);
  if (parser.HandleNextDocument(check)) throw InputError(file, "", "more than one YAML document (---): expected one");
}

}  // namespace

YamlNode YamlNode::load_file(const std::string& path) {
  std::error_code error;
  const auto bytes = std::filesystem::file_size(path, error);
  if (!error && bytes > kMaxYamlBytes) {
    throw InputError(path, "",
                     std::to_string(bytes) + " bytes, more than the " + std::to_string(kMaxYamlBytes >> 20) + " MiB limit of a YAML file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path, error)) throw InputError(path, "", "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return load_string(text.str(), path);
}

YamlNode YamlNode::load_string(const std::string& text, const std::string& file) {
  auto name = std::make_shared<const std::string>(file);
  if (text.size() > kMaxYamlBytes) {
    throw InputError(
        file, "",
        std::to_string(text.size()) + " bytes, more than the " + std::to_string(kMaxYamlBytes >> 20) + " MiB limit of a YAML file");
  }
  YAML::Node root;
  try {
    check_structure(text, file);
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "not valid YAML: " + e.msg);
  }
  if (!root || root.IsNull()) throw InputError(file, "", "empty file, expected a YAML map");
  if (!root.IsMap()) throw InputError(file, 1, "", "expected a YAML map at the top level");
  YamlNode node(root, name, "");
  node.expect_unique_keys();
  return node;
}

YAML::Node YamlNode::load_value(const std::string& text, const std::string& file, const std::string& key) {
  try {
    check_structure(text, file);
    return YAML::Load(text);
  } catch (const InputError& e) {
    // The structure check names a line of the file; a value has none.
    const std::string what = e.what();
    const std::string problem = what.substr(what.find(": ", file.size()) + 2);
    throw InputError(file, key, "the value '" + text + "': " + problem);
  } catch (const YAML::Exception& e) {
    throw InputError(file, key, "the value '" + text + "' is not YAML: " + e.msg);
  }
}

std::string YamlNode::describe() const {
  if (!node_ || node_.IsNull()) return "nothing";
  if (node_.IsScalar()) return "'" + node_.Scalar() + "'";
  if (node_.IsSequence()) return "a list";
  return "a map";
}

void YamlNode::fail(const std::string& problem) const { throw InputError(*file_, line(), key_, problem); }

YamlNode YamlNode::operator[](const std::string& child) const {
  if (!node_.IsMap()) fail("expected a map with key '" + child + "', got " + describe());
  const YAML::Node value = node_[child];
  const std::string path = key_.empty() ? child : key_ + "." + child;
  if (!value) throw InputError(*file_, line(), path, "missing required key");
  return YamlNode(value, file_, path);
}

std::optional<YamlNode> YamlNode::find(const std::string& child) const {
  if (!has(child)) return std::nullopt;
  return (*this)[child];
}

std::vector<YamlNode> YamlNode::elements() const {
  if (!node_.IsSequence()) fail("expected a list, got " + describe());
  std::vector<YamlNode> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.push_back(YamlNode(node_[i], file_, key_ + "[" + std::to_string(i) + "]"));
  }
  return out;
}

void YamlNode::expect_keys(const std::vector<const char*>& allowed) const {
  if (!node_.IsMap()) fail("expected a map, got " + describe());
  for (const auto& entry : node_) {
    const std::string name = entry.first.as<std::string>();
    const bool known = std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return name == a; });
    if (!known) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      const std::string path = key_.empty() ? name : key_ + "." + name;
      throw InputError(*file_, entry.first.Mark().line + 1, path, "unknown key, expected one of: " + list);
    }
  }
}

namespace {

void expect_unique_keys_below(const YAML::Node& node, const std::string& key, const std::string& file) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) expect_unique_keys_below(node[i], key + "[" + std::to_string(i) + "]", file);
    return;
  }
  if (!node.IsMap()) return;
  std::vector<std::pair<std::string, int>> seen;  // key, line
  for (const auto& entry : node) {
    const int line = entry.first.Mark().line + 1;
    if (!entry.first.IsScalar()) throw InputError(file, line, key, "expected plain text keys, got a list or map as a key");
    const std::string name = entry.first.Scalar();
    const std::string path = key.empty() ? name : key + "." + name;
    for (const auto& [other, other_line] : seen) {
      if (other == name) throw InputError(file, line, path, "repeated key, first given on line " + std::to_string(other_line));
    }
    seen.emplace_back(name, line);
    expect_unique_keys_below(entry.second, path, file);
  }
}

}  // namespace

void YamlNode::expect_unique_keys() const { expect_unique_keys_below(node_, key_, *file_); }

double YamlNode::as_double() const {
  if (node_.IsScalar()) {
    const std::string& s = node_.Scalar();
    std::size_t used = 0;
    try {
      const double v = std::stod(s, &used);
      if (used == s.size() && std::isfinite(v)) return v;
    } catch (const std::exception&) {
    }
  }
  fail("expected a number, got " + describe());
}

double YamlNode::as_double(double lo, double hi) const {
  const double v = as_double();
  if (!(v >= lo && v <= hi)) {
    std::ostringstream msg;
    msg << "expected a number in [" << lo << ", " << hi << "], got " << v;
    fail(msg.str());
  }
  return v;
}

long long YamlNode::as_int() const {
  if (node_.IsScalar()) {
    const std::string& s = node_.Scalar();
    std::size_t used = 0;
    try {
      const long long v = std::stoll(s, &used);
      if (used == s.size()) return v;
    } catch (const std::exception&) {
    }
  }
  fail("expected an integer, got " + describe());
}

long long YamlNode::as_int(long long lo, long long hi) const {
  const long long v = as_int();
  if (v < lo || v > hi) {
    fail("expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
  }
  return v;
}

std::uint64_t YamlNode::as_uint64() const {
  if (node_.IsScalar()) {
    const std::string& s = node_.Scalar();
    std::size_t used = 0;
    try {
      if (!s.empty() && std::isdigit(static_cast<unsigned char>(s[0]))) {
        const unsigned long long v = std::stoull(s, &used);
        if (used == s.size()) return v;
      }
    } catch (const std::exception&) {
    }
  }
  fail("expected a non-negative integer below 2^64, got " + describe());
}

bool YamlNode::as_bool() const {
  if (node_.IsScalar()) {
    const std::string& s = node_.Scalar();
    if (s == "true" || s == "True" || s == "1") return true;
    if (s == "false" || s == "False" || s == "0") return false;
  }
  fail("expected true or false, got " + describe());
}

std::string YamlNode::as_string() const {
  if (!node_.IsScalar()) fail("expected a string, got " + describe());
  return node_.Scalar();
}

std::string YamlNode::as_choice(std::initializer_list<const char*> choices) const {
  const std::string s = as_string();
  std::string list;
  for (const char* c : choices) {
    if (s == c) return s;
    list += (list.empty() ? "" : ", ") + std::string(c);
  }
  fail("expected one of " + list + ", got '" + s + "'");
}

std::vector<double> YamlNode::as_numbers(std::size_t n) const {
  if (!node_.IsSequence() || node_.size() != n) {
    fail("expected a list of " + std::to_string(n) + " numbers, got " + describe() +
         (node_.IsSequence() ? " of " + std::to_string(node_.size()) : std::string()));
  }
  std::vector<double> out;
  for (const YamlNode& e : elements()) out.push_back(e.as_double());
  return out;
}

Eigen::Vector2d YamlNode::as_vec2() const {
  const auto v = as_numbers(2);
  return {v[0], v[1]};
}

double YamlNode::get_double(const std::string& child, double fallback) const {
  const auto n = find(child);
  return n ? n->as_double() : fallback;
}

bool YamlNode::get_bool(const std::string& child, bool fallback) const {
  const auto n = find(child);
  return n ? n->as_bool() : fallback;
}

}  // namespace cmcl::world
