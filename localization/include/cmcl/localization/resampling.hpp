#pragma once
/// Low-variance (systematic) resampling (Probabilistic Robotics, Table 4.4), gated by N_eff.

#include "cmcl/localization/particles.hpp"
#include "cmcl/core/random.hpp"

namespace cmcl::localization {

/// Replaces `particles` by N draws proportional to the normalised weights, with one random
/// offset r ~ U[0, 1/N) and pointers r + j/N; every weight becomes 1/N. `scratch` is reused.
void low_variance_resample(ParticleSet& particles, Rng& rng, ParticleSet& scratch);

/// KLD-sampling (Fox 2003, as nav2 AMCL does it, docs/models.md "Adaptive particle counts"): the
/// particle count adapts to how spread the belief is. Off by default (the paper: a fixed count).
struct KldConfig {
  bool enabled = false;
  int min_particles = 500;               ///< at least this many (nav2's default)
  int max_particles = 0;                 ///< at most this many; 0: the filter's particle count
  double bin_m = 0.5;                    ///< the histogram's cell in x and y, m (AMCL's 0.5 m)
  double bin_rad = 0.17453292519943295;  ///< ... and in heading (10 deg)
  double err = 0.05;                     ///< epsilon: the bound on the K-L divergence (nav2's pf_err)
  double z = 0.99;                       ///< the standard normal quantile of the bound (nav2's pf_z, used as AMCL uses it)
  friend bool operator==(const KldConfig&, const KldConfig&) = default;
};

/// The KLD bound for `k` occupied bins: ceil((k - 1) / (2 err) (1 - 2 / (9 (k - 1)) + sqrt(2 / (9
/// (k - 1))) z)^3), clamped to [min_particles, max_particles]; min_particles for k <= 1 (Fox's
/// bound, where AMCL takes the maximum).
std::size_t kld_bound(std::size_t k, const KldConfig& config, std::size_t max_particles);

/// KLD resampling: draws particles one at a time by weight (a uniform draw each, the index by
/// bisection of the cumulative weights), counting the histogram bins they fall in, until the
/// count reaches the bound of the bins so far; every weight becomes 1/count.
void kld_resample(ParticleSet& particles, const KldConfig& config, std::size_t max_particles, Rng& rng, ParticleSet& scratch);

/// Resamples only when N_eff < threshold * N (paper: 0.5), low-variance or, with `kld` enabled,
/// by KLD resampling up to `max_particles`. Returns whether it did.
bool resample_if_needed(ParticleSet& particles, double threshold, Rng& rng, ParticleSet& scratch, const KldConfig& kld = {},
                        std::size_t max_particles = 0);

}  // namespace cmcl::localization
