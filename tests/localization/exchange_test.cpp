// Method-specific behaviour of the exchange; the checks every method shares are in
// exchange_methods_test.cpp.

#include "cmcl/localization/exchange.hpp"
#include "cmcl/localization/estimate.hpp"
#include "cmcl/localization/exchange_codec.hpp"

#include <gtest/gtest.h>

#include "particle_fixtures.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace cmcl::localization {
namespace {

using testing::observer_set;
using testing::receiver_set;

TEST(Exchange, HypothesesFollowTheDetectionTransform) {
  ParticleSet p(1);
  p.set(0, {1.0, 2.0, std::numbers::pi / 2});
  const auto h = detection_hypotheses(p, 2.0, -std::numbers::pi / 2);  // straight along +x
  EXPECT_NEAR(h[0].x(), 3.0, 1e-12);
  EXPECT_NEAR(h[0].y(), 2.0, 1e-12);
}

TEST(Exchange, ProrokSplitsTheLargestSingleAxisVarianceAtTheMean) {
  // Points spread along x from -5 to 5 and tightly in y: the first split is x at 0.
  ParticleSet p(100);
  for (std::size_t i = 0; i < 100; ++i) p.set(i, {-4.95 + 0.1 * static_cast<double>(i), 0.001 * static_cast<double>(i % 3), 0.0});
  const auto h = detection_hypotheses(p, 1.0, 0.0);
  const auto two = prorok_clusters(p, h, 2, 0.01, 0.001);
  ASSERT_EQ(two.clusters.size(), 2u);
  EXPECT_NEAR(two.clusters[0].centroid.x(), -2.5, 1e-4);
  EXPECT_NEAR(two.clusters[1].centroid.x(), 2.5, 1e-4);
  EXPECT_NEAR(two.clusters[0].weight, 0.5, 1e-6);
  // Seen from the centroid (heading 0), the hypotheses lie 1 m ahead on average: range ~ 1 + spread.
  EXPECT_NEAR(two.clusters[0].mean.y(), 0.0, 0.05);
}

TEST(Exchange, KMeansFindsBlobs) {
  std::vector<Eigen::Vector2d> pts;
  Rng rng(7);
  const Eigen::Vector2d centres[4] = {{0, 3}, {3, 0}, {0, -3}, {-3, 0}};
  for (int i = 0; i < 800; ++i) pts.push_back(centres[i % 4] + 0.2 * Eigen::Vector2d(rng.normal(), rng.normal()));
  const auto clusters = kmeans_clusters(pts, 4, 5, rng).clusters;
  ASSERT_EQ(clusters.size(), 4u);
  for (const auto& c : centres) {
    double best = 1e9;
    for (const auto& k : clusters) best = std::min(best, (k.mean_m.cast<double>() - c).norm());
    EXPECT_LT(best, 0.1);
  }
  // Identical points: one cluster, no NaN.
  const std::vector<Eigen::Vector2d> same(50, Eigen::Vector2d(1, 1));
  const auto one = kmeans_clusters(same, 8, 5, rng).clusters;
  ASSERT_EQ(one.size(), 1u);
  EXPECT_FLOAT_EQ(one[0].weight, 1.0f);

  const ParticleSet a = observer_set(2000, 8);
  Rng r2(10);
  const auto msg = compress_belief(MethodId::of<KMeans>(), a, 2.0, 0.1, 0, 1, 0.0, {}, r2);
  EXPECT_EQ(msg.size(), 8u);
}

TEST(Exchange, GaussianMixtureRecoversBlobsAndTheirCovariances) {
  // Four anisotropic blobs of different weights: EM with K = 4 finds each mean, covariance, weight.
  Rng rng(31);
  const Eigen::Vector2d centres[4] = {{0, 3}, {3, 0}, {0, -3}, {-3, 0}};
  const double share[4] = {0.4, 0.3, 0.2, 0.1};
  std::vector<Eigen::Vector2d> pts;
  for (int b = 0; b < 4; ++b) {
    for (int i = 0; i < static_cast<int>(4000 * share[b]); ++i)
      pts.push_back(centres[b] + Eigen::Vector2d(0.3 * rng.normal(), 0.1 * rng.normal()));
  }
  const std::vector<double> counts(pts.size(), 1.0);
  Gmm::Config config;
  config.k = 4;
  const auto fit = fit_gaussian_mixture(pts, counts, config, rng).clusters;
  ASSERT_EQ(fit.size(), 4u);
  for (int b = 0; b < 4; ++b) {
    const GaussianCluster* nearest = &fit[0];
    for (const auto& c : fit) {
      if ((c.mean_m.cast<double>() - centres[b]).norm() < (nearest->mean_m.cast<double>() - centres[b]).norm()) nearest = &c;
    }
    EXPECT_LT((nearest->mean_m.cast<double>() - centres[b]).norm(), 0.05) << b;
    EXPECT_NEAR(nearest->weight, share[b], 0.01) << b;
    EXPECT_NEAR(nearest->covariance_m2.x(), 0.09 + 1e-4, 0.015) << b;
    EXPECT_NEAR(nearest->covariance_m2.z(), 0.01 + 1e-4, 0.003) << b;
    EXPECT_NEAR(nearest->covariance_m2.y(), 0.0, 0.005) << b;
  }
}

TEST(Exchange, GaussianMixtureOfOnePointKeepsTheFloor) {
  // A belief collapsed to one particle: one component, covariance the floor, no NaN.
  ParticleSet a(500);
  for (std::size_t i = 0; i < a.size(); ++i) a.set(i, {1.0, 2.0, 0.5});
  Rng rng(32);
  const auto msg = compress_belief(MethodId::of<Gmm>(), a, 2.0, 0.0, 0, 1, 0.0, {}, rng);
  const auto& c = std::get<MethodPayload<Gmm>>(msg.payload).value.clusters;
  ASSERT_EQ(c.size(), 1u);
  EXPECT_FLOAT_EQ(c[0].weight, 1.0f);
  EXPECT_FLOAT_EQ(c[0].covariance_m2.x(), 1e-4f);
  EXPECT_FLOAT_EQ(c[0].covariance_m2.z(), 1e-4f);
  EXPECT_FLOAT_EQ(c[0].covariance_m2.y(), 0.0f);
}

TEST(Exchange, DensityTreeIsANormalisedPartition) {
  Rng rng(11);
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 5000; ++i)
    pts.push_back(i % 2 ? Eigen::Vector2d(rng.normal(), rng.normal()) : Eigen::Vector2d(rng.uniform(3, 6), rng.uniform(-1, 1)));
  const auto tree = build_density_tree(pts, 20, 50);
  ASSERT_LE(tree.leaves.size(), 20u);
  EXPECT_GE(tree.leaves.size(), 10u);
  double mass = 0.0;
  for (const auto& l : tree.leaves) {
    const double v = double(l.max_m.x() - l.min_m.x()) * (l.max_m.y() - l.min_m.y());
    mass += l.density * v;
    // Brute force: the leaf's density is its share of the points over its volume, >= 50 points.
    int inside = 0;
    for (const auto& p : pts) inside += p.x() >= l.min_m.x() && p.x() < l.max_m.x() && p.y() >= l.min_m.y() && p.y() < l.max_m.y();
    EXPECT_GE(inside, 45);  // float box edges may move a boundary point or two
    EXPECT_NEAR(l.density, inside / (5000.0 * v), 0.02 * l.density + 1e-6);
  }
  EXPECT_NEAR(mass, 1.0, 1e-3);
  // The density at a point is that of its leaf, 0 outside the root box.
  EXPECT_GT(tree_density(tree, {0.0, 0.0}), tree_density(tree, {2.0, 3.0}));
  EXPECT_EQ(tree_density(tree, {100.0, 0.0}), 0.0);
}

