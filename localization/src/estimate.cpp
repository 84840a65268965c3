#include "cmcl/localization/estimate.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>
#include <unordered_map>

namespace cmcl::localization {

PoseEstimate weighted_mean(const ParticleSet& p) {
  PoseEstimate e;
  double sw = 0, sx = 0, sy = 0, sc = 0, ss = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double w = p.weight[i];
    sw += w;
    sx += w * p.x[i];
    sy += w * p.y[i];
    sc += w * std::cos(p.theta[i]);
    ss += w * std::sin(p.theta[i]);
  }
  if (!(sw > 0.0)) return e;
  const double mx = sx / sw, my = sy / sw;
  e.pose = {mx, my, std::atan2(ss, sc)};
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d d(p.x[i] - mx, p.y[i] - my);
    e.covariance_xy += p.weight[i] * d * d.transpose();
  }
  e.covariance_xy /= sw;
  e.circular_variance = 1.0 - std::hypot(sc, ss) / sw;
  return e;
}

Pose2 mode_estimate(const ParticleSet& p, double bin_m) {
  if (p.size() == 0) return {};
  const auto key = [](long long i, long long j) { return (i << 32) ^ (j & 0xFFFFFFFF); };
  std::unordered_map<long long, double> bins;
  std::vector<std::pair<long long, long long>> cell(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    cell[k] = {static_cast<long long>(std::floor(p.x[k] / bin_m)), static_cast<long long>(std::floor(p.y[k] / bin_m))};
    bins[key(cell[k].first, cell[k].second)] += p.weight[k];
  }
  // Heaviest 3 x 3 block, scanning particles' cells in order so ties resolve deterministically.
  double best = -1.0;
  std::pair<long long, long long> centre{0, 0};
  for (const auto& [i, j] : cell) {
    double total = 0.0;
    for (long long di = -1; di <= 1; ++di) {
      for (long long dj = -1; dj <= 1; ++dj) {
        const auto it = bins.find(key(i + di, j + dj));
        if (it != bins.end()) total += it->second;
      }
    }
    if (total > best) {
      best = total;
      centre = {i, j};
    }
  }
  ParticleSet cluster;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (std::abs(cell[k].first - centre.first) <= 1 && std::abs(cell[k].second - centre.second) <= 1) {
      cluster.x.push_back(p.x[k]);
      cluster.y.push_back(p.y[k]);
      cluster.theta.push_back(p.theta[k]);
      cluster.weight.push_back(p.weight[k]);
    }
  }
  return weighted_mean(cluster).pose;
}

BeliefShape belief_shape(const ParticleSet& p, double bin_m) {
  BeliefShape shape;
  double total = 0.0, sum2 = 0.0;
  for (const double w : p.weight) total += w, sum2 += w * w;
  if (!(total > 0.0)) return shape;
  shape.n_eff = total * total / sum2;
  const PoseEstimate mean = weighted_mean(p);
  shape.spread_m = std::sqrt(std::max(0.0, mean.covariance_xy.trace()));
  // Bins holding at least 0.1 % of the weight, then their 8-connected clusters (a flood fill).
  std::map<std::pair<long long, long long>, double> bins;
  for (std::size_t k = 0; k < p.size(); ++k) {
    bins[{static_cast<long long>(std::floor(p.x[k] / bin_m)), static_cast<long long>(std::floor(p.y[k] / bin_m))}] += p.weight[k];
  }
  std::map<std::pair<long long, long long>, bool> seen;
  for (const auto& [cell, w] : bins) {
    if (w >= 1e-3 * total) seen[cell] = false;
  }
  for (auto& [start, visited] : seen) {
    if (visited) continue;
    visited = true;
    double cluster = 0.0;
    std::vector<std::pair<long long, long long>> stack{start};
    while (!stack.empty()) {
      const auto [i, j] = stack.back();
      stack.pop_back();
      cluster += bins[{i, j}];
      for (long long di = -1; di <= 1; ++di) {
        for (long long dj = -1; dj <= 1; ++dj) {
          const auto next = seen.find({i + di, j + dj});
          if (next == seen.end() || next->second) continue;
          next->second = true;
          stack.push_back(next->first);
        }
      }
    }
    if (cluster >= 0.05 * total) ++shape.modes;
  }
  return shape;
}

}  // namespace cmcl::localization
