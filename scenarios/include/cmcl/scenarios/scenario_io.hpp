#pragma once
/// Reading and writing scenario files (docs/scenario-format.md). Reading is strict: every problem
/// is a cmcl::InputError "file:line: key: problem", e.g. "s.yaml:12: robots[1].goals[0]: ...".

#include "cmcl/scenarios/scenario.hpp"
#include "cmcl/world/map.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace cmcl::scenarios {

/// A scenario and the map it was checked against (loaded at the map's own resolution).
struct LoadedScenario {
  Scenario scenario;
  world::Map map;
};

/// Reads and validates the scenario file `path`, including its map and every start and goal.
/// `file` is `path` as given; `map_path` is the bundled environment or `environment` taken
/// relative to the folder of `path`.
Scenario load_scenario(const std::string& path);

/// A value set on a scenario by its key path: `particles`, `channel.drop_probability`,
/// `robots[*].lidar.beams` (every robot) or `robots[1].camera.sigma_range_rel` (one robot). The
/// value is YAML, usually a number. Missing maps on the way are created.
struct Setting {
  std::string key;
  std::string value;
  bool operator==(const Setting&) const = default;
};

/// `load_scenario` of the file with the settings applied to its YAML before it is read, so every
/// setting is checked as a value written in the file would be. Throws cmcl::InputError naming the
/// setting when its path does not fit the file (a list where a map is, an index beyond the list).
Scenario load_scenario(const std::string& path, const std::vector<Setting>& settings);

/// As `load_scenario`, keeping the loaded map.
LoadedScenario load_scenario_and_map(const std::string& path);

/// Reads scenario YAML text: `file` names it in messages (and gives the default name, its stem);
/// a relative map path in `environment` is taken relative to `base_dir` ("" for the current folder).
Scenario load_scenario_string(const std::string& text, const std::string& file, const std::string& base_dir);

/// YAML text that `load_scenario` reads back to an identical Scenario, with every value written
/// out (defaults included) in the shortest form that reads back exactly. `particles` is omitted
/// when it is 0, and so is `name` when it is empty (it then reads back as the file's stem).
/// `environment` is written as it is: a relative map path stays relative to the file's folder.
/// The values are written as given, not validated.
std::string write_scenario(const Scenario& scenario);

/// Writes `write_scenario(scenario)` to `path` atomically; throws cmcl::WriteError when it cannot.
void save_scenario(const Scenario& scenario, const std::string& path);

/// A 64-bit FNV-1a hash of what the simulator's output depends on: `write_scenario` of the
/// scenario without its name, group, particle count, channel, observation model, exchange policy
/// and the original's behaviours other than its detections. Event logs carry it
/// (docs/event-log.md), so a log is never replayed against another scenario.
std::uint64_t scenario_fingerprint(const Scenario& scenario);

/// A 64-bit FNV-1a hash of the whole scenario, `write_scenario` of it: results are keyed by it
/// beside the scenario's name (docs/metrics.md, "Results"), so results of two different scenarios
/// of one name, or of a scenario edited since, never mix. The map file's content is not in it.
std::uint64_t definition_fingerprint(const Scenario& scenario);

/// The 64-bit FNV-1a hash of `text`, the hash of every fingerprint.
std::uint64_t fnv1a(std::string_view text);

/// A fingerprint as results and file names write it: 16 lower-case hex digits.
std::string fingerprint_text(std::uint64_t fingerprint);

/// Particles per filter: `particles`, or when it is 0 the paper's count for the environment,
/// 2000 on env3 and 10000 on every other map.
int particle_count(const Scenario& scenario);

/// Particles over all the filters of one run at most: about 230 bytes each in the filters and
/// their exchanges (measured, docs/reliability.md, "Limits"), so 3.5 GB. The reader holds a
/// scenario's own `particles` to it, a run any count it is given.
inline constexpr double kBytesPerParticle = 230;
inline constexpr double kMaxParticlesInAllFilters = 1.5e7;
/// What is wrong with `particles` per filter on `robots` robots, or "" within the limit.
std::string particles_problem(int particles, std::size_t robots);

/// Degrees in a `_deg` key to the radians stored in the structs: deg * pi / 180 in double.
double degrees_to_radians(double degrees);

}  // namespace cmcl::scenarios
