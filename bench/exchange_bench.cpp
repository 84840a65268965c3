// The paper's Table IV (docs/benchmarks.md): compression (observer side) and fusion with
// reciprocal sampling (receiver side) per method, 10000 particles, one thread; and the cost of
// scoring a message against the truth.

#include "cmcl/localization/exchange.hpp"
#include "cmcl/localization/exchange_codec.hpp"
#include "cmcl/localization/fidelity.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace {

using namespace cmcl;
using namespace cmcl::localization;

/// A somewhat-localized observer: particles spread around (2, 1) with a heading spread.
ParticleSet observer(std::size_t n) {
  Rng rng(1);
  ParticleSet p(n);
  for (std::size_t i = 0; i < n; ++i) p.set(i, {2.0 + 0.3 * rng.normal(), 1.0 + 0.3 * rng.normal(), 0.4 + 0.1 * rng.normal()});
  return p;
}

/// A real observer belief with its detection: bench/data/env2_multimodal_observer.csv, written by
/// `cmcl run --save-beliefs` (an observer that started global, 8 modes over Env2).
struct SavedBelief {
  ParticleSet particles;
  double range_m = 0.0;
  double bearing_rad = 0.0;
};

const SavedBelief& multimodal_observer() {
  static const SavedBelief belief = [] {
    const std::string path = std::string(CMCL_SOURCE_DIR) + "/bench/data/env2_multimodal_observer.csv";
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open the saved belief");
    SavedBelief b;
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("# sender", 0) == 0) {
        const auto at = [&](const char* key) { return std::stod(line.substr(line.find(key) + std::string(key).size())); };
        b.range_m = at("range_m ");
        b.bearing_rad = at("bearing_rad ");
      }
      if (line.empty() || line[0] == '#' || line[0] == 'x') continue;
      double x, y, theta, w;
      if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &x, &y, &theta, &w) != 4) throw std::runtime_error(path + ": bad line " + line);
      b.particles.x.push_back(x);
      b.particles.y.push_back(y);
      b.particles.theta.push_back(theta);
      b.particles.weight.push_back(w);
    }
    return b;
  }();
  return belief;
}

const LocalizationMap& open_map() {
  static const LocalizationMap map({400, 400, 0.05, {-10, -10}}, std::vector<float>(160000, 1.0f), std::vector<std::uint8_t>(160000, 1));
  return map;
}

/// The method's defaults (the paper's K = 8, 20 DET leaves), or `size` elements where it has a size.
ExchangeConfig config_for(std::optional<int> size) {
  ExchangeConfig c;
  if (size) c.set_size(*size);
  return c;
}

void BM_Compress(benchmark::State& state, MethodId method, std::optional<int> size) {
  const ParticleSet a = observer(10000);
  const ExchangeConfig config = config_for(size);
  Rng rng(2);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const auto message = compress_belief(method, a, 3.0, 0.2, 0, 1, 0.0, config, rng);
    bytes = encode_message(message).size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}

void BM_CompressMultimodal(benchmark::State& state, MethodId method, std::optional<int> size) {
  const SavedBelief& a = multimodal_observer();
  const ExchangeConfig config = config_for(size);
  Rng rng(2);
  for (auto _ : state) {
    const auto message = compress_belief(method, a.particles, a.range_m, a.bearing_rad, 0, 1, 0.0, config, rng);
    benchmark::DoNotOptimize(message.payload.index());
  }
}

/// What `cmcl compress` and the Python module's cmcl.compress do in C++ (docs/benchmarks.md,
/// "Python"): the saved belief's positions and weights compressed as a point set, the message
/// encoded and its geometry taken.
void BM_CompressPointSet(benchmark::State& state, MethodId method) {
  ParticleSet points = multimodal_observer().particles;
  std::fill(points.theta.begin(), points.theta.end(), 0.0);
  for (auto _ : state) {
    const auto message = compress_point_set(method, points, std::nullopt, 1.0, 1);
    const auto bytes = encode_message(message);
    const auto geometry = message_geometry(message);
    benchmark::DoNotOptimize(bytes.data());
    benchmark::DoNotOptimize(geometry.points.data());
  }
}

void BM_Fuse(benchmark::State& state, MethodId method, std::optional<int> size) {
  const ParticleSet a = observer(10000);
  const ExchangeConfig config = config_for(size);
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

/// Fusion on beliefs from a run: the saved observer's message at its detection, fused into that
/// same saved belief (eight modes over Env2), as a delocalized receiver that sees it.
void BM_FuseSaved(benchmark::State& state, MethodId method, std::optional<int> size) {
  const SavedBelief& a = multimodal_observer();
  const ExchangeConfig config = config_for(size);
  Rng rng(3);
  const auto message = compress_belief(method, a.particles, a.range_m, a.bearing_rad, 0, 1, 0.0, config, rng);
  FilterConfig fc;
  fc.particles = static_cast<int>(a.particles.size());
  ParticleFilter receiver(open_map(), fc, Rng(4));
  for (auto _ : state) {
    state.PauseTiming();
    receiver.particles_mut() = a.particles;
    state.ResumeTiming();
    fuse_belief(message, receiver, config);
    benchmark::DoNotOptimize(receiver.particles().x.data());
  }
}

/// The fidelity measures of one message (docs/metrics.md, "Fidelity"), as the runner takes them
/// for every message sent: on the saved belief's 10000 hypotheses, so the MMD draws 4096.
void BM_Fidelity(benchmark::State& state, MethodId method, std::optional<int> size) {
  const SavedBelief& a = multimodal_observer();
  const ExchangeConfig config = config_for(size);
  Rng rng(5);
  std::vector<Eigen::Vector2d> hypotheses;
  const auto message = compress_belief(method, a.particles, a.range_m, a.bearing_rad, 0, 1, 0.0, config, rng, &hypotheses);
  const Eigen::Vector2d truth = hypotheses.front();
  for (auto _ : state) {
    const MessageGeometry density = message_density(message);
    Rng draws = Rng::stream(1, "fidelity", 0);
    benchmark::DoNotOptimize(hypotheses_mass_within(hypotheses, truth, kTruthRadiusM));
    benchmark::DoNotOptimize(density_mass_within(density, truth, kTruthRadiusM));
    benchmark::DoNotOptimize(message_mmd(density, hypotheses, config.of<CompressPP>().lambda2, draws));
  }
}

}  // namespace

// Every method of the registry at its defaults, and at 64 elements (the paper's budget) where it
// has a size: BM_Compress/<method> and BM_Compress/<method>_64, the same for BM_Fuse and the others.
int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  for (const MethodId method : MethodId::all()) {
    if (method.is_mcl()) continue;
    benchmark::RegisterBenchmark(("BM_CompressPointSet/" + std::string(method.name())).c_str(), BM_CompressPointSet, method)
        ->Unit(benchmark::kMillisecond);
    std::vector<std::pair<std::string, std::optional<int>>> variants{{std::string(method.name()), std::nullopt}};
    if (!method.info()->size_meaning.empty()) variants.emplace_back(std::string(method.name()) + "_64", 64);
    for (const auto& [name, size] : variants) {
      benchmark::RegisterBenchmark(("BM_Compress/" + name).c_str(), BM_Compress, method, size)->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("BM_Fuse/" + name).c_str(), BM_Fuse, method, size)->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("BM_FuseSaved/" + name).c_str(), BM_FuseSaved, method, size)->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("BM_CompressMultimodal/" + name).c_str(), BM_CompressMultimodal, method, size)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("BM_Fidelity/" + name).c_str(), BM_Fidelity, method, size)->Unit(benchmark::kMillisecond);
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
