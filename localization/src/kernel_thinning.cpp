// Kernel thinning and KT-Compress++; the section marks (§1a, §4c, ...) refer to
// docs/compress-plus-plus.md.

#include "cmcl/localization/kernel_thinning.hpp"
#include "kernel_rows.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

#include "cmcl/localization/fast_exp.hpp"
#include "cmcl/core/random.hpp"
#include "cmcl/localization/vector_clones.hpp"

namespace cmcl::localization {
namespace {

using kernel_rows::accumulate;

IndexList iota_list(std::size_t n) {
  IndexList list(n);
  for (std::size_t i = 0; i < n; ++i) list[i] = i;
  return list;
}

bool is_power_of_four(std::size_t n) { return n != 0 && (n & (n - 1)) == 0 && (std::countr_zero(n) % 2) == 0; }

int log4(std::size_t n) { return std::countr_zero(n) / 2; }

// stat[y] = (stat[y] + coef add[y]) - coef sub[y], y < n: two refine steps' updates in one pass,
// bit-identical to two passes. add or sub may be null.
CMCL_VECTOR_CLONES void add_sub_rows(double* stat, const double* add, const double* sub, double coef, std::size_t n) {
  if (add != nullptr && sub != nullptr) {
    for (std::size_t y = 0; y < n; ++y) stat[y] = (stat[y] + coef * add[y]) - coef * sub[y];
  } else if (add != nullptr) {
    for (std::size_t y = 0; y < n; ++y) stat[y] += coef * add[y];
  } else if (sub != nullptr) {
    for (std::size_t y = 0; y < n; ++y) stat[y] -= coef * sub[y];
  }
}

// §1a running signed sums psi[t] += right[t] - left[t], t < n (contiguous positions) ...
CMCL_VECTOR_CLONES void add_difference(double* psi, const double* right, const double* left, std::size_t n) {
  for (std::size_t t = 0; t < n; ++t) psi[t] += right[t] - left[t];
}

// ... and psi[t] += right[at[t]] - left[at[t]] (a KT-SPLIT round after the first).
CMCL_VECTOR_CLONES void add_difference_at(double* psi, const double* right, const double* left, const std::size_t* at, std::size_t n) {
  for (std::size_t t = 0; t < n; ++t) psi[t] += right[at[t]] - left[at[t]];
}

// §2 relMMD^2 = sum_{c in C} [ (sum_{c' in C} K[c][c']) / s^2 - 2 meanK[c] / s ], each row summed
// in coreset order, rows accumulated in coreset order; four rows at a time for parallel adds.
double relative_mmd2_impl(const KernelMatrix& kernel, std::span<const std::size_t> coreset) {
  const std::span<const double> row_means = kernel.row_means();
  const std::size_t s = coreset.size();
  const double s_d = static_cast<double>(s);
  const double s2 = s_d * s_d;
  double total = 0.0;
  std::size_t k = 0;
  for (; k + 4 <= s; k += 4) {
    const double* r0 = kernel.row(coreset[k]);
    const double* r1 = kernel.row(coreset[k + 1]);
    const double* r2 = kernel.row(coreset[k + 2]);
    const double* r3 = kernel.row(coreset[k + 3]);
    double a0 = 0.0;
    double a1 = 0.0;
    double a2 = 0.0;
    double a3 = 0.0;
    for (const std::size_t c : coreset) {
      a0 += r0[c];
      a1 += r1[c];
      a2 += r2[c];
      a3 += r3[c];
    }
    total += a0 / s2 - 2.0 * row_means[coreset[k]] / s_d;
    total += a1 / s2 - 2.0 * row_means[coreset[k + 1]] / s_d;
    total += a2 / s2 - 2.0 * row_means[coreset[k + 2]] / s_d;
    total += a3 / s2 - 2.0 * row_means[coreset[k + 3]] / s_d;
  }
  for (; k < s; ++k) {
    const double* r = kernel.row(coreset[k]);
    double a = 0.0;
    for (const std::size_t c : coreset) a += r[c];
    total += a / s2 - 2.0 * row_means[coreset[k]] / s_d;
  }
  return total;
}

// sums[y] = sum_{c in C} K[c][y] for all y, rows accumulated in coreset order. K is symmetric, so
// sums[c] equals the coreset row sum sum_{c' in C} K[c][c'] in coreset order, as gathered by
// relative_mmd2_impl, bit for bit; contiguous rows make this the faster way when s is about n/2.
std::vector<double> coreset_column_sums(const KernelMatrix& kernel, std::span<const std::size_t> coreset) {
  std::vector<double> sums(kernel.size(), 0.0);
  for (const std::size_t c : coreset) accumulate(sums.data(), kernel.row(c), kernel.size());
  return sums;
}

// relative_mmd2_impl from coreset_column_sums.
double relative_mmd2_from_sums(const KernelMatrix& kernel, std::span<const std::size_t> coreset, std::span<const double> sums) {
  const std::span<const double> row_means = kernel.row_means();
  const double s_d = static_cast<double>(coreset.size());
  const double s2 = s_d * s_d;
  double total = 0.0;
  for (const std::size_t c : coreset) total += sums[c] / s2 - 2.0 * row_means[c] / s_d;
  return total;
}

// §2 refine statistic stat[y] = K[y][y]/s + 2 ((1/s) sum_{c in C} K[y][c] - meanK[y]), in place
// over coreset_column_sums.
std::vector<double> refine_statistic(const KernelMatrix& kernel, std::size_t s, std::vector<double> sums) {
  const std::span<const double> row_means = kernel.row_means();
  const double s_d = static_cast<double>(s);
  for (std::size_t y = 0; y < sums.size(); ++y) sums[y] = kernel(y, y) / s_d + 2.0 * (sums[y] / s_d - row_means[y]);
  return sums;
}

// §2 unique refine from a given statistic.
void refine_unique_impl(const KernelMatrix& kernel, IndexList& coreset, IndexList& complement, std::vector<double> stat) {
  const std::size_t n = kernel.size();
  const double coef = 2.0 / static_cast<double>(coreset.size());
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  const double* added = nullptr;
  for (std::size_t& entry : coreset) {
    // Remove the outgoing point (and add the previous step's incoming one in the same pass).
    add_sub_rows(stat.data(), added, kernel.row(entry), coef, n);
    double best_value = stat[entry];
    std::size_t best = kNone;
    for (std::size_t j = 0; j < complement.size(); ++j) {
      if (stat[complement[j]] < best_value) {
        best_value = stat[complement[j]];
        best = j;
      }
    }
    if (best != kNone) std::swap(entry, complement[best]);
    added = kernel.row(entry);
  }
}

// §4a COMPRESS on 4^k rows, k >= g; `leaf` = 4^g.
IndexList compress_recursive(const PointsRef& points, std::span<const std::size_t> indices, std::size_t leaf, double halve_prob,
                             double lambda2, const UniformSource& uniform01, KernelMatrix& halve_kernel) {
  const std::size_t n = indices.size();
  if (n <= leaf) return IndexList(indices.begin(), indices.end());
  const std::size_t quarter = n / 4;
  IndexList merged;
  merged.reserve(n);
  for (std::size_t q = 0; q < 4; ++q) {
    const IndexList part =
        compress_recursive(points, indices.subspan(q * quarter, quarter), leaf, halve_prob, lambda2, uniform01, halve_kernel);
    merged.insert(merged.end(), part.begin(), part.end());
  }
  // §3 Halve on l points with delta_h = halve_prob * l^2.
  halve_kernel.assign_gaussian(points, merged, lambda2);
  const double ell = static_cast<double>(merged.size());
  const IndexList positions = symmetrized_halving(halve_kernel, halve_prob * ell * ell, uniform01);
  IndexList out(positions.size());
  for (std::size_t k = 0; k < positions.size(); ++k) out[k] = merged[positions[k]];
  return out;
}

IndexList map_through(std::span<const std::size_t> map, std::span<const std::size_t> positions) {
  IndexList out(positions.size());
  for (std::size_t k = 0; k < positions.size(); ++k) out[k] = map[positions[k]];
  return out;
}

void validate(const CompressPPConfig& config) {
  if (config.g < 0 || config.g > 12) {
    throw std::invalid_argument("compresspp: g must be in 0 ... 12, got " + std::to_string(config.g));
  }
  if (!(config.delta > 0.0 && config.delta <= 1.0)) {
    throw std::invalid_argument("compresspp: delta must be in (0, 1], got " + std::to_string(config.delta));
  }
  if (!(config.lambda2 > 0.0 && std::isfinite(config.lambda2))) {
    throw std::invalid_argument("compresspp: lambda2 must be positive and finite, got " + std::to_string(config.lambda2));
  }
  if (config.num_bins < 1 || !is_power_of_four(static_cast<std::size_t>(config.num_bins))) {
    throw std::invalid_argument("compresspp: num_bins must be a power of 4, got " + std::to_string(config.num_bins));
  }
  if (config.max_points < 0) throw std::invalid_argument("compresspp: max_points must be >= 0, got " + std::to_string(config.max_points));
}

}  // namespace

KernelHalves kernel_halving(const KernelMatrix& kernel, std::span<const std::size_t> positions, double delta,
                            const UniformSource& uniform01) {
  assert(delta > 0.0);
  const std::size_t ell = positions.size();
  const std::size_t pairs = ell / 2;
  KernelHalves halves;
  halves.left.reserve(pairs);
  halves.right.reserve(pairs);
  if (pairs == 0) return halves;

  // psi[t] = sum_{r in R} K[r][x_t] - sum_{l in L} K[l][x_t] at the list entries t still to come,
  // so that alpha = <f, psi> = psi[2i] - psi[2i+1] for f = k(p, .) - k(q, .) (§1a step 5).
  std::vector<double> psi(2 * pairs, 0.0);
  bool contiguous = true;
  for (std::size_t t = 1; t < 2 * pairs && contiguous; ++t) contiguous = positions[t] == positions[0] + t;

  // §1a: logM = 2 ln(2 l / delta), i.e. 2 ln(2 / delta_i) with delta_i = delta / l.
  const double log_m = 2.0 * std::log(2.0 * static_cast<double>(ell) / delta);
  double sigma2 = 0.0;
  for (std::size_t i = 0; i < pairs; ++i) {
    const std::size_t p = positions[2 * i];
    const std::size_t q = positions[2 * i + 1];
    // Step 1: squared RKHS norm of f = k(p, .) - k(q, .).
    const double b2 = kernel(p, p) + kernel(q, q) - 2.0 * kernel(p, q);
    // Step 2: threshold.
    double a = std::max(std::sqrt(sigma2 * b2 * log_m), b2);
    // Step 3: sub-Gaussian constant update.
    if (sigma2 == 0.0) {
      sigma2 = b2;
    } else if (a != 0.0) {
      const double t = 1.0 + (b2 / a - 2.0) * sigma2 / a;
      if (t > 0.0) sigma2 += b2 * t;
    }
    // Step 4: b2 = 0 (identical points) makes alpha = 0 too; any positive a avoids 0/0.
    if (a == 0.0) a = 1.0;
    // Steps 5-6: swap the pair into (q -> L, p -> R) with probability 1/2 (1 - alpha / a).
    const double alpha = psi[2 * i] - psi[2 * i + 1];
    const double probability = 0.5 * (1.0 - alpha / a);
    const bool swap = uniform01() <= probability;
    const std::size_t to_left = swap ? q : p;
    const std::size_t to_right = swap ? p : q;
    halves.left.push_back(to_left);
    halves.right.push_back(to_right);
    if (i + 1 == pairs) break;
    const std::size_t first = 2 * i + 2;
    if (contiguous) {
      const std::size_t offset = positions[0] + first;
      add_difference(psi.data() + first, kernel.row(to_right) + offset, kernel.row(to_left) + offset, 2 * pairs - first);
    } else {
      add_difference_at(psi.data() + first, kernel.row(to_right), kernel.row(to_left), positions.data() + first, 2 * pairs - first);
    }
  }
  return halves;
}

std::vector<IndexList> kt_split(const KernelMatrix& kernel, int m, double delta, const UniformSource& uniform01) {
  assert(m >= 0);
  std::vector<IndexList> lists;
  lists.push_back(iota_list(kernel.size()));
  // §1b round j halves every list with delta_j = delta 2^j / m; outputs go to 2l (L), 2l+1 (R).
  for (int j = 0; j < m; ++j) {
    const double delta_j = delta * std::ldexp(1.0, j) / static_cast<double>(m);
    std::vector<IndexList> next;
    next.reserve(2 * lists.size());
    for (const IndexList& list : lists) {
      KernelHalves halves = kernel_halving(kernel, list, delta_j, uniform01);
      next.push_back(std::move(halves.left));
      next.push_back(std::move(halves.right));
    }
    lists = std::move(next);
  }
  return lists;
}

double relative_mmd2(const KernelMatrix& kernel, std::span<const std::size_t> coreset) {
  assert(!coreset.empty());
  return relative_mmd2_impl(kernel, coreset);
}

IndexList thinning_baseline(std::size_t n, std::size_t s) {
  assert(s >= 1 && s <= n);
  const std::size_t t = n / s;
  IndexList baseline(s);
  for (std::size_t k = 0; k < s; ++k) baseline[s - 1 - k] = n - 1 - k * t;
  return baseline;
}

IndexList kt_swap_best(const KernelMatrix& kernel, std::span<const IndexList> candidates) {
  assert(!candidates.empty());
  IndexList best = thinning_baseline(kernel.size(), candidates.front().size());
  double best_value = relative_mmd2_impl(kernel, best);
  // Two candidates are the two halves of one KH: equal MMD to P_in, so only the first is tried.
  const std::size_t evaluated = candidates.size() == 2 ? 1 : candidates.size();
  std::size_t chosen = candidates.size();
  for (std::size_t c = 0; c < evaluated; ++c) {
    const double value = relative_mmd2_impl(kernel, candidates[c]);
    if (value < best_value) {
      best_value = value;
      chosen = c;
    }
  }
  if (chosen < candidates.size()) best = candidates[chosen];
  return best;
}

void kt_refine(const KernelMatrix& kernel, IndexList& coreset) {
  const std::size_t n = kernel.size();
  if (coreset.empty()) return;
  std::vector<double> stat = refine_statistic(kernel, coreset.size(), coreset_column_sums(kernel, coreset));
  const double coef = 2.0 / static_cast<double>(coreset.size());
  const double* added = nullptr;
  for (std::size_t& entry : coreset) {
    // Remove the outgoing point; stat[y] / s is then the y-dependent part of
    // MMD^2((C \ {out}) + {y}, P_in). (Adds the previous step's incoming point in the same pass.)
    add_sub_rows(stat.data(), added, kernel.row(entry), coef, n);
    std::size_t best = 0;
    double best_value = stat[0];
    for (std::size_t y = 1; y < n; ++y) {
      if (stat[y] < best_value) {
        best_value = stat[y];
        best = y;
      }
    }
    entry = best;
    added = kernel.row(best);
  }
}

void kt_refine_unique(const KernelMatrix& kernel, IndexList& coreset, IndexList& complement) {
  if (coreset.empty()) return;
  refine_unique_impl(kernel, coreset, complement, refine_statistic(kernel, coreset.size(), coreset_column_sums(kernel, coreset)));
}

IndexList kt_thin(const KernelMatrix& kernel, int m, double delta, const UniformSource& uniform01) {
  assert(m >= 0 && (std::size_t{1} << m) <= std::max<std::size_t>(kernel.size(), 1));
  if (m == 0) return iota_list(kernel.size());
  const std::vector<IndexList> candidates = kt_split(kernel, m, delta, uniform01);
  IndexList coreset = kt_swap_best(kernel, candidates);
  kt_refine(kernel, coreset);
  return coreset;
}

IndexList four_point_halving(const KernelMatrix& kernel, const UniformSource& uniform01) {
  assert(kernel.size() == 4);
  // Within-half kernel sums of the three pairings {03|12}, {01|23}, {02|13}.
  const double a = kernel(1, 2) + kernel(0, 3);
  const double b = kernel(0, 1) + kernel(2, 3);
  const double c = kernel(0, 2) + kernel(1, 3);
  IndexList first;
  IndexList second;
  if (a < b) {
    if (a < c) {
      first = {0, 3};
      second = {1, 2};
    } else {
      first = {0, 2};
      second = {1, 3};
    }
  } else if (b < c) {
    first = {0, 1};
    second = {2, 3};
  } else {
    first = {0, 2};
    second = {1, 3};
  }
  return uniform01() < 0.5 ? first : second;
}

IndexList symmetrized_halving(const KernelMatrix& kernel, double delta, const UniformSource& uniform01) {
  const std::size_t n = kernel.size();
  assert(n % 2 == 0 && n >= 2);
  if (n == 4) return four_point_halving(kernel, uniform01);
  const IndexList all = iota_list(n);
  KernelHalves halves = kernel_halving(kernel, all, delta, uniform01);
  // §3 step 4: L against the odd-position baseline, strict improvement only.
  IndexList odd(n / 2);
  IndexList even(n / 2);
  for (std::size_t k = 0; k < n / 2; ++k) {
    even[k] = 2 * k;
    odd[k] = 2 * k + 1;
  }
  std::vector<double> sums_left = coreset_column_sums(kernel, halves.left);
  std::vector<double> sums_odd = coreset_column_sums(kernel, odd);
  const bool take_left = relative_mmd2_from_sums(kernel, halves.left, sums_left) < relative_mmd2_from_sums(kernel, odd, sums_odd);
  IndexList coreset = take_left ? std::move(halves.left) : std::move(odd);
  IndexList complement = take_left ? std::move(halves.right) : std::move(even);
  // §3 step 5: unique refine, starting from the sums already at hand.
  refine_unique_impl(kernel, coreset, complement,
                     refine_statistic(kernel, coreset.size(), take_left ? std::move(sums_left) : std::move(sums_odd)));
  // §3 step 6: the coreset or its complement with probability 1/2 each makes Halve unbiased.
  return uniform01() > 0.5 ? complement : coreset;
}

IndexList compress(const PointsRef& points, std::span<const std::size_t> indices, int g, double halve_prob, double lambda2,
                   const UniformSource& uniform01, KernelMatrix& halve_kernel) {
  assert(g >= 0);
  const std::size_t leaf = std::size_t{1} << (2 * g);
  assert(is_power_of_four(indices.size()) && indices.size() >= leaf);
  return compress_recursive(points, indices, leaf, halve_prob, lambda2, uniform01, halve_kernel);
}

IndexList power_of_four_subsample(std::size_t n) {
  assert(n >= 1);
  std::size_t reduced = 1;
  while (reduced <= n / 4) reduced *= 4;
  if (reduced == n) return iota_list(n);
  if (reduced == 1) return {n - 1};
  // numpy linspace(n-1, 0, n'): y_k = k * step + (n-1), step = -(n-1)/(n'-1), last forced to 0,
  // truncated; reversed to ascending order.
  const double start = static_cast<double>(n - 1);
  const double step = -start / static_cast<double>(reduced - 1);
  IndexList kept(reduced);
  for (std::size_t k = 0; k < reduced; ++k) {
    const double y = k + 1 == reduced ? 0.0 : static_cast<double>(k) * step + start;
    kept[reduced - 1 - k] = static_cast<std::size_t>(y);
  }
  return kept;
}

IndexList compresspp_kt(const PointsRef& points, const CompressPPConfig& config, const UniformSource& compress_uniform01,
                        const UniformSource& thin_uniform01, CompressPPWorkspace& workspace) {
  validate(config);
  const auto n = static_cast<std::size_t>(points.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    if (!std::isfinite(points(i, 0)) || !std::isfinite(points(i, 1))) {
      throw std::invalid_argument("compresspp: point " + std::to_string(i) + " is not finite");
    }
  }
  if (n == 0) return {};
  // §4c step 0: power-of-4 pre-thinning.
  const IndexList kept = power_of_four_subsample(n);
  const std::size_t reduced = kept.size();
  // Step 1: m = g + log2(sqrt(num_bins)), L2 = log4(n').
  const int bins_log4 = log4(static_cast<std::size_t>(config.num_bins));
  const int m = config.g + bins_log4;
  const int l2 = log4(reduced);
  // The final thin's halvings: log2 of its input over sqrt(n'), or over the budget's power of two.
  const auto final_halvings = [&](std::size_t input) {
    const int to_sqrt = std::countr_zero(input) - l2;
    if (config.max_points == 0) return to_sqrt;
    const int budget_log2 = std::bit_width(static_cast<unsigned>(config.max_points)) - 1;
    return std::clamp(std::countr_zero(input) - budget_log2, 0, std::countr_zero(input));
  };
  // Step 2: small inputs, plain KT to sqrt(n').
  if (l2 <= m) {
    workspace.final_kernel.assign_gaussian(points, kept, config.lambda2);
    return map_through(kept, kt_thin(workspace.final_kernel, final_halvings(reduced), config.delta, thin_uniform01));
  }
  // Step 3: delta split between the final thin and the compress stage.
  const double m_d = static_cast<double>(m);
  const double f = m_d / (m_d + std::ldexp(1.0, m) * static_cast<double>(l2 - m));
  const double delta_thin = config.delta * f;
  const double delta_compress = config.delta * (1.0 - f);
  // Step 5: bins of B = n' / num_bins consecutive points, each compressed to 2^g sqrt(B).
  const std::size_t bin_size = reduced / static_cast<std::size_t>(config.num_bins);
  const int bin_log4 = log4(bin_size);
  const double halve_prob =
      delta_compress / std::ldexp(1.0, 2 * (config.g + 1)) / static_cast<double>(bin_log4 - config.g) / static_cast<double>(reduced);
  IndexList merged;
  for (std::size_t b = 0; b < static_cast<std::size_t>(config.num_bins); ++b) {
    const std::span<const std::size_t> bin(kept.data() + b * bin_size, bin_size);
    const IndexList part = compress(points, bin, config.g, halve_prob, config.lambda2, compress_uniform01, workspace.halve_kernel);
    merged.insert(merged.end(), part.begin(), part.end());
  }
  // Step 6: KT with m = g + log4(num_bins) halving rounds on the 2^m sqrt(n') merged points.
  workspace.final_kernel.assign_gaussian(points, merged, config.lambda2);
  return map_through(merged, kt_thin(workspace.final_kernel, final_halvings(merged.size()), delta_thin, thin_uniform01));
}

IndexList compresspp_kt(const PointsRef& points, const CompressPPConfig& config, std::uint64_t seed, CompressPPWorkspace& workspace) {
  Rng compress_rng(derive_seed(seed, "compresspp/compress"));
  Rng thin_rng(derive_seed(seed, "compresspp/thin"));
  const UniformSource compress_uniform01 = [&compress_rng] { return compress_rng.uniform01(); };
  const UniformSource thin_uniform01 = [&thin_rng] { return thin_rng.uniform01(); };
  return compresspp_kt(points, config, compress_uniform01, thin_uniform01, workspace);
}

IndexList compresspp_kt(const PointsRef& points, const CompressPPConfig& config, std::uint64_t seed) {
  CompressPPWorkspace workspace;
  return compresspp_kt(points, config, seed, workspace);
}

}  // namespace cmcl::localization
