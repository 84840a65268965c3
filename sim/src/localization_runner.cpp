#include "cmcl/sim/localization_runner.hpp"

#include "cmcl/localization/exchange_codec.hpp"
#include "cmcl/localization/fidelity.hpp"
#include "cmcl/world/distance_field.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace cmcl::sim {

localization::LocalizationMap make_localization_map(const world::OccupancyGrid& grid) {
  const world::DistanceField field = world::compute_distance_field(grid, world::Obstacles::kOccupied);
  std::vector<std::uint8_t> free(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) free[i] = grid.cells[i] == world::Cell::kFree;
  return localization::LocalizationMap(grid, field.distance_m, std::move(free));
}

double bits_on_link(const ExchangeRecord& e, double bandwidth_bps, double from_s, double to_s) {
  if (e.fate == Fate::kStale) return 0.0;
  const double bits = 8.0 * static_cast<double>(e.bytes), start = e.transmit_start_s;
  if (bandwidth_bps <= 0.0) return start >= from_s && start < to_s ? bits : 0.0;
  const double overlap = std::min(start + bits / bandwidth_bps, to_s) - std::max(start, from_s);
  return overlap > 0.0 ? overlap * bandwidth_bps : 0.0;
}

LocalizationRunner::LocalizationRunner(const scenarios::Scenario& scenario, const localization::LocalizationMap& map,
                                       const RunnerConfig& config, std::uint64_t seed)
    : scenario_(scenario),
      config_(config),
      seed_(seed),
      truth_(scenario.robots.size(), scenario.steps_per_second, config.sample_rate_hz),
      delocalized_at_s_(scenario.robots.size(), -1.0),
      odometry_(scenario.robots.size()),
      odometry_origin_(scenario.robots.size()) {
  if (config.methods.empty()) throw std::invalid_argument("LocalizationRunner: no method");
  std::vector<FilterPtr> filters;
  for (const auto& spec : scenario.robots) {
    exchange_configs_.push_back(config.exchange);
    exchange_configs_.back().noise = spec.camera.noise;
    exchange_configs_.back().set_original(scenario.original);
    exchange_configs_.back().fusion = scenario.exchange.fusion;
    if (scenario.exchange.fusion == localization::FusionRule::kTempered)
      exchange_configs_.back().fusion_beta = scenario.exchange.fusion_beta;
    localization::FilterConfig filter_config = config.filter;
    if (scenario.original.sensor_model) {
      // The original's sensor model, sharper for the observer than for the robot it delocalizes (docs/original.md).
      const bool receiver = spec.filter_init == scenarios::FilterInit::kDelocalized;
      filter_config.beam.sigma_m = receiver ? localization::kOriginalReceiverSigmaM : localization::kOriginalObserverSigmaM;
      filter_config.beam.max_distance_m = localization::kOriginalMaxDistanceM;
    }
    auto filter = std::make_shared<localization::ParticleFilter>(map, filter_config, Rng::stream(seed, spec.name + "/filter"));
    // The original starts every filter uniform, the observer's too (docs/original.md, "Filter starts").
    if (spec.filter_init == scenarios::FilterInit::kGlobal || scenario.original.filter_starts) {
      filter->init_global();
    } else if (spec.filter_init == scenarios::FilterInit::kHypotheses) {
      std::vector<Pose2> means;
      std::vector<double> weights;
      for (const auto& h : spec.prior) means.push_back(h.pose), weights.push_back(h.weight);
      filter->init_hypotheses(means, weights, spec.tracking_sigma);
    } else {
      filter->init_tracking(spec.start, spec.tracking_sigma);
    }
    distinct_.push_back({filter.get()});
    filters.push_back(std::move(filter));
  }
  // Every method starts from the same filters and identical copies of the exchange streams.
  for (const auto method : config.methods) {
    Branch b{method, filters, {}, Channel(scenario.channel, Rng::stream(seed, "channel")), {}, {}, {}, {}, {}, {}, {}, {}};
    for (const auto& spec : scenario.robots) b.exchange_rngs.push_back(Rng::stream(seed, spec.name + "/exchange"));
    b.first_message_s.resize(scenario.robots.size());
    b.estimates.resize(scenario.robots.size());
    b.update_ms.resize(scenario.robots.size());
    b.particle_counts.resize(scenario.robots.size());
    b.predict_ms.resize(scenario.robots.size(), 0.0);
    branches_.push_back(std::move(b));
  }
}

