#pragma once
// Particle sets built in code for the exchange tests.

#include "cmcl/localization/particles.hpp"
#include "cmcl/core/random.hpp"

namespace cmcl::testing {

/// Observer particles in two clusters with random headings, weights uneven.
inline localization::ParticleSet observer_set(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  localization::ParticleSet p(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool left = i % 3 == 0;
    p.set(i, {(left ? -2.0 : 1.5) + 0.3 * rng.normal(), 0.5 + 0.4 * rng.normal(), (left ? 0.3 : -0.5) + 0.1 * rng.normal()});
    p.weight[i] = 0.5 + rng.uniform01();
  }
  p.normalize();
  return p;
}

/// Receiver particles spread uniformly over the observer's surroundings.
inline localization::ParticleSet receiver_set(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  localization::ParticleSet p(n);
  for (std::size_t i = 0; i < n; ++i) p.set(i, {rng.uniform(-4, 6), rng.uniform(-3, 5), rng.uniform(-3, 3)});
  return p;
}

}  // namespace cmcl::testing
