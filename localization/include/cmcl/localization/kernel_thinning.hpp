#pragma once
/// Kernel thinning (KT) and KT-Compress++ for 2-D point sets: the distribution compression behind
/// the compresspp exchange method.
///
/// Papers: Dwivedi & Mackey, "Kernel Thinning" (JMLR 2024) and "Generalized Kernel Thinning"
/// (ICLR 2022); Shetty, Dwivedi & Mackey, "Distribution Compression in Near-linear Time" (ICLR 2022).
/// Section marks (§1a, §2, ...) refer to the project's description of these algorithms
/// (docs/compress-plus-plus.md), which follows goodpoints' `compresspp_kt`, the call CMCL makes.
///
/// Kernel matrices are indexed by position (0 ... n-1); every function returns positions into the
/// kernel matrix it was given, except `compress` and `compresspp_kt`, which return row indices of
/// the input points. Randomness comes only from an injected uniform source; each function states
/// how many values it draws and in which order, so a fixed sequence reproduces a fixed result.

#include "cmcl/localization/huge_buffer.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace cmcl::localization {

/// 2-D points, one per row (x, y) [m].
using PointSet2 = Eigen::Matrix<double, Eigen::Dynamic, 2>;

/// Read-only n x 2 point view; any Eigen n x 2 expression binds (copied if its layout differs).
using PointsRef = Eigen::Ref<const PointSet2>;

/// Positions in a kernel matrix or row indices of a point set; a multiset where stated.
using IndexList = std::vector<std::size_t>;

/// Source of uniform doubles in [0, 1); each random decision draws exactly one value.
using UniformSource = std::function<double()>;

/// Dense symmetric kernel matrix K[i][j] = k(x_i, x_j) with its row means, row-major in a buffer
/// that only grows: one object reused across calls allocates once (§5: one Halve buffer, one
/// final-stage buffer).
class KernelMatrix {
 public:
  /// Gaussian kernel exp(-|x_i - x_j|^2 / lambda2) over the rows `indices` of `points`, in that
  /// order (repeats allowed); lambda2 [m^2] > 0. Values below exp(-708) are stored as 0.
  void assign_gaussian(const PointsRef& points, std::span<const std::size_t> indices, double lambda2);

  /// Gaussian kernel over all rows of `points`, in row order; lambda2 [m^2] > 0.
  void assign_gaussian(const PointsRef& points, double lambda2);

  /// Copies an arbitrary symmetric n x n kernel matrix (other kernels, scaled kernels in tests).
  void assign(const Eigen::Ref<const Eigen::MatrixXd>& values);

  /// Number of points n; the matrix is n x n.
  std::size_t size() const { return size_; }

  /// K[i][j].
  double operator()(std::size_t i, std::size_t j) const { return data_.data()[i * stride_ + j]; }

  /// Row i: n contiguous values K[i][0 ... n-1].
  const double* row(std::size_t i) const { return data_.data() + i * stride_; }

  /// §2 meanK[i] = (1/n) sum_j K[i][j]: the input mean embedding at point i.
  std::span<const double> row_means() const { return {row_means_.data(), size_}; }

 private:
  void resize(std::size_t n);
  void fill_gaussian(double lambda2);

  HugeBuffer data_;  ///< size_ rows of stride_ values
  std::vector<double> row_means_;
  std::vector<double> xs_;
  std::vector<double> ys_;
  std::vector<double> exponents_;
  std::size_t size_ = 0;
  std::size_t stride_ = 0;  // row pitch in doubles, padded off multiples of 4 kB (cache sets)
};

/// The two halves of a kernel halving: a partition of the input list, in pair order.
struct KernelHalves {
  IndexList left;   ///< L: one point of every pair.
  IndexList right;  ///< R: the other point of every pair.
};

/// §1a Kernel halving KH of the positions `positions` (pairs are consecutive entries; an odd tail
/// is ignored) with failure parameter delta in (0, 1]. Draws one uniform per pair, in pair order.
KernelHalves kernel_halving(const KernelMatrix& kernel, std::span<const std::size_t> positions, double delta,
                            const UniformSource& uniform01);

