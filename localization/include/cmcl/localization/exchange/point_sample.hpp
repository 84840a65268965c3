#pragma once
/// The part shared by the methods that send equal-weight hypotheses (naive, thinning,
/// compresspp; docs/exchange-methods.md): the payload, its likelihood
/// (1/K) sum_j N(x; d_j, sigma^2 I), its proposal and its encoding (x, y per point).

#include "cmcl/localization/exchange/method.hpp"

namespace cmcl::localization {

struct PointPayload {
  std::vector<Eigen::Vector2f> points;  ///< hypotheses of the detected robot's position, m
};

struct PointSampleMethod {
  using Payload = PointPayload;

  /// The hypotheses at `indices`, in that order.
  static Payload select(std::span<const Eigen::Vector2d> hypotheses, std::span<const std::size_t> indices);

  /// The mean over the points of exp(-|x_i - d_j|^2 / (2 variance)) for every receiver particle
  /// i; without the Gaussian's norm, 0 everywhere for no points.
  static std::vector<double> kernel_means(const Payload& payload, const ParticleSet& receiver, double variance_m2);
  /// kernel_means times the Gaussian's norm 1 / (2 pi sigma^2), the detection noise's variance.
  static std::vector<double> likelihood(const Payload& payload, const ParticleSet& receiver, double noise_variance_m2);
  template <class Config>
  static bool proposes(const Config&) {
    return true;
  }
  /// A uniformly chosen point plus isotropic detection noise.
  static std::optional<Eigen::Vector2d> sample_proposal(const Payload& payload, double noise_variance_m2, Rng& rng);
  static MessageGeometry geometry(const Payload& payload);
  static std::size_t size(const Payload& payload) { return payload.points.size(); }
  static void encode(const Payload& payload, ByteWriter& writer);
  static Payload decode(ByteReader& reader, std::size_t count);
};

}  // namespace cmcl::localization