/// The density tree as the method states it, in the plainest form: each axis's order by a stable
/// sort, every split between distinct values scored one by one, best-first growth.
DetPayload plain_density_tree(const std::vector<Eigen::Vector2d>& pts, int max_leaves, int min_leaf) {
  struct Leaf {
    Eigen::Vector2d lo, hi;
    std::vector<std::size_t> members;
    double gain = 0.0, at = 0.0;
    int axis = -1;
  };
  const auto score = [&](Leaf& leaf) {
    leaf.gain = 0.0, leaf.axis = -1;
    const std::size_t n = leaf.members.size();
    if (n < static_cast<std::size_t>(2 * min_leaf)) return;
    const double v = (leaf.hi.x() - leaf.lo.x()) * (leaf.hi.y() - leaf.lo.y());
    for (int axis = 0; axis < 2; ++axis) {
      std::vector<std::size_t> order = leaf.members;
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return pts[a][axis] < pts[b][axis]; });
      for (std::size_t left = static_cast<std::size_t>(min_leaf); left + static_cast<std::size_t>(min_leaf) <= n; ++left) {
        const double a = pts[order[left - 1]][axis], b = pts[order[left]][axis];
        if (a == b) continue;
        const double at = 0.5 * (a + b), lo = leaf.lo[axis], hi = leaf.hi[axis];
        const double vl = v * (at - lo) / (hi - lo), vr = v * (hi - at) / (hi - lo);
        const double nl = static_cast<double>(left), nr = static_cast<double>(n - left);
        const double gain = nl * nl / vl + nr * nr / vr - static_cast<double>(n) * static_cast<double>(n) / v;
        if (gain > leaf.gain) leaf.gain = gain, leaf.axis = axis, leaf.at = at;
      }
    }
  };
  Leaf root{pts[0], pts[0], {}};
  for (std::size_t i = 0; i < pts.size(); ++i) {
    root.lo = root.lo.cwiseMin(pts[i]), root.hi = root.hi.cwiseMax(pts[i]);
    root.members.push_back(i);
  }
  for (int axis = 0; axis < 2; ++axis) {
    if (root.hi[axis] - root.lo[axis] < 1e-3) {
      const double c = 0.5 * (root.hi[axis] + root.lo[axis]);
      root.lo[axis] = c - 0.5e-3, root.hi[axis] = c + 0.5e-3;
    }
  }
  score(root);
  std::vector<Leaf> leaves{root};
  while (static_cast<int>(leaves.size()) < max_leaves) {
    std::size_t best = leaves.size();
    for (std::size_t i = 0; i < leaves.size(); ++i)
      if (leaves[i].axis >= 0 && (best == leaves.size() || leaves[i].gain > leaves[best].gain)) best = i;
    if (best == leaves.size()) break;
    const Leaf parent = leaves[best];
    Leaf left{parent.lo, parent.hi, {}}, right{parent.lo, parent.hi, {}};
    left.hi[parent.axis] = right.lo[parent.axis] = parent.at;
    for (std::size_t m : parent.members) (pts[m][parent.axis] < parent.at ? left : right).members.push_back(m);
    score(left);
    score(right);
    leaves[best] = left;
    leaves.insert(leaves.begin() + static_cast<std::ptrdiff_t>(best) + 1, right);
  }
  DetPayload out;
  for (const Leaf& l : leaves) {
    const double v = (l.hi.x() - l.lo.x()) * (l.hi.y() - l.lo.y());
    out.leaves.push_back({l.lo.cast<float>(), l.hi.cast<float>(),
                          static_cast<float>(static_cast<double>(l.members.size()) / (static_cast<double>(pts.size()) * v))});
  }
  return out;
}

