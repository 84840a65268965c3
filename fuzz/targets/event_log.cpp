#include "targets.hpp"

#include "cmcl/eval/run.hpp"
#include "cmcl/core/input_error.hpp"
#include "cmcl/scenarios/scenario_io.hpp"
#include "cmcl/sim/event_log.hpp"
#include "cmcl/sim/localization_runner.hpp"

#include "scratch.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace cmcl::fuzz {
namespace {

/// The scenario a replayed log drives, loaded once: two robots, 64 particles each, a small map.
struct Setup {
  scenarios::LoadedScenario loaded = scenarios::load_scenario_and_map(CMCL_SOURCE_DIR "/fuzz/data/two_robots.yaml");
  localization::LocalizationMap map = sim::make_localization_map(loaded.map.grid);
};

std::uint32_t get_u32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | static_cast<std::uint32_t>(b[at + 1]) << 8 | static_cast<std::uint32_t>(b[at + 2]) << 16 |
         static_cast<std::uint32_t>(b[at + 3]) << 24;
}

void put_crc(std::vector<std::uint8_t>& b, std::size_t at, std::size_t from, std::size_t to) {
  const std::uint32_t crc = sim::crc32(std::string_view(reinterpret_cast<const char*>(b.data()) + from, to - from));
  for (std::size_t i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>(crc >> (8 * i));
}

/// The log with the header's and every block's CRC-32 recomputed, as far as the layout of
/// docs/event-log.md can be followed; nothing when it cannot be followed to the header's end.
std::optional<std::vector<std::uint8_t>> with_matching_checksums(Bytes bytes) {
  std::vector<std::uint8_t> b(bytes.begin(), bytes.end());
  std::size_t at = 32;  // magic, version, steps per second, seed, fingerprint
  if (b.size() < at + 4) return std::nullopt;
  const std::uint32_t robots = get_u32(b, at);
  at += 4;
  for (std::uint32_t i = 0; i < robots && i < 1024; ++i) {
    if (b.size() < at + 2) return std::nullopt;
    at += 2 + (static_cast<std::size_t>(b[at]) | static_cast<std::size_t>(b[at + 1]) << 8) + 4;
  }
  if (b.size() < at + 4) return std::nullopt;
  put_crc(b, at, 0, at);
  at += 4;
  while (b.size() >= at + 8) {
    const std::size_t length = get_u32(b, at);
    if (b.size() - (at + 8) < length) break;
    put_crc(b, at + 4, at + 8, at + 8 + length);
    at += 8 + length;
  }
  return b;
}

/// Reads the log at `path` and replays it into the filters; false on a documented input error.
bool read_and_replay(const std::string& path) {
  std::optional<sim::EventLogReader> log;
  try {
    log.emplace(path);
  } catch (const sim::LogError&) {
    return false;
  }
  static const Setup setup;
  const scenarios::Scenario& scenario = setup.loaded.scenario;
  try {
    eval::check_log_matches(path, log->header(), scenario);
  } catch (const InputError&) {
    return false;
  }
  const auto methods = localization::MethodId::all();
  sim::RunnerConfig config;
  config.filter.particles = scenarios::particle_count(scenario);
  config.methods = {methods[log->header().seed % methods.size()]};
  sim::LocalizationRunner runner(scenario, setup.map, config, log->header().seed);
  log->replay(runner);  // the reader checked the whole log: replaying cannot fail
  // Not a documented error: a log the reader accepts must leave the filters with finite estimates.
  for (int r = 0; r < static_cast<int>(runner.robot_count()); ++r) {
    for (const sim::TimedPose& e : runner.estimates(r)) {
      if (!std::isfinite(e.pose.x) || !std::isfinite(e.pose.y) || !std::isfinite(e.pose.theta)) {
        throw std::logic_error("the filters of a valid log end with an estimate that is not finite");
      }
    }
  }
  return true;
}

}  // namespace

bool event_log_input(Bytes bytes) {
  const bool replayed = read_and_replay(write_scratch_file("events.log", bytes));
  // Mutated bytes almost never match their CRC-32s: read them once more with matching ones, so
  // the record checks and the filters see them too.
  const auto fixed = with_matching_checksums(bytes);
  if (fixed && !std::equal(fixed->begin(), fixed->end(), bytes.begin(), bytes.end())) {
    read_and_replay(write_scratch_file("events.log", *fixed));
  }
  return replayed;
}

}  // namespace cmcl::fuzz
