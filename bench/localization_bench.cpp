// Particle filter benchmarks (docs/benchmarks.md): correction with 10000 particles and 667 beams,
// prediction and resampling of 10000 particles, on Env2's distance field.

#include "cmcl/localization/float_sincos.hpp"
#include "cmcl/localization/particle_filter.hpp"
#include "cmcl/robots/lidar.hpp"
#include "cmcl/sim/localization_runner.hpp"
#include "cmcl/world/box2d_geometry.hpp"
#include "cmcl/world/map.hpp"
#include "cmcl/world/planner.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace cmcl;

const world::Map& env2_world() {
  static const world::Map map = world::load_map(std::string(CMCL_SOURCE_DIR) + "/world/maps/env2.yaml");
  return map;
}

const localization::LocalizationMap& env2() {
  static const localization::LocalizationMap map = sim::make_localization_map(env2_world().grid);
  return map;
}

/// A 667-beam scan of ranges between 0.5 and 8 m (the values do not change the cost).
struct SyntheticScan {
  std::vector<float> ranges;
  std::vector<std::uint8_t> valid;
  SyntheticScan() {
    Rng rng(5);
    for (int i = 0; i < 667; ++i) {
      ranges.push_back(static_cast<float>(rng.uniform(0.5, 8.0)));
      valid.push_back(1);
    }
  }
  localization::RangeScan view() const { return {-M_PI, 2 * M_PI / 667, 12.0, ranges, valid}; }
};

localization::ParticleFilter make_filter(int threads) {
  localization::FilterConfig config;
  config.particles = 10000;
  config.threads = threads;
  localization::ParticleFilter filter(env2(), config, Rng(1));
  filter.init_global();
  return filter;
}

