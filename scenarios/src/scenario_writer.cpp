#include "cmcl/scenarios/scenario_io.hpp"
#include "cmcl/core/output_file.hpp"
#include "scenario_schema.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>

namespace cmcl::scenarios {
namespace {

using schema::number_text;
using schema::Presence;
using schema::Range;

/// `fov_deg` with the shortest value that converts back to exactly `fov_rad`, else `fov_rad`.
std::pair<const char*, std::string> fov_entry(double fov_rad) {
  std::optional<std::string> best;
  const auto consider = [&](double d) {
    if (!schema::kFovDeg.contains(d) || degrees_to_radians(d) != fov_rad) return;
    std::string t = number_text(d);
    if (!best || t.size() < best->size()) best = std::move(t);
  };
  // The conversion errs by about an ulp, so an exact preimage, if any, lies within a few ulps.
  const double estimate = fov_rad * 180.0 / std::numbers::pi;
  double up = estimate;
  double down = estimate;
  for (int k = 0; k < 8; ++k) {
    consider(up);
    consider(down);
    up = std::nextafter(up, std::numeric_limits<double>::infinity());
    down = std::nextafter(down, -std::numeric_limits<double>::infinity());
  }
  return best ? std::pair{"fov_deg", *best} : std::pair{"fov_rad", number_text(fov_rad)};
}

/// Writes a struct's keys through yaml-cpp's emitter, every value in full; blocks in flow
/// style, one line each. Numbers are the shortest text that reads back exactly.
class Writer {
 public:
  explicit Writer(YAML::Emitter& out) : out_(out) {}

  void constant(const char* key, const char* text) { out_ << YAML::Key << key << YAML::Value << text; }
  void constant(const char* key, int value) { out_ << YAML::Key << key << YAML::Value << value; }
  void text(const char* key, const std::string& value, Presence presence) {
    if (presence == Presence::kOmittedAtDefault && value.empty()) return;
    out_ << YAML::Key << key << YAML::Value << value;
  }
  void seed(const char* key, std::uint64_t value) { out_ << YAML::Key << key << YAML::Value << std::to_string(value); }
  void number(const char* key, double value, Range, Presence presence) {
    if (presence == Presence::kOmittedAtDefault && value == 0.0) return;
    out_ << YAML::Key << key << YAML::Value << number_text(value);
  }
  void integer(const char* key, int value, int, int, Presence presence) {
    if (presence == Presence::kOmittedAtDefault && value == 0) return;
    out_ << YAML::Key << key << YAML::Value << std::to_string(value);
  }
  void numbers(const char* key, const std::array<double, 3>& value, Range, Presence presence) {
    if (presence == Presence::kOmittedAtDefault && value == std::array<double, 3>{}) return;
    list(key, {value[0], value[1], value[2]});
  }
  void pose(const char* key, const Pose2& value) { list(key, {value.x, value.y, value.theta}); }
  void points(const char* key, const std::vector<Eigen::Vector2d>& value, std::size_t, const char*) {
    out_ << YAML::Key << key << YAML::Value;
    number_rows(rows_of(value));
  }
  template <class Enum, std::size_t N>
  void choice(const char* key, Enum value, const std::array<std::pair<const char*, Enum>, N>& names,
              Presence presence = Presence::kOptional) {
    if (presence == Presence::kOmittedAtDefault && value == Enum{}) return;
    for (const auto& [name, v] : names) {
      if (v == value) out_ << YAML::Key << key << YAML::Value << name;
    }
  }
  void fov(double fov_rad) {
    const auto [key, value] = fov_entry(fov_rad);
    out_ << YAML::Key << key << YAML::Value << value;
  }
  void flag(const char* key, bool value) { out_ << YAML::Key << key << YAML::Value << value; }
  void polygons(const char* key, const std::vector<std::vector<Eigen::Vector2d>>& value) {
    if (value.empty()) return;
    out_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const auto& polygon : value) number_rows(rows_of(polygon));
    out_ << YAML::EndSeq;
  }
  void hypotheses(const char* key, const std::vector<PoseHypothesis>& value) {
    if (value.empty()) return;
    std::vector<std::vector<double>> rows;
    for (const auto& h : value) rows.push_back({h.pose.x, h.pose.y, h.pose.theta, h.weight});
    out_ << YAML::Key << key << YAML::Value;
    number_rows(rows);
  }
  void sectors(const char* key, const std::vector<robots::AngleSector>& value) {
    if (value.empty()) return;
    std::vector<std::vector<double>> rows;
    for (const auto& sector : value) rows.push_back({sector.from_deg, sector.to_deg});
    out_ << YAML::Key << key << YAML::Value;
    number_rows(rows);
  }
  template <class Block, class Owner>
  void block(const Owner& owner) {
    if constexpr (requires { Block::at_default(owner); }) {
      if (Block::at_default(owner)) return;
    }
    out_ << YAML::Key << Block::kKey << YAML::Value << YAML::Flow << YAML::BeginMap;
    Block::fields(*this, owner);
    out_ << YAML::EndMap;
  }
  template <class Fields, class T>
  void list(const char* key, const std::vector<T>& value, std::size_t min, const char*) {
    if (min == 0 && value.empty()) return;
    out_ << YAML::Key << key << YAML::Value << YAML::BeginSeq;
    for (const T& item : value) {
      out_ << YAML::BeginMap;
      Fields::fields(*this, item);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndSeq;
  }

 private:
  /// A flow list of flow lists of numbers, e.g. [[1, 2], [3, 4]].
  void number_rows(const std::vector<std::vector<double>>& rows) {
    out_ << YAML::Flow << YAML::BeginSeq;
    for (const auto& row : rows) {
      out_ << YAML::Flow << YAML::BeginSeq;
      for (const double v : row) out_ << number_text(v);
      out_ << YAML::EndSeq;
    }
    out_ << YAML::EndSeq;
  }
  static std::vector<std::vector<double>> rows_of(const std::vector<Eigen::Vector2d>& points) {
    std::vector<std::vector<double>> rows;
    for (const Eigen::Vector2d& p : points) rows.push_back({p.x(), p.y()});
    return rows;
  }
  void list(const char* key, std::initializer_list<double> values) {
    out_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const double v : values) out_ << number_text(v);
    out_ << YAML::EndSeq;
  }

  YAML::Emitter& out_;
};

}  // namespace

std::string write_scenario(const Scenario& s) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  Writer writer(out);
  schema::ScenarioFields::fields(writer, s);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void save_scenario(const Scenario& scenario, const std::string& path) { write_file(path, write_scenario(scenario)); }

std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const char c : text) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return hash;
}

std::uint64_t scenario_fingerprint(const Scenario& scenario) {
  Scenario simulated = scenario;
  simulated.name.clear();
  simulated.group.clear();
  simulated.particles = 0;
  simulated.channel = {};
  simulated.observation = {};
  simulated.compute = {};
  simulated.exchange = {};
  simulated.original = {.detections = scenario.original.detections};  // the one the camera simulates
  return fnv1a(write_scenario(simulated));
}

std::string_view filter_init_name(FilterInit init) {
  for (const auto& [name, value] : schema::kFilterNames) {
    if (value == init) return name;
  }
  return "?";
}

std::uint64_t definition_fingerprint(const Scenario& scenario) { return fnv1a(write_scenario(scenario)); }

std::string fingerprint_text(std::uint64_t fingerprint) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(fingerprint));
  return text;
}

}  // namespace cmcl::scenarios