TEST(Exchange, DensityTreeEqualsThePlainAlgorithm) {
  // Negative coordinates, zeros of both signs, values repeated by rounding to 1 cm and by
  // resampling: the tree's sort and vectorised split scan must give the plain version's leaves.
  Rng rng(17);
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<Eigen::Vector2d> pts;
    const int n = 300 + 700 * trial;
    for (int i = 0; i < n; ++i) {
      Eigen::Vector2d p =
          i % 3 ? Eigen::Vector2d(rng.normal(-2.0, 1.0), rng.normal(0.0, 0.5)) : Eigen::Vector2d(rng.uniform(-1, 4), rng.uniform(-3, 0));
      if (trial % 2) p = (100.0 * p).array().round() / 100.0;
      if (i % 50 == 0) p.x() = i % 100 ? 0.0 : -0.0;
      pts.push_back(p);
    }
    if (trial >= 4) {
      const auto source = pts;
      for (auto& p : pts) p = source[rng.uniform_index(source.size() / 4)];
    }
    for (const int leaves : {5, 20, 64}) {
      const DetPayload expected = plain_density_tree(pts, leaves, 20), got = build_density_tree(pts, leaves, 20);
      ASSERT_EQ(got.leaves.size(), expected.leaves.size()) << trial << " " << leaves;
      for (std::size_t i = 0; i < got.leaves.size(); ++i) {
        EXPECT_EQ(got.leaves[i].min_m, expected.leaves[i].min_m);
        EXPECT_EQ(got.leaves[i].max_m, expected.leaves[i].max_m);
        EXPECT_EQ(got.leaves[i].density, expected.leaves[i].density);
      }
    }
  }
}

