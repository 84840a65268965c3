#include "targets.hpp"

#include "cmcl/core/input_error.hpp"
#include "cmcl/eval/bag_replay.hpp"
#include "cmcl/eval/run.hpp"

#include "scratch.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <vector>

namespace cmcl::fuzz {
namespace {

/// The bytes with every CRC-32 of the MCAP layout set to 0 ("not computed"), as far as the record
/// lengths can be followed (docs/ros.md, "The MCAP file"); nothing when there is no magic.
std::optional<std::vector<std::uint8_t>> without_checksums(Bytes bytes) {
  std::vector<std::uint8_t> b(bytes.begin(), bytes.end());
  if (b.size() < 8) return std::nullopt;
  const auto zero = [&](std::size_t at) {
    if (at + 4 <= b.size()) std::fill_n(b.begin() + static_cast<std::ptrdiff_t>(at), 4, 0);
  };
  std::size_t at = 8;
  while (b.size() - at >= 9) {
    std::uint64_t length;
    std::memcpy(&length, b.data() + at + 1, 8);
    if (length > b.size() - at - 9) break;
    const std::size_t content = at + 9;
    switch (b[at]) {
      case 0x06: zero(content + 24); break;          // chunk: after its two times and its size
      case 0x09: zero(content + length - 4); break;  // attachment: its last field
      case 0x0F: zero(content); break;               // data end
      case 0x02: zero(content + 16); break;          // footer: after the two offsets
      default: break;
    }
    at = content + length;
  }
  return b;
}

/// Reads the bag at `path` as `cmcl run --from-bag` does and runs the filters on it when it is
/// small; false on a documented input error.
bool read_and_run(const std::string& path) {
  eval::BagInput in;
  try {
    in = eval::read_bag_input(path, std::nullopt, std::nullopt);
  } catch (const InputError&) {
    return false;
  }
  // A valid bag may be long; the fuzzer runs the filters on short ones only, with few particles.
  if (in.events->size() > 5000 || in.scenario.robots.size() > 4) return true;
  eval::RunSpec spec;
  spec.scenario = in.scenario;
  spec.map = in.map;
  spec.replay_events = in.events;
  spec.seed = in.seed;
  spec.particles = std::min(64, in.particles.value_or(64));
  if (in.method) spec.methods = {*in.method};
  try {
    eval::Run run(spec);
    const eval::RunOutcome outcome = run.execute().front();
    for (const auto& estimates : outcome.estimates) {
      for (const auto& e : estimates) {
        if (!std::isfinite(e.pose.x) || !std::isfinite(e.pose.y) || !std::isfinite(e.pose.theta)) {
          throw std::logic_error("the filters on a valid bag end with an estimate that is not finite");
        }
      }
    }
  } catch (const InputError&) {
    return false;
  }
  return true;
}

}  // namespace

bool bag_input(Bytes bytes) {
  const bool read = read_and_run(write_scratch_file("run.mcap", bytes));
  const auto fixed = without_checksums(bytes);
  if (fixed && !std::equal(fixed->begin(), fixed->end(), bytes.begin(), bytes.end())) read_and_run(write_scratch_file("run.mcap", *fixed));
  return read;
}

}  // namespace cmcl::fuzz
