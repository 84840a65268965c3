#pragma once
/// Localization metrics of the paper (Sec. V-D, docs/metrics.md): convergence time, success,
/// ATE after convergence, and the convergence curve.

#include "cmcl/core/pose.hpp"

#include <optional>
#include <vector>

namespace cmcl::eval {

/// Ground truth and estimate at one sample time.
struct Sample {
  double t_s = 0.0;
  Pose2 truth;
  Pose2 estimate;
};

struct Thresholds {
  double position_m = 0.3;
  double heading_rad = 0.3;
  double max_outside_fraction = 0.05;     ///< of the remaining sequence, after convergence
  double converge_within_fraction = 0.9;  ///< of the sequence after t0, for success
};

double position_error(const Sample& s);
/// |wrap(truth - estimate)|, rad.
double heading_error(const Sample& s);
bool within(const Sample& s, const Thresholds& th);

struct RobotMetrics {
  double t0_s = 0.0;                    ///< arrival of the first message (or when it would have arrived)
  std::optional<double> convergence_s;  ///< t_c - t0
  bool success = false;
  std::optional<double> ate_position_m;  ///< RMSE over [t_c, T_end]
  std::optional<double> ate_heading_rad;
  double final_position_error_m = 0.0;
  double final_heading_error_rad = 0.0;
  double mean_position_error_m = 0.0;  ///< over [t0, T_end]
  double mean_heading_error_rad = 0.0;
};

/// Metrics of one robot's run. `samples` are equally spaced (the spacing is the time a sample
/// stands for) and sorted by time.
RobotMetrics compute_metrics(const std::vector<Sample>& samples, double t0_s, const Thresholds& th = {});

/// Fraction of runs within the thresholds at t0 + tau for each tau in `taus` (runs that have ended
/// by then count as they were at their last sample).
std::vector<double> convergence_curve(const std::vector<std::vector<Sample>>& runs, const std::vector<double>& t0s,
                                      const std::vector<double>& taus, const Thresholds& th = {});

}  // namespace cmcl::eval