template <class F>
void LocalizationRunner::for_each_filter(int robot, F&& f) {
  for (localization::ParticleFilter* filter : distinct_[index(robot)]) f(*filter);
}

template <class F>
void LocalizationRunner::timed_for_each_filter(int robot, double t_s, F&& f) {
  using Clock = std::chrono::steady_clock;
  for (localization::ParticleFilter* filter : distinct_[index(robot)]) {
    const auto start = Clock::now();
    const bool corrected = f(*filter);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    for (Branch& b : branches_) {
      if (b.filters[index(robot)].get() != filter) continue;
      double& pending = b.predict_ms[index(robot)];
      if (!corrected) {
        pending += ms;
        continue;
      }
      b.update_ms[index(robot)].push_back(pending + ms);
      b.particle_counts[index(robot)].push_back({t_s, filter->particles().size()});
      pending = 0.0;
    }
  }
}

std::size_t LocalizationRunner::distinct_filters() const {
  std::size_t n = 0;
  for (const auto& d : distinct_) n += d.size();
  return n;
}

localization::ParticleFilter& LocalizationRunner::own_filter(Branch& branch, int robot) {
  FilterPtr& filter = branch.filters[index(robot)];
  if (filter.use_count() == 1) return *filter;
  // Copy on the first change: the copy carries the particles and the filter stream's state, so
  // from here on it sees exactly what a runner of this method alone would have.
  filter = std::make_shared<localization::ParticleFilter>(*filter);
  auto& distinct = distinct_[index(robot)];
  distinct.clear();
  for (const Branch& b : branches_) {
    localization::ParticleFilter* f = b.filters[index(robot)].get();
    if (std::find(distinct.begin(), distinct.end(), f) == distinct.end()) distinct.push_back(f);
  }
  return *filter;
}

void LocalizationRunner::on_ground_truth(std::int64_t step, int robot, const Pose2& p) { truth_.on_ground_truth(step, robot, p); }

void LocalizationRunner::on_odometry(std::int64_t step, int robot, const Pose2& p) {
  odometry_[index(robot)] = p;
  if (!odometry_origin_[index(robot)]) odometry_origin_[index(robot)] = p;
  timed_for_each_filter(robot, step_time_s(step, scenario_.steps_per_second), [&](localization::ParticleFilter& f) {
    f.on_odometry(p);
    return false;
  });
}

void LocalizationRunner::on_scan(std::int64_t step, int robot, const robots::Scan& scan) {
  const localization::RangeScan range_scan{scan.angle_min_rad, scan.angle_increment_rad, scan.range_max_m, scan.ranges_m, scan.hit};
  timed_for_each_filter(robot, step_time_s(step, scenario_.steps_per_second),
                        [&](localization::ParticleFilter& f) { return f.on_scan(range_scan); });
}

void LocalizationRunner::on_detection(std::int64_t step, const Detection& d) {
  truth_.on_detection(step, d);
  const double t = step_time_s(step, scenario_.steps_per_second);
  // Paper Sec. V-C: the detected robot is delocalized at its first detection.
  const auto target = index(d.target);
  // The original's receiver runs from t = 0 instead (docs/original.md, "Filter starts").
  if (scenario_.robots[target].filter_init == scenarios::FilterInit::kDelocalized && delocalized_at_s_[target] < 0.0 &&
      !scenario_.original.filter_starts) {
    delocalized_at_s_[target] = t;
    for_each_filter(d.target, [](localization::ParticleFilter& f) { f.init_global(); });
  }
  // Gate (paper Sec. III-B): the first detection of a robot always sends; later ones only after
  // the observer has moved gate_distance_m or turned gate_angle_rad since its last message to it.
  // The original measures from the odometry origin instead, gating the first detection too.
  const auto key = std::pair{d.observer, d.target};
  const Pose2& now = odometry_[index(d.observer)];
  const bool original = scenario_.original.exchange_gate;
  if (original && !last_sent_from_.contains(key)) last_sent_from_[key] = odometry_origin_[index(d.observer)].value_or(now);
  if (const auto it = last_sent_from_.find(key); it != last_sent_from_.end()) {
    const Pose2 moved = relative_motion(it->second, now);
    const double angle = original ? localization::kOriginalGateAngleRad : config_.gate_angle_rad;
    if (std::hypot(moved.x, moved.y) < config_.gate_distance_m && std::abs(moved.theta) < angle) return;
  }
  last_sent_from_[key] = now;
  for (Branch& branch : branches_) exchange(branch, t, d);
}

