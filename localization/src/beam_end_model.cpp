#include "cmcl/localization/beam_end_model.hpp"

#include <algorithm>
#include <cmath>

namespace cmcl::localization {

BeamEndModel::BeamEndModel(const LocalizationMap& map, const BeamEndModelConfig& config) : map_(&map), config_(config) {
  const auto max = static_cast<float>(config.max_distance_m);
  clipped_sq_.resize(map.distances().size());
  std::transform(map.distances().begin(), map.distances().end(), clipped_sq_.begin(), [max](float d) {
    const float c = std::min(d, max);
    return c * c;
  });
}

std::vector<Eigen::Vector2f> BeamEndModel::endpoints(const RangeScan& scan) const {
  std::vector<Eigen::Vector2f> out;
  const auto stride = static_cast<std::size_t>(std::max(config_.beam_stride, 1));
  for (std::size_t i = 0; i < scan.ranges_m.size(); i += stride) {
    const float r = scan.ranges_m[i];
    if (!scan.valid[i] || !(r > 0.0f) || r >= scan.range_max_m) continue;
    const double a = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    out.emplace_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)));
  }
  return out;
}

void BeamEndModel::weigh(ParticleSet& particles, std::span<const Eigen::Vector2f> endpoints, std::size_t begin,
                         std::size_t end) const {
  if (endpoints.empty()) return;
  const GridGeometry& g = map_->geometry();
  const float inv_res = static_cast<float>(1.0 / g.resolution_m);
  const float ox = static_cast<float>(g.origin_m.x()), oy = static_cast<float>(g.origin_m.y());
  const float off_map = static_cast<float>(config_.max_distance_m * config_.max_distance_m);
  const int w = g.width, h = g.height;
  const float* field = clipped_sq_.data();
  const double scale = -1.0 / (2.0 * config_.sigma_m * config_.sigma_m * static_cast<double>(endpoints.size()));
  // Hot loop (BM_Correction_10000x667): per beam one transform, one cell lookup, one add.
  for (std::size_t i = begin; i < end; ++i) {
    const float c = static_cast<float>(std::cos(particles.theta[i])), s = static_cast<float>(std::sin(particles.theta[i]));
    // Grid coordinates of the particle and of the rotated beam, in cells.
    const float px = (static_cast<float>(particles.x[i]) - ox) * inv_res;
    const float py = (static_cast<float>(particles.y[i]) - oy) * inv_res;
    const float cr = c * inv_res, sr = s * inv_res;
    float sum = 0.0f;
    for (const Eigen::Vector2f& e : endpoints) {
      const float gx = px + cr * e.x() - sr * e.y();
      const float gy = py + sr * e.x() + cr * e.y();
      const int col = static_cast<int>(gx), row = static_cast<int>(gy);
      const bool inside = gx >= 0.0f && gy >= 0.0f && col < w && row < h;
      sum += inside ? field[static_cast<std::size_t>(row) * static_cast<std::size_t>(w) + static_cast<std::size_t>(col)] : off_map;
    }
    particles.weight[i] *= std::exp(scale * static_cast<double>(sum));
  }
}

double BeamEndModel::log_factor(const Pose2& map_T_robot, std::span<const Eigen::Vector2f> endpoints) const {
  ParticleSet one(1);
  one.set(0, map_T_robot);
  one.weight[0] = 1.0;
  weigh(one, endpoints, 0, 1);
  return std::log(one.weight[0]);
}

}  // namespace cmcl::localization
