#pragma once
/// The belief exchange, written once over every method of the registry (paper Sec. III-B to
/// III-D, docs/exchange-methods.md): the observer resamples and compresses, the receiver fuses and
/// reciprocal-samples.

#include "cmcl/localization/exchange_message.hpp"
#include "cmcl/localization/fusion_rule.hpp"
#include "cmcl/localization/original.hpp"
#include "cmcl/localization/particle_filter.hpp"

#include <vector>

namespace cmcl::localization {

struct ExchangeConfig {
  double reciprocal_alpha = 0.06;  ///< reciprocal sampling ratio (Table II)
  FusionRule fusion = FusionRule::kProduct;
  double fusion_beta = 1.0;     ///< FusionRule::kTempered's exponent, in (0, 1]
  double epsilon = 1e-9;        ///< added to every fused factor
  DetectionNoise noise;         ///< of the observer's camera
  Methods::Configs methods;     ///< each method's parameters, with the paper's defaults
  OriginalBehaviours original;  ///< the authors' implementation's behaviours (all off: the paper's equations)

  template <class M>
  typename M::Config& of() {
    return std::get<typename M::Config>(methods);
  }
  template <class M>
  const typename M::Config& of() const {
    return std::get<typename M::Config>(methods);
  }
  /// Sets the `--k` size of every method that has one (points, clusters, leaves, components).
  void set_size(int k);
  /// Takes on the original's behaviours `b`, the methods' own switches included.
  void set_original(const OriginalBehaviours& b);
};

/// Hypotheses of the detected robot's position, one per observer particle:
/// T(d; x_j) = (x + r cos(theta + phi), y + r sin(theta + phi)).
std::vector<Eigen::Vector2d> detection_hypotheses(const ParticleSet& observer, double range_m, double bearing_rad);
/// The same into `out`, reusing its memory.
void detection_hypotheses(const ParticleSet& observer, double range_m, double bearing_rad, std::vector<Eigen::Vector2d>& out);

/// Observer side: resamples a copy of `observer` (low variance) and compresses the hypotheses
/// with `method` (not MCL); the hypotheses it compressed into `hypotheses` when given.
ExchangeMessage compress_belief(MethodId method, const ParticleSet& observer, double range_m, double bearing_rad, std::uint16_t sender,
                                std::uint16_t receiver, double time_s, const ExchangeConfig& config, Rng& rng,
                                std::vector<Eigen::Vector2d>* hypotheses = nullptr);
/// Detected robot's side of a mutual exchange: its own resampled positions compressed with
/// `method` (one whose MethodInfo::replies), for the observer, with the observer's detection
/// (range, bearing: of the sender in the receiver's frame) in the header.
ExchangeMessage compress_reply(MethodId method, const ParticleSet& own, double range_m, double bearing_rad, std::uint16_t sender,
                               std::uint16_t receiver, double time_s, const ExchangeConfig& config, Rng& rng,
                               std::vector<Eigen::Vector2d>* hypotheses = nullptr);

/// A 2-D point set compressed as `cmcl compress` does it (docs/cli.md): the points (weights in
/// `points.weight`) are the hypotheses themselves, a detection at range 0 mapping each onto
/// itself; resampled and compressed by `method` (not MCL) with `size` elements where it has a size
/// (its default when nothing; std::invalid_argument for a method that decides its own) and
/// Compress++'s kernel `lambda2`, from a stream seeded with `seed`.
ExchangeMessage compress_point_set(MethodId method, const ParticleSet& points, std::optional<int> size, double lambda2, std::uint64_t seed);

/// Whether `method` sends points fused by a kernel: thinning, naive and Compress++.
bool is_point_method(MethodId method);

/// The detection noise variance the receiver assumes for `message`, m^2: the camera's, isotropic
/// (docs/exchange-methods.md), or with OriginalBehaviours::detections the original's 0.1 r for
/// the point methods.
double assumed_variance_m2(const ExchangeMessage& message, const ExchangeConfig& config);

/// Receiver side: p(x_B | M) for every receiver particle position (without epsilon). A message
/// with a stale variance (OriginalBehaviours::point_fusion) is fused as the original does: the
/// mean of exp(-|x - d_j|^2 / (2 v_x)) over its points, 0 everywhere when v_x is 0.
std::vector<double> message_likelihood(const ExchangeMessage& message, const ParticleSet& receiver, const ExchangeConfig& config);

/// One position from the method's proposal for reciprocal sampling; nothing when it has none.
std::optional<Eigen::Vector2d> sample_proposal(const ExchangeMessage& message, const ExchangeConfig& config, Rng& rng);

/// The message as geometry: weighted representatives (weights sum to 1), boxes or Gaussians.
MessageGeometry message_geometry(const ExchangeMessage& message);

/// Receiver side, the whole step, by config.fusion (docs/exchange-methods.md, "Fusion rules").
/// The product: w *= p(x | M) + epsilon, normalise, resample, then reciprocal sampling (each
/// particle replaced with probability alpha by a proposal sample, uniform heading, weight 1/N;
/// weight 0 for K-means with OriginalBehaviours::kmeans_reciprocal) where the method proposes.
/// A stale variance (v_x, v_y) spreads a proposal point by sqrt|v_x cos v_y| in x and
/// sqrt|v_x sin v_y| in y, as the original does. Uses the filter's own random stream. For a
/// reply, p is taken at each particle's T(d; x), where it puts the sender, and a proposal sample s
/// becomes the particle s - r (cos(theta + phi), sin(theta + phi)) with a uniform heading theta.
/// Returns false when the gated rule skipped the message (the receiver unchanged).
bool fuse_belief(const ExchangeMessage& message, ParticleFilter& receiver, const ExchangeConfig& config);

}  // namespace cmcl::localization
