#pragma once
/// K-means exchange (docs/exchange-methods.md#kmeans): Lloyd's algorithm on the hypotheses from a
/// seeded k-means++ start; each cluster sent as its mean, full covariance and weight, fused as a
/// Gaussian mixture with the detection noise added.

#include "cmcl/localization/exchange/method.hpp"

namespace cmcl::localization {

/// A Gaussian component: mean, full covariance (xx, xy, yy) and weight.
struct GaussianCluster {
  Eigen::Vector2f mean_m;
  Eigen::Vector3f covariance_m2;  ///< xx, xy, yy (without detection noise)
  float weight = 0.0f;
};
struct GaussianMixturePayload {
  std::vector<GaussianCluster> clusters;
};

/// What the wire accepts of a component: weight >= 0 and a positive semi-definite covariance (up
/// to float rounding).
inline bool valid_component(const GaussianCluster& c) {
  const Eigen::Vector3f& v = c.covariance_m2;
  return c.weight >= 0.0f && v.x() >= 0.0f && v.z() >= 0.0f && v.x() * v.z() - v.y() * v.y() >= -1e-6f * (v.x() * v.z() + 1e-12f);
}

/// k-means++ seeding: the first centre uniformly, each next with probability proportional to the
/// squared distance to the nearest centre so far; stops early when every point is a centre. One
/// index draw, then one uniform draw per further centre. The draws are found from block sums and
/// checked against a bound on their rounding, else made point by point (docs/exchange-methods.md#kmeans);
/// `margin_scale` widens that bound so that tests reach both ways.
std::vector<Eigen::Vector2d> kmeans_plus_plus(std::span<const Eigen::Vector2d> points, int k, Rng& rng, double margin_scale = 1.0);

/// K-means of equal-weight points: k-means++ start, `iterations` Lloyd iterations; empty clusters
/// are dropped. Weights are the clusters' shares of the points.
GaussianMixturePayload kmeans_clusters(std::span<const Eigen::Vector2d> points, int k, int iterations, Rng& rng);

/// What K-means and the Gaussian mixture share: the likelihood sum_k W_k N(x; c_k, Sigma_k +
/// sigma^2 I), its proposal, its geometry and its encoding (6 float32 per component).
struct GaussianMixtureMethod {
  using Payload = GaussianMixturePayload;
  static std::vector<double> likelihood(const Payload& payload, const ParticleSet& receiver, double noise_variance_m2);
  template <class Config>
  static bool proposes(const Config&) {
    return true;
  }
  /// A component chosen by weight, then a sample of it with the detection noise added.
  static std::optional<Eigen::Vector2d> sample_proposal(const Payload& payload, double noise_variance_m2, Rng& rng);
  static MessageGeometry geometry(const Payload& payload);
  static std::size_t size(const Payload& payload) { return payload.clusters.size(); }
  static void encode(const Payload& payload, ByteWriter& writer);
  static Payload decode(ByteReader& reader, std::size_t count);
};

/// The original's K-means (docs/original.md, B2): k centres drawn uniformly from the points
/// (duplicates possible), `iterations` Lloyd iterations with ties to the first centre; a cluster
/// left empty stays empty (its mean is 0/0 there) and is sent as a component of weight 0; the
/// covariance is the members' x and y variances plus 0.0995 r and 0.00998 r, xy 0.
GaussianMixturePayload original_kmeans_clusters(std::span<const Eigen::Vector2d> points, int k, int iterations, double range_m, Rng& rng);

/// The original's K-means fusion: sum_k W_k exp(-(dx^2 / S_xx + dy^2 / S_yy) / 2), without the
/// Gaussian's norm; nothing when a component is empty (weight 0), which the receiver takes as the
/// original's NaN and re-initialises.
std::optional<std::vector<double>> original_kmeans_likelihood(const GaussianMixturePayload& payload, const ParticleSet& receiver);

struct KMeans : GaussianMixtureMethod {
  static constexpr MethodInfo kInfo{.name = "kmeans",
                                    .summary = "K-means clusters as Gaussians (mean, covariance, weight)",
                                    .codec_tag = 5,
                                    .element_floats = 6,
                                    .element = "Gaussians",
                                    .size_meaning = "clusters (default 8)"};
  struct Config {
    int k = 8;              ///< clusters (paper K = 8)
    int iterations = 5;     ///< Lloyd iterations
    bool original = false;  ///< cluster as the original does (OriginalBehaviours::kmeans_clustering)
  };
  static Payload compress(const CompressInput& input, const Config& config, Rng& rng);
  static void set_size(Config& config, int k) { config.k = k; }
};

}  // namespace cmcl::localization
