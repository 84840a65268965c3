// Methods registered at run time (exchange/external.hpp): a registered copy of a built-in method
// sends what the built-in one sends, names and payloads are checked, and a registration is a
// method like the others for every lookup. The shared checks of every registry unit, the two
// families among them, are in exchange_methods_test.cpp.

#include "cmcl/localization/exchange.hpp"
#include "cmcl/localization/exchange_codec.hpp"

#include <gtest/gtest.h>

#include "particle_fixtures.hpp"

#include <cmath>
#include <limits>

namespace cmcl::localization {
namespace {

using testing::observer_set;
using testing::receiver_set;

ExternalPayload registered_thinning(std::span<const Eigen::Vector2d> h, int k, Rng& rng) {
  return PointSampleMethod::select(h, sample_without_replacement(h.size(), static_cast<std::size_t>(k), rng));
}

ExchangeMessage compress_with(MethodId method, const ExchangeConfig& config = {}, std::uint64_t seed = 4) {
  Rng rng(seed);
  return compress_belief(method, observer_set(2000, seed), 2.5, -0.4, 0, 1, 3.0, config, rng);
}

TEST(ExternalMethods, ARegisteredThinningSendsWhatThinningSends) {
  const MethodId method = register_method("copy-of-thinning", ExternalFamily::kPoints, registered_thinning);
  for (const int budget : {1, 16, 64, 3000}) {
    ExchangeConfig config;
    config.set_size(budget);  // what --set budget does
    const auto mine = compress_with(method, config), theirs = compress_with(MethodId::of<Thinning>(), config);
    const auto& a = std::get<MethodPayload<ExternalPoints>>(mine.payload).value.points;
    const auto& b = std::get<MethodPayload<Thinning>>(theirs.payload).value.points;
    EXPECT_EQ(a, b) << budget;
    const ParticleSet receiver = receiver_set(300, 7);
    EXPECT_EQ(message_likelihood(mine, receiver, config), message_likelihood(theirs, receiver, config));
    // Same size on the wire, only the method byte differs.
    auto wire = encode_message(mine), built_in = encode_message(theirs);
    ASSERT_EQ(wire.size(), built_in.size());
    EXPECT_EQ(wire[3], ExternalPoints::kInfo.codec_tag);
    EXPECT_EQ(decode_message(wire).method(), MethodId::of<ExternalPoints>());
  }
}

TEST(ExternalMethods, ARegistrationIsAMethodForEveryLookup) {
  const MethodId method = register_method("lookup-points", ExternalFamily::kPoints, registered_thinning, "for the lookup test");
  EXPECT_EQ(method.name(), "lookup-points");
  EXPECT_EQ(method.info()->summary, "for the lookup test");
  EXPECT_EQ(method.info()->codec_tag, ExternalPoints::kInfo.codec_tag);
  EXPECT_EQ(method.row(), MethodId::of<ExternalPoints>().row());
  EXPECT_NE(method, MethodId::of<ExternalPoints>());
  ASSERT_TRUE(MethodId::parse("lookup-points"));
  EXPECT_EQ(*MethodId::parse("lookup-points"), method);
  EXPECT_TRUE(is_point_method(method));
  const auto all = MethodId::all();
  EXPECT_NE(std::find(all.begin(), all.end(), method), all.end());
  // The families themselves are no methods.
  EXPECT_FALSE(MethodId::parse("points"));
  EXPECT_FALSE(MethodId::parse("mixture"));
  EXPECT_EQ(std::find(all.begin(), all.end(), MethodId::of<ExternalMixture>()), all.end());
  // A mixture method fuses as a mixture.
  const MethodId mixture = register_method("lookup-mixture", ExternalFamily::kMixture,
                                           [](auto h, int k, Rng& rng) -> ExternalPayload { return kmeans_clusters(h, k, 5, rng); });
  EXPECT_FALSE(is_point_method(mixture));
  EXPECT_EQ(compress_with(mixture).size(), 8u);  // the family's default budget
}

TEST(ExternalMethods, RegisteringANameAgainReplacesItsCompression) {
  const auto constant = [](float x) {
    return [x](auto, int, Rng&) -> ExternalPayload { return PointPayload{{Eigen::Vector2f(x, 0.0f)}}; };
  };
  const MethodId first = register_method("replaced", ExternalFamily::kPoints, constant(1.0f));
  const MethodId second = register_method("replaced", ExternalFamily::kPoints, constant(2.0f));
  EXPECT_EQ(first, second);
  EXPECT_EQ(std::get<MethodPayload<ExternalPoints>>(compress_with(first).payload).value.points[0].x(), 2.0f);
  EXPECT_THROW(register_method("replaced", ExternalFamily::kMixture, constant(3.0f)), std::invalid_argument);
}

TEST(ExternalMethods, BadNamesAreRefused) {
  for (const std::string& name :
       std::vector<std::string>{"", "mcl", "thinning", "compresspp", "has space", "semi;colon", std::string(65, 'a')}) {
    EXPECT_THROW(register_method(name, ExternalFamily::kPoints, registered_thinning), std::invalid_argument) << name;
  }
  EXPECT_THROW(register_method("no-function", ExternalFamily::kPoints, ExternalCompress{}), std::invalid_argument);
}

TEST(ExternalMethods, PayloadsTheWireCannotCarryFailTheCompressionNamingTheMethod) {
  const auto returning = [](ExternalPayload p) { return [p](auto, int, Rng&) { return p; }; };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  GaussianMixturePayload not_psd{{GaussianCluster{{0.0f, 0.0f}, {1.0f, 2.0f, 1.0f}, 1.0f}}};
  GaussianMixturePayload weightless{{GaussianCluster{{0.0f, 0.0f}, {1.0f, 0.0f, 1.0f}, 0.0f}}};
  const std::pair<ExternalFamily, ExternalPayload> bad[] = {
      {ExternalFamily::kPoints, PointPayload{}},
      {ExternalFamily::kPoints, PointPayload{{Eigen::Vector2f(nan, 0.0f)}}},
      {ExternalFamily::kPoints, PointPayload{{Eigen::Vector2f(2e6f, 0.0f)}}},
      {ExternalFamily::kPoints, GaussianMixturePayload{}},
      {ExternalFamily::kMixture, not_psd},
      {ExternalFamily::kMixture, weightless},
  };
  int i = 0;
  for (const auto& [family, payload] : bad) {
    const std::string name = "bad-" + std::to_string(i++);
    const MethodId method = register_method(name, family, returning(payload));
    try {
      compress_with(method);
      ADD_FAILURE() << name << " was accepted";
    } catch (const ExternalMethodError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("method '" + name + "': ", 0), 0u) << e.what();
    }
  }
  // A failing compression fails the exchange with its own error.
  const MethodId failing = register_method("failing", ExternalFamily::kPoints,
                                           [](auto, int, Rng&) -> ExternalPayload { throw ExternalMethodError("failing", "no luck"); });
  EXPECT_THROW(compress_with(failing), ExternalMethodError);
  // A family alone has no compression.
  EXPECT_THROW(compress_with(MethodId::of<ExternalPoints>()), std::logic_error);
}

}  // namespace
}  // namespace cmcl::localization
