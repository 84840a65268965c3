#include "cmcl/eval/statistics.hpp"

#include "cmcl/localization/random.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace cmcl::eval {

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
  const std::size_t n = differences.size();
  if (n == 0 || resamples <= 0) return {NAN, NAN};
  localization::Rng rng(seed);
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (double& mean : means) {
    long sum = 0;
    for (std::size_t i = 0; i < n; ++i)
      sum += differences[std::min(n - 1, static_cast<std::size_t>(rng.uniform01() * static_cast<double>(n)))];
    mean = static_cast<double>(sum) / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  const auto at = [&](double q) {
    return means[std::min(means.size() - 1, static_cast<std::size_t>(q * static_cast<double>(means.size())))];
  };
  return {at(0.025), at(0.975)};
}

}  // namespace cmcl::eval
