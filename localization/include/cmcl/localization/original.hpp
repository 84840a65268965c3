#pragma once
/// The authors' implementation's behaviours, each as its own switch, all off by default
/// (docs/original.md): what their code does where it departs from the paper's equations, so that
/// the paper's Table III can be traced to its causes. Every switch is reproducible (seeded).

#include <array>
#include <cmath>
#include <string_view>

namespace cmcl::localization {

struct OriginalBehaviours {
  /// Thinning, naive and Compress++ send the observer's stale particle-set variance (the set as
  /// initialised, 0 once any particle was redrawn) and fuse with it as the kernel variance; the
  /// reciprocal copies get the same stale spread, split onto the map axes (docs/original.md, B1).
  bool point_fusion = false;
  /// K-means' reciprocal samples get weight 0 (an integer division), so they die at the next
  /// resampling (docs/original.md, B2).
  bool kmeans_reciprocal = false;
  /// Every filter starts uniform at t = 0, the observer too, and the detected robot is not
  /// re-initialised at its first detection (docs/original.md, "Filter starts").
  bool filter_starts = false;
  /// Detections with a half-normal range error r + |N(0, (0.05 r)^2)| and bearing sigma 0.05
  /// rad; the point methods' receiver assumes the original's 0.1 r m^2 as the variance
  /// (docs/original.md, B6).
  bool detections = false;
  /// The exchange gate measured from the observer's odometry origin, so the first detection is
  /// gated too: a message after 1 m of motion or a heading cosine below 0.9 (docs/original.md,
  /// "Exchange gate").
  bool exchange_gate = false;
  /// K-means as the original clusters: centres drawn uniformly from the points (duplicates
  /// possible), an empty cluster sent as such and turned by the receiver into a uniform
  /// re-initialisation, axis-aligned variances plus 0.0995 r and 0.00998 r, the mixture without
  /// its norm and without epsilon (docs/original.md, B2).
  bool kmeans_clustering = false;
  /// Prorok's method with the original's noise, 0.1 r m^2 and 0.1 rad^2 taken as variances,
  /// bearing differences unwrapped, the mixture without its norm and without epsilon
  /// (docs/original.md, "Prorok").
  bool prorok = false;
  /// The original's sensor model: sigma 0.15 m for the observer and 0.3 m for a delocalized
  /// robot, distances clipped at 20 m instead of 2 m, off-map beams at 20 m (docs/original.md,
  /// "Sensor model").
  bool sensor_model = false;
  /// Fox et al.'s tree as the original grows it: leaves of 500 to 1000 points without a limit on
  /// their number, and the receiver resamples after the fusion only when N_eff < N / 2
  /// (docs/original.md, "DET").
  bool det = false;

  bool operator==(const OriginalBehaviours&) const = default;
  /// Every switch on: the original implementation as far as it is emulated.
  static OriginalBehaviours all() { return {true, true, true, true, true, true, true, true, true}; }
};

/// The switches by name, in the order of the scenario's `original` block.
inline constexpr std::array<std::pair<std::string_view, bool OriginalBehaviours::*>, 9> kOriginalSwitches{{
    {"point_fusion", &OriginalBehaviours::point_fusion},
    {"kmeans_reciprocal", &OriginalBehaviours::kmeans_reciprocal},
    {"filter_starts", &OriginalBehaviours::filter_starts},
    {"detections", &OriginalBehaviours::detections},
    {"exchange_gate", &OriginalBehaviours::exchange_gate},
    {"kmeans_clustering", &OriginalBehaviours::kmeans_clustering},
    {"prorok", &OriginalBehaviours::prorok},
    {"sensor_model", &OriginalBehaviours::sensor_model},
    {"det", &OriginalBehaviours::det},
}};

/// The original's sensor model for an observer (its robot A) and for a robot delocalized by a
/// detection (its robot B).
inline constexpr double kOriginalObserverSigmaM = 0.15;
inline constexpr double kOriginalReceiverSigmaM = 0.3;
inline constexpr double kOriginalMaxDistanceM = 20.0;

/// The original's gate on turning: a heading cosine below 0.9.
inline const double kOriginalGateAngleRad = std::acos(0.9);

/// The variance the original's point methods assume for a detection at range r: 0.1 r, taken as
/// m^2 (docs/original.md, B6).
inline double original_assumed_variance_m2(double range_m) { return 0.1 * range_m; }

}  // namespace cmcl::localization
