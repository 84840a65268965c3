#include "cmcl/sim/localization_runner.hpp"

#include "cmcl/world/distance_field.hpp"

namespace cmcl::sim {

localization::LocalizationMap make_localization_map(const world::OccupancyGrid& grid) {
  const world::DistanceField field = world::compute_distance_field(grid, world::Obstacles::kOccupied);
  std::vector<std::uint8_t> free(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) free[i] = grid.cells[i] == world::Cell::kFree;
  return localization::LocalizationMap({grid.width, grid.height, grid.resolution_m, grid.origin_m}, field.distance_m, std::move(free));
}

LocalizationRunner::LocalizationRunner(const scenarios::Scenario& scenario, const localization::LocalizationMap& map,
                                       const RunnerConfig& config, std::uint64_t seed)
    : scenario_(scenario),
      truth_(scenario.robots.size(), scenario.steps_per_second, config.sample_rate_hz),
      estimates_(scenario.robots.size()),
      delocalized_at_s_(scenario.robots.size(), -1.0) {
  for (const auto& spec : scenario.robots) {
    auto filter = std::make_unique<localization::ParticleFilter>(map, config.filter,
                                                                 localization::Rng::stream(seed, spec.name + "/filter"));
    if (spec.filter_init == scenarios::FilterInit::kGlobal) {
      filter->init_global();
    } else {
      filter->init_tracking(spec.start, spec.tracking_sigma);
    }
    filters_.push_back(std::move(filter));
  }
}

void LocalizationRunner::on_ground_truth(std::int64_t step, int robot, const localization::Pose2& p) {
  truth_.on_ground_truth(step, robot, p);
}

void LocalizationRunner::on_odometry(std::int64_t, int robot, const localization::Pose2& p) {
  filters_[static_cast<std::size_t>(robot)]->on_odometry(p);
}

void LocalizationRunner::on_scan(std::int64_t, int robot, const robots::Scan& scan) {
  filters_[static_cast<std::size_t>(robot)]->on_scan(
      {scan.angle_min_rad, scan.angle_increment_rad, scan.range_max_m, scan.ranges_m, scan.hit});
}

void LocalizationRunner::on_detection(std::int64_t step, const Detection& d) {
  truth_.on_detection(step, d);
  const double t = step_time_s(step, scenario_.steps_per_second);
  // Paper Sec. V-C: the detected robot is delocalized at its first detection.
  const auto target = static_cast<std::size_t>(d.target);
  if (scenario_.robots[target].filter_init == scenarios::FilterInit::kDelocalized && delocalized_at_s_[target] < 0.0) {
    delocalized_at_s_[target] = t;
    filters_[target]->init_global();
  }
}

void LocalizationRunner::on_step_end(std::int64_t step) {
  truth_.on_step_end(step);
  if (step % truth_.sample_period_steps() != 0) return;
  const double t = step_time_s(step, scenario_.steps_per_second);
  for (std::size_t i = 0; i < filters_.size(); ++i) estimates_[i].push_back({t, filters_[i]->estimate().pose});
}

}  // namespace cmcl::sim
