#pragma once
/// The six belief-exchange methods behind one interface (paper Sec. III-B to III-D,
/// ALGORITHMS.md §3): the observer compresses, the receiver fuses and reciprocal-samples.

#include "cmcl/localization/exchange_message.hpp"
#include "cmcl/localization/kernel_thinning.hpp"
#include "cmcl/localization/particle_filter.hpp"

#include <vector>

namespace cmcl::localization {

/// Zero-mean detection noise sigma_r = rel * r, sigma_theta; in the map frame it is taken as
/// isotropic with variance (rel r)^2 + (r sigma_theta)^2 (ALGORITHMS.md §3).
struct DetectionNoise {
  double sigma_range_rel = 0.05;
  double sigma_bearing_rad = 0.03;
  double isotropic_variance_m2(double range_m) const {
    const double a = sigma_range_rel * range_m, b = range_m * sigma_bearing_rad;
    return a * a + b * b;
  }
};

struct ExchangeConfig {
  int thinning_k = 64;            ///< points sent by standard thinning
  int prorok_k = 8;               ///< Prorok et al. clusters (paper K = 8)
  int kmeans_k = 8;               ///< K-means clusters (paper K = 8)
  int kmeans_iterations = 5;      ///< Lloyd iterations
  int fox_max_leaves = 20;        ///< DET leaves at most (paper Sec. V-E)
  int fox_min_leaf = 50;          ///< hypotheses per leaf at least
  CompressPPConfig compresspp;    ///< g = 3, lambda^2 = 1 m^2, delta = 0.5, 4 bins
  double reciprocal_alpha = 0.06; ///< reciprocal sampling ratio (Table II)
  double epsilon = 1e-9;          ///< added to every fused factor
  bool fox_reciprocal = false;    ///< Fox et al. has no reciprocal step (paper parity)
  DetectionNoise noise;
};

/// Hypotheses of the detected robot's position, one per observer particle:
/// T(d; x_j) = (x + r cos(theta + phi), y + r sin(theta + phi)).
std::vector<Eigen::Vector2d> detection_hypotheses(const ParticleSet& observer, double range_m, double bearing_rad);

/// Observer side: resamples a copy of `observer` (low variance) and compresses the hypotheses.
ExchangeMessage compress_belief(ExchangeMethod method, const ParticleSet& observer, double range_m, double bearing_rad,
                                std::uint16_t sender, std::uint16_t receiver, double time_s, const ExchangeConfig& config,
                                Rng& rng);

/// Receiver side: p(x_B | M) for every receiver particle position (without epsilon).
std::vector<double> message_likelihood(const ExchangeMessage& message, const ParticleSet& receiver, const ExchangeConfig& config);

/// One position from the method's proposal for reciprocal sampling; false when it has none.
bool sample_proposal(const ExchangeMessage& message, const ExchangeConfig& config, Rng& rng, Eigen::Vector2d& position);

/// The message as weighted representative points (weights sum to 1): the points themselves, DET
/// leaf centres with their mass, Prorok clusters' mean hypotheses, K-means means.
void message_representatives(const ExchangeMessage& message, std::vector<Eigen::Vector2d>& points, std::vector<double>& weights);

/// Receiver side, the whole step: w *= p(x | M) + epsilon, normalise, resample, then reciprocal
/// sampling (each particle replaced with probability alpha by a proposal sample, uniform heading,
/// weight 1/N). Uses the filter's own random stream.
void fuse_belief(const ExchangeMessage& message, ParticleFilter& receiver, const ExchangeConfig& config);

}  // namespace cmcl::localization
