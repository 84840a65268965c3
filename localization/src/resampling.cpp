#include "cmcl/localization/resampling.hpp"

namespace cmcl::localization {

void low_variance_resample(ParticleSet& particles, Rng& rng, ParticleSet& scratch) {
  const std::size_t n = particles.size();
  if (n == 0) return;
  scratch.resize(n);
  const double step = 1.0 / static_cast<double>(n);
  const double r = rng.uniform01() * step;
  double cumulative = particles.weight[0];
  std::size_t k = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const double u = r + static_cast<double>(j) * step;
    // The k < n - 1 bound guards against the float sum ending just below the last pointer.
    while (u > cumulative && k + 1 < n) cumulative += particles.weight[++k];
    scratch.x[j] = particles.x[k];
    scratch.y[j] = particles.y[k];
    scratch.theta[j] = particles.theta[k];
    scratch.weight[j] = step;
  }
  std::swap(particles, scratch);
}

bool resample_if_needed(ParticleSet& particles, double threshold, Rng& rng, ParticleSet& scratch) {
  if (particles.effective_size() >= threshold * static_cast<double>(particles.size())) return false;
  low_variance_resample(particles, rng, scratch);
  return true;
}

}  // namespace cmcl::localization
