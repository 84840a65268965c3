#pragma once
/// The scenario schema, stated once (docs/scenario-format.md): every key of a scenario file, its
/// place in the structs, its type and its bounds. The reader, the writer and the key check of
/// `scenario_reader.cpp` and `scenario_writer.cpp` are visitors of this one table, so a key added here is read, written and
/// allowed everywhere at once.
///
/// A visitor provides, for a value `v` of the scenario or of a robot (const when writing):
///   constant(key, text)                  a fixed value: `format`, `version`
///   text(key, v, presence)               a string
///   seed(key, v)                         an unsigned 64-bit integer
///   number(key, v, range, presence)      a double within `range`
///   integer(key, v, lo, hi, presence)    an int within [lo, hi]
///   numbers(key, array<double, 3>, range, presence)
///   points(key, vector<Vector2d>, n, what)  a list of at least n [x, y], `what` naming n of them
///   choice(key, v, names)                an enum by name
///   pose(key, v)                         a required [x, y, theta]
///   fov(v)                               a field of view, `fov_deg` or `fov_rad`
///   sectors(key, vector<AngleSector>)    a list of [from, to] in degrees, each in [0, 360]
///   hypotheses(key, vector<PoseHypothesis>)  a list of [x, y, theta, weight], weight > 0
///   polygons(key, vector<vector<Vector2d>>)   a list of convex polygons, each 3 to 8 [x, y]
///   flag(key, v)                         a boolean
///   block<Block>(owner)                  a nested map of Block::fields(visitor, owner)
///   list<Fields>(key, vector<T>, n, what) a list of at least n maps, each by Fields::fields
/// Cross-key checks (sensor rates against the physics rate, cruise against top speed, names,
/// positions on the map) are the reader's, after the table.

#include "cmcl/scenarios/scenario.hpp"

#include <array>
#include <charconv>
#include <limits>
#include <string>
#include <numbers>
#include <utility>

namespace cmcl::scenarios::schema {

/// Shortest text that reads back to exactly `v` (std::to_chars without a format).
inline std::string number_text(double v) {
  std::array<char, 64> buf{};
  const auto result = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), result.ptr);
}

/// Whether a key must be given, and whether the writer leaves it out at its default (T{}).
enum class Presence { kRequired, kOptional, kOmittedAtDefault };

/// The values a number may take, with the words of the error message.
struct Range {
  double lo;
  bool lo_open;
  double hi;
  const char* expected;
  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && v <= hi; }
};

inline constexpr double kInf = std::numeric_limits<double>::infinity();
/// A camera sees no farther than fusion can use a detection (detection_noise.hpp).
inline constexpr Range kCameraRange{0.0, true, 1e4, "a number in (0, 10000] m"};
inline constexpr Range kAny{-kInf, false, kInf, "a number"};
inline constexpr Range kPositive{0.0, true, kInf, "a number > 0"};
inline constexpr Range kNonNegative{0.0, false, kInf, "a number >= 0"};
inline constexpr Range kProbability{0.0, false, 1.0, "a number in [0, 1]"};
inline constexpr Range kFusionExponent{0.0, true, 1.0, "a number in (0, 1]"};
/// The outlier weight of the robust observation model: 0 (off) or in [0.002, 1), checked by the reader.
inline constexpr Range kOutlierWeight{0.0, false, 1.0, "0 or a number in [0.002, 1)"};
/// A systematic scale error: the measured increment is (1 + e) times the true one.
inline constexpr Range kScaleError{-1.0, true, 1.0, "a number in (-1, 1]"};
inline constexpr Range kWalkerRadius{0.0, true, 2.0, "a radius in (0, 2] m"};
inline constexpr Range kHalfTurn{0.0, true, std::numbers::pi, "an angle in (0, pi] rad"};
/// Fields of view, in the unit of their key (the reader converts degrees).
inline constexpr Range kFovDeg{0.0, true, 360.0, "a field of view in (0, 360] degrees"};
inline constexpr Range kSectorEndDeg{0.0, false, 360.0, "an angle in [0, 360] degrees"};
inline constexpr Range kFovRad{0.0, true, 2.0 * std::numbers::pi, "a field of view in (0, 2 pi] rad"};
/// Bounds that keep a run finite and its world buildable (docs/reliability.md, "Limits").
inline constexpr Range kDuration{0.0, true, 3600.0, "a duration in (0, 3600] s"};
inline constexpr Range kBandwidth{0.0, false, 1e12, "0 (unlimited) or a number in [1, 1e12] bit/s"};
/// A clutter box's side: at least twice Box2D's linear slop (5 mm), at most 50 m.
inline constexpr Range kBoxSide{0.01, false, 50.0, "a side in [0.01, 50] m"};
inline constexpr Range kClearance{0.0, false, 100.0, "a clearance in [0, 100] m"};
inline constexpr Range kWallOffset{0.0, false, 1.0, "a standard deviation in [0, 1] m"};

