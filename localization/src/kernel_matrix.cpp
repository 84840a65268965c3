// The Gaussian kernel of Compress++: kernel rows, the kernel matrix of a point set and kernel
// means and MMD between weighted sets; the section marks (§4c, §6) refer to
// docs/compress-plus-plus.md.

#include "cmcl/localization/kernel_thinning.hpp"
#include "kernel_rows.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>

#include "cmcl/localization/fast_exp.hpp"
#include "cmcl/localization/vector_clones.hpp"

namespace cmcl::localization {

namespace kernel_rows {

// acc[y] += row[y], y < n (kernel_rows.hpp).
CMCL_VECTOR_CLONES void accumulate(double* acc, const double* row, std::size_t n) {
  for (std::size_t y = 0; y < n; ++y) acc[y] += row[y];
}

}  // namespace kernel_rows

namespace {

using kernel_rows::accumulate;

// Gaussian kernel rows. The kernel evaluations dominate Compress++ (about 1.6 M per call for
// n = 10000, g = 3, §4c), so exp is the vectorisable `exp_nonpositive` (fast_exp.hpp;
// BM_CompressPP_10000 justifies it: std::exp cannot be vectorised).
using fast_exp::exp_core;
using fast_exp::kMinExponent;

// True if every exponent -|x_i - x_j|^2 / lambda2 among the points is above kMinExponent: the
// squared bounding-box diagonal bounds every squared distance, also after rounding (each step is
// monotonic), so then the clamping passes of gaussian_row change nothing and can be skipped.
bool exponents_stay_above_min(const double* xs, const double* ys, std::size_t n, double neg_inv_lambda2) {
  if (n == 0) return true;
  const auto [x_min, x_max] = std::minmax_element(xs, xs + n);
  const auto [y_min, y_max] = std::minmax_element(ys, ys + n);
  const double dx = *x_max - *x_min;
  const double dy = *y_max - *y_min;
  return (dx * dx + dy * dy) * neg_inv_lambda2 > kMinExponent;
}

// The four loops of gaussian_row's far-point case on j < count.
inline void clamped_gaussian_row(const double* xs, const double* ys, std::size_t count, double xi, double yi, double neg_inv_lambda2,
                                 double* exponents, double* out) {
  for (std::size_t j = 0; j < count; ++j) {
    const double dx = xs[j] - xi;
    const double dy = ys[j] - yi;
    exponents[j] = (dx * dx + dy * dy) * neg_inv_lambda2;
  }
  for (std::size_t j = 0; j < count; ++j) exponents[j] = exponents[j] < kMinExponent ? kMinExponent : exponents[j];
  for (std::size_t j = 0; j < count; ++j) out[j] = exp_core(exponents[j]);
  for (std::size_t j = 0; j < count; ++j) out[j] = exponents[j] == kMinExponent ? 0.0 : out[j];
}

// out[j] = exp(-((xs[j] - xi)^2 + (ys[j] - yi)^2) / lambda2), j < count. With far points, four
// simple loops instead of one, because each of them vectorises (a select after arithmetic does not),
// over blocks of kBlock so that a long row's exponents stay in the first-level cache between them.
CMCL_VECTOR_CLONES void gaussian_row(const double* xs, const double* ys, std::size_t count, double xi, double yi, double neg_inv_lambda2,
                                     bool clamp, double* exponents, double* out) {
  if (!clamp) {
    for (std::size_t j = 0; j < count; ++j) {
      const double dx = xs[j] - xi;
      const double dy = ys[j] - yi;
      out[j] = exp_core((dx * dx + dy * dy) * neg_inv_lambda2);
    }
    return;
  }
  constexpr std::size_t kBlock = 512;
  if (count <= kBlock) {
    clamped_gaussian_row(xs, ys, count, xi, yi, neg_inv_lambda2, exponents, out);
    return;
  }
  for (std::size_t j0 = 0; j0 < count; j0 += kBlock) {
    clamped_gaussian_row(xs + j0, ys + j0, std::min(kBlock, count - j0), xi, yi, neg_inv_lambda2, exponents, out + j0);
  }
}

// Mirrors the upper part of rows ib ... ie-1 into the lower triangle of the rows below: K[j][i] =
// K[i][j] for j > i. Off the diagonal block in 4 x 4 tiles through a local buffer, so that loads
// and stores are contiguous runs of 4 (2-3x faster than column-wise copies, BM_GaussianKernelMatrix).
CMCL_VECTOR_CLONES void mirror_rows(double* data, std::size_t pitch, std::size_t ib, std::size_t ie, std::size_t n) {
  for (std::size_t j = ib + 1; j < ie; ++j) {
    for (std::size_t i = ib; i < j; ++i) data[j * pitch + i] = data[i * pitch + j];
  }
  constexpr std::size_t kTile = 4;
  const std::size_t i_tiled = ib + (ie - ib) / kTile * kTile;
  std::size_t j0 = ie;
  for (; j0 + kTile <= n; j0 += kTile) {
    for (std::size_t i0 = ib; i0 < i_tiled; i0 += kTile) {
      double tile[kTile][kTile];
      for (std::size_t a = 0; a < kTile; ++a) {
        for (std::size_t b = 0; b < kTile; ++b) tile[b][a] = data[(i0 + a) * pitch + j0 + b];
      }
      for (std::size_t b = 0; b < kTile; ++b) {
        for (std::size_t a = 0; a < kTile; ++a) data[(j0 + b) * pitch + i0 + a] = tile[b][a];
      }
    }
    for (std::size_t j = j0; j < j0 + kTile; ++j) {
      for (std::size_t i = i_tiled; i < ie; ++i) data[j * pitch + i] = data[i * pitch + j];
    }
  }
  for (std::size_t j = j0; j < n; ++j) {
    for (std::size_t i = ib; i < ie; ++i) data[j * pitch + i] = data[i * pitch + j];
  }
}

// Sum of v[0 ... n-1] in 8 interleaved lanes (vectorises; a fixed order, the same on every ISA).
CMCL_VECTOR_CLONES double lane_sum(const double* v, std::size_t n) {
  double lanes[8] = {};
  std::size_t j = 0;
  for (; j + 8 <= n; j += 8) {
    for (std::size_t l = 0; l < 8; ++l) lanes[l] += v[j + l];
  }
  double total = ((lanes[0] + lanes[1]) + (lanes[2] + lanes[3])) + ((lanes[4] + lanes[5]) + (lanes[6] + lanes[7]));
  for (; j < n; ++j) total += v[j];
  return total;
}

}  // namespace

void KernelMatrix::resize(std::size_t n) {
  size_ = n;
  // Rows a multiple of 4 kB apart share cache sets, which makes the strided accesses of the mirror
  // thrash; pad such rows by one cache line.
  stride_ = n >= 64 && n % 64 == 0 ? n + 8 : n;
  data_.reserve(n * stride_);
  if (xs_.size() < n) {
    xs_.resize(n);
    ys_.resize(n);
    exponents_.resize(n);
    row_means_.resize(n);
  }
}

void KernelMatrix::assign_gaussian(const PointsRef& points, std::span<const std::size_t> indices, double lambda2) {
  resize(indices.size());
  for (std::size_t k = 0; k < indices.size(); ++k) {
    assert(indices[k] < static_cast<std::size_t>(points.rows()));
    const auto row = static_cast<Eigen::Index>(indices[k]);
    xs_[k] = points(row, 0);
    ys_[k] = points(row, 1);
  }
  fill_gaussian(lambda2);
}

void KernelMatrix::assign_gaussian(const PointsRef& points, double lambda2) {
  resize(static_cast<std::size_t>(points.rows()));
  for (std::size_t k = 0; k < size_; ++k) {
    xs_[k] = points(static_cast<Eigen::Index>(k), 0);
    ys_[k] = points(static_cast<Eigen::Index>(k), 1);
  }
  fill_gaussian(lambda2);
}

void KernelMatrix::fill_gaussian(double lambda2) {
  assert(lambda2 > 0.0);
  const std::size_t n = size_;
  const std::size_t pitch = stride_;
  const double neg_inv_lambda2 = -1.0 / lambda2;
  double* data = data_.data();
  double* means = row_means_.data();
  std::fill(means, means + n, 0.0);
  const bool clamp = !exponents_stay_above_min(xs_.data(), ys_.data(), n, neg_inv_lambda2);
  // Blocks of rows, so that each block is still in cache for its mirror.
  constexpr std::size_t kBlock = 32;
  for (std::size_t ib = 0; ib < n; ib += kBlock) {
    const std::size_t ie = std::min(ib + kBlock, n);
    for (std::size_t i = ib; i < ie; ++i) {
      // Upper triangle (one exp per pair) and the diagonal exp(0) = 1.
      double* row = data + i * pitch;
      row[i] = 1.0;
      gaussian_row(xs_.data() + i + 1, ys_.data() + i + 1, n - i - 1, xs_[i], ys_[i], neg_inv_lambda2, clamp, exponents_.data(),
                   row + i + 1);
      // Row sums while the row is in cache: K[i][j >= i] for row i, K[j][i] = K[i][j] for rows j > i.
      means[i] += lane_sum(row + i, n - i);
      accumulate(means + i + 1, row + i + 1, n - i - 1);
    }
    mirror_rows(data, pitch, ib, ie, n);
  }
  const double n_d = static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) means[i] /= n_d;
}

