#pragma once
/// What an evaluation sets beyond its scenario files (docs/cli.md, "Sweeps"): `--set KEY=VALUE`
/// and `--sweep KEY=V1,V2,...`. A key is `budget` (payload elements per message for every method
/// that has a size), `reciprocal_alpha` (the receiver's reciprocal sampling ratio), or a scenario
/// key path (scenarios::Setting), checked by the scenario reader like a value in the file.

#include "cmcl/localization/exchange.hpp"
#include "cmcl/scenarios/scenario_io.hpp"

#include <string>
#include <vector>

namespace cmcl::eval {

using scenarios::Setting;
/// One point of a sweep: its settings, the --set ones first, then one value per --sweep key.
using SweepPoint = std::vector<Setting>;

/// "KEY=VALUE" given to `option`; throws cmcl::InputError naming the option.
Setting parse_setting(const std::string& text, const std::string& option);
/// "KEY=V1,V2,..." given to --sweep: one setting per value, in order.
std::vector<Setting> parse_sweep(const std::string& text);

/// Every combination of one value per sweep (the first sweep varying slowest), each after the
/// fixed `sets`; one point of `sets` alone without sweeps. Throws cmcl::InputError when a key is
/// given twice or clashes with a results column.
std::vector<SweepPoint> sweep_points(const std::vector<Setting>& sets, const std::vector<std::vector<Setting>>& sweeps);

/// The point's name in file names and tables, "budget=8+particles=1000"; "" without settings.
std::string point_label(const SweepPoint& point);

/// The paper's exchange configuration with the point's `budget` and `reciprocal_alpha`; throws
/// cmcl::InputError on a value out of range.
localization::ExchangeConfig exchange_config(const SweepPoint& point);
/// The point's settings of the scenario: all but `budget` and `reciprocal_alpha`.
std::vector<Setting> scenario_settings(const SweepPoint& point);

/// The scenario file with the point's scenario settings; an InputError says which point.
scenarios::Scenario load_scenario_at(const std::string& file, const SweepPoint& point);

}  // namespace cmcl::eval
