#pragma once
/// Low-variance (systematic) resampling (Probabilistic Robotics, Table 4.4), gated by N_eff.

#include "cmcl/localization/particles.hpp"
#include "cmcl/core/random.hpp"

namespace cmcl::localization {

/// Replaces `particles` by N draws proportional to the normalised weights, with one random
/// offset r ~ U[0, 1/N) and pointers r + j/N; every weight becomes 1/N. `scratch` is reused.
void low_variance_resample(ParticleSet& particles, Rng& rng, ParticleSet& scratch);

/// Resamples only when N_eff < threshold * N (paper: 0.5). Returns whether it did.
bool resample_if_needed(ParticleSet& particles, double threshold, Rng& rng, ParticleSet& scratch);

}  // namespace cmcl::localization