/// k-means++ and Lloyd's iterations in their plainest form: point by point, sums in order.
std::vector<Eigen::Vector2d> plain_kmeans_plus_plus(const std::vector<Eigen::Vector2d>& points, int k, Rng& rng) {
  const std::size_t n = points.size();
  std::vector<Eigen::Vector2d> centres{points[rng.uniform_index(n)]};
  std::vector<double> d2(n, std::numeric_limits<double>::infinity());
  while (static_cast<int>(centres.size()) < k) {
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      d2[i] = std::min(d2[i], (points[i] - centres.back()).squaredNorm());
      total += d2[i];
    }
    if (!(total > 0.0)) break;
    double u = rng.uniform01() * total;
    std::size_t pick = n - 1;
    for (std::size_t i = 0; i < n; ++i) {
      if (u < d2[i]) {
        pick = i;
        break;
      }
      u -= d2[i];
    }
    centres.push_back(points[pick]);
  }
  return centres;
}

GaussianMixturePayload plain_kmeans(const std::vector<Eigen::Vector2d>& points, int k, int iterations, Rng& rng) {
  std::vector<Eigen::Vector2d> centres = plain_kmeans_plus_plus(points, k, rng);
  const std::size_t n = points.size(), kc = centres.size();
  std::vector<std::size_t> label(n);
  std::vector<Eigen::Vector2d> sum;
  std::vector<std::size_t> count;
  for (int it = 0; it <= iterations; ++it) {
    for (std::size_t i = 0; i < n; ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t c = 0; c < kc; ++c) {
        const double d = (points[i] - centres[c]).squaredNorm();
        if (d < best) best = d, label[i] = c;
      }
    }
    sum.assign(kc, Eigen::Vector2d::Zero());
    count.assign(kc, 0);
    for (std::size_t i = 0; i < n; ++i) sum[label[i]] += points[i], ++count[label[i]];
    for (std::size_t c = 0; c < kc; ++c)
      if (count[c]) centres[c] = sum[c] / static_cast<double>(count[c]);
  }
  std::vector<Eigen::Matrix2d> covs(kc, Eigen::Matrix2d::Zero());
  for (std::size_t i = 0; i < n; ++i) covs[label[i]] += (points[i] - centres[label[i]]) * (points[i] - centres[label[i]]).transpose();
  GaussianMixturePayload out;
  for (std::size_t c = 0; c < kc; ++c) {
    if (count[c] == 0) continue;
    const Eigen::Matrix2d cov = covs[c] / static_cast<double>(count[c]);
    out.clusters.push_back({centres[c].cast<float>(),
                            Eigen::Vector3f(static_cast<float>(cov(0, 0)), static_cast<float>(cov(0, 1)), static_cast<float>(cov(1, 1))),
                            static_cast<float>(static_cast<double>(count[c]) / static_cast<double>(n))});
  }
  return out;
}

TEST(Exchange, KMeansEqualsThePlainAlgorithm) {
  // Blobs, resampled copies side by side, 1 cm rounding, zeros of both signs, fewer distinct
  // points than clusters; the draws' bound widened so that many are made point by point too.
  Rng rng(23);
  for (int trial = 0; trial < 8; ++trial) {
    std::vector<Eigen::Vector2d> pts;
    const int n = trial == 7 ? 40 : 500 + 1300 * trial;
    for (int i = 0; i < n; ++i) {
      const double mode = static_cast<double>(i % 5);
      Eigen::Vector2d p(rng.normal(3.0 * mode - 6.0, 0.4), rng.normal(mode, 0.3));
      if (trial % 2) p = (100.0 * p).array().round() / 100.0;
      if (i % 60 == 0) p.x() = i % 120 ? 0.0 : -0.0;
      pts.push_back(p);
    }
    if (trial >= 3) {  // copies side by side, as low-variance resampling leaves them
      const auto source = pts;
      std::size_t j = 0;
      for (auto& p : pts) {
        p = source[j];
        j = (j + (rng.uniform01() < 0.3)) % (trial == 7 ? 5 : source.size());
      }
    }
    for (const double scale : {1.0, 1e4, 1e6, 1e9}) {
      for (const int k : {8, 64}) {
        Rng a(100 + trial), b(100 + trial);
        const auto expected = plain_kmeans_plus_plus(pts, k, a), got = kmeans_plus_plus(pts, k, b, scale);
        ASSERT_EQ(got, expected) << trial << " " << scale << " " << k;
        EXPECT_EQ(a(), b());  // the same draws
      }
    }
    for (const int k : {8, 64}) {
      Rng a(200 + trial), b(200 + trial);
      const auto expected = plain_kmeans(pts, k, 5, a).clusters, got = kmeans_clusters(pts, k, 5, b).clusters;
      ASSERT_EQ(got.size(), expected.size()) << trial << " " << k;
      for (std::size_t c = 0; c < got.size(); ++c) {
        EXPECT_EQ(got[c].mean_m, expected[c].mean_m);
        EXPECT_EQ(got[c].covariance_m2, expected[c].covariance_m2);
        EXPECT_EQ(got[c].weight, expected[c].weight);
      }
    }
  }
}

