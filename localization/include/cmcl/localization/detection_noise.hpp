#pragma once
/// The camera's detection noise, one definition for the simulated camera and for the fusion that
/// models it (paper Sec. V-A; docs/models.md, docs/exchange-methods.md).

#include <cmath>

namespace cmcl::localization {

/// The detection ranges a camera can report and fusion can use: the noise is proportional to the
/// range, so at 0 the fused likelihood would be a Dirac and beyond 10 km its variance overflows
/// nothing useful. Scenarios, event logs and messages are checked against it.
inline constexpr double kMinDetectionRangeM = 1e-3;
inline constexpr double kMaxDetectionRangeM = 1e4;
inline bool valid_detection(double range_m, double bearing_rad) {
  // A bearing is an angle: within +-4 pi whatever its wrapping, and so always a finite float.
  return range_m >= kMinDetectionRangeM && range_m <= kMaxDetectionRangeM && std::abs(bearing_rad) <= 4.0 * 3.141592653589793;
}

/// Zero-mean noise on a detection at range r: sigma_range = rel * r, sigma_bearing. In the map
/// frame fusion takes it as isotropic with variance (rel r)^2 + (r sigma_bearing)^2.
struct DetectionNoise {
  double sigma_range_rel = 0.05;
  double sigma_bearing_rad = 0.03;

  double range_variance_m2(double range_m) const {
    const double s = sigma_range_rel * range_m;
    return s * s;
  }
  double bearing_variance_rad2() const { return sigma_bearing_rad * sigma_bearing_rad; }
  double isotropic_variance_m2(double range_m) const {
    const double a = sigma_range_rel * range_m, b = range_m * sigma_bearing_rad;
    return a * a + b * b;
  }
};

}  // namespace cmcl::localization
