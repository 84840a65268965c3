#pragma once
/// Strict YAML reading for every input file of cmcl: typed getters that fail with
/// "file:line: key: problem" (InputError), and a check that rejects unknown keys. Every file is
/// one document of at most 16 MiB and 10^6 values, without anchors or aliases, and no map in it
/// repeats a key (docs/reliability.md).

#include "cmcl/core/input_error.hpp"

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cmcl::world {

/// A YAML node together with the file it came from and its key path ("robots[0].start").
class YamlNode {
 public:
  /// Parses `path`; a missing, unreadable, empty or non-YAML file, or one beyond the limits
  /// above, is an InputError.
  static YamlNode load_file(const std::string& path);
  /// Parses YAML text; `file` names it in errors.
  static YamlNode load_string(const std::string& text, const std::string& file);
  /// One YAML value (a scalar, a list, a map), as `--set` gives it, under the same limits (no
  /// anchors or aliases); throws InputError naming `file` and `key`.
  static YAML::Node load_value(const std::string& text, const std::string& file, const std::string& key);

  const std::string& file() const { return *file_; }
  const std::string& key() const { return key_; }
  int line() const { return node_.Mark().line >= 0 ? node_.Mark().line + 1 : 0; }
  const YAML::Node& raw() const { return node_; }

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool has(const std::string& child) const { return node_.IsMap() && node_[child]; }

  /// Required child of a map.
  YamlNode operator[](const std::string& child) const;
  /// Child of a map, or nothing when absent.
  std::optional<YamlNode> find(const std::string& child) const;
  /// Elements of a sequence (the node must be one).
  std::vector<YamlNode> elements() const;
  /// Fails unless the node is a map whose keys are all in `allowed`.
  void expect_keys(std::initializer_list<const char*> allowed) const { expect_keys(std::vector<const char*>(allowed)); }
  void expect_keys(const std::vector<const char*>& allowed) const;
  /// Fails when a map anywhere in this subtree repeats a key or has a key that is not a plain
  /// scalar (yaml-cpp itself keeps the first of repeated keys silently).
  void expect_unique_keys() const;

  double as_double() const;
  /// A number within [lo, hi].
  double as_double(double lo, double hi) const;
  long long as_int() const;
  long long as_int(long long lo, long long hi) const;
  /// An integer in [0, 2^64 - 1], e.g. a seed.
  std::uint64_t as_uint64() const;
  bool as_bool() const;
  std::string as_string() const;
  /// A string among `choices`.
  std::string as_choice(std::initializer_list<const char*> choices) const;
  /// A sequence of exactly two numbers.
  Eigen::Vector2d as_vec2() const;
  /// A sequence of exactly `n` numbers.
  std::vector<double> as_numbers(std::size_t n) const;

  /// Optional typed children with defaults.
  double get_double(const std::string& child, double fallback) const;
  bool get_bool(const std::string& child, bool fallback) const;

  /// Throws InputError at this node: "file:line: key: problem".
  [[noreturn]] void fail(const std::string& problem) const;

 private:
  YamlNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string key)
      : node_(std::move(node)), file_(std::move(file)), key_(std::move(key)) {}
  std::string describe() const;

  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string key_;
};

}  // namespace cmcl::world