/// Prorok et al.'s clusters in their plainest form: index lists, one axis's statistics at a time,
/// every transcendental called for every particle.
ProrokPayload plain_prorok(const ParticleSet& p, const std::vector<Eigen::Vector2d>& h, int k, double range_var, double bearing_var) {
  std::vector<std::vector<std::size_t>> clusters(1);
  for (std::size_t i = 0; i < p.size(); ++i) clusters[0].push_back(i);
  const auto axis_stats = [&](const std::vector<std::size_t>& c, int axis) {
    const auto& v = axis == 0 ? p.x : p.y;
    double w = 0, m = 0, var = 0;
    for (std::size_t i : c) w += p.weight[i], m += p.weight[i] * v[i];
    if (!(w > 0.0)) return std::pair{0.0, 0.0};
    m /= w;
    for (std::size_t i : c) var += p.weight[i] * (v[i] - m) * (v[i] - m);
    return std::pair{m, var / w};
  };
  while (static_cast<int>(clusters.size()) < k) {
    double best_var = 0.0, best_mean = 0.0;
    std::size_t best = clusters.size();
    int best_axis = 0;
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      for (int axis = 0; axis < 2; ++axis) {
        const auto [mean, var] = axis_stats(clusters[c], axis);
        if (var > best_var) best_var = var, best = c, best_axis = axis, best_mean = mean;
      }
    }
    if (best == clusters.size()) break;
    std::vector<std::size_t> left, right;
    for (std::size_t i : clusters[best]) ((best_axis == 0 ? p.x : p.y)[i] < best_mean ? left : right).push_back(i);
    if (left.empty() || right.empty()) break;
    clusters[best] = left;
    clusters.insert(clusters.begin() + static_cast<std::ptrdiff_t>(best) + 1, right);
  }
  ProrokPayload out;
  double total = 0.0;
  for (double w : p.weight) total += w;
  for (const auto& c : clusters) {
    double w = 0, x = 0, y = 0, sc = 0, ss = 0;
    for (std::size_t i : c) {
      w += p.weight[i], x += p.weight[i] * p.x[i], y += p.weight[i] * p.y[i];
      sc += p.weight[i] * std::cos(p.theta[i]), ss += p.weight[i] * std::sin(p.theta[i]);
    }
    if (!(w > 0.0)) continue;
    ProrokCluster pc;
    pc.centroid = Eigen::Vector3f(static_cast<float>(x / w), static_cast<float>(y / w), static_cast<float>(std::atan2(ss, sc)));
    pc.weight = static_cast<float>(w / total);
    std::vector<Eigen::Vector2d> polar;
    double mr = 0, mbc = 0, mbs = 0, vr = 0, vb = 0;
    for (std::size_t i : c) {
      polar.push_back(polar_from(pc.centroid, h[i]));
      mr += p.weight[i] * polar.back().x(), mbc += p.weight[i] * std::cos(polar.back().y()),
          mbs += p.weight[i] * std::sin(polar.back().y());
    }
    mr /= w;
    const double mb = std::atan2(mbs, mbc);
    for (std::size_t j = 0; j < c.size(); ++j) {
      const double db = wrap_angle(polar[j].y() - mb);
      vr += p.weight[c[j]] * (polar[j].x() - mr) * (polar[j].x() - mr), vb += p.weight[c[j]] * db * db;
    }
    pc.mean = Eigen::Vector2f(static_cast<float>(mr), static_cast<float>(mb));
    pc.variance = Eigen::Vector2f(static_cast<float>(vr / w + range_var), static_cast<float>(vb / w + bearing_var));
    out.clusters.push_back(pc);
  }
  return out;
}