/// §1b KT-SPLIT (offline form: m rounds of kernel halving) of all n positions: 2^m candidate
/// coresets of floor(n / 2^m) positions. Draws n/2 uniforms per round, round-major, lists in order.
std::vector<IndexList> kt_split(const KernelMatrix& kernel, int m, double delta, const UniformSource& uniform01);

/// §2 Relative squared MMD of the equal-weight multiset `coreset` to the uniform measure on all n
/// positions, without the constant mean(K): MMD^2 = relative_mmd2 + mean(row_means()).
double relative_mmd2(const KernelMatrix& kernel, std::span<const std::size_t> coreset);

/// §2 Standard thinning from the end: s positions n-1, n-1-t, ... with t = n div s, ascending.
IndexList thinning_baseline(std::size_t n, std::size_t s);

/// §2 KT-SWAP best: the candidate with the smallest relative MMD^2, starting from the thinning
/// baseline and replacing it only on strict improvement; with exactly 2 candidates only the first
/// is evaluated (the halves tie mathematically). All candidates have the same size.
IndexList kt_swap_best(const KernelMatrix& kernel, std::span<const IndexList> candidates);

/// §2 KT-SWAP refine, one greedy pass: each coreset entry in turn becomes the position (any of the
/// n, first minimum) that minimises the MMD; duplicates may appear. MMD never increases.
void kt_refine(const KernelMatrix& kernel, IndexList& coreset);

/// §2 KT-SWAP refine, unique variant: each entry may only swap with an entry of `complement`
/// (the non-coreset positions, scanned in order) on strict improvement, so the coreset stays
/// duplicate-free and `complement` stays its complement.
void kt_refine_unique(const KernelMatrix& kernel, IndexList& coreset, IndexList& complement);

/// §2 KT = thin: KT-SPLIT(m, delta), then best + non-unique refine, with the same (target) kernel:
/// floor(n / 2^m) positions, a multiset in coreset order. m = 0 returns all positions. Draws as
/// kt_split.
IndexList kt_thin(const KernelMatrix& kernel, int m, double delta, const UniformSource& uniform01);

/// §3 step 2 Optimal four-point halving (kernel of exactly 4 points): the pairing with the
/// smallest within-half kernel sum; one uniform picks the first half (u < 0.5) or the second.
IndexList four_point_halving(const KernelMatrix& kernel, const UniformSource& uniform01);

/// §3 Symmetrized target-KT halving of all n (even) positions with failure parameter delta:
/// KH, best against the odd-position baseline, unique refine, then a fair coin returns the coreset
/// or its complement. n/2 distinct positions. Draws n/2 uniforms (KH) then 1 (coin); for n = 4,
/// four_point_halving's single draw.
IndexList symmetrized_halving(const KernelMatrix& kernel, double delta, const UniformSource& uniform01);

/// §4a COMPRESS (paper Alg. 1) of the point rows `indices` (4^k of them, k >= g) with the
/// symmetrized halving of §3 (delta_h = halve_prob * l^2 on l points): 2^g sqrt(4^k) distinct row
/// indices. One uniform stream, consumed depth first (quarter 0's subtree, ..., then the parent's
/// Halve). `halve_kernel` is the reused Halve buffer.
IndexList compress(const PointsRef& points, std::span<const std::size_t> indices, int g, double halve_prob, double lambda2,
                   const UniformSource& uniform01, KernelMatrix& halve_kernel);

/// §4c step 0 Power-of-4 pre-thinning: 4^floor(log4 n) row indices evenly spaced from the end
/// (numpy linspace(n-1, 0, n') truncated), ascending, always containing 0 and n-1; all of 0 ... n-1
/// if n is a power of 4. n >= 1.
IndexList power_of_four_subsample(std::size_t n);

