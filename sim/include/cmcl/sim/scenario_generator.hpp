#pragma once
/// The paper's scenario procedure (Sec. V-E): A gets a random start and goal with clearance and
/// its shortest path; B a start from which A sees B somewhere along that path, and a random goal.
/// Each candidate is simulated and kept only if A detects B often enough (and, on request, A's
/// belief is multimodal when it first sees B). Teams of 2 to 16 robots extend it: each further
/// robot starts in the view of one placed before it (docs/scenario-format.md, "Generated teams").

#include "cmcl/scenarios/scenario.hpp"

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace cmcl::sim {

/// Team scenarios: at most this many robots, starts at least this far apart, and every robot
/// keeps right by this much (robots::DriveConfig::pass_offset_m).
constexpr int kMaxTeamRobots = 16;
constexpr double kStartSpacingM = 1.0;
constexpr double kTeamPassOffsetM = 0.3;

/// Where a minority observer's decoys are (docs/scenario-format.md, "Minority observers"):
/// anywhere in the free space, on a ring about A, or in pairs 1 m apart.
enum class DecoyLayout { kRandom, kRing, kTwins };

/// A minority observer: A starts `hypotheses` with its true pose at weight true_mode_weight and
/// `decoys` false poses sharing the rest, and sees B from its start, before its LiDAR first
/// corrects its belief. Kept only if A's weight within 1 m of its true position at its first
/// detection of B is within kMinorityTolerance of the weight given.
struct MinorityObserver {
  double true_mode_weight = 0.1;
  int decoys = 3;
  DecoyLayout layout = DecoyLayout::kRandom;
};
/// Decoys at least this far from A's true pose and from each other (a twin 1 m from its pair);
/// the positions they imply for B free and at least kDecoyImpliedGapM from B.
constexpr double kDecoySeparationM = 3.0;
constexpr double kTwinGapM = 1.0;
constexpr double kDecoyImpliedGapM = 2.0;
constexpr int kMaxDecoys = 12;
/// |kept weight - given weight| <= kMinorityTolerance * given weight + 0.01.
constexpr double kMinorityTolerance = 0.25;

struct GeneratorConfig {
  std::string environment = "env1";  ///< env1, env2, env3 or a map path
  std::string name_prefix;           ///< scenario names are prefix_NN (default: the map's file stem)
  int count = 1;
  std::uint64_t seed = 0;
  double min_path_m = 6.0;     ///< A's path at least this long (shortened for small regions)
  double b_min_path_m = 3.0;   ///< B's path at least this long
  int goals = 1;               ///< goals per robot, each leg at least the minimum length
  double b_min_range_m = 1.0;  ///< B's start seen by A from this far ...
  double b_max_range_m = 6.0;  ///< ... up to this far
  double b_path_gap_m = 0.7;   ///< B's start this far from A's path, so B does not block it
  int min_detections = 3;      ///< kept only if A detects B at least this often
  int max_attempts = 400;      ///< candidates tried per scenario before giving up
  /// A starts inside [xmin, ymin, xmax, ymax] m, e.g. one room of a map; empty: anywhere.
  std::optional<std::array<double, 4>> start_box;
  std::string group;  ///< the scenarios' results group (Scenario::group)
  /// How A's filter starts; with `global`, A partly converges before it first sees B.
  scenarios::FilterInit observer_filter = scenarios::FilterInit::kTracking;
  /// With min_modes > 0, a candidate is kept only if, run with the scenario seed, A's belief at
  /// its first detection of B has at least this many modes (localization::belief_shape) and at
  /// least 5 % of its weight within 1 m of A's true position.
  int min_modes = 0;
  /// 0: the paper's pair (A observes, B's camera off). 2 to 16: a team, every camera on; kept
  /// only if every robot arrives, every delocalized robot is detected at least min_detections
  /// times, and at least min_pairs (observer, target) pairs detect each other that often.
  int robots = 0;
  int delocalized = 1;  ///< team: the last robots, delocalized at their first detection; the rest track
  int min_pairs = 1;
  std::optional<MinorityObserver> minority;  ///< the pair with a minority observer (observer_filter is then ignored)
  int max_messages = 0;                      ///< written as exchange.max_messages (0: no limit)
  /// Seconds each kept scenario lasts (0: 1.5 times its longest tour at cruise speed, plus 20 s).
  /// Candidates are checked over the full tours; a shorter run may end before the goals.
  double duration_s = 0.0;
};

/// Generates `count` scenarios; throws std::runtime_error when a scenario cannot be found in
/// `max_attempts` candidates, and cmcl::InputError for a bad map.
std::vector<scenarios::Scenario> generate_scenarios(const GeneratorConfig& config,
                                                    const std::function<void(int done, int total)>& progress = {});

}  // namespace cmcl::sim