TEST(Exchange, ProrokEqualsThePlainAlgorithm) {
  // Observer sets with unequal weights, resampled as the exchange does (copies side by side), and
  // rounded so that coordinates repeat across particles that are not copies.
  for (int trial = 0; trial < 4; ++trial) {
    ParticleSet p = observer_set(1500 + 2500 * static_cast<std::size_t>(trial), static_cast<std::uint64_t>(40 + trial));
    if (trial % 2) {
      for (std::size_t i = 0; i < p.size(); ++i) p.x[i] = std::round(100.0 * p.x[i]) / 100.0;
    }
    Rng rng(static_cast<std::uint64_t>(60 + trial));
    for (double& w : p.weight) w = 0.1 + rng.uniform01();
    p.normalize();
    ParticleSet scratch;
    if (trial >= 1) low_variance_resample(p, rng, scratch);
    const auto h = detection_hypotheses(p, 1.7, 0.3);
    for (const int k : {1, 8, 64}) {
      const auto expected = plain_prorok(p, h, k, 0.01, 0.002).clusters, got = prorok_clusters(p, h, k, 0.01, 0.002).clusters;
      ASSERT_EQ(got.size(), expected.size()) << trial << " " << k;
      for (std::size_t c = 0; c < got.size(); ++c) {
        EXPECT_EQ(got[c].centroid, expected[c].centroid);
        EXPECT_EQ(got[c].weight, expected[c].weight);
        EXPECT_EQ(got[c].mean, expected[c].mean);
        EXPECT_EQ(got[c].variance, expected[c].variance);
      }
    }
  }
}

TEST(Exchange, FuseReweightsResamplesAndReciprocalSamples) {
  const ParticleSet a = observer_set(4000, 12);
  const ExchangeConfig config;
  Rng rng(13);
  const auto msg = compress_belief(MethodId::of<Thinning>(), a, 2.0, 0.0, 0, 1, 0.0, config, rng);
  // A receiver filter spread uniformly: after fusion most particles sit near the hypotheses.
  GridGeometry g{200, 200, 0.05, {-5, -5}};
  LocalizationMap map(g, std::vector<float>(40000, 1.0f), std::vector<std::uint8_t>(40000, 1));
  FilterConfig fc;
  fc.particles = 20000;
  ParticleFilter filter(map, fc, Rng(14));
  filter.init_global();
  fuse_belief(msg, filter, config);
  const auto& p = filter.particles();
  for (double w : p.weight) ASSERT_DOUBLE_EQ(w, 1.0 / 20000);
  const auto f = message_likelihood(msg, p, config);
  double max_f = 0;
  for (double v : f) max_f = std::max(max_f, v);
  int near = 0;
  for (double v : f) near += v > 1e-3 * max_f;
  EXPECT_GT(near, 19000);
}

/// A filter on an open 10 m x 10 m map.
ParticleFilter open_filter(int particles, std::uint64_t seed) {
  static const LocalizationMap map(GridGeometry{100, 100, 0.1, {-5, -5}}, std::vector<float>(10000, 1.0f),
                                   std::vector<std::uint8_t>(10000, 1));
  FilterConfig fc;
  fc.particles = particles;
  return ParticleFilter(map, fc, Rng(seed));
}

ExchangeMessage points_message(std::vector<Eigen::Vector2f> points) {
  ExchangeMessage msg;
  msg.range_m = 2.0f;
  msg.payload = MethodPayload<Thinning>{{std::move(points)}};
  return msg;
}

TEST(FusionRules, TemperedWithBetaOneIsTheProduct) {
  ParticleFilter product = open_filter(5000, 31);
  product.init_global();
  ParticleFilter tempered = product;
  const auto msg = points_message({{1.0f, 1.0f}, {1.2f, 0.8f}});
  ExchangeConfig config;
  ASSERT_TRUE(fuse_belief(msg, product, config));
  config.fusion = FusionRule::kTempered;
  config.fusion_beta = 1.0;
  ASSERT_TRUE(fuse_belief(msg, tempered, config));
  EXPECT_EQ(product.particles().x, tempered.particles().x);
  EXPECT_EQ(product.particles().weight, tempered.particles().weight);
}

