#include "cmcl/localization/resampling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <unordered_set>
#include <vector>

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

std::size_t kld_bound(std::size_t k, const KldConfig& config, std::size_t max_particles) {
  const auto lo = static_cast<std::size_t>(config.min_particles);
  if (k <= 1) return std::min(lo, max_particles);
  const double km1 = static_cast<double>(k - 1);
  const double b = 2.0 / (9.0 * km1);
  const double x = 1.0 - b + std::sqrt(b) * config.z;
  const double n = std::ceil(km1 / (2.0 * config.err) * x * x * x);
  if (!(n < static_cast<double>(max_particles))) return max_particles;
  return std::min(std::max(lo, static_cast<std::size_t>(n)), max_particles);
}

void kld_resample(ParticleSet& particles, const KldConfig& config, std::size_t max_particles, Rng& rng, ParticleSet& scratch) {
  const std::size_t n = particles.size();
  if (n == 0 || max_particles == 0) return;
  std::vector<double> cumulative(n);
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) cumulative[i] = total += particles.weight[i];
  // A bin is (floor(x / bin), floor(y / bin), floor(wrapped theta / bin)), packed into 64 bits.
  const auto bin_of = [&](std::size_t i) {
    const auto cell = [](double v, double size) {
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / size)) & 0x1FFFFF);
    };
    const double theta = std::remainder(particles.theta[i], 2.0 * std::numbers::pi);
    return cell(particles.x[i], config.bin_m) << 42 | cell(particles.y[i], config.bin_m) << 21 | cell(theta, config.bin_rad);
  };
  std::unordered_set<std::uint64_t> bins;
  scratch.resize(0);
  std::size_t target = kld_bound(0, config, max_particles);
  while (scratch.size() < std::max<std::size_t>(target, 1)) {
    const double u = rng.uniform01() * total;
    const auto k = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin()), n - 1);
    scratch.x.push_back(particles.x[k]);
    scratch.y.push_back(particles.y[k]);
    scratch.theta.push_back(particles.theta[k]);
    if (bins.insert(bin_of(k)).second) target = kld_bound(bins.size(), config, max_particles);
  }
  scratch.weight.assign(scratch.x.size(), 1.0 / static_cast<double>(scratch.x.size()));
  std::swap(particles, scratch);
}

bool resample_if_needed(ParticleSet& particles, double threshold, Rng& rng, ParticleSet& scratch, const KldConfig& kld,
                        std::size_t max_particles) {
  if (particles.effective_size() >= threshold * static_cast<double>(particles.size())) return false;
  if (kld.enabled) {
    kld_resample(particles, kld, max_particles, rng, scratch);
  } else {
    low_variance_resample(particles, rng, scratch);
  }
  return true;
}

}  // namespace cmcl::localization
