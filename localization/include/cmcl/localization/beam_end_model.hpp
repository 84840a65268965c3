#pragma once
/// Beam-end (likelihood-field) sensor model over the map's distance field (paper Sec. III-A):
/// weight factor = exp(-mean_b(d_b^2) / (2 sigma^2)), the geometric mean of per-beam Gaussians;
/// or, robust, the geometric mean of per-beam mixtures (1 - z_rand) exp(-d^2 / (2 sigma^2)) + z_rand.

#include "cmcl/localization/beam_sum_kernels.hpp"
#include "cmcl/localization/localization_map.hpp"
#include "cmcl/localization/particles.hpp"

#include <algorithm>
#include <cstdint>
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
  double sigma_m = 0.5;         ///< sigma_obs (Table II)
  double max_distance_m = 2.0;  ///< distances are clipped here (at most 25 m); off-map endpoints count as this
  /// Beams weighed per scan: this many, evenly spaced, beam floor(j n / max_beams) for j <
  /// max_beams of n (nav2 AMCL's max_beams); 0: every beam (the paper).
  int max_beams = 0;
  /// Weight of a uniform outlier term beside the Gaussian (likelihood-field z_rand, z_hit = 1 -
  /// z_rand): 0 is the paper's model; else in [kMinOutlierWeight, 1).
  double z_rand = 0.0;
};

/// The smallest non-zero z_rand: -log(z_rand) must fit 16 bits in units of 1e-4.
inline constexpr double kMinOutlierWeight = 0.002;

/// Evaluates the beam-end model for particle sets.
class BeamEndModel {
 public:
  BeamEndModel(const LocalizationMap& map, const BeamEndModelConfig& config);

  /// Robot-frame end points of the used beams of `scan`, m.
  struct Endpoints {
    std::vector<float> x;
    std::vector<float> y;
    std::size_t size() const { return x.size(); }
  };
  Endpoints endpoints(const RangeScan& scan) const;

  /// Multiplies weight[i] by the model's factor for particles [begin, end) given the end points.
  void weigh(ParticleSet& particles, const Endpoints& endpoints, std::size_t begin, std::size_t end) const;

  /// log of the factor for one pose: -mean(d^2) / (2 sigma^2), or mean(log mixture(d)).
  double log_factor(const Pose2& map_T_robot, const Endpoints& endpoints) const;

  /// Squared clipped distances are stored in units of this many m^2, as 16-bit integers, so the
  /// sum over beams is exact in any order (identical in every vector version) and Env2's field
  /// (640 x 640 cells) takes 0.8 MB; a clip beyond 2.5 m takes the coarser unit clip^2 / 65535
  /// (docs/models.md).
  static constexpr double kSquaredDistanceUnit_m2 = 1e-4;
  /// The largest clip: the original's 20 m fits with a unit of 0.0061 m^2.
  static constexpr double kMaxDistance_m = 25.0;
  /// The unit of the stored squares for a clip of `max_distance_m`.
  static double squared_distance_unit_m2(double max_distance_m) {
    return std::max(kSquaredDistanceUnit_m2, max_distance_m * max_distance_m / 65535.0);
  }
  /// The robust model's per-beam -log likelihood is stored in these units.
  static constexpr double kLogUnit = 1e-4;

  const BeamEndModelConfig& config() const { return config_; }

 private:
  const LocalizationMap* map_;
  BeamEndModelConfig config_;
  /// Per cell, min(d, max)^2 in kSquaredDistanceUnit_m2 (the paper's model) or -log(mixture) in
  /// units of kLogUnit (robust), and one cell of padding.
  std::vector<std::uint16_t> cell_values_;
  std::uint32_t off_map_value_ = 0;
  double unit_m2_ = kSquaredDistanceUnit_m2;  ///< of the stored squares
  BeamSumKernel sum_;                         ///< the fastest version this CPU runs (BM_Correction_10000x667)
};

}  // namespace cmcl::localization