TEST(FusionRules, TemperingFlattensTheFactor) {
  // Reweighting by p^beta: with beta = 0.5 the resampled set is wider than with the product.
  const auto spread_after = [](FusionRule rule, double beta) {
    ParticleFilter f = open_filter(20000, 33);
    f.init_global();
    ExchangeConfig config;
    config.fusion = rule, config.fusion_beta = beta, config.reciprocal_alpha = 0.0;
    fuse_belief(points_message({{0.0f, 0.0f}}), f, config);
    return belief_shape(f.particles()).spread_m;
  };
  EXPECT_GT(spread_after(FusionRule::kTempered, 0.5), 1.3 * spread_after(FusionRule::kProduct, 1.0));
}

TEST(FusionRules, ProposalOnlyReplacesAlphaOfTheParticlesAndReweightsNone) {
  ParticleFilter f = open_filter(50000, 35);
  f.init_global();
  const ParticleSet before = f.particles();
  ExchangeConfig config;
  config.fusion = FusionRule::kProposalOnly;
  ASSERT_TRUE(fuse_belief(points_message({{100.0f, 100.0f}}), f, config));
  int replaced = 0, kept = 0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    if (f.particles().x[i] > 50.0) {
      ++replaced;
    } else {
      kept += f.particles().x[i] == before.x[i] && f.particles().y[i] == before.y[i];
    }
    ASSERT_NEAR(f.particles().weight[i], 1.0 / 50000, 1e-15);
  }
  EXPECT_EQ(replaced + kept, 50000);
  EXPECT_NEAR(replaced / 50000.0, 0.06, 4 * std::sqrt(0.06 * 0.94 / 50000));
}

TEST(FusionRules, GatedSkipsOnlyWhatAConfidentReceiverFindsImplausible) {
  ExchangeConfig config;
  config.fusion = FusionRule::kGated;
  ParticleFilter confident = open_filter(5000, 37);
  confident.init_tracking({0, 0, 0}, {0.1, 0.1, 0.05});
  const ParticleSet before = confident.particles();
  // 3 m away with sigma(2 m) about 0.12 m: far beyond the 99 % ellipse.
  EXPECT_FALSE(fuse_belief(points_message({{3.0f, 0.0f}}), confident, config));
  EXPECT_EQ(confident.particles().x, before.x);
  // A message that agrees with it, or one of whose modes does, is fused.
  EXPECT_TRUE(fuse_belief(points_message({{0.1f, 0.0f}}), confident, config));
  EXPECT_TRUE(fuse_belief(points_message({{3.0f, 0.0f}, {0.05f, 0.0f}}), confident, config));
  // An unsure receiver fuses whatever it gets.
  ParticleFilter unsure = open_filter(5000, 39);
  unsure.init_global();
  EXPECT_TRUE(fuse_belief(points_message({{3.0f, 0.0f}}), unsure, config));
}

TEST(Exchange, ReciprocalFractionIsAlpha) {
  const ExchangeConfig config;
  ExchangeMessage msg;
  msg.range_m = 1.0f;
  msg.payload = MethodPayload<Thinning>{{{Eigen::Vector2f(100.0f, 100.0f)}}};  // far from everything: a replaced particle is obvious
  GridGeometry g{10, 10, 1.0, {0, 0}};
  LocalizationMap map(g, std::vector<float>(100, 1.0f), std::vector<std::uint8_t>(100, 1));
  FilterConfig fc;
  fc.particles = 50000;
  ParticleFilter filter(map, fc, Rng(15));
  filter.init_global();
  fuse_belief(msg, filter, config);
  int replaced = 0;
  for (double x : filter.particles().x) replaced += x > 50.0;
  EXPECT_NEAR(replaced / 50000.0, 0.06, 4 * std::sqrt(0.06 * 0.94 / 50000));
}

