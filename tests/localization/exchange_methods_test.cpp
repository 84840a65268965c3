// The same checks over every exchange method of the registry (docs/exchange-methods.md): codec
// round trip, truncated and corrupted bytes, likelihood against a brute-force sum, proposal
// moments against the payload's analytic moments, bytes as documented. A method added to the
// registry runs here once it has an Oracle below.

#include "cmcl/localization/exchange.hpp"
#include "cmcl/localization/exchange_codec.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "particle_fixtures.hpp"

#include <cmath>
#include <numbers>
#include <set>

namespace cmcl::localization {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

using testing::observer_set;
using testing::receiver_set;

double gaussian2(const Eigen::Vector2d& d, const Eigen::Matrix2d& s) {
  return std::exp(-0.5 * d.dot(s.inverse() * d)) / (kTwoPi * std::sqrt(s.determinant()));
}

/// Mean and (where it has a closed form) covariance of a proposal.
struct Moments {
  Eigen::Vector2d mean;
  std::optional<Eigen::Matrix2d> covariance;
};

/// Mixture moments of components (weight, mean, covariance).
Moments mixture_moments(const std::vector<std::tuple<double, Eigen::Vector2d, Eigen::Matrix2d>>& components) {
  double total = 0.0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (const auto& [w, m, s] : components) total += w, mean += w * m, second += w * (s + m * m.transpose());
  mean /= total;
  return {mean, second / total - mean * mean.transpose()};
}

Eigen::Matrix2d gaussian_covariance(const GaussianCluster& c) {
  Eigen::Matrix2d s;
  s << c.covariance_m2.x(), c.covariance_m2.y(), c.covariance_m2.y(), c.covariance_m2.z();
  return s;
}

/// Per method: its documented message size for the default compression of 10000 particles, and
/// written out from the formulas of docs/exchange-methods.md, the density p(x | M) and the
/// proposal's moments.
template <class M>
struct Oracle;

template <class M>
requires std::is_base_of_v<PointSampleMethod, M>
struct Oracle<M> {
  static double density(const PointPayload& p, const Eigen::Vector2d& x, double var) {
    double sum = 0.0;
    for (const auto& q : p.points) sum += gaussian2(x - q.cast<double>(), var * Eigen::Matrix2d::Identity());
    return sum / static_cast<double>(p.points.size());
  }
  static Moments moments(const PointPayload& p, double var) {
    std::vector<std::tuple<double, Eigen::Vector2d, Eigen::Matrix2d>> c;
    for (const auto& q : p.points) c.emplace_back(1.0, q.cast<double>(), var * Eigen::Matrix2d::Identity());
    return mixture_moments(c);
  }
  static std::size_t documented_bytes() {
    if constexpr (std::is_same_v<M, Naive>) return 80032;  // every hypothesis, 8 bytes each
    return 544;                                            // 64 points
  }
};

template <>
struct Oracle<Fox> {
  static double density(const DetPayload& p, const Eigen::Vector2d& x, double) {
    for (const auto& l : p.leaves) {
      if (x.x() >= l.min_m.x() && x.x() <= l.max_m.x() && x.y() >= l.min_m.y() && x.y() <= l.max_m.y()) return l.density;
    }
    return 0.0;
  }
  static Moments moments(const DetPayload& p, double) {
    std::vector<std::tuple<double, Eigen::Vector2d, Eigen::Matrix2d>> c;
    for (const auto& l : p.leaves) {
      const Eigen::Vector2d e = (l.max_m - l.min_m).cast<double>();
      c.emplace_back(l.density * e.x() * e.y(), 0.5 * (l.min_m + l.max_m).cast<double>(),
                     Eigen::Vector2d(e.cwiseProduct(e) / 12.0).asDiagonal());
    }
    return mixture_moments(c);
  }
  static std::size_t documented_bytes() { return 20 * 20 + 32; }  // at most 20 leaves
};

template <>
struct Oracle<Prorok> {
  static double density(const ProrokPayload& p, const Eigen::Vector2d& x, double) {
    double sum = 0.0;
    for (const auto& c : p.clusters) {
      const Eigen::Vector2d d = x - c.centroid.head<2>().cast<double>();
      const double dr = d.norm() - c.mean.x();
      double db = std::atan2(d.y(), d.x()) - c.centroid.z() - c.mean.y();
      db = std::remainder(db, kTwoPi);
      sum += c.weight * std::exp(-0.5 * (dr * dr / c.variance.x() + db * db / c.variance.y())) /
             (kTwoPi * std::sqrt(double(c.variance.x()) * c.variance.y()));
    }
    return sum;
  }
  /// Range and bearing independent Gaussians: E[rho (cos, sin)(theta + beta)] =
  /// mu_rho exp(-var_beta / 2) (cos, sin)(theta + mu_beta).
  static Moments moments(const ProrokPayload& p, double) {
    double total = 0.0;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& c : p.clusters) {
      const double a = c.centroid.z() + c.mean.y();
      const Eigen::Vector2d m =
          c.centroid.head<2>().cast<double>() + c.mean.x() * std::exp(-0.5 * c.variance.y()) * Eigen::Vector2d(std::cos(a), std::sin(a));
      total += c.weight, mean += c.weight * m;
    }
    return {mean / total, std::nullopt};
  }
  static std::size_t documented_bytes() { return 8 * 32 + 32; }
};