inline constexpr int kMaxStepsPerSecond = 10000;
inline constexpr int kMaxRateHz = 10000;
inline constexpr int kMaxBeams = 100000;
inline constexpr int kMaxParticles = 10000000;
inline constexpr int kMaxClutter = 1000;

inline constexpr std::array<std::pair<const char*, ExchangeDirection>, 2> kExchangeDirections{{
    {"observer", ExchangeDirection::kObserver},
    {"mutual", ExchangeDirection::kMutual},
}};

inline constexpr std::array<std::pair<const char*, localization::FusionRule>, 4> kFusionRules{{
    {"product", localization::FusionRule::kProduct},
    {"proposal_only", localization::FusionRule::kProposalOnly},
    {"tempered", localization::FusionRule::kTempered},
    {"gated", localization::FusionRule::kGated},
}};

inline constexpr std::array<std::pair<const char*, FilterInit>, 4> kFilterNames{{
    {"global", FilterInit::kGlobal},
    {"tracking", FilterInit::kTracking},
    {"delocalized", FilterInit::kDelocalized},
    {"hypotheses", FilterInit::kHypotheses},
}};

// Each block names its key and lists its fields on the robot (or scenario) that owns it.

struct BodyBlock {
  static constexpr const char* kKey = "body";
  template <class V, class R>
  static void fields(V& v, R& robot) {
    auto& b = robot.body;
    v.number("length_m", b.length_m, kPositive, Presence::kOptional);
    v.number("width_m", b.width_m, kPositive, Presence::kOptional);
    v.number("mass_kg", b.mass_kg, kPositive, Presence::kOptional);
    v.number("max_speed_mps", b.max_speed_mps, kPositive, Presence::kOptional);
    v.number("max_accel_mps2", b.max_accel_mps2, kPositive, Presence::kOptional);
    v.number("max_omega_radps", b.max_omega_radps, kPositive, Presence::kOptional);
    v.number("max_alpha_radps2", b.max_alpha_radps2, kPositive, Presence::kOptional);
  }
};

struct DriveBlock {
  static constexpr const char* kKey = "drive";
  template <class V, class R>
  static void fields(V& v, R& robot) {
    auto& d = robot.drive;
    v.number("cruise_speed_mps", d.cruise_speed_mps, kPositive, Presence::kOptional);
    v.number("lookahead_m", d.lookahead_m, kPositive, Presence::kOptional);
    v.number("goal_tolerance_m", d.goal_tolerance_m, kPositive, Presence::kOptional);
    v.number("heading_gain", d.heading_gain, kPositive, Presence::kOptional);
    v.number("yield_distance_m", d.yield_distance_m, kNonNegative, Presence::kOptional);
    v.number("yield_half_angle_rad", d.yield_half_angle_rad, kHalfTurn, Presence::kOptional);
    v.number("max_wait_s", d.max_wait_s, kNonNegative, Presence::kOptional);
    v.number("pass_offset_m", d.pass_offset_m, kNonNegative, Presence::kOmittedAtDefault);
    v.number("clearance_m", d.clearance_m, kPositive, Presence::kOptional);
  }
};

struct LidarBlock {
  static constexpr const char* kKey = "lidar";
  template <class V, class R>
  static void fields(V& v, R& robot) {
    auto& l = robot.lidar;
    v.integer("beams", l.beams, 1, kMaxBeams, Presence::kOptional);
    v.fov(l.fov_rad);
    v.number("range_max_m", l.range_max_m, kPositive, Presence::kOptional);
    v.integer("rate_hz", l.rate_hz, 1, kMaxRateHz, Presence::kOptional);
    v.number("noise_m", l.noise_m, kNonNegative, Presence::kOptional);
    v.number("noise_rel", l.noise_rel, kNonNegative, Presence::kOmittedAtDefault);
    v.sectors("blocked_sectors_deg", l.faults.blocked_sectors);
    v.number("dropout_probability", l.faults.dropout_probability, kProbability, Presence::kOmittedAtDefault);
    v.number("max_range_probability", l.faults.max_range_probability, kProbability, Presence::kOmittedAtDefault);
    v.number("short_return_probability", l.faults.short_return_probability, kProbability, Presence::kOmittedAtDefault);
  }
};

