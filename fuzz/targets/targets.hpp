#pragma once
/// The fuzz targets' entry points (fuzz/README.md): each feeds bytes to one input reader of the
/// project and returns normally on a result (true: the input was read as valid) or on a documented
/// input error (false). Anything else escapes: another exception type, a crash, a sanitizer report
/// or a hang is a finding. The libFuzzer programs (fuzz/*_fuzzer.cpp) and the regression test
/// (tests/fuzz/) call these same functions.

#include <cstdint>
#include <span>

namespace cmcl::fuzz {

using Bytes = std::span<const std::uint8_t>;

/// Scenario YAML through `scenarios::load_scenario_string`, relative maps taken from
/// tests/data/scenarios/valid (bundled environments by name), then the limits a run checks and
/// the simulated world built from it (clutter, walls, bodies, ray caster), as `cmcl scenario check`
/// and every run do. InputError is documented.
bool scenario_input(Bytes bytes);
/// A map file through `world::load_map` (a cmcl-world file is parsed and rasterized, a ROS map
/// YAML finds no image beside it). InputError is documented.
bool world_input(Bytes bytes);
/// A ROS map_server YAML, optionally followed by `kImageSeparator` and the bytes of `map.pgm`
/// beside it, through `world::load_ros_map`. InputError is documented.
bool ros_map_input(Bytes bytes);
/// An event log through `sim::EventLogReader`, as it is and with its CRC-32s made to match; a log
/// that reads and matches fuzz/data/two_robots.yaml (`eval::check_log_matches`) then drives the
/// filters of its robots, as `cmcl run --from-log` does, with the method chosen by the log's seed,
/// and must leave them with finite estimates. LogError and InputError are documented; true when
/// the log as it is was replayed.
bool event_log_input(Bytes bytes);
/// Exchange message bytes through `localization::decode_message`, as they are and with the CRC
/// trailer made to match, then the receiver's use of a decoded message, which must give finite,
/// non-negative factors. MessageError is documented; true when the bytes as they are decoded.
bool message_input(Bytes bytes);
/// results.csv text through `eval::parse_results_csv`. std::runtime_error is documented.
bool results_input(Bytes bytes);
/// An MCAP bag through `eval::read_bag_input`, as it is and with its CRC-32s set to 0 (not
/// computed); a short bag that reads is then run through the filters with at most 64 particles,
/// as `cmcl run --from-bag` does, and must leave them with finite estimates. InputError is
/// documented; true when the bag as it is was read.
bool bag_input(Bytes bytes);

/// Separates the YAML from the image bytes in a ros_map input (a YAML comment line).
inline constexpr char kImageSeparator[] = "\n#--image--\n";

}  // namespace cmcl::fuzz
