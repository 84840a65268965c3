#pragma once
/// Prorok et al.'s exchange (docs/exchange-methods.md#prorok): the observer's particles split K - 1
/// times along the axis (x or y) of largest variance at its weighted mean; each cluster sent as its
/// centroid pose, weight, and the mean and variance of its hypotheses' (range, bearing) seen from
/// the centroid, detection noise included.

#include "cmcl/localization/exchange/method.hpp"

namespace cmcl::localization {

struct ProrokCluster {
  Eigen::Vector3f centroid;  ///< x m, y m, theta rad
  float weight = 0.0f;
  Eigen::Vector2f mean;      ///< range m, bearing rad
  Eigen::Vector2f variance;  ///< range m^2, bearing rad^2
};
struct ProrokPayload {
  std::vector<ProrokCluster> clusters;
};

/// The clusters of `observer` (weighted), with its hypotheses and the detection variances
/// `range_var_m2` and `bearing_var_rad2` added to each cluster's polar variances. The bearing
/// deviations are wrapped in the variance unless `wrap_deviations` is false (the original's).
ProrokPayload prorok_clusters(const ParticleSet& observer, std::span<const Eigen::Vector2d> hypotheses, int k, double range_var_m2,
                              double bearing_var_rad2, bool wrap_deviations = true);

/// The original's fusion (docs/original.md, "Prorok"): sum over the clusters of weight at least
/// 0.01 of W_k exp(-((rho - mu_rho)^2 / S_rho + (beta - mu_beta)^2 / S_beta) / 2), the bearing
/// difference unwrapped, without the Gaussian's norm.
std::vector<double> prorok_original_likelihood(const ProrokPayload& payload, const ParticleSet& receiver);

/// Range and bearing of `p` seen from the pose `centroid` (x, y, theta).
Eigen::Vector2d polar_from(const Eigen::Vector3f& centroid, const Eigen::Vector2d& p);

struct Prorok {
  static constexpr MethodInfo kInfo{.name = "prorok",
                                    .summary = "clusters of the observer's particles in polar form (Prorok et al.)",
                                    .codec_tag = 4,
                                    .element_floats = 8,
                                    .element = "clusters",
                                    .size_meaning = "clusters (default 8)",
                                    .replies = false};
  using Payload = ProrokPayload;
  struct Config {
    int k = 8;              ///< clusters (paper K = 8)
    bool original = false;  ///< the original's noise 0.1 r m^2, 0.1 rad^2 and unwrapped deviations (OriginalBehaviours::prorok)
  };
  static Payload compress(const CompressInput& input, const Config& config, Rng& rng);
  /// sum_k W_k N((rho, beta)(x; C_k); mu_k, Sigma_k), bearing differences wrapped; the detection
  /// noise is already in Sigma_k.
  static std::vector<double> likelihood(const Payload& payload, const ParticleSet& receiver, double noise_variance_m2);
  template <class Config>
  static bool proposes(const Config&) {
    return true;
  }
  /// A cluster chosen by weight, then (rho, beta) from its polar Gaussian.
  static std::optional<Eigen::Vector2d> sample_proposal(const Payload& payload, double noise_variance_m2, Rng& rng);
  static MessageGeometry geometry(const Payload& payload);
  /// Each cluster's polar Gaussian linearised at its mean into a Cartesian one, for the fidelity
  /// measures (localization/fidelity.hpp): mean C + mu_rho u, covariance
  /// S_rho u u' + mu_rho^2 S_beta v v', u the unit vector of the mean bearing, v u turned 90 degrees.
  static MessageGeometry density(const Payload& payload);
  static std::size_t size(const Payload& payload) { return payload.clusters.size(); }
  static void encode(const Payload& payload, ByteWriter& writer);
  static Payload decode(ByteReader& reader, std::size_t count);
  static void set_size(Config& config, int k) { config.k = k; }
};

}  // namespace cmcl::localization