void LocalizationRunner::exchange(Branch& branch, double t, const Detection& d) {
  const bool mutual = scenario_.exchange.direction == scenarios::ExchangeDirection::kMutual;
  if (branch.method.is_mcl()) {
    // Single-robot MCL sends nothing; t0 is when the first message would have arrived (a robot
    // too unsure of itself would not have sent), a reply's too.
    const auto would_arrive = [&](int from, int to) {
      auto& first = branch.first_message_s[index(to)];
      if (!first && willing(*branch.filters[index(from)])) first = branch.channel.delivery_time(t, 0);
    };
    would_arrive(d.observer, d.target);
    if (mutual) would_arrive(d.target, d.observer);
    return;
  }
  send(branch, t, d, false);
  // Mutual: the detected robot answers with its own position, for the observer's detection.
  if (mutual && branch.method.info()->replies) send(branch, t, d, true);
}

bool LocalizationRunner::willing(const localization::ParticleFilter& sender, std::optional<localization::BeliefShape>* shape) const {
  const double max_spread = scenario_.exchange.max_sender_spread_m;
  if (max_spread <= 0.0) return true;
  const auto s = localization::belief_shape(sender.particles());
  if (shape) *shape = s;
  return s.spread_m <= max_spread;
}

void LocalizationRunner::send(Branch& branch, double t, const Detection& d, bool reply) {
  const int from = reply ? d.target : d.observer, to = reply ? d.observer : d.target;
  const localization::ParticleFilter& sender = *branch.filters[index(from)];
  // The exchange policy: a robot too unsure of itself does not send.
  std::optional<localization::BeliefShape> shape;
  if (!willing(sender, &shape)) return;
  const int limit = scenario_.exchange.max_messages;
  if (int& sent = branch.sent[{from, to}]; limit > 0 && sent++ >= limit) return;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto compress = reply ? localization::compress_reply : localization::compress_belief;
  // The detection noise is that of the observer's camera, whichever way the message goes.
  // Looked up once: in a shared library every use of a thread_local is a call.
  thread_local std::vector<Eigen::Vector2d> hypotheses_kept;
  std::vector<Eigen::Vector2d>& hypotheses = hypotheses_kept;
  auto message =
      compress(branch.method, sender.particles(), d.measurement.range_m, d.measurement.bearing_rad, static_cast<std::uint16_t>(from),
               static_cast<std::uint16_t>(to), t, exchange_config(d.observer), branch.exchange_rngs[index(from)], &hypotheses);
  // The original's point methods send the sender's stale set variance beside the points (docs/original.md, B1).
  if (scenario_.original.point_fusion && localization::is_point_method(branch.method)) {
    const auto& v = sender.stale_variance();
    message.stale_variance_m2 = std::array<float, 2>{static_cast<float>(v[0]), static_cast<float>(v[1])};
  }
  auto bytes = localization::encode_message(message);
  const double compress_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  ExchangeRecord record;
  record.sent_s = t;
  record.sender = from;
  record.receiver = to;
  record.bytes = bytes.size();
  record.compress_ms = compress_ms;
  record.message = std::move(message);
  // Compression works on a copy: the sender's particles are those the policy looked at.
  record.sender_shape = shape ? *shape : localization::belief_shape(sender.particles());
  const int about = reply ? from : to;
  record.fidelity =
      fidelity(record.message, hypotheses, truth_.known(about) ? std::optional(truth_.latest(about).translation()) : std::nullopt,
               branch.exchanges.size());
  if (config_.keep_sender_beliefs) record.sender_belief = sender.particles();
  const Transmission sent = branch.channel.send(t, from, to, branch.exchanges.size(), std::move(bytes));
  record.delivered_s = sent.delivered_s;
  record.transmit_start_s = sent.start_s;
  record.fate = sent.fate;
  branch.exchanges.push_back(std::move(record));
}