/// Parameters of `compresspp_kt` (§4c, §7); the defaults are CMCL's call.
struct CompressPPConfig {
  int g = 3;             ///< Compress oversampling parameter g >= 0 (paper's g; error vs time).
  double delta = 0.5;    ///< Total failure probability in (0, 1], split between Halves and Thin.
  double lambda2 = 1.0;  ///< Gaussian kernel exp(-|x - y|^2 / lambda2) bandwidth lambda^2 [m^2].
  int num_bins = 4;      ///< Number of consecutive bins compressed separately, a power of 4.
  /// 0: sqrt(n') points (Compress++ as published). Else a budget: the largest power of two not
  /// above it that the final thin can give, at most 2^(g + log4 num_bins) sqrt(n') (n' when
  /// n' <= 4^(g + log4 num_bins)); the final thin halves more or fewer times for it.
  int max_points = 0;
};

/// Reused buffers of `compresspp_kt`; keep one per caller to avoid allocating every call.
struct CompressPPWorkspace {
  KernelMatrix halve_kernel;  ///< Halve kernel, up to (2^(g+1) sqrt(n' / num_bins))^2 values.
  KernelMatrix final_kernel;  ///< Final-thin kernel, (2^(g+1) sqrt(n'))^2 values.
};

/// §4c KT-Compress++ (goodpoints compresspp_kt): pre-thin to n' = 4^floor(log4 n) points, COMPRESS
/// each bin, KT with m = g + log4(num_bins) on the concatenation: exactly sqrt(n') row indices
/// into `points` (n = 0 gives none; `max_points` changes the count), a multiset, in coreset order. Bins draw from
/// `compress_uniform01` in bin order; the final thin (or the whole KT when n' <= 4^m) draws from
/// `thin_uniform01`. Throws std::invalid_argument on an invalid config or a non-finite point.
IndexList compresspp_kt(const PointsRef& points, const CompressPPConfig& config, const UniformSource& compress_uniform01,
                        const UniformSource& thin_uniform01, CompressPPWorkspace& workspace);

/// §4c KT-Compress++ seeded: the compress stage draws from Rng(derive_seed(seed,
/// "compresspp/compress")), the final thin from Rng(derive_seed(seed, "compresspp/thin")), each
/// through Rng::uniform01 (random.hpp). A caller with its own Rng passes rng() as the seed.
IndexList compresspp_kt(const PointsRef& points, const CompressPPConfig& config, std::uint64_t seed, CompressPPWorkspace& workspace);

/// §4c KT-Compress++ seeded, with a temporary workspace.
IndexList compresspp_kt(const PointsRef& points, const CompressPPConfig& config, std::uint64_t seed);

/// For each row p_i: (1/m) sum_j exp(-|p_i - q_j|^2 / lambda2) over the m rows of q (vectorised,
/// the same bits on every instruction set). Used by the naive and point-set exchange fusions.
std::vector<double> gaussian_kernel_means(const PointsRef& p, const PointsRef& q, double lambda2);

/// §6 sum_i sum_j w_i v_j exp(-|p_i - q_j|^2 / lambda2): the inner product of the kernel mean
/// embeddings of the weighted sets (p, w) and (q, v). Empty weights mean uniform 1/n.
double gaussian_kernel_mean(const PointsRef& p, std::span<const double> p_weights, const PointsRef& q, std::span<const double> q_weights,
                            double lambda2);

/// gaussian_kernel_mean of (p, w) with itself, each pair computed once: half the work.
double gaussian_kernel_self_mean(const PointsRef& p, std::span<const double> weights, double lambda2);

/// §6 Maximum mean discrepancy between the weighted sets (p, w) and (q, v) under the Gaussian
/// kernel exp(-|x - y|^2 / lambda2), lambda2 [m^2]; MMD^2 is clamped at 0 before the square root.
/// Empty weights mean uniform 1/n.
double mmd(const PointsRef& p, std::span<const double> p_weights, const PointsRef& q, std::span<const double> q_weights, double lambda2);

}  // namespace cmcl::localization
