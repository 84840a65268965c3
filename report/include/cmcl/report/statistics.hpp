#pragma once
/// The statistics of the tables (docs/metrics.md, "Statistics"): intervals for success rates and
/// paired tests between methods evaluated on the same (scenario, repeat).

#include <cstdint>
#include <span>
#include <vector>

namespace cmcl::report {

struct Interval {
  double lo;
  double hi;
};

/// The Wilson score interval of a binomial proportion, successes of runs; z = 1.96 for 95 %.
/// NaN bounds without runs.
Interval wilson_interval(int successes, int runs, double z = 1.959963984540054);

/// The exact (binomial) two-sided McNemar test of b against c discordant pairs: the probability,
/// under Binomial(b + c, 1/2), of a split at least as uneven; 1 without discordant pairs.
double mcnemar_exact_p(int b, int c);

/// Holm's step-down adjustment of p-values for a family of tests (controls the family-wise
/// error rate), in the order given.
std::vector<double> holm_adjust(std::span<const double> p);

/// The 95 % percentile bootstrap interval of the mean of `differences` (each +1, 0 or -1: the
/// paired success difference of one unit), from `resamples` resamplings with replacement drawn
/// from a generator seeded with `seed`.
Interval bootstrap_mean_interval(std::span<const int> differences, std::uint64_t seed, int resamples = 2000);
/// The same resampling whole clusters (e.g. every unit of one scenario, which share its sensor
/// data) with replacement: the mean of a resample is its units' sum over its units' count. With
/// one unit per cluster it gives bootstrap_mean_interval's interval, draw for draw.
Interval cluster_bootstrap_mean_interval(std::span<const std::vector<int>> clusters, std::uint64_t seed, int resamples = 2000);
/// The same for real-valued units (e.g. paired differences of a message's truth mass).
Interval cluster_bootstrap_mean_interval(std::span<const std::vector<double>> clusters, std::uint64_t seed, int resamples = 2000);

}  // namespace cmcl::report
