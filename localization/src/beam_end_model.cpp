#include "cmcl/localization/beam_end_model.hpp"

#include "cmcl/localization/vector_clones.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cmcl::localization {
namespace {

/// Grid coordinates of beam end points are clamped to [-kShift, width] and [-kShift, height]
/// cells (real ones lie within 12 m beams of the map, 0.05 m cells: 240); NaN goes to -kShift.
constexpr float kShift = 65536.0f;

/// `v` in [-kShift, hi], NaN as -kShift: the ends stay off the map, and the int conversion below
/// cannot overflow whatever the scan or the particle (huge, infinite or NaN coordinates).
inline float clamp_cells(float v, float hi) { return std::min(std::max(-kShift, v), hi); }

std::uint32_t quantize_squared(double d_m) {
  return static_cast<std::uint32_t>(std::lround(d_m * d_m / BeamEndModel::kSquaredDistanceUnit_m2));
}

/// Sum over beams of the quantized squared distances for one pose given in cell units:
/// (px, py) the particle in cells, (cr, sr) its cos and sin divided by the resolution.
CMCL_VECTOR_CLONES std::uint32_t sum_squared_distances(const float* ex, const float* ey, std::size_t beams, float px, float py, float cr,
                                                       float sr, const std::uint32_t* field, int width, int height, std::uint32_t off_map) {
  std::uint32_t sum = 0;
  const auto max_col = static_cast<float>(width), max_row = static_cast<float>(height);
  for (std::size_t b = 0; b < beams; ++b) {
    const float gx = clamp_cells(px + cr * ex[b] - sr * ey[b], max_col);
    const float gy = clamp_cells(py + sr * ex[b] + cr * ey[b], max_row);
    // floor by truncation after a shift (grid coordinates are clamped above -kShift), then one
    // unsigned comparison per axis: integer-only and branch-free, so the loop vectorises. The
    // index is unsigned arithmetic: off the map it is multiplied by 0, whatever it wrapped to.
    const int col = static_cast<int>(gx + kShift) - static_cast<int>(kShift);
    const int row = static_cast<int>(gy + kShift) - static_cast<int>(kShift);
    const std::uint32_t inside = static_cast<std::uint32_t>((static_cast<unsigned>(col) < static_cast<unsigned>(width)) &
                                                            (static_cast<unsigned>(row) < static_cast<unsigned>(height)));
    const std::uint32_t index = static_cast<std::uint32_t>(row) * static_cast<std::uint32_t>(width) + static_cast<std::uint32_t>(col);
    const std::uint32_t v = field[inside * index];
    sum += inside * v + (1u - inside) * off_map;
  }
  return sum;
}

}  // namespace

BeamEndModel::BeamEndModel(const LocalizationMap& map, const BeamEndModelConfig& config) : map_(&map), config_(config) {
  if (!(config.max_distance_m > 0.0 && config.max_distance_m <= 20.0)) {
    throw std::invalid_argument("BeamEndModel: max_distance_m must be in (0, 20] m");
  }
  clipped_sq_.resize(map.distances().size());
  std::transform(map.distances().begin(), map.distances().end(), clipped_sq_.begin(),
                 [&](float d) { return quantize_squared(std::min<double>(d, config.max_distance_m)); });
  off_map_sq_ = quantize_squared(config.max_distance_m);
}

BeamEndModel::Endpoints BeamEndModel::endpoints(const RangeScan& scan) const {
  Endpoints out;
  const auto stride = static_cast<std::size_t>(std::max(config_.beam_stride, 1));
  for (std::size_t i = 0; i < scan.ranges_m.size(); i += stride) {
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
  if (static_cast<double>(endpoints.size()) * off_map_sq_ >= 4294967295.0) {
    throw std::invalid_argument("BeamEndModel: too many beams for the distance clip (the integer sum would overflow)");
  }
  const GridGeometry& g = map_->geometry();
  const float inv_res = static_cast<float>(1.0 / g.resolution_m);
  const double scale = -kSquaredDistanceUnit_m2 / (2.0 * config_.sigma_m * config_.sigma_m * static_cast<double>(endpoints.size()));
  for (std::size_t i = begin; i < end; ++i) {
    const float c = static_cast<float>(std::cos(particles.theta[i])), s = static_cast<float>(std::sin(particles.theta[i]));
    const auto px = static_cast<float>((particles.x[i] - g.origin_m.x()) / g.resolution_m);
    const auto py = static_cast<float>((particles.y[i] - g.origin_m.y()) / g.resolution_m);
    const std::uint32_t sum = sum_squared_distances(endpoints.x.data(), endpoints.y.data(), endpoints.size(), px, py, c * inv_res,
                                                    s * inv_res, clipped_sq_.data(), g.width, g.height, off_map_sq_);
    particles.weight[i] *= std::exp(scale * static_cast<double>(sum));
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