void KernelMatrix::assign(const Eigen::Ref<const Eigen::MatrixXd>& values) {
  assert(values.rows() == values.cols());
  resize(static_cast<std::size_t>(values.rows()));
  std::fill(row_means_.begin(), row_means_.begin() + static_cast<std::ptrdiff_t>(size_), 0.0);
  for (std::size_t i = 0; i < size_; ++i) {
    for (std::size_t j = 0; j < size_; ++j) {
      data_.data()[i * stride_ + j] = values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      row_means_[i] += data_.data()[i * stride_ + j];
    }
  }
  for (std::size_t i = 0; i < size_; ++i) row_means_[i] /= static_cast<double>(size_);
}

std::vector<double> gaussian_kernel_means(const PointsRef& p, const PointsRef& q, double lambda2) {
  assert(lambda2 > 0.0);
  const auto np = static_cast<std::size_t>(p.rows());
  const auto nq = static_cast<std::size_t>(q.rows());
  std::vector<double> means(np, 0.0);
  if (np == 0 || nq == 0) return means;
  std::vector<double> qx(nq), qy(nq), exponents(nq), row(nq);
  bool boxed = true;  // no NaN among the points
  for (std::size_t j = 0; j < nq; ++j) {
    qx[j] = q(static_cast<Eigen::Index>(j), 0);
    qy[j] = q(static_cast<Eigen::Index>(j), 1);
    boxed = boxed && !std::isnan(qx[j]) && !std::isnan(qy[j]);
  }
  // The nearest and farthest corner of q's bounding box bound every squared distance from a point,
  // also after rounding (each step is monotonic). Where even the nearest gives an exponent at or
  // below kMinExponent, every kernel value of the row is 0 and so is its mean; where even the
  // farthest stays above it, the row needs no clamping (exponents_stay_above_min). A NaN among the
  // points has no box: then every row is computed in full.
  const auto [x_min, x_max] = std::minmax_element(qx.begin(), qx.end());
  const auto [y_min, y_max] = std::minmax_element(qy.begin(), qy.end());
  const double neg_inv_lambda2 = -1.0 / lambda2;
  for (std::size_t i = 0; i < np; ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    const double x = p(r, 0), y = p(r, 1);
    const double near_x = x < *x_min ? *x_min - x : (x > *x_max ? x - *x_max : 0.0);
    const double near_y = y < *y_min ? *y_min - y : (y > *y_max ? y - *y_max : 0.0);
    if (boxed && (near_x * near_x + near_y * near_y) * neg_inv_lambda2 <= kMinExponent) continue;
    const double far_x = std::max(x - *x_min, *x_max - x), far_y = std::max(y - *y_min, *y_max - y);
    const bool clamp = !boxed || !((far_x * far_x + far_y * far_y) * neg_inv_lambda2 > kMinExponent);
    gaussian_row(qx.data(), qy.data(), nq, x, y, neg_inv_lambda2, clamp, exponents.data(), row.data());
    means[i] = lane_sum(row.data(), nq) / static_cast<double>(nq);
  }
  return means;
}

