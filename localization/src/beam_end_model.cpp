#include "cmcl/localization/beam_end_model.hpp"

#include "cmcl/localization/float_sincos.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace cmcl::localization {
BeamEndModel::BeamEndModel(const LocalizationMap& map, const BeamEndModelConfig& config)
    : map_(&map), config_(config), unit_m2_(squared_distance_unit_m2(config.max_distance_m)), sum_(fastest_beam_sum_kernel()) {
  if (!(config.max_distance_m > 0.0 && config.max_distance_m <= kMaxDistance_m)) {
    throw std::invalid_argument("BeamEndModel: max_distance_m must be in (0, 25] m");
  }
  if (!(config.z_rand == 0.0 || (config.z_rand >= kMinOutlierWeight && config.z_rand < 1.0))) {
    throw std::invalid_argument("BeamEndModel: z_rand must be 0 or in [0.002, 1)");
  }
  // The per-cell value of a clipped distance d: its quantized square (the paper's model, where
  // the factor is exp(-mean(d^2) / (2 sigma^2))) or its quantized -log of the mixture.
  const double two_sigma2 = 2.0 * config.sigma_m * config.sigma_m;
  const auto cell_value = [&](double d) -> std::uint32_t {
    d = std::min(d, config.max_distance_m);
    if (config.z_rand == 0.0) return static_cast<std::uint32_t>(std::lround(d * d / unit_m2_));
    const double likelihood = (1.0 - config.z_rand) * std::exp(-d * d / two_sigma2) + config.z_rand;
    return static_cast<std::uint32_t>(std::lround(-std::log(likelihood) / kLogUnit));
  };
  // One cell of padding: the vector versions read a 32-bit word at the last cell.
  cell_values_.assign(map.distances().size() + 1, 0);
  std::transform(map.distances().begin(), map.distances().end(), cell_values_.begin(),
                 [&](float d) { return static_cast<std::uint16_t>(cell_value(d)); });
  off_map_value_ = cell_value(config.max_distance_m);
}

BeamEndModel::Endpoints BeamEndModel::endpoints(const RangeScan& scan) const {
  Endpoints out;
  const std::size_t n = scan.ranges_m.size();
  const std::size_t used = config_.max_beams > 0 ? std::min(n, static_cast<std::size_t>(config_.max_beams)) : n;
  for (std::size_t j = 0; j < used; ++j) {
    const std::size_t i = j * n / used;  // j itself when every beam is used
    const float r = scan.ranges_m[i];
    if (!scan.valid[i] || !(r > 0.0f) || r >= scan.range_max_m) continue;
    const double a = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    out.x.push_back(static_cast<float>(r * std::cos(a)));
    out.y.push_back(static_cast<float>(r * std::sin(a)));
  }
  return out;
}

void BeamEndModel::weigh(ParticleSet& particles, const Endpoints& endpoints, std::size_t begin, std::size_t end) const {
  if (endpoints.size() == 0) return;
  if (static_cast<double>(endpoints.size()) * off_map_value_ >= 4294967295.0) {
    throw std::invalid_argument("BeamEndModel: too many beams for the distance clip (the integer sum would overflow)");
  }
  const GridGeometry& g = map_->geometry();
  const BeamSumInput in{endpoints.x.data(), endpoints.y.data(), endpoints.size(), cell_values_.data(), g.width, g.height, off_map_value_};
  const float inv_res = static_cast<float>(1.0 / g.resolution_m);
  const auto beams = static_cast<double>(endpoints.size());
  const double scale = config_.z_rand == 0.0 ? -unit_m2_ / (2.0 * config_.sigma_m * config_.sigma_m * beams) : -kLogUnit / beams;
  constexpr std::size_t kBlock = 256;
  std::array<float, kBlock> cos_theta, sin_theta;
  for (std::size_t block = begin; block < end; block += kBlock) {
    const std::size_t n = std::min(kBlock, end - block);
    float_cos_sin(particles.theta.data() + block, n, cos_theta.data(), sin_theta.data());
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t i = block + j;
      const auto px = static_cast<float>((particles.x[i] - g.origin_m.x()) / g.resolution_m);
      const auto py = static_cast<float>((particles.y[i] - g.origin_m.y()) / g.resolution_m);
      particles.weight[i] *= std::exp(scale * static_cast<double>(sum_(in, px, py, cos_theta[j] * inv_res, sin_theta[j] * inv_res)));
    }
  }
}

double BeamEndModel::log_factor(const Pose2& map_T_robot, const Endpoints& endpoints) const {
  ParticleSet one(1);
  one.set(0, map_T_robot);
  one.weight[0] = 1.0;
  weigh(one, endpoints, 0, 1);
  return std::log(one.weight[0]);
}

}  // namespace cmcl::localization
