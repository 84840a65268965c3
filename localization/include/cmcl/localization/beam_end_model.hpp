#pragma once
/// Beam-end (likelihood-field) sensor model over the map's distance field (paper Sec. III-A):
/// weight factor = exp(-mean_b(d_b^2) / (2 sigma^2)), the geometric mean of per-beam Gaussians.

#include "cmcl/localization/localization_map.hpp"
#include "cmcl/localization/particles.hpp"

#include <span>
#include <vector>

namespace cmcl::localization {

/// A range scan in the robot frame, as plain data: beam i at angle_min + i * increment.
struct RangeScan {
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double range_max_m = 12.0;
  std::span<const float> ranges_m;
  std::span<const std::uint8_t> valid;  ///< 1 for a real return; no-hit beams are skipped
};

struct BeamEndModelConfig {
  double sigma_m = 0.5;          ///< sigma_obs (Table II)
  double max_distance_m = 2.0;   ///< distances are clipped here; off-map endpoints count as this
  int beam_stride = 1;           ///< use every k-th beam (1: all)
};

/// Evaluates the beam-end model for particle sets.
class BeamEndModel {
 public:
  BeamEndModel(const LocalizationMap& map, const BeamEndModelConfig& config);

  /// Robot-frame end points of the used beams of `scan`.
  std::vector<Eigen::Vector2f> endpoints(const RangeScan& scan) const;

  /// Multiplies weight[i] by the model's factor for particles [begin, end) given the end points.
  void weigh(ParticleSet& particles, std::span<const Eigen::Vector2f> endpoints, std::size_t begin, std::size_t end) const;

  /// log of the factor for one pose: -mean(d^2) / (2 sigma^2).
  double log_factor(const Pose2& map_T_robot, std::span<const Eigen::Vector2f> endpoints) const;

  const BeamEndModelConfig& config() const { return config_; }

 private:
  const LocalizationMap* map_;
  BeamEndModelConfig config_;
  std::vector<float> clipped_sq_;  ///< per cell, min(d, max)^2 (BM_Correction: one load per beam)
};

}  // namespace cmcl::localization
