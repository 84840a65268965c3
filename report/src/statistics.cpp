#include "cmcl/report/statistics.hpp"

#include "cmcl/core/random.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace cmcl::report {

Interval wilson_interval(int successes, int runs, double z) {
  if (runs <= 0) return {NAN, NAN};
  const double n = runs, p = successes / n, z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double mcnemar_exact_p(int b, int c) {
  const int n = b + c, k = std::min(b, c);
  if (n == 0) return 1.0;
  // 2 * P(X <= k) for X ~ Binomial(n, 1/2), in logs so that large n do not overflow.
  double tail = 0.0;
  for (int i = 0; i <= k; ++i) {
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - n * std::log(2.0));
  }
  return std::min(1.0, 2.0 * tail);
}

std::vector<double> holm_adjust(std::span<const double> p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(m);
  double running = 0.0;
  for (std::size_t rank = 0; rank < m; ++rank) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - rank) * p[order[rank]]));
    adjusted[order[rank]] = running;
  }
  return adjusted;
}

Interval bootstrap_mean_interval(std::span<const int> differences, std::uint64_t seed, int resamples) {
  std::vector<std::vector<int>> singletons;
  for (const int d : differences) singletons.push_back({d});
  return cluster_bootstrap_mean_interval(singletons, seed, resamples);
}

namespace {

template <class T>
Interval cluster_bootstrap(std::span<const std::vector<T>> clusters, std::uint64_t seed, int resamples) {
  const std::size_t n = clusters.size();
  if (n == 0 || resamples <= 0) return {NAN, NAN};
  std::vector<T> sums;
  for (const auto& c : clusters) sums.push_back(std::accumulate(c.begin(), c.end(), T{0}));
  Rng rng(seed);
  std::vector<double> means;
  for (int k = 0; k < resamples; ++k) {
    T sum = 0;
    std::size_t units = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t pick = std::min(n - 1, static_cast<std::size_t>(rng.uniform01() * static_cast<double>(n)));
      sum += sums[pick], units += clusters[pick].size();
    }
    if (units) means.push_back(static_cast<double>(sum) / static_cast<double>(units));
  }
  if (means.empty()) return {NAN, NAN};
  std::sort(means.begin(), means.end());
  const auto at = [&](double q) {
    return means[std::min(means.size() - 1, static_cast<std::size_t>(q * static_cast<double>(means.size())))];
  };
  return {at(0.025), at(0.975)};
}

}  // namespace

Interval cluster_bootstrap_mean_interval(std::span<const std::vector<int>> clusters, std::uint64_t seed, int resamples) {
  return cluster_bootstrap(clusters, seed, resamples);
}

Interval cluster_bootstrap_mean_interval(std::span<const std::vector<double>> clusters, std::uint64_t seed, int resamples) {
  return cluster_bootstrap(clusters, seed, resamples);
}

}  // namespace cmcl::report
