#include "cmcl/localization/particle_filter.hpp"

#include <stdexcept>

#include <cmath>
#include <numbers>
#include <thread>

namespace cmcl::localization {

ParticleFilter::ParticleFilter(const LocalizationMap& map, const FilterConfig& config, Rng rng)
    : map_(&map), config_(config), beam_(map, config.beam), rng_(rng), particles_(static_cast<std::size_t>(config.particles)) {}

void ParticleFilter::init_global() {
  ParticleSet& particles = changed();
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const Eigen::Vector2d p = map_->sample_free(rng_);
    particles.set(i, {p.x(), p.y(), rng_.uniform(-std::numbers::pi, std::numbers::pi)});
  }
  particles.reset_weights();
  initialised();
}

void ParticleFilter::initialised() {
  const double n = static_cast<double>(particles_.size());
  double mx = 0.0, my = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) mx += particles_.x[i], my += particles_.y[i];
  mx /= n, my /= n;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    sxx += (particles_.x[i] - mx) * (particles_.x[i] - mx);
    syy += (particles_.y[i] - my) * (particles_.y[i] - my);
  }
  stale_variance_ = {sxx / n, syy / n};
}

Pose2 ParticleFilter::draw_around(const Pose2& mean, const std::array<double, 3>& sigma) {
  const double x = mean.x + sigma[0] * rng_.normal();
  const double y = mean.y + sigma[1] * rng_.normal();
  const double t = mean.theta + sigma[2] * rng_.normal();
  return {x, y, wrap_angle(t)};
}

void ParticleFilter::init_tracking(const Pose2& mean, const std::array<double, 3>& sigma) {
  ParticleSet& particles = changed();
  for (std::size_t i = 0; i < particles.size(); ++i) particles.set(i, draw_around(mean, sigma));
  particles.reset_weights();
  initialised();
}

void ParticleFilter::init_hypotheses(const std::vector<Pose2>& means, const std::vector<double>& weights,
                                     const std::array<double, 3>& sigma) {
  if (means.empty() || means.size() != weights.size())
    throw std::invalid_argument("init_hypotheses: one weight per hypothesis, at least one");
  double total = 0.0;
  for (const double w : weights) total += w;
  ParticleSet& particles = changed();
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const double u = rng_.uniform01() * total;
    std::size_t k = 0;
    for (double cumulative = weights[0]; k + 1 < means.size() && u >= cumulative; cumulative += weights[++k]) {
    }
    particles.set(i, draw_around(means[k], sigma));
  }
  particles.reset_weights();
  initialised();
}

bool ParticleFilter::on_odometry(const Pose2& odom_T_robot) {
  if (!last_odometry_) {
    last_odometry_ = odom_T_robot;
    return false;
  }
  const Pose2 u = relative_motion(*last_odometry_, odom_T_robot);
  if (std::hypot(u.x, u.y) < config_.trigger_distance_m && std::abs(u.theta) < config_.trigger_angle_rad) return false;
  predict(u);
  last_odometry_ = odom_T_robot;
  return true;
}

bool ParticleFilter::on_scan(const RangeScan& scan) {
  if (!predicted_since_correction_) return false;
  correct(scan);
  return true;
}

void ParticleFilter::predict(const Pose2& u) {
  config_.motion.sample(changed(), u, rng_, noise_);
  if (config_.redraw_outside_free) {
    const double w = 1.0 / static_cast<double>(particles_.size());
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      if (map_->is_free(particles_.x[i], particles_.y[i])) continue;
      const Eigen::Vector2d p = map_->sample_free(rng_);
      particles_.set(i, {p.x(), p.y(), rng_.uniform(-std::numbers::pi, std::numbers::pi)});
      particles_.weight[i] = w;
      stale_variance_ = {0.0, 0.0};
    }
  }
  predicted_since_correction_ = true;
}

void ParticleFilter::weigh(const BeamEndModel::Endpoints& endpoints) {
  const std::size_t n = particles_.size();
  const int threads = std::max(1, config_.threads);
  if (threads == 1 || n < 256) {
    beam_.weigh(particles_, endpoints, 0, n);
    return;
  }
  // Each particle's factor depends only on itself: any split gives the same bits.
  std::vector<std::thread> workers;
  const std::size_t chunk = (n + static_cast<std::size_t>(threads) - 1) / static_cast<std::size_t>(threads);
  for (int t = 1; t < threads; ++t) {
    const std::size_t begin = std::min(n, chunk * static_cast<std::size_t>(t));
    const std::size_t end = std::min(n, begin + chunk);
    workers.emplace_back([this, &endpoints, begin, end] { beam_.weigh(particles_, endpoints, begin, end); });
  }
  beam_.weigh(particles_, endpoints, 0, std::min(n, chunk));
  for (auto& w : workers) w.join();
}

void ParticleFilter::correct(const RangeScan& scan) {
  changed();
  const auto endpoints = beam_.endpoints(scan);
  weigh(endpoints);
  normalize_and_maybe_resample();
  predicted_since_correction_ = false;
  ++corrections_;
}

bool ParticleFilter::normalize_and_maybe_resample() {
  changed().normalize();
  return resample_if_needed(particles_, config_.resample_threshold, rng_, scratch_, config_.kld, max_particles());
}

void ParticleFilter::resample_now() {
  changed().normalize();
  if (config_.kld.enabled) {
    kld_resample(particles_, config_.kld, max_particles(), rng_, scratch_);
  } else {
    low_variance_resample(particles_, rng_, scratch_);
  }
}

std::size_t ParticleFilter::max_particles() const {
  return static_cast<std::size_t>(config_.kld.max_particles > 0 ? config_.kld.max_particles : config_.particles);
}

}  // namespace cmcl::localization
