// The paper's Table IV (docs/benchmarks.md): compression (observer side) and fusion with
// reciprocal sampling (receiver side) per method, 10000 particles, one thread.

#include "cmcl/localization/exchange.hpp"
#include "cmcl/localization/exchange_codec.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace cmcl::localization;

/// A somewhat-localized observer: particles spread around (2, 1) with a heading spread.
ParticleSet observer(std::size_t n) {
  Rng rng(1);
  ParticleSet p(n);
  for (std::size_t i = 0; i < n; ++i) p.set(i, {2.0 + 0.3 * rng.normal(), 1.0 + 0.3 * rng.normal(), 0.4 + 0.1 * rng.normal()});
  return p;
}

const LocalizationMap& open_map() {
  static const LocalizationMap map({400, 400, 0.05, {-10, -10}}, std::vector<float>(160000, 1.0f), std::vector<std::uint8_t>(160000, 1));
  return map;
}

/// Budgets: 64 elements for every method (the paper's protocol), and the paper's K = 8.
ExchangeConfig config_for(int budget) {
  ExchangeConfig c;
  c.thinning_k = c.prorok_k = c.kmeans_k = budget;
  return c;
}

void BM_Compress(benchmark::State& state, ExchangeMethod method, int budget) {
  const ParticleSet a = observer(10000);
  const ExchangeConfig config = config_for(budget);
  Rng rng(2);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const auto message = compress_belief(method, a, 3.0, 0.2, 0, 1, 0.0, config, rng);
    bytes = encode_message(message).size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}

void BM_Fuse(benchmark::State& state, ExchangeMethod method, int budget) {
  const ParticleSet a = observer(10000);
  const ExchangeConfig config = config_for(budget);
  Rng rng(3);
  const auto message = compress_belief(method, a, 3.0, 0.2, 0, 1, 0.0, config, rng);
  FilterConfig fc;
  fc.particles = 10000;
  ParticleFilter receiver(open_map(), fc, Rng(4));
  receiver.init_global();
  const ParticleSet start = receiver.particles();
  for (auto _ : state) {
    state.PauseTiming();
    receiver.particles_mut() = start;  // every iteration fuses into the same delocalized belief
    state.ResumeTiming();
    fuse_belief(message, receiver, config);
    benchmark::DoNotOptimize(receiver.particles().x.data());
  }
}

#define CMCL_EXCHANGE_BENCH(name, method, budget)                                                       \
  BENCHMARK_CAPTURE(BM_Compress, name, method, budget)->Unit(benchmark::kMillisecond);                 \
  BENCHMARK_CAPTURE(BM_Fuse, name, method, budget)->Unit(benchmark::kMillisecond)

CMCL_EXCHANGE_BENCH(naive, ExchangeMethod::kNaive, 64);
CMCL_EXCHANGE_BENCH(thinning_64, ExchangeMethod::kThinning, 64);
CMCL_EXCHANGE_BENCH(fox_20_leaves, ExchangeMethod::kFox, 64);
CMCL_EXCHANGE_BENCH(prorok_64, ExchangeMethod::kProrok, 64);
CMCL_EXCHANGE_BENCH(prorok_8, ExchangeMethod::kProrok, 8);
CMCL_EXCHANGE_BENCH(kmeans_64, ExchangeMethod::kKMeans, 64);
CMCL_EXCHANGE_BENCH(kmeans_8, ExchangeMethod::kKMeans, 8);
CMCL_EXCHANGE_BENCH(compresspp_64, ExchangeMethod::kCompressPP, 64);

}  // namespace

BENCHMARK_MAIN();
