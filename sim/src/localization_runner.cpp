#include "cmcl/sim/localization_runner.hpp"

#include "cmcl/localization/exchange_codec.hpp"
#include "cmcl/world/distance_field.hpp"

#include <chrono>
#include <cmath>

namespace cmcl::sim {

localization::LocalizationMap make_localization_map(const world::OccupancyGrid& grid) {
  const world::DistanceField field = world::compute_distance_field(grid, world::Obstacles::kOccupied);
  std::vector<std::uint8_t> free(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) free[i] = grid.cells[i] == world::Cell::kFree;
  return localization::LocalizationMap(grid, field.distance_m, std::move(free));
}

LocalizationRunner::LocalizationRunner(const scenarios::Scenario& scenario, const localization::LocalizationMap& map,
                                       const RunnerConfig& config, std::uint64_t seed)
    : scenario_(scenario),
      config_(config),
      truth_(scenario.robots.size(), scenario.steps_per_second, config.sample_rate_hz),
      estimates_(scenario.robots.size()),
      delocalized_at_s_(scenario.robots.size(), -1.0),
      first_message_s_(scenario.robots.size()),
      odometry_(scenario.robots.size()),
      channel_(scenario.channel, localization::Rng::stream(seed, "channel")) {
  for (const auto& spec : scenario.robots) {
    exchange_configs_.push_back(config.exchange);
    exchange_configs_.back().noise = spec.camera.noise;
    exchange_rngs_.push_back(localization::Rng::stream(seed, spec.name + "/exchange"));
    auto filter =
        std::make_unique<localization::ParticleFilter>(map, config.filter, localization::Rng::stream(seed, spec.name + "/filter"));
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
  odometry_[static_cast<std::size_t>(robot)] = p;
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
  exchange(step, d);
}

void LocalizationRunner::exchange(std::int64_t step, const Detection& d) {
  // Gate (paper Sec. III-B): the first detection of a robot always sends; later ones only after
  // the observer has moved gate_distance_m or turned gate_angle_rad since its last message to it.
  const auto key = std::pair{d.observer, d.target};
  const localization::Pose2& now = odometry_[static_cast<std::size_t>(d.observer)];
  if (const auto it = last_sent_from_.find(key); it != last_sent_from_.end()) {
    const localization::Pose2 moved = localization::relative_motion(it->second, now);
    if (std::hypot(moved.x, moved.y) < config_.gate_distance_m && std::abs(moved.theta) < config_.gate_angle_rad) return;
  }
  last_sent_from_[key] = now;
  const double t = step_time_s(step, scenario_.steps_per_second);
  auto& first = first_message_s_[static_cast<std::size_t>(d.target)];
  if (config_.method.is_mcl()) {
    // Single-robot MCL sends nothing; t0 is when the first message would have arrived.
    if (!first) first = channel_.delivery_time(t, 0);
    return;
  }
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto message =
      localization::compress_belief(config_.method, filters_[static_cast<std::size_t>(d.observer)]->particles(), d.measurement.range_m,
                                    d.measurement.bearing_rad, static_cast<std::uint16_t>(d.observer), static_cast<std::uint16_t>(d.target),
                                    t, exchange_config(d.observer), exchange_rngs_[static_cast<std::size_t>(d.observer)]);
  auto bytes = localization::encode_message(message);
  const double compress_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  ExchangeRecord record{t, std::nullopt, d.observer, d.target, bytes.size(), compress_ms, 0.0, std::move(message), std::nullopt};
  if (config_.keep_sender_beliefs) record.sender_belief = filters_[static_cast<std::size_t>(d.observer)]->particles();
  record.delivered_s = channel_.send(t, d.observer, d.target, exchanges_.size(), std::move(bytes));
  exchanges_.push_back(std::move(record));
}

void LocalizationRunner::deliver(double now_s) {
  for (const Packet& packet : channel_.deliver(now_s)) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const auto message = localization::decode_message(packet.bytes);
    localization::fuse_belief(message, *filters_[static_cast<std::size_t>(packet.receiver)], exchange_config(message.sender));
    const double fuse_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    auto& first = first_message_s_[static_cast<std::size_t>(packet.receiver)];
    if (!first) first = packet.deliver_s;
    exchanges_[packet.id].fuse_ms = fuse_ms;
  }
}

void LocalizationRunner::on_step_end(std::int64_t step) {
  deliver(step_time_s(step, scenario_.steps_per_second));
  truth_.on_step_end(step);
  if (step % truth_.sample_period_steps() != 0) return;
  const double t = step_time_s(step, scenario_.steps_per_second);
  for (std::size_t i = 0; i < filters_.size(); ++i) estimates_[i].push_back({t, filters_[i]->estimate().pose});
}

}  // namespace cmcl::sim
