#pragma once
/// Particle storage, laid out as structure of arrays for the hot loops (BM_Correction).

#include "cmcl/core/pose.hpp"

#include <cstddef>
#include <vector>

namespace cmcl::localization {

/// N weighted pose hypotheses in the map frame.
struct ParticleSet {
  std::vector<double> x;       ///< m
  std::vector<double> y;       ///< m
  std::vector<double> theta;   ///< rad, wrapped
  std::vector<double> weight;  ///< normalised after every update

  ParticleSet() = default;
  explicit ParticleSet(std::size_t n) : x(n), y(n), theta(n), weight(n, n ? 1.0 / static_cast<double>(n) : 0.0) {}

  std::size_t size() const { return x.size(); }
  Pose2 pose(std::size_t i) const { return {x[i], y[i], theta[i]}; }
  void set(std::size_t i, const Pose2& p) {
    x[i] = p.x;
    y[i] = p.y;
    theta[i] = p.theta;
  }
  void resize(std::size_t n) {
    x.resize(n);
    y.resize(n);
    theta.resize(n);
    weight.resize(n);
  }
  /// Divides by the sum of weights; all-zero (or non-finite) weights become uniform. Returns the sum.
  double normalize();
  /// Effective sample size 1 / sum w^2 of normalised weights.
  double effective_size() const;
  /// Sets every weight to 1/N.
  void reset_weights();
};

}  // namespace cmcl::localization