TEST(Exchange, AReplyPlacesTheObserverWhereItSeesTheSender) {
  // B is sure it stands at (2, 1). A, unsure, detected B 3 m ahead and 0.5 rad to its left.
  ParticleSet b(2000);
  Rng draw(31);
  for (std::size_t i = 0; i < b.size(); ++i) b.set(i, {2.0 + 0.05 * draw.normal(), 1.0 + 0.05 * draw.normal(), draw.uniform(-3.0, 3.0)});
  b.normalize();
  const double r = 3.0, phi = 0.5;
  ExchangeConfig config;
  Rng rng(32);
  const auto reply = compress_reply(MethodId::of<Thinning>(), b, r, phi, 1, 0, 0.0, config, rng);
  EXPECT_TRUE(reply.reply);
  EXPECT_TRUE(decode_message(encode_message(reply)).reply);
  EXPECT_FALSE(decode_message(encode_message(compress_belief(MethodId::of<Thinning>(), b, r, phi, 1, 0, 0.0, config, rng))).reply);
  EXPECT_THROW(compress_reply(MethodId::of<Prorok>(), b, r, phi, 1, 0, 0.0, config, rng), std::invalid_argument);

  GridGeometry g{200, 200, 0.05, {-5, -5}};
  LocalizationMap map(g, std::vector<float>(40000, 1.0f), std::vector<std::uint8_t>(40000, 1));
  FilterConfig fc;
  fc.particles = 20000;
  const auto sees_b_at = [&](const ParticleSet& p, std::size_t i) {
    return Eigen::Vector2d(p.x[i] + r * std::cos(p.theta[i] + phi), p.y[i] + r * std::sin(p.theta[i] + phi));
  };
  for (const double alpha : {0.0, 1.0}) {
    // Without reciprocal sampling the weights pick A's poses that see B at (2, 1); with every
    // particle replaced, the proposals are such poses by construction.
    config.reciprocal_alpha = alpha;
    ParticleFilter a(map, fc, Rng(33));
    a.init_global();
    fuse_belief(reply, a, config);
    int close = 0;
    for (std::size_t i = 0; i < a.particles().size(); ++i) close += (sees_b_at(a.particles(), i) - Eigen::Vector2d(2, 1)).norm() < 0.6;
    EXPECT_GT(close, 19000) << alpha;
  }
}

TEST(ExchangeCodec, MalformedBytesAreRejected) {
  const ParticleSet a = observer_set(1000, 19);
  Rng rng(20);
  const auto bytes = encode_message(compress_belief(MethodId::of<KMeans>(), a, 2.0, 0.0, 0, 1, 0.0, {}, rng));
  EXPECT_THROW(decode_message(std::span(bytes).first(bytes.size() - 1)), MessageError);
  EXPECT_THROW(decode_message({}), MessageError);
  auto version = bytes;
  version[2] = 2;
  EXPECT_THROW(decode_message(version), MessageError);
  auto corrupt = bytes;
  corrupt[40] ^= 0x10;
  EXPECT_THROW(decode_message(corrupt), MessageError);
}

TEST(ExchangeCodec, RandomAndMutatedBuffersNeverCrash) {
  const ParticleSet a = observer_set(500, 21);
  std::vector<std::vector<std::uint8_t>> valid;
  for (const MethodId m : MethodId::all()) {
    if (m.is_mcl()) continue;
    Rng rng(22);
    valid.push_back(encode_message(compress_belief(m, a, 3.0, 0.2, 0, 1, 0.0, {}, rng)));
  }
  Rng rng(23);
  int rejected = 0, accepted = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    std::vector<std::uint8_t> buffer;
    if (trial % 2 == 0) {
      buffer.resize(rng.uniform_index(600));
      for (auto& b : buffer) b = static_cast<std::uint8_t>(rng());
      if (trial % 4 == 0 && buffer.size() >= 3) buffer[0] = 'C', buffer[1] = 'X', buffer[2] = 1;
    } else {
      buffer = valid[rng.uniform_index(valid.size())];
      const auto edits = 1 + rng.uniform_index(4);
      for (std::uint64_t e = 0; e < edits; ++e) {
        switch (rng.uniform_index(3)) {
          case 0: buffer[rng.uniform_index(buffer.size())] ^= static_cast<std::uint8_t>(1u << rng.uniform_index(8)); break;
          case 1: buffer.resize(rng.uniform_index(buffer.size() + 1)); break;
          default: buffer.push_back(static_cast<std::uint8_t>(rng())); break;
        }
        if (buffer.empty()) break;
      }
    }
    try {
      decode_message(buffer);
      ++accepted;
    } catch (const MessageError&) {
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 9900);  // with a CRC-32 a mutated buffer passes only by chance
  EXPECT_EQ(accepted + rejected, 10000);
}

}  // namespace
}  // namespace cmcl::localization