struct CameraBlock {
  static constexpr const char* kKey = "camera";
  template <class V, class R>
  static void fields(V& v, R& robot) {
    auto& c = robot.camera;
    v.flag("enabled", robot.camera_enabled);
    v.fov(c.fov_rad);
    v.number("range_max_m", c.range_max_m, kCameraRange, Presence::kOptional);
    v.integer("rate_hz", c.rate_hz, 1, kMaxRateHz, Presence::kOptional);
    v.number("sigma_range_rel", c.noise.sigma_range_rel, kNonNegative, Presence::kOptional);
    v.number("sigma_bearing_rad", c.noise.sigma_bearing_rad, kNonNegative, Presence::kOptional);
    v.number("miss_probability", c.faults.miss_probability, kProbability, Presence::kOmittedAtDefault);
    v.number("false_detection_rate_hz", c.faults.false_detection_rate_hz, kNonNegative, Presence::kOmittedAtDefault);
  }
};

struct OdometryBlock {
  static constexpr const char* kKey = "odometry";
  template <class V, class R>
  static void fields(V& v, R& robot) {
    v.numbers("alpha", robot.odometry.alpha, kNonNegative, Presence::kOptional);
    v.numbers("scale_error", robot.odometry.faults.scale_error, kScaleError, Presence::kOmittedAtDefault);
  }
};

struct RobotFields {
  template <class V, class R>
  static void fields(V& v, R& robot) {
    v.text("name", robot.name, Presence::kRequired);
    v.pose("start", robot.start);
    v.points("goals", robot.goals, 1, "one goal");
    v.choice("filter", robot.filter_init, kFilterNames);
    v.numbers("tracking_sigma", robot.tracking_sigma, kPositive, Presence::kOptional);
    v.hypotheses("prior", robot.prior);
    v.template block<BodyBlock>(robot);
    v.template block<DriveBlock>(robot);
    v.template block<LidarBlock>(robot);
    v.template block<CameraBlock>(robot);
    v.template block<OdometryBlock>(robot);
  }
};

/// The radio; the writer leaves the block out when it is the default (paper: ideal).
struct ChannelBlock {
  static constexpr const char* kKey = "channel";
  template <class V, class S>
  static void fields(V& v, S& scenario) {
    auto& c = scenario.channel;
    v.number("latency_s", c.latency_s, kNonNegative, Presence::kOptional);
    v.number("drop_probability", c.drop_probability, kProbability, Presence::kOptional);
    v.number("bandwidth_bps", c.bandwidth_bps, kBandwidth, Presence::kOptional);
    v.number("max_wait_s", c.max_wait_s, kNonNegative, Presence::kOmittedAtDefault);
  }
  template <class S>
  static bool at_default(const S& scenario) {
    return scenario.channel == ChannelSpec{};
  }
};

/// The filters' observation model; left out at the paper's.
struct ObservationBlock {
  static constexpr const char* kKey = "observation";
  template <class V, class S>
  static void fields(V& v, S& scenario) {
    v.number("z_rand", scenario.observation.z_rand, kOutlierWeight, Presence::kOptional);
  }
  template <class S>
  static bool at_default(const S& scenario) {
    return scenario.observation == ObservationSpec{};
  }
};

/// KLD-sampling's parameters (nav2 AMCL's names in its comments), under `compute`.
struct KldBlock {
  static constexpr const char* kKey = "kld";
  template <class V, class S>
  static void fields(V& v, S& scenario) {
    auto& k = scenario.compute.kld;
    v.flag("enabled", k.enabled);
    v.integer("min_particles", k.min_particles, 1, kMaxParticles, Presence::kOptional);
    v.integer("max_particles", k.max_particles, 0, kMaxParticles, Presence::kOptional);
    v.number("bin_m", k.bin_m, kPositive, Presence::kOptional);
    v.number("bin_rad", k.bin_rad, kHalfTurn, Presence::kOptional);
    v.number("err", k.err, kFusionExponent, Presence::kOptional);  // pf_err
    v.number("z", k.z, kPositive, Presence::kOptional);            // pf_z
  }
  template <class S>
  static bool at_default(const S& scenario) {
    return scenario.compute.kld == localization::KldConfig{};
  }
};

/// The filters' compute; left out at the paper's (every beam, a fixed count).
struct ComputeBlock {
  static constexpr const char* kKey = "compute";
  template <class V, class S>
  static void fields(V& v, S& scenario) {
    v.integer("max_beams", scenario.compute.max_beams, 0, kMaxBeams, Presence::kOptional);
    v.template block<KldBlock>(scenario);
  }
  template <class S>
  static bool at_default(const S& scenario) {
    return scenario.compute == ComputeSpec{};
  }
};