template <class M>
requires std::is_base_of_v<GaussianMixtureMethod, M>
struct Oracle<M> {
  static double density(const GaussianMixturePayload& p, const Eigen::Vector2d& x, double var) {
    double sum = 0.0;
    for (const auto& c : p.clusters)
      sum += c.weight * gaussian2(x - c.mean_m.cast<double>(), gaussian_covariance(c) + var * Eigen::Matrix2d::Identity());
    return sum;
  }
  static Moments moments(const GaussianMixturePayload& p, double var) {
    std::vector<std::tuple<double, Eigen::Vector2d, Eigen::Matrix2d>> c;
    for (const auto& k : p.clusters)
      c.emplace_back(k.weight, k.mean_m.cast<double>(), gaussian_covariance(k) + var * Eigen::Matrix2d::Identity());
    return mixture_moments(c);
  }
  static std::size_t documented_bytes() { return 8 * 24 + 32; }
};

/// The registry's methods as GoogleTest types.
template <class List>
struct AsTestTypes;
template <class... M>
struct AsTestTypes<MethodList<M...>> {
  using type = ::testing::Types<M...>;
};

/// The method that compresses with unit M: M itself, or for a family of methods registered at
/// run time one of it, compressing by thinning's draws or by K-means' clusters.
template <class M>
MethodId compressing_method() {
  if constexpr (!M::kInfo.external) {
    return MethodId::of<M>();
  } else if constexpr (std::is_same_v<M, ExternalPoints>) {
    static const MethodId id =
        register_method("registered-thinning", ExternalFamily::kPoints, [](auto h, int k, Rng& rng) -> ExternalPayload {
          return PointSampleMethod::select(h, sample_without_replacement(h.size(), static_cast<std::size_t>(k), rng));
        });
    return id;
  } else {
    static const MethodId id = register_method("registered-kmeans", ExternalFamily::kMixture,
                                               [](auto h, int k, Rng& rng) -> ExternalPayload { return kmeans_clusters(h, k, 5, rng); });
    return id;
  }
}

template <class M>
class ExchangeMethodTest : public ::testing::Test {
 protected:
  /// The default compression of a 10000-particle observer, detection at 3 m.
  static ExchangeMessage message(std::uint64_t seed = 17, std::size_t particles = 10000) {
    Rng rng(seed);
    return compress_belief(compressing_method<M>(), observer_set(particles, seed), 3.0, 0.7, 3, 9, 12.25, config(), rng);
  }
  /// The defaults, with reciprocal sampling on where a method can turn it off.
  static ExchangeConfig config() {
    ExchangeConfig c;
    c.of<Fox>().reciprocal = true;
    return c;
  }
  static const typename M::Payload& payload(const ExchangeMessage& m) { return std::get<MethodPayload<M>>(m.payload).value; }
};
struct MethodNames {
  template <class M>
  static std::string GetName(int) {
    return std::string(M::kInfo.name);
  }
};
TYPED_TEST_SUITE(ExchangeMethodTest, AsTestTypes<Methods>::type, MethodNames);

TYPED_TEST(ExchangeMethodTest, CodecRoundTripIsTheIdentity) {
  const auto msg = this->message();
  const auto bytes = encode_message(msg);
  const auto back = decode_message(bytes);
  EXPECT_EQ(back.method(), MethodId::of<TypeParam>());
  EXPECT_EQ(back.sender, 3);
  EXPECT_EQ(back.receiver, 9);
  EXPECT_EQ(back.time_s, 12.25);
  EXPECT_EQ(back.range_m, 3.0f);
  EXPECT_EQ(back.bearing_rad, 0.7f);
  EXPECT_EQ(back.size(), msg.size());
  EXPECT_EQ(encode_message(back), bytes);
  const ParticleSet b = receiver_set(200, 18);
  EXPECT_EQ(message_likelihood(back, b, this->config()), message_likelihood(msg, b, this->config()));
}

