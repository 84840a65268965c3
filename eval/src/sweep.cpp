#include "cmcl/eval/sweep.hpp"
#include "cmcl/eval/results_table.hpp"

#include "cmcl/eval/experiment.hpp"
#include "cmcl/core/input_error.hpp"

#include <algorithm>
#include <charconv>
#include <set>
#include <sstream>

namespace cmcl::eval {
namespace {

constexpr int kMaxBudget = 1 << 20;
constexpr double kMaxSweepPoints = 100000;

bool is_exchange_key(const std::string& key) { return key == "budget" || key == "reciprocal_alpha"; }

/// The whole text as a number; nothing when it is not one.
template <class T>
std::optional<T> parse_number(const std::string& text) {
  T v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

/// Refuses a value that would carry raw text into labels and tables: control characters (a line
/// break, a tab) and YAML comments.
void check_value_text(const Setting& s, const std::string& option) {
  if (std::any_of(s.value.begin(), s.value.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; })) {
    throw cmcl::InputError(option, s.key, "the value holds a control character (a line break, a tab): expected one line of text");
  }
  if (s.value.front() == '#' || s.value.find(" #") != std::string::npos) {
    throw cmcl::InputError(option, s.key, "the value '" + s.value + "' holds a YAML comment (#): give the value alone");
  }
}

/// A key path with its list selectors dropped, "robots[*].lidar.beams" -> "robots.lidar.beams":
/// what two keys that may set the same value have in common.
std::string path_of(const std::string& key) {
  std::string out;
  bool inside = false;
  for (const char c : key) {
    if (c == '[') inside = true;
    if (!inside) out += c;
    if (c == ']') inside = false;
  }
  return out;
}

}  // namespace

Setting parse_setting(const std::string& text, const std::string& option) {
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size()) {
    throw cmcl::InputError(option, "", "expected KEY=VALUE, got '" + text + "'");
  }
  const Setting setting{text.substr(0, equals), text.substr(equals + 1)};
  check_value_text(setting, option);
  return setting;
}

std::vector<Setting> parse_sweep(const std::string& text) {
  const Setting all = parse_setting(text, "--sweep");
  std::vector<Setting> out;
  std::stringstream values(all.value);
  for (std::string v; std::getline(values, v, ',');) {
    if (v.empty()) throw cmcl::InputError("--sweep", all.key, "an empty value in '" + all.value + "'");
    out.push_back({all.key, v});
  }
  if (all.value.back() == ',') throw cmcl::InputError("--sweep", all.key, "an empty value in '" + all.value + "'");
  std::set<std::string> seen;
  for (const auto& s : out) {
    if (!seen.insert(s.value).second) throw cmcl::InputError("--sweep", all.key, "the value " + s.value + " twice");
  }
  return out;
}

std::vector<SweepPoint> sweep_points(const std::vector<Setting>& sets, const std::vector<std::vector<Setting>>& sweeps) {
  std::set<std::string> keys;
  const auto add_key = [&](const std::string& key) {
    if (!keys.insert(key).second) throw cmcl::InputError("--set/--sweep", key, "given twice");
    // A block and a key inside it (world and world.clutter.count) would depend on their order.
    for (const auto& other : keys) {
      const std::string a = path_of(key), b = path_of(other);
      const auto inside = [](const std::string& outer, const std::string& inner) {
        return inner.size() > outer.size() && inner.starts_with(outer + ".");
      };
      if (other != key && (a == b || inside(a, b) || inside(b, a))) {
        throw cmcl::InputError("--set/--sweep", key, "overlaps " + other + ": set each value by one key");
      }
    }
    const auto columns = result_columns();
    if (std::any_of(columns.begin(), columns.end(), [&](const ResultColumn& c) { return c.name == key; })) {
      throw cmcl::InputError("--set/--sweep", key, "is also a results column; set it in the scenario files");
    }
  };
  for (const auto& s : sets) add_key(s.key);
  for (const auto& sweep : sweeps) add_key(sweep.front().key);
  // Every combination is planned in memory: refuse a grid beyond any evaluation's reach first.
  double combinations = 1.0;
  for (const auto& sweep : sweeps) combinations *= static_cast<double>(sweep.size());
  if (combinations > kMaxSweepPoints) {
    throw cmcl::InputError("--sweep", "",
                           "the sweeps make " + std::to_string(static_cast<long long>(combinations)) +
                               " points, more than 100000: sweep fewer values or keys");
  }
  std::vector<SweepPoint> points{sets};
  for (const auto& sweep : sweeps) {
    std::vector<SweepPoint> next;
    for (const auto& point : points) {
      for (const auto& value : sweep) {
        next.push_back(point);
        next.back().push_back(value);
      }
    }
    points = std::move(next);
  }
  return points;
}

std::string point_label(const SweepPoint& point) {
  std::string out;
  for (const auto& s : point) out += (out.empty() ? "" : "+") + s.key + "=" + s.value;
  // A label is also part of file names: a '/' (a map's path as a value) and '%' as %2F and %25.
  std::string safe;
  for (const char c : out) safe += c == '/' ? "%2F" : c == '%' ? "%25" : std::string(1, c);
  return safe;
}

localization::ExchangeConfig exchange_config(const SweepPoint& point) {
  localization::ExchangeConfig config;
  for (const auto& s : point) {
    if (s.key == "budget") {
      const auto k = parse_number<int>(s.value);
      if (!k || *k < 1 || *k > kMaxBudget) {
        throw cmcl::InputError("--set/--sweep", s.key,
                               "expected an integer in [1, " + std::to_string(kMaxBudget) + "], got '" + s.value + "'");
      }
      config.set_size(*k);
    } else if (s.key == "reciprocal_alpha") {
      const auto alpha = parse_number<double>(s.value);
      if (!alpha || !(*alpha >= 0.0 && *alpha <= 1.0)) {
        throw cmcl::InputError("--set/--sweep", s.key, "expected a number in [0, 1], got '" + s.value + "'");
      }
      config.reciprocal_alpha = *alpha;
    }
  }
  return config;
}

std::vector<Setting> scenario_settings(const SweepPoint& point) {
  std::vector<Setting> out;
  std::copy_if(point.begin(), point.end(), std::back_inserter(out), [](const Setting& s) { return !is_exchange_key(s.key); });
  return out;
}

scenarios::Scenario load_scenario_at(const std::string& file, const SweepPoint& point) {
  const auto settings = scenario_settings(point);
  if (settings.empty()) return scenarios::load_scenario(file);
  try {
    return scenarios::load_scenario(file, settings);
  } catch (const cmcl::InputError& e) {
    throw cmcl::InputError("at " + point_label(point), "", e.what());
  }
}

}  // namespace cmcl::eval
