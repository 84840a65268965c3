#pragma once
/// A scenario: the environment, the robots with their starts, goals, sensors and noise, the
/// duration and the seed (docs/scenario-format.md). Plain data; `load_scenario` fills it.

#include "cmcl/core/pose.hpp"
#include "cmcl/localization/fusion_rule.hpp"
#include "cmcl/localization/original.hpp"
#include "cmcl/localization/resampling.hpp"
#include "cmcl/robots/sensors_config.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace cmcl::scenarios {

/// How a robot's particle filter starts (paper Sec. V-C).
enum class FilterInit {
  kGlobal,       ///< uniform over free space from the start
  kTracking,     ///< Gaussian around the true start pose
  kDelocalized,  ///< tracking, then global re-initialisation at its first detection by another robot (robot B)
  kHypotheses,   ///< a mixture of Gaussians (tracking_sigma) around the `prior` poses: a multimodal belief
};

/// One pose hypothesis of a multimodal prior and its weight (any scale; normalised over the list).
struct PoseHypothesis {
  Pose2 pose;
  double weight = 1.0;
};

/// Whether `text` is a name of a scenario or robot: letters, digits, '_' or '-', not empty. Names
/// become file names and CSV fields, so they are never paths and hold no separators.
inline bool is_name(std::string_view text) {
  const auto allowed = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  };
  return !text.empty() && std::all_of(text.begin(), text.end(), allowed);
}

/// `text` with every character that a name does not allow replaced by '_'.
inline std::string to_name(std::string text) {
  for (char& c : text) {
    if (!is_name(std::string_view(&c, 1))) c = '_';
  }
  return text;
}

/// Ground truth and estimates are sampled at this rate for the metrics (docs/metrics.md), so
/// `steps_per_second` is a multiple of it.
inline constexpr int kSampleRateHz = 10;

struct RobotSpec {
  std::string name;
  Pose2 start;                         ///< map frame; theta in rad
  std::vector<Eigen::Vector2d> goals;  ///< visited in order, m
  robots::BodyConfig body;
  robots::DriveConfig drive;
  robots::LidarConfig lidar;
  robots::CameraConfig camera;
  robots::OdometryConfig odometry;
  FilterInit filter_init = FilterInit::kGlobal;
  std::array<double, 3> tracking_sigma{0.1, 0.1, 0.05};  ///< x m, y m, theta rad
  std::vector<PoseHypothesis> prior;                     ///< with FilterInit::kHypotheses only
  bool camera_enabled = true;
};

/// The radio between the robots, for exchange messages (paper: zero latency, no loss).
struct ChannelSpec {
  double latency_s = 0.0;         ///< added to every message's delivery
  double drop_probability = 0.0;  ///< each message is lost with this probability
  double bandwidth_bps = 0.0;     ///< bits per second shared by all messages; 0: unlimited
  /// Queue policy: a message that would wait longer than this for the shared link is dropped as
  /// stale when it is queued (tail drop; queued messages are never displaced); 0: every message waits.
  double max_wait_s = 0.0;
  bool operator==(const ChannelSpec&) const = default;
};

/// The filters' observation model (docs/models.md): the paper's beam-end Gaussian, or with an
/// outlier term. It changes what the filters compute, never what the simulator senses.
struct ObservationSpec {
  double z_rand = 0.0;  ///< 0: the paper's model; else the uniform term's weight, in [0.002, 1)
  bool operator==(const ObservationSpec&) const = default;
};

/// The name a scenario file gives `init` (`robots[i].filter`): global, tracking, delocalized or hypotheses.
std::string_view filter_init_name(FilterInit init);

/// The filters' compute (docs/scenario-format.md, "Compute"): beams weighed per scan and adaptive
/// particle counts. Off by default (the paper: every beam, a fixed count); it changes what the
/// filters compute, never what the simulator senses.
struct ComputeSpec {
  int max_beams = 0;            ///< 0: every beam
  localization::KldConfig kld;  ///< kld.max_particles 0: the scenario's particle count
  bool operator==(const ComputeSpec&) const = default;
};

/// When an observer sends (paper Sec. III-B: at every detection, gated by its motion). It changes
/// what the filters exchange, never what the simulator senses.
/// Who sends at a detection: the observer to the robot it detected (the paper), or both ways, the
/// detected robot replying with its belief of its own position (docs/messages.md, "Replies").
enum class ExchangeDirection { kObserver, kMutual };

struct ExchangePolicySpec {
  ExchangeDirection direction = ExchangeDirection::kObserver;
  /// 0: always (the paper). Else an observer sends only while its belief's spread (the square
  /// root of the trace of its particles' xy covariance) is at most this, m: a belief too spread
  /// to help is kept to itself.
  double max_sender_spread_m = 0.0;
  /// 0: no limit (the paper). Else each robot sends each other robot at most this many messages
  /// (a reply counts for the robot that replies).
  int max_messages = 0;
  /// How receivers fuse (docs/exchange-methods.md, "Fusion rules"); the tempered rule's exponent
  /// in (0, 1], given with it and only with it.
  localization::FusionRule fusion = localization::FusionRule::kProduct;
  double fusion_beta = 0.0;
  bool operator==(const ExchangePolicySpec&) const = default;
};

/// Boxes the simulator places at random in free space, away from the robots' ways; the filters'
/// map does not have them (docs/scenario-format.md, "The world is not the map").
struct ClutterSpec {
  int count = 0;
  double size_min_m = 0.2;  ///< side lengths uniform in [size_min_m, size_max_m]
  double size_max_m = 0.6;
  double clearance_m = 0.5;  ///< from every robot's start, goals and planned path, beyond the box itself
  bool operator==(const ClutterSpec&) const = default;
};

/// A person walking a closed loop through `path` (back to its first point) at constant speed,
/// from its first point at t = 0; seen by the LiDAR, blocking the camera, yielded to by robots.
struct WalkerSpec {
  double radius_m = 0.25;
  double speed_mps = 1.0;
  std::vector<Eigen::Vector2d> path;  ///< at least two points, m
  bool operator==(const WalkerSpec&) const = default;
};

/// What the simulator builds beyond the map; never what the filters see.
struct WorldSpec {
  std::vector<std::vector<Eigen::Vector2d>> objects;  ///< unmapped convex polygons, 3 to 8 vertices, m
  ClutterSpec clutter;
  std::vector<WalkerSpec> walkers;
  double wall_offset_sigma_m = 0.0;  ///< construction error: each shape of a cmcl-world map moved by N(0, sigma^2) per axis
  std::vector<std::vector<Eigen::Vector2d>> removed;  ///< parts of a cmcl-world map not built: convex polygons, m
  bool operator==(const WorldSpec&) const = default;
};

struct Scenario {
  std::string file;  ///< where it was loaded from ("" when built in code)
  std::string name;
  std::string group;        ///< the results' environment column ("" : the environment's)
  std::string environment;  ///< as written: env1, env2, env3 or a map path
  std::string map_path;     ///< resolved path of the map file
  std::uint64_t seed = 0;
  double duration_s = 120.0;  ///< upper bound; the run also ends when every robot is done
  int steps_per_second = 60;  ///< physics rate, a multiple of kSampleRateHz; sensor rates divide it
  int particles = 0;          ///< 0: the paper's count for the environment
  ChannelSpec channel;
  ObservationSpec observation;
  ComputeSpec compute;
  ExchangePolicySpec exchange;
  WorldSpec world;
  /// The authors' implementation's behaviours (docs/original.md); all off: the paper's equations.
  localization::OriginalBehaviours original;
  std::vector<RobotSpec> robots;
};

}  // namespace cmcl::scenarios