TYPED_TEST(ExchangeMethodTest, TruncatedAndCorruptedBytesAreRejected) {
  const auto bytes = encode_message(this->message(19, 1000));
  const std::size_t step = std::max<std::size_t>(1, bytes.size() / 200);
  for (std::size_t n = 0; n < bytes.size(); n += step) EXPECT_THROW(decode_message(std::span(bytes).first(n)), MessageError) << n;
  for (std::size_t i = 0; i < bytes.size(); i += step) {
    for (const std::uint8_t bit : {std::uint8_t{0x01}, std::uint8_t{0x80}}) {
      auto corrupt = bytes;
      corrupt[i] ^= bit;
      EXPECT_THROW(decode_message(corrupt), MessageError) << "byte " << i;
    }
  }
  auto longer = bytes;
  longer.insert(longer.end() - 4, {0, 0, 0, 0});
  EXPECT_THROW(decode_message(longer), MessageError);
}

TYPED_TEST(ExchangeMethodTest, LikelihoodMatchesTheBruteForceSum) {
  const auto msg = this->message();
  const ParticleSet b = receiver_set(500, 2);
  const double var = this->config().noise.isotropic_variance_m2(msg.range_m);
  const auto f = message_likelihood(msg, b, this->config());
  ASSERT_EQ(f.size(), b.size());
  double peak = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double oracle = Oracle<TypeParam>::density(this->payload(msg), {b.x[i], b.y[i]}, var);
    peak = std::max(peak, oracle);
    EXPECT_NEAR(f[i], oracle, 1e-9 * (1 + oracle)) << i;
  }
  EXPECT_GT(peak, 1e-3);  // the receiver set reaches the message's support
}

TYPED_TEST(ExchangeMethodTest, ProposalHasThePayloadsMoments) {
  const auto msg = this->message();
  const double var = this->config().noise.isotropic_variance_m2(msg.range_m);
  const Moments expected = Oracle<TypeParam>::moments(this->payload(msg), var);
  Rng rng(5);
  constexpr int kSamples = 40000;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (int i = 0; i < kSamples; ++i) {
    const auto p = sample_proposal(msg, this->config(), rng);
    ASSERT_TRUE(p.has_value());
    mean += *p, second += *p * p->transpose();
  }
  mean /= kSamples;
  const Eigen::Matrix2d cov = second / kSamples - mean * mean.transpose();
  // Tolerance: 5 standard errors of the mean, 10 % of the covariance.
  const double se = std::sqrt(cov.trace() / kSamples);
  EXPECT_NEAR(mean.x(), expected.mean.x(), 5 * se);
  EXPECT_NEAR(mean.y(), expected.mean.y(), 5 * se);
  if (expected.covariance) {
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(cov(k), (*expected.covariance)(k), 0.1 * expected.covariance->trace()) << k;
  }
}

TYPED_TEST(ExchangeMethodTest, BytesAreAsDocumented) {
  const auto msg = this->message();
  const auto bytes = encode_message(msg);
  EXPECT_EQ(bytes.size(), kMessageOverheadBytes + msg.size() * TypeParam::kInfo.element_floats * 4);
  if constexpr (std::is_same_v<TypeParam, Fox>) {
    EXPECT_LE(bytes.size(), Oracle<TypeParam>::documented_bytes());
  } else {
    EXPECT_EQ(bytes.size(), Oracle<TypeParam>::documented_bytes());
  }
  EXPECT_EQ(bytes[3], TypeParam::kInfo.codec_tag);
}

TYPED_TEST(ExchangeMethodTest, GeometryWeightsSumToOne) {
  const auto g = message_geometry(this->message());
  ASSERT_EQ(g.points.size(), g.weights.size());
  ASSERT_FALSE(g.points.empty());
  double total = 0.0;
  for (double w : g.weights) total += w;
  EXPECT_NEAR(total, 1.0, 1e-9);
}

TEST(ExchangeRegistry, NamesAndTagsAreUniqueAndRoundTrip) {
  std::set<std::string> names;
  std::set<int> tags;
  for (const MethodId id : MethodId::all()) {
    EXPECT_TRUE(names.insert(std::string(id.name())).second) << id.name();
    EXPECT_EQ(MethodId::parse(id.name()), id);
    if (id.is_mcl()) continue;
    EXPECT_TRUE(tags.insert(id.info()->codec_tag).second) << id.name();
  }
  EXPECT_TRUE(MethodId::parse("mcl")->is_mcl());
  EXPECT_FALSE(MethodId::parse("foxy").has_value());
  EXPECT_EQ(method_names().rfind("mcl thinning naive", 0), 0u);
}

}  // namespace
}  // namespace cmcl::localization