double gaussian_kernel_mean(const PointsRef& p, std::span<const double> p_weights, const PointsRef& q, std::span<const double> q_weights,
                            double lambda2) {
  assert(lambda2 > 0.0);
  const auto np = static_cast<std::size_t>(p.rows());
  const auto nq = static_cast<std::size_t>(q.rows());
  assert(p_weights.empty() || p_weights.size() == np);
  assert(q_weights.empty() || q_weights.size() == nq);
  if (np == 0 || nq == 0) return 0.0;
  std::vector<double> qx(nq);
  std::vector<double> qy(nq);
  for (std::size_t j = 0; j < nq; ++j) {
    qx[j] = q(static_cast<Eigen::Index>(j), 0);
    qy[j] = q(static_cast<Eigen::Index>(j), 1);
  }
  std::vector<double> exponents(nq);
  std::vector<double> row(nq);
  const double uniform_p = 1.0 / static_cast<double>(np);
  const double uniform_q = 1.0 / static_cast<double>(nq);
  double total = 0.0;
  for (std::size_t i = 0; i < np; ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    gaussian_row(qx.data(), qy.data(), nq, p(r, 0), p(r, 1), -1.0 / lambda2, true, exponents.data(), row.data());
    double sum = 0.0;
    if (q_weights.empty()) {
      for (std::size_t j = 0; j < nq; ++j) sum += row[j];
      sum *= uniform_q;
    } else {
      for (std::size_t j = 0; j < nq; ++j) sum += q_weights[j] * row[j];
    }
    total += (p_weights.empty() ? uniform_p : p_weights[i]) * sum;
  }
  return total;
}

