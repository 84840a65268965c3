#pragma once
/// Cluster summaries for the exchange: Prorok et al.'s variance splitting of the observer's
/// particles, and K-means of the hypotheses.

#include "cmcl/localization/exchange_message.hpp"
#include "cmcl/localization/particles.hpp"
#include "cmcl/localization/random.hpp"

#include <span>

namespace cmcl::localization {

/// Prorok et al.: split the cluster with the largest single-axis (x or y) variance at its weighted
/// mean along that axis, K-1 times; summarise each cluster seen from its centroid in polar
/// coordinates, adding the detection variances `range_var` (m^2) and `bearing_var` (rad^2).
ProrokPayload prorok_clusters(const ParticleSet& observer, std::span<const Eigen::Vector2d> hypotheses, int k,
                              double range_var_m2, double bearing_var_rad2);

/// Range and bearing of `p` seen from the pose `centroid` (x, y, theta).
Eigen::Vector2d polar_from(const Eigen::Vector3f& centroid, const Eigen::Vector2d& p);

/// K-means of equal-weight points: seeded k-means++ start, `iterations` Lloyd iterations; empty
/// clusters are dropped. Weights are the clusters' shares of the points.
KMeansPayload kmeans_clusters(std::span<const Eigen::Vector2d> points, int k, int iterations, Rng& rng);

}  // namespace cmcl::localization
