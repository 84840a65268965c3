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

bool is_exchange_key(const std::string& key) { return key == "budget" || key == "reciprocal_alpha"; }

/// The whole text as a number; nothing when it is not one.
template <class T>
std::optional<T> parse_number(const std::string& text) {
  T v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

}  // namespace

Setting parse_setting(const std::string& text, const std::string& option) {
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size()) {
    throw cmcl::InputError(option, "", "expected KEY=VALUE, got '" + text + "'");
  }
  return {text.substr(0, equals), text.substr(equals + 1)};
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
    const auto columns = result_columns();
    if (std::any_of(columns.begin(), columns.end(), [&](const ResultColumn& c) { return c.name == key; })) {
      throw cmcl::InputError("--set/--sweep", key, "is also a results column; set it in the scenario files");
    }
  };
  for (const auto& s : sets) add_key(s.key);
  for (const auto& sweep : sweeps) add_key(sweep.front().key);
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
  return out;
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