double gaussian_kernel_self_mean(const PointsRef& p, std::span<const double> weights, double lambda2) {
  assert(lambda2 > 0.0);
  const auto n = static_cast<std::size_t>(p.rows());
  assert(weights.empty() || weights.size() == n);
  if (n == 0) return 0.0;
  std::vector<double> xs(n), ys(n), exponents(n), row(n);
  for (std::size_t j = 0; j < n; ++j) xs[j] = p(static_cast<Eigen::Index>(j), 0), ys[j] = p(static_cast<Eigen::Index>(j), 1);
  const double uniform = 1.0 / static_cast<double>(n);
  const auto w = [&](std::size_t i) { return weights.empty() ? uniform : weights[i]; };
  // The diagonal (k = 1) once, each pair above it twice.
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t rest = n - i - 1;
    gaussian_row(xs.data() + i + 1, ys.data() + i + 1, rest, xs[i], ys[i], -1.0 / lambda2, true, exponents.data(), row.data());
    double sum = 0.0;
    for (std::size_t j = 0; j < rest; ++j) sum += w(i + 1 + j) * row[j];
    total += w(i) * (w(i) + 2.0 * sum);
  }
  return total;
}

double mmd(const PointsRef& p, std::span<const double> p_weights, const PointsRef& q, std::span<const double> q_weights, double lambda2) {
  // §6 MMD^2 = <P, P> + <Q, Q> - 2 <P, Q> in the RKHS, clamped at 0.
  const double pp = gaussian_kernel_mean(p, p_weights, p, p_weights, lambda2);
  const double qq = gaussian_kernel_mean(q, q_weights, q, q_weights, lambda2);
  const double pq = gaussian_kernel_mean(p, p_weights, q, q_weights, lambda2);
  return std::sqrt(std::max(0.0, pp + qq - 2.0 * pq));
}

}  // namespace cmcl::localization
