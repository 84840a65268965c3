// The original implementation's behaviours in the exchange (docs/original.md): each switch does
// what the authors' code does, and nothing when it is off.

#include "cmcl/localization/exchange.hpp"
#include "cmcl/localization/exchange_codec.hpp"

#include <gtest/gtest.h>

#include "particle_fixtures.hpp"

#include <cmath>

namespace cmcl::localization {
namespace {

/// A filter over an open 10 x 10 m square, its particles uniform.
struct OpenSquare {
  GridGeometry grid{200, 200, 0.05, {-5, -5}};
  LocalizationMap map{grid, std::vector<float>(40000, 1.0f), std::vector<std::uint8_t>(40000, 1)};
  ParticleFilter filter(int particles, std::uint64_t seed) {
    FilterConfig fc;
    fc.particles = particles;
    ParticleFilter f(map, fc, Rng(seed));
    f.init_global();
    return f;
  }
};

ExchangeMessage points_message(std::vector<Eigen::Vector2f> points, std::optional<std::array<float, 2>> stale) {
  ExchangeMessage msg;
  msg.range_m = 2.0f;
  msg.stale_variance_m2 = stale;
  msg.payload = MethodPayload<Thinning>{{std::move(points)}};
  return msg;
}

TEST(OriginalPointFusion, AZeroStaleVarianceLeavesTheWeightsAsTheyWere) {
  // exp(-d^2 / 0) is 0 for every particle: every factor is epsilon, so the fusion reweights nothing.
  OpenSquare square;
  ParticleFilter b = square.filter(1000, 3);
  const auto msg = points_message({{1.0f, 1.0f}, {-2.0f, 0.5f}}, std::array<float, 2>{0.0f, 0.0f});
  for (const double f : message_likelihood(msg, b.particles(), ExchangeConfig{})) EXPECT_EQ(f, 0.0);
  // Without it, the same points do reweight.
  const auto plain = message_likelihood(points_message({{1.0f, 1.0f}, {-2.0f, 0.5f}}, std::nullopt), b.particles(), ExchangeConfig{});
  EXPECT_GT(*std::max_element(plain.begin(), plain.end()), 0.0);
}

TEST(OriginalPointFusion, AStaleVarianceIsTheKernelsVarianceWithoutItsNorm) {
  ParticleSet receiver(2);
  receiver.set(0, {1.0, 0.0, 0.0});
  receiver.set(1, {0.0, 2.0, 0.0});
  const auto f = message_likelihood(points_message({{0.0f, 0.0f}}, std::array<float, 2>{0.5f, 7.0f}), receiver, ExchangeConfig{});
  EXPECT_NEAR(f[0], std::exp(-1.0 / (2 * 0.5)), 1e-12);
  EXPECT_NEAR(f[1], std::exp(-4.0 / (2 * 0.5)), 1e-12);
}

TEST(OriginalPointFusion, ReciprocalCopiesTakeTheStaleSpreadOnTheMapAxes) {
  Rng rng(5);
  const ExchangeConfig config;
  // Spread 0: exact copies of the points.
  const auto exact = points_message({{1.5f, -0.5f}}, std::array<float, 2>{0.0f, 0.0f});
  for (int i = 0; i < 100; ++i) EXPECT_EQ(*sample_proposal(exact, config, rng), Eigen::Vector2d(1.5, -0.5));
  // (v_x, v_y) = (2, 0.1): standard deviations sqrt(2 cos 0.1) in x and sqrt(2 sin 0.1) in y.
  const auto spread = points_message({{0.0f, 0.0f}}, std::array<float, 2>{2.0f, 0.1f});
  const int n = 20000;
  double sxx = 0.0, syy = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d p = *sample_proposal(spread, config, rng);
    sxx += p.x() * p.x(), syy += p.y() * p.y();
  }
  EXPECT_NEAR(sxx / n, 2.0 * std::cos(0.1), 4 * 2.0 * std::cos(0.1) * std::sqrt(2.0 / n));
  EXPECT_NEAR(syy / n, 2.0 * std::sin(0.1), 4 * 2.0 * std::sin(0.1) * std::sqrt(2.0 / n));
}

TEST(OriginalPointFusion, TheStaleVarianceTravelsInEightMoreBytes) {
  const auto with = points_message({{1.0f, 2.0f}}, std::array<float, 2>{0.25f, 3.5f});
  const auto without = points_message({{1.0f, 2.0f}}, std::nullopt);
  const auto bytes = encode_message(with);
  EXPECT_EQ(bytes.size(), encode_message(without).size() + 8);
  EXPECT_EQ(decode_message(bytes).stale_variance_m2, with.stale_variance_m2);
  EXPECT_FALSE(decode_message(encode_message(without)).stale_variance_m2);
  // A negative variance is not a variance.
  const auto negative = encode_message(points_message({{1.0f, 2.0f}}, std::array<float, 2>{-1.0f, 0.0f}));
  EXPECT_THROW(decode_message(negative), MessageError);
}

TEST(OriginalPointFusion, TheFilterSendsItsInitialSetsVarianceUntilARedraw) {
  OpenSquare square;
  FilterConfig fc;
  fc.particles = 20000;
  ParticleFilter f(square.map, fc, Rng(8));
  f.init_tracking({1.0, 2.0, 0.0}, {0.3, 0.1, 0.05});
  EXPECT_NEAR(f.stale_variance()[0], 0.09, 0.005);
  EXPECT_NEAR(f.stale_variance()[1], 0.01, 0.0006);
  f.init_global();  // uniform on 10 x 10 m: 100 / 12 per axis
  EXPECT_NEAR(f.stale_variance()[0], 100.0 / 12, 0.3);
  // Motion carries particles off the map: they are redrawn, and the original's statistics then describe one particle.
  for (int i = 0; i < 20 && f.stale_variance()[0] > 0.0; ++i) f.predict({0.5, 0.0, 0.0});
  EXPECT_EQ(f.stale_variance()[0], 0.0);
  EXPECT_EQ(f.stale_variance()[1], 0.0);
}

TEST(OriginalKMeansReciprocal, ReciprocalSamplesWeighNothingAndDieAtTheNextResampling) {
  OpenSquare square;
  ExchangeMessage msg;
  msg.range_m = 1.0f;
  msg.payload = MethodPayload<KMeans>{{{{Eigen::Vector2f(100.0f, 100.0f), Eigen::Vector3f(0.01f, 0.0f, 0.01f), 1.0f}}}};
  for (const bool bug : {false, true}) {
    ExchangeConfig config;
    config.original.kmeans_reciprocal = bug;
    ParticleFilter b = square.filter(20000, 9);
    fuse_belief(msg, b, config);
    int replaced = 0;
    for (std::size_t i = 0; i < b.particles().size(); ++i) {
      if (b.particles().x[i] < 50.0) continue;
      ++replaced;
      EXPECT_EQ(b.particles().weight[i], bug ? 0.0 : 1.0 / 20000);
    }
    EXPECT_NEAR(replaced, 0.06 * 20000, 4 * std::sqrt(0.06 * 0.94 * 20000)) << bug;
    b.resample_now();
    int survivors = 0;
    for (const double x : b.particles().x) survivors += x > 50.0;
    if (bug) {
      EXPECT_EQ(survivors, 0);
    } else {
      EXPECT_GT(survivors, replaced / 2);
    }
  }
}

TEST(OriginalDetections, PointMethodsAssumeTheOriginalsVariance) {
  ExchangeConfig config;
  ExchangeMessage points = points_message({{0.0f, 0.0f}}, std::nullopt);
  points.range_m = 3.0f;
  ExchangeMessage clusters = points;
  clusters.payload = MethodPayload<KMeans>{};
  EXPECT_DOUBLE_EQ(assumed_variance_m2(points, config), config.noise.isotropic_variance_m2(3.0));
  config.original.detections = true;
  EXPECT_DOUBLE_EQ(assumed_variance_m2(points, config), 0.3);
  EXPECT_DOUBLE_EQ(assumed_variance_m2(clusters, config), config.noise.isotropic_variance_m2(3.0));
}

}  // namespace
}  // namespace cmcl::localization