void BM_Correction_10000x667(benchmark::State& state) {
  auto filter = make_filter(static_cast<int>(state.range(0)));
  const SyntheticScan scan;
  const localization::BeamEndModel model(env2(), filter.config().beam);
  const auto ends = model.endpoints(scan.view());
  for (auto _ : state) {
    filter.particles_mut().reset_weights();
    model.weigh(filter.particles_mut(), ends, 0, filter.particles().size());
    benchmark::DoNotOptimize(filter.particles().weight.data());
  }
  state.counters["ns_per_particle_beam"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 10000 * 667, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Correction_10000x667)->Arg(1)->Unit(benchmark::kMillisecond);

/// Beam-end weights for a LiDAR scan cast in Env2's world from a free pose: arg 0, 10000 particles
/// spread globally (a delocalized robot); arg 1, around the true pose with 0.2 m and 0.1 rad (tracking).
/// A LiDAR scan cast in Env2's world from a free pose, and that pose.
struct RealScan {
  Pose2 truth;
  robots::Scan scan;
};
RealScan real_scan() {
  b2World world(b2Vec2(0.0f, 0.0f));
  world::add_static_geometry(world, env2_world());
  const world::RayCaster rays(world);
  Rng rng(11);
  const world::Traversability space(env2_world().grid, 0.2);
  const Eigen::Vector2d at = world::sample_passable(space, [&] { return rng.uniform01(); });
  const Pose2 truth{at.x(), at.y(), 0.7};
  return {truth, robots::simulate_scan(rays, nullptr, truth, robots::LidarConfig{}, rng, rng)};
}

void BM_CorrectionRealScan_10000x667(benchmark::State& state) {
  const auto [truth, scan] = real_scan();
  auto filter = make_filter(1);
  if (state.range(0) == 1) filter.init_tracking(truth, {0.2, 0.2, 0.1});
  const localization::BeamEndModel model(env2(), filter.config().beam);
  const auto ends = model.endpoints({scan.angle_min_rad, scan.angle_increment_rad, scan.range_max_m, scan.ranges_m, scan.hit});
  for (auto _ : state) {
    filter.particles_mut().reset_weights();
    model.weigh(filter.particles_mut(), ends, 0, filter.particles().size());
    benchmark::DoNotOptimize(filter.particles().weight.data());
  }
  state.counters["beams"] = static_cast<double>(ends.size());
}
BENCHMARK(BM_CorrectionRealScan_10000x667)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// The same correction (tracking) weighing `max_beams` evenly spaced beams of the 667 (docs/models.md,
/// "Beam-end observation model"): the end points and the weighting, as a correction does both.
void BM_CorrectionMaxBeams_10000(benchmark::State& state) {
  const auto [truth, scan] = real_scan();
  auto filter = make_filter(1);
  filter.init_tracking(truth, {0.2, 0.2, 0.1});
  localization::BeamEndModelConfig config = filter.config().beam;
  config.max_beams = static_cast<int>(state.range(0));
  const localization::BeamEndModel model(env2(), config);
  std::size_t beams = 0;
  for (auto _ : state) {
    const auto ends = model.endpoints({scan.angle_min_rad, scan.angle_increment_rad, scan.range_max_m, scan.ranges_m, scan.hit});
    filter.particles_mut().reset_weights();
    model.weigh(filter.particles_mut(), ends, 0, filter.particles().size());
    beams = ends.size();
    benchmark::DoNotOptimize(filter.particles().weight.data());
  }
  state.counters["beams"] = static_cast<double>(beams);
}
BENCHMARK(BM_CorrectionMaxBeams_10000)->Arg(30)->Arg(60)->Arg(180)->Arg(667)->Unit(benchmark::kMillisecond);

/// The headings' float cosines and sines of 10000 particles, as a correction needs them: arg 0,
/// std::cos and std::sin one particle at a time; arg 1, float_cos_sin (the same bits).
void BM_HeadingCosSin_10000(benchmark::State& state) {
  auto filter = make_filter(1);
  const auto& theta = filter.particles().theta;
  std::vector<float> c(theta.size()), s(theta.size());
  for (auto _ : state) {
    if (state.range(0) == 0) {
      for (std::size_t i = 0; i < theta.size(); ++i) {
        c[i] = static_cast<float>(std::cos(theta[i]));
        s[i] = static_cast<float>(std::sin(theta[i]));
      }
    } else {
      localization::float_cos_sin(theta.data(), theta.size(), c.data(), s.data());
    }
    benchmark::DoNotOptimize(c.data());
    benchmark::DoNotOptimize(s.data());
  }
}
BENCHMARK(BM_HeadingCosSin_10000)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_CorrectStep_10000x667(benchmark::State& state) {
  auto filter = make_filter(static_cast<int>(state.range(0)));
  const SyntheticScan scan;
  for (auto _ : state) {
    filter.correct(scan.view());
    benchmark::DoNotOptimize(filter.particles().weight.data());
  }
}
BENCHMARK(BM_CorrectStep_10000x667)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

/// Arg 0: the particles all distinct. Arg 1: each prediction right after a resampling of
/// uneven weights (u^8 of a uniform u: about a third of the particles survive, their copies side
/// by side), as in a run.
void BM_Predict_10000(benchmark::State& state) {
  auto filter = make_filter(1);
  Rng rng(5);
  for (auto _ : state) {
    if (state.range(0) == 1) {
      state.PauseTiming();
      for (auto& w : filter.particles_mut().weight) w = std::pow(rng.uniform01(), 8);
      filter.resample_now();
      state.ResumeTiming();
    }
    filter.predict({0.05, 0.01, 0.02});
    benchmark::DoNotOptimize(filter.particles().x.data());
  }
}
BENCHMARK(BM_Predict_10000)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_Resample_10000(benchmark::State& state) {
  auto filter = make_filter(1);
  Rng rng(3);
  for (auto _ : state) {
    state.PauseTiming();
    for (auto& w : filter.particles_mut().weight) w = rng.uniform01();
    state.ResumeTiming();
    filter.resample_now();
    benchmark::DoNotOptimize(filter.particles().x.data());
  }
}
BENCHMARK(BM_Resample_10000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