void LocalizationRunner::deliver(Branch& branch, double now_s) {
  for (const Packet& packet : branch.channel.deliver(now_s)) {
    // The truth's measures are not part of the fusion's time.
    const Pose2& truth = truth_.latest(packet.receiver);
    const bool known = truth_.known(packet.receiver);
    MessageFidelity& fidelity = branch.exchanges[packet.id].fidelity;
    if (known) fidelity.receiver_before = localization::pose_mass_near(branch.filters[index(packet.receiver)]->particles(), truth);
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const auto message = localization::decode_message(packet.bytes);
    // The detection noise of the observer's camera: the sender's, or for a reply the receiver's.
    const int observer = message.reply ? message.receiver : message.sender;
    localization::ParticleFilter& receiver = own_filter(branch, packet.receiver);
    fidelity.fused = localization::fuse_belief(message, receiver, exchange_config(observer));
    const double fuse_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    if (known) {
      fidelity.receiver_after = localization::pose_mass_near(receiver.particles(), truth);
      branch.pending_after_1s.push_back({packet.id, packet.deliver_s + 1.0});
    }
    auto& first = branch.first_message_s[index(packet.receiver)];
    if (!first) first = packet.deliver_s;
    branch.exchanges[packet.id].fuse_ms = fuse_ms;
  }
}

void LocalizationRunner::measure_after_1s(Branch& branch, double now_s) {
  std::erase_if(branch.pending_after_1s, [&](const std::pair<std::size_t, double>& due) {
    if (now_s < due.second - 1e-9) return false;
    ExchangeRecord& e = branch.exchanges[due.first];
    e.fidelity.receiver_after_1s = localization::pose_mass_near(branch.filters[index(e.receiver)]->particles(), truth_.latest(e.receiver));
    return true;
  });
}

MessageFidelity LocalizationRunner::fidelity(const localization::ExchangeMessage& message, const std::vector<Eigen::Vector2d>& hypotheses,
                                             const std::optional<Eigen::Vector2d>& truth, std::size_t index) const {
  const localization::MessageGeometry density = localization::message_density(message);
  MessageFidelity f;
  if (truth) {
    f.sender_truth_mass = localization::hypotheses_mass_within(hypotheses, *truth, localization::kTruthRadiusM);
    f.message_truth_mass = localization::density_mass_within(density, *truth, localization::kTruthRadiusM);
  }
  Rng rng = Rng::stream(seed_, "fidelity", index);
  f.message_mmd = localization::message_mmd(density, hypotheses, config_.exchange.of<localization::CompressPP>().lambda2, rng);
  return f;
}

void LocalizationRunner::on_step_end(std::int64_t step) {
  const double t = step_time_s(step, scenario_.steps_per_second);
  for (Branch& branch : branches_) deliver(branch, t), measure_after_1s(branch, t);
  truth_.on_step_end(step);
  if (step % truth_.sample_period_steps() != 0) return;
  for (std::size_t i = 0; i < scenario_.robots.size(); ++i) {
    // One estimate per distinct filter, shared by the methods that see it.
    std::vector<std::pair<const localization::ParticleFilter*, Pose2>> done;
    for (Branch& branch : branches_) {
      const localization::ParticleFilter* f = branch.filters[i].get();
      auto it = std::find_if(done.begin(), done.end(), [f](const auto& e) { return e.first == f; });
      if (it == done.end()) it = done.insert(done.end(), {f, f->estimate().pose});
      branch.estimates[i].push_back({t, it->second});
    }
  }
}

}  // namespace cmcl::sim