namespace cmcl::localization {
namespace {

TEST(OriginalKMeansClustering, DuplicateCentresLeaveAnEmptyClusterThatReinitialisesTheReceiver) {
  // Two points, three centres drawn from them: at least one centre is a duplicate, and its
  // cluster stays empty (ties go to the first centre).
  const std::vector<Eigen::Vector2d> points{{0.0, 0.0}, {4.0, 0.0}};
  Rng rng(2);
  const auto payload = original_kmeans_clusters(points, 3, 5, 2.0, rng);
  ASSERT_EQ(payload.clusters.size(), 3u);
  int empty = 0;
  for (const auto& c : payload.clusters) {
    if (c.weight == 0.0f) {
      ++empty;
      continue;
    }
    // One point per cluster: variance 0, plus the original's axis split of 0.1 r.
    EXPECT_FLOAT_EQ(c.covariance_m2.x(), static_cast<float>(0.0995 * 2.0));
    EXPECT_FLOAT_EQ(c.covariance_m2.y(), 0.0f);
    EXPECT_FLOAT_EQ(c.covariance_m2.z(), static_cast<float>(0.00998 * 2.0));
  }
  EXPECT_GE(empty, 1);

  OpenSquare square;
  ExchangeConfig config;
  OriginalBehaviours b;
  b.kmeans_clustering = true;
  config.set_original(b);
  ExchangeMessage msg;
  msg.range_m = 2.0f;
  msg.payload = MethodPayload<KMeans>{payload};
  ParticleFilter receiver = square.filter(2000, 4);
  receiver.init_tracking({1.0, 1.0, 0.0}, {0.05, 0.05, 0.05});
  EXPECT_FALSE(original_kmeans_likelihood(payload, receiver.particles()));
  fuse_belief(msg, receiver, config);
  EXPECT_GT(belief_shape(receiver.particles()).spread_m, 3.0);  // the original's Recover: uniform again
}

TEST(OriginalKMeansClustering, TheMixtureHasNoNormAndNoEpsilon) {
  GaussianMixturePayload payload{{{Eigen::Vector2f(0.0f, 0.0f), Eigen::Vector3f(0.5f, 0.0f, 2.0f), 0.25f},
                                  {Eigen::Vector2f(3.0f, 0.0f), Eigen::Vector3f(1.0f, 0.0f, 1.0f), 0.75f}}};
  ParticleSet receiver(1);
  receiver.set(0, {1.0, 1.0, 0.0});
  const auto f = original_kmeans_likelihood(payload, receiver);
  ASSERT_TRUE(f);
  EXPECT_NEAR((*f)[0], 0.25 * std::exp(-0.5 * (1.0 / 0.5 + 1.0 / 2.0)) + 0.75 * std::exp(-0.5 * (4.0 + 1.0)), 1e-12);
  // Far from every component, every factor is 0 without epsilon: the weights turn NaN in the
  // original, which re-initialises.
  OpenSquare square;
  ExchangeConfig config;
  OriginalBehaviours b;
  b.kmeans_clustering = true;
  config.set_original(b);
  GaussianMixturePayload far{{{Eigen::Vector2f(1000.0f, 1000.0f), Eigen::Vector3f(0.01f, 0.0f, 0.01f), 1.0f}}};
  ExchangeMessage msg;
  msg.range_m = 2.0f;
  msg.payload = MethodPayload<KMeans>{far};
  ParticleFilter receiver_filter = square.filter(2000, 5);
  receiver_filter.init_tracking({1.0, 1.0, 0.0}, {0.05, 0.05, 0.05});
  fuse_belief(msg, receiver_filter, config);
  EXPECT_GT(belief_shape(receiver_filter.particles()).spread_m, 3.0);
}

TEST(OriginalProrok, TheOriginalsNoiseAndUnwrappedBearings) {
  ParticleSet observer(200);
  Rng draw(7);
  for (std::size_t i = 0; i < observer.size(); ++i) observer.set(i, {0.02 * draw.normal(), 0.02 * draw.normal(), 0.01 * draw.normal()});
  observer.normalize();
  const double r = 3.0;
  const auto hypotheses = detection_hypotheses(observer, r, 0.0);
  const CompressInput input{observer, hypotheses, r, 0.0, DetectionNoise{}};
  const auto paper = Prorok::compress(input, {.k = 1}, draw);
  const auto original = Prorok::compress(input, {.k = 1, .original = true}, draw);
  ASSERT_EQ(original.clusters.size(), 1u);
  const float spread_r = paper.clusters[0].variance.x() - static_cast<float>(DetectionNoise{}.range_variance_m2(r));
  EXPECT_NEAR(original.clusters[0].variance.x(), spread_r + 0.1 * r, 1e-5);
  // A receiver particle at the cluster's mean hypothesis gets its weight: no norm.
  ProrokPayload one{{{Eigen::Vector3f(0.0f, 0.0f, 0.0f), 1.0f, Eigen::Vector2f(2.0f, 3.1f), Eigen::Vector2f(0.3f, 0.1f)}}};
  ParticleSet receiver(2);
  receiver.set(0, {2.0 * std::cos(3.1), 2.0 * std::sin(3.1), 0.0});
  // Just across the bearing's wrap, 0.1 rad away: wrapped it is near, unwrapped 2 pi away.
  receiver.set(1, {2.0 * std::cos(3.2), 2.0 * std::sin(3.2), 0.0});
  const auto f = prorok_original_likelihood(one, receiver);
  EXPECT_NEAR(f[0], 1.0, 1e-6);
  EXPECT_LT(f[1], 1e-50);
  EXPECT_GT(Prorok::likelihood(one, receiver, 0.0)[1], 0.1 * Prorok::likelihood(one, receiver, 0.0)[0]);
}

}  // namespace
}  // namespace cmcl::localization

