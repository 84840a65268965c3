#pragma once
/// Pose estimates of a particle set: the weighted mean (paper) and the mode of the heaviest cluster.

#include "cmcl/localization/particles.hpp"

#include <Eigen/Core>

namespace cmcl::localization {

struct PoseEstimate {
  Pose2 pose;                                               ///< weighted mean, circular mean heading
  Eigen::Matrix2d covariance_xy = Eigen::Matrix2d::Zero();  ///< m^2
  double circular_variance = 0.0;                           ///< 1 - |mean unit heading vector|, in [0, 1]
};

/// Weighted mean, xy covariance and circular heading variance (weights need not be normalised).
PoseEstimate weighted_mean(const ParticleSet& particles);

/// Mean of the heaviest cluster: particles binned on a `bin_m` grid, the heaviest 3 x 3 block of
/// bins taken, its weighted mean returned. Robust when the belief is multimodal.
Pose2 mode_estimate(const ParticleSet& particles, double bin_m = 0.5);

/// How spread and how many-peaked a belief is (docs/metrics.md, "Sender belief shape").
struct BeliefShape {
  double n_eff = 0.0;     ///< effective sample size 1 / sum(w^2) of the normalised weights
  int modes = 0;          ///< clusters of `bin_m` bins (8-connected, each bin >= 0.1 % of the weight) holding >= 5 % each
  double spread_m = 0.0;  ///< sqrt of the trace of the xy covariance
};

BeliefShape belief_shape(const ParticleSet& particles, double bin_m = 0.5);

}  // namespace cmcl::localization