/// When observers send; left out at the paper's (always).
struct ExchangeBlock {
  static constexpr const char* kKey = "exchange";
  template <class V, class S>
  static void fields(V& v, S& scenario) {
    v.choice("direction", scenario.exchange.direction, kExchangeDirections);
    v.number("max_sender_spread_m", scenario.exchange.max_sender_spread_m, kNonNegative, Presence::kOptional);
    // Written only when set, so that scenarios written before these keys keep their fingerprints.
    v.integer("max_messages", scenario.exchange.max_messages, 0, 1000000, Presence::kOmittedAtDefault);
    v.choice("fusion", scenario.exchange.fusion, kFusionRules, Presence::kOmittedAtDefault);
    v.number("fusion_beta", scenario.exchange.fusion_beta, kFusionExponent, Presence::kOmittedAtDefault);
  }
  template <class S>
  static bool at_default(const S& scenario) {
    return scenario.exchange == ExchangePolicySpec{};
  }
};

struct ClutterBlock {
  static constexpr const char* kKey = "clutter";
  template <class V, class S>
  static void fields(V& v, S& scenario) {
    auto& c = scenario.world.clutter;
    v.integer("count", c.count, 0, kMaxClutter, Presence::kOptional);
    v.number("size_min_m", c.size_min_m, kBoxSide, Presence::kOptional);
    v.number("size_max_m", c.size_max_m, kBoxSide, Presence::kOptional);
    v.number("clearance_m", c.clearance_m, kClearance, Presence::kOptional);
  }
  template <class S>
  static bool at_default(const S& scenario) {
    return scenario.world.clutter == ClutterSpec{};
  }
};

struct WalkerFields {
  template <class V, class W>
  static void fields(V& v, W& walker) {
    v.number("radius_m", walker.radius_m, kWalkerRadius, Presence::kOptional);
    v.number("speed_mps", walker.speed_mps, kPositive, Presence::kOptional);
    v.points("path", walker.path, 2, "two points");
  }
};

/// The simulated world beyond the map; left out when there is nothing beyond it.
struct WorldBlock {
  static constexpr const char* kKey = "world";
  template <class V, class S>
  static void fields(V& v, S& scenario) {
    v.polygons("objects", scenario.world.objects);
    v.template block<ClutterBlock>(scenario);
    v.template list<WalkerFields>("walkers", scenario.world.walkers, 0, "");
    v.number("wall_offset_sigma_m", scenario.world.wall_offset_sigma_m, kWallOffset, Presence::kOmittedAtDefault);
    v.polygons("removed", scenario.world.removed);
  }
  template <class S>
  static bool at_default(const S& scenario) {
    return scenario.world == WorldSpec{};
  }
};

/// The original implementation's behaviours (docs/original.md): a map of switches, or `all`;
/// left out when every switch is off.
struct OriginalBlock {
  static constexpr const char* kKey = "original";
  /// The word that switches every behaviour on at once.
  static constexpr const char* kAll = "all";
  template <class V, class S>
  static void fields(V& v, S& scenario) {
    for (const auto& [name, member] : localization::kOriginalSwitches) v.flag(name.data(), scenario.original.*member);
  }
  template <class S>
  static void set_all(S& scenario) {
    scenario.original = localization::OriginalBehaviours::all();
  }
  template <class S>
  static bool at_default(const S& scenario) {
    return scenario.original == localization::OriginalBehaviours{};
  }
};

struct ScenarioFields {
  template <class V, class S>
  static void fields(V& v, S& s) {
    v.constant("format", "cmcl-scenario");
    v.constant("version", 1);
    v.text("name", s.name, Presence::kOmittedAtDefault);
    v.text("group", s.group, Presence::kOmittedAtDefault);
    v.text("environment", s.environment, Presence::kRequired);
    v.seed("seed", s.seed);
    v.number("duration_s", s.duration_s, kDuration, Presence::kRequired);
    v.integer("steps_per_second", s.steps_per_second, 1, kMaxStepsPerSecond, Presence::kOptional);
    v.integer("particles", s.particles, 1, kMaxParticles, Presence::kOmittedAtDefault);
    v.template block<ChannelBlock>(s);
    v.template block<ObservationBlock>(s);
    v.template block<ComputeBlock>(s);
    v.template block<ExchangeBlock>(s);
    v.template block<WorldBlock>(s);
    v.template block<OriginalBlock>(s);
    v.template list<RobotFields>("robots", s.robots, 1, "one robot");
  }
};

}  // namespace cmcl::scenarios::schema
