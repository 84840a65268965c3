#pragma once
/// Gaussian mixture exchange (docs/exchange-methods.md#gmm): a K-component mixture with full
/// covariances fitted to the hypotheses by expectation-maximisation, sent as weights, means and
/// covariances and fused like K-means' Gaussians. A parametric compression the paper does not
/// compare.

#include "cmcl/localization/exchange/kmeans.hpp"

namespace cmcl::localization {

struct Gmm : GaussianMixtureMethod {
  static constexpr MethodInfo kInfo{.name = "gmm",
                                    .summary = "Gaussian mixture fitted by EM (weights, means, full covariances)",
                                    .codec_tag = 7,
                                    .element_floats = 6,
                                    .element = "Gaussians",
                                    .size_meaning = "components (default 8)"};
  struct Config {
    int k = 8;                          ///< components
    int iterations = 10;                ///< EM iterations after the k-means++ start
    double covariance_floor_m2 = 1e-4;  ///< added to each covariance's diagonal: no component collapses
  };
  static Payload compress(const CompressInput& input, const Config& config, Rng& rng);
  static void set_size(Config& config, int k) { config.k = k; }
};

/// EM for a Gaussian mixture of at most `config.k` components on `points` with multiplicities
/// `counts`: k-means++ start from `rng` on the points, one hard assignment, then
/// `config.iterations` EM steps. Components left without responsibility are dropped.
GaussianMixturePayload fit_gaussian_mixture(std::span<const Eigen::Vector2d> points, std::span<const double> counts,
                                            const Gmm::Config& config, Rng& rng);

}  // namespace cmcl::localization
