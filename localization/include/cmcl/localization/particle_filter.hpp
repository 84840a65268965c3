#pragma once
/// The Monte Carlo localizer every robot runs (paper Sec. III-A, Table II): predict on the
/// odometry trigger distance, correct on the next scan, resample when N_eff < N/2.

#include "cmcl/localization/beam_end_model.hpp"
#include "cmcl/localization/estimate.hpp"
#include "cmcl/localization/motion_model.hpp"
#include "cmcl/localization/resampling.hpp"

#include <array>
#include <optional>

namespace cmcl::localization {

struct FilterConfig {
  int particles = 10000;
  OmniMotionModel motion;
  BeamEndModelConfig beam;
  double trigger_distance_m = 0.05;  ///< predict after this much translation ...
  double trigger_angle_rad = 0.05;   ///< ... or this much rotation (wrapped)
  double resample_threshold = 0.5;   ///< resample when N_eff < threshold * N
  bool redraw_outside_free = true;   ///< particles predicted out of free space are re-drawn uniformly
  /// Adaptive particle counts (off: `particles` throughout); `particles` is then the start's count
  /// and, unless kld.max_particles says otherwise, the most.
  KldConfig kld;
  int threads = 1;  ///< weighting threads; results do not depend on it
};

/// A particle filter over a LocalizationMap. All randomness comes from the Rng it is given.
class ParticleFilter {
 public:
  ParticleFilter(const LocalizationMap& map, const FilterConfig& config, Rng rng);

  /// Uniform over free space, uniform heading, w = 1/N.
  void init_global();
  /// Gaussian around `mean` with standard deviations (x m, y m, theta rad), w = 1/N.
  void init_tracking(const Pose2& mean, const std::array<double, 3>& sigma);
  /// A mixture: each particle picks hypothesis k with probability weights[k] / sum(weights) (one
  /// uniform draw), then is drawn as init_tracking around it. w = 1/N.
  void init_hypotheses(const std::vector<Pose2>& means, const std::vector<double>& weights, const std::array<double, 3>& sigma);

  /// Feeds an odometry pose; predicts when it has moved by the trigger distance since the last
  /// prediction. Returns whether it predicted. The first pose only sets the reference.
  bool on_odometry(const Pose2& odom_T_robot);
  /// Corrects with `scan` when a prediction happened since the last correction. Returns whether it did.
  bool on_scan(const RangeScan& scan);

  /// Moves every particle by the relative motion `u` (robot frame) with noise.
  void predict(const Pose2& u);
  /// Weighs by the beam-end model, normalises, resamples when N_eff is low.
  void correct(const RangeScan& scan);
  /// Normalises and resamples when N_eff is low (after any reweighting, e.g. a fusion).
  bool normalize_and_maybe_resample();
  /// Normalises and resamples unconditionally.
  void resample_now();
  /// The most particles a resampling may draw: config().particles, or KLD's own maximum.
  std::size_t max_particles() const;

  /// The weighted mean of the particles, computed once per state of them (estimates are sampled
  /// more often than the filter changes).
  PoseEstimate estimate() const {
    if (!estimate_) estimate_ = weighted_mean(particles_);
    return *estimate_;
  }
  Pose2 mode() const { return mode_estimate(particles_); }
  /// Read-only view of the particles; no copy.
  const ParticleSet& particles() const { return particles_; }
  /// Write access for fusion and reciprocal sampling: the particles count as changed from this call on.
  ParticleSet& particles_mut() { return changed(); }
  const LocalizationMap& map() const { return *map_; }
  const FilterConfig& config() const { return config_; }
  Rng& rng() { return rng_; }
  std::size_t corrections() const { return corrections_; }
  /// What the original implementation's set statistics return (docs/original.md, B1): the x and
  /// y variances of the particles as last initialised, and 0 once a prediction redrew any
  /// particle (its statistics then describe that one particle alone).
  const std::array<double, 2>& stale_variance() const { return stale_variance_; }

 private:
  /// A pose drawn around `mean` with the given standard deviations (x, y, theta in that order).
  Pose2 draw_around(const Pose2& mean, const std::array<double, 3>& sigma);

  void weigh(const BeamEndModel::Endpoints& endpoints);
  /// Records the new set's variances as the stale ones; called by every init.
  void initialised();
  /// The particles, about to change: the cached estimate is dropped.
  ParticleSet& changed() {
    estimate_.reset();
    return particles_;
  }

  const LocalizationMap* map_;
  FilterConfig config_;
  BeamEndModel beam_;
  Rng rng_;
  ParticleSet particles_;
  ParticleSet scratch_;
  std::vector<double> noise_;  ///< the motion model's normal draws
  std::optional<Pose2> last_odometry_;
  bool predicted_since_correction_ = false;
  std::size_t corrections_ = 0;
  std::array<double, 2> stale_variance_{0.0, 0.0};
  mutable std::optional<PoseEstimate> estimate_;  ///< of the particles as they are, once asked for
};

}  // namespace cmcl::localization