namespace cmcl::localization {
namespace {

TEST(OriginalDet, LeavesOfFiveHundredToAThousandPointsAndAGatedResampling) {
  Rng rng(12);
  std::vector<Eigen::Vector2d> points(2000);
  for (auto& p : points) p = {rng.normal(), 0.5 * rng.normal()};
  const CompressInput input{ParticleSet(2000), points, 2.0, 0.0, DetectionNoise{}};
  const auto tree = Fox::compress(input, {.original = true}, rng);
  ASSERT_GE(tree.leaves.size(), 2u);
  ASSERT_LE(tree.leaves.size(), 4u);
  for (const auto& leaf : tree.leaves) {
    const std::size_t inside = std::count_if(points.begin(), points.end(), [&](const Eigen::Vector2d& p) {
      return p.x() >= leaf.min_m.x() && p.x() <= leaf.max_m.x() && p.y() >= leaf.min_m.y() && p.y() <= leaf.max_m.y();
    });
    EXPECT_GE(inside, 495u);  // the float bounds of a leaf may move a point at its edge
    EXPECT_LE(inside, 1005u);
  }
  // One leaf over 80 % of the square: N_eff stays near 0.8 N, so the original does not resample.
  OpenSquare square;
  ExchangeMessage msg;
  msg.range_m = 2.0f;
  msg.payload = MethodPayload<Fox>{{{{Eigen::Vector2f(-5.0f, -5.0f), Eigen::Vector2f(5.0f, 3.0f), 0.0125f}}}};
  for (const bool original : {false, true}) {
    ExchangeConfig config;
    OriginalBehaviours b;
    b.det = original;
    config.set_original(b);
    ParticleFilter receiver = square.filter(4000, 13);
    fuse_belief(msg, receiver, config);
    const auto& w = receiver.particles().weight;
    const bool equal = std::all_of(w.begin(), w.end(), [&](double v) { return v == w.front(); });
    EXPECT_EQ(equal, !original) << original;
  }
}

}  // namespace
}  // namespace cmcl::localization
