#include "cmcl/localization/exchange.hpp"
#include "cmcl/core/pose.hpp"
#include "cmcl/localization/estimate.hpp"
#include "cmcl/localization/original_fusion.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <cmath>
#include <numbers>

namespace cmcl::localization {

// A registered method's message names its family: the payload does not say which method of it.
MethodId ExchangeMessage::method() const {
  return std::visit([]<class M>(const MethodPayload<M>&) { return MethodId::of<M>(); }, payload);
}

std::size_t ExchangeMessage::size() const {
  return std::visit([]<class M>(const MethodPayload<M>& p) { return M::size(p.value); }, payload);
}

void ExchangeConfig::set_size(int k) {
  Methods::for_each([&]<class M>(std::type_identity<M>) {
    if constexpr (requires(typename M::Config & c) { M::set_size(c, k); }) M::set_size(of<M>(), k);
  });
}

void ExchangeConfig::set_original(const OriginalBehaviours& b) {
  original = b;
  of<KMeans>().original = b.kmeans_clustering;
  of<Prorok>().original = b.prorok;
  of<Fox>().original = b.det;
}

void detection_hypotheses(const ParticleSet& observer, double range_m, double bearing_rad, std::vector<Eigen::Vector2d>& out) {
  out.resize(observer.size());
  RepeatedCosSin cos_sin;
  for (std::size_t j = 0; j < observer.size(); ++j) {
    double c, s;
    cos_sin(observer.theta[j] + bearing_rad, c, s);
    out[j] = {observer.x[j] + range_m * c, observer.y[j] + range_m * s};
  }
}

std::vector<Eigen::Vector2d> detection_hypotheses(const ParticleSet& observer, double range_m, double bearing_rad) {
  std::vector<Eigen::Vector2d> out;
  detection_hypotheses(observer, range_m, bearing_rad, out);
  return out;
}

namespace {

/// Resamples a copy of `particles` (low variance), maps it to position hypotheses at (range,
/// bearing) from each particle, and compresses those with `method`.
ExchangeMessage compress_positions(MethodId method, const ParticleSet& particles, double hypothesis_range_m, double hypothesis_bearing_rad,
                                   double range_m, double bearing_rad, std::uint16_t sender, std::uint16_t receiver, double time_s,
                                   const ExchangeConfig& config, Rng& rng, std::vector<Eigen::Vector2d>* hypotheses_out) {
  ExchangeMessage msg;
  msg.sender = sender;
  msg.receiver = receiver;
  msg.time_s = time_s;
  msg.range_m = static_cast<float>(range_m);
  msg.bearing_rad = static_cast<float>(bearing_rad);

  // Every method works on equal weights: resample a copy of the set (low variance).
  // The copies are kept per thread: fresh ones cost more in page faults than the work in them.
  // Looked up once: in a shared library every use of a thread_local is a call.
  thread_local ParticleSet resampled_kept, scratch_kept;
  ParticleSet& resampled = resampled_kept;
  ParticleSet& scratch = scratch_kept;
  thread_local std::vector<Eigen::Vector2d> hypotheses_kept;
  std::vector<Eigen::Vector2d>& hypotheses = hypotheses_kept;
  resampled = particles;
  resampled.normalize();
  low_variance_resample(resampled, rng, scratch);
  detection_hypotheses(resampled, hypothesis_range_m, hypothesis_bearing_rad, hypotheses);
  const CompressInput input{resampled, hypotheses, range_m, bearing_rad, config.noise, method.external()};
  msg.payload = method.visit(
      [&]<class M>(std::type_identity<M>) -> MessagePayload { return MethodPayload<M>{M::compress(input, config.of<M>(), rng)}; });
  if (hypotheses_out) *hypotheses_out = hypotheses;
  return msg;
}

}  // namespace

ExchangeMessage compress_belief(MethodId method, const ParticleSet& observer, double range_m, double bearing_rad, std::uint16_t sender,
                                std::uint16_t receiver, double time_s, const ExchangeConfig& config, Rng& rng,
                                std::vector<Eigen::Vector2d>* hypotheses) {
  return compress_positions(method, observer, range_m, bearing_rad, range_m, bearing_rad, sender, receiver, time_s, config, rng,
                            hypotheses);
}

ExchangeMessage compress_reply(MethodId method, const ParticleSet& own, double range_m, double bearing_rad, std::uint16_t sender,
                               std::uint16_t receiver, double time_s, const ExchangeConfig& config, Rng& rng,
                               std::vector<Eigen::Vector2d>* hypotheses) {
  if (!method.info() || !method.info()->replies) throw std::invalid_argument("compress_reply: the method cannot reply");
  // The hypotheses are the particles' own positions.
  ExchangeMessage msg = compress_positions(method, own, 0.0, 0.0, range_m, bearing_rad, sender, receiver, time_s, config, rng, hypotheses);
  msg.reply = true;
  return msg;
}

ExchangeMessage compress_point_set(MethodId method, const ParticleSet& points, std::optional<int> size, double lambda2,
                                   std::uint64_t seed) {
  ExchangeConfig config;
  config.of<CompressPP>().lambda2 = lambda2;
  if (size) {
    if (method.is_mcl() || method.info()->size_meaning.empty()) {
      throw std::invalid_argument(std::string(method.name()) + " decides its own output size");
    }
    config.set_size(*size);
  }
  Rng rng(seed);
  return compress_belief(method, points, 0.0, 0.0, 0, 1, 0.0, config, rng);
}

bool is_point_method(MethodId method) {
  return !method.is_mcl() && method.visit([]<class M>(std::type_identity<M>) { return std::is_base_of_v<PointSampleMethod, M>; });
}

double assumed_variance_m2(const ExchangeMessage& message, const ExchangeConfig& config) {
  if (config.original.detections && is_point_method(message.method())) return original_assumed_variance_m2(message.range_m);
  return config.noise.isotropic_variance_m2(message.range_m);
}

std::vector<double> message_likelihood(const ExchangeMessage& message, const ParticleSet& receiver, const ExchangeConfig& config) {
  if (auto factor = original_likelihood(message, receiver, config)) return std::move(*factor);
  const double var = assumed_variance_m2(message, config);
  return std::visit([&]<class M>(const MethodPayload<M>& p) { return M::likelihood(p.value, receiver, var); }, message.payload);
}

std::optional<Eigen::Vector2d> sample_proposal(const ExchangeMessage& message, const ExchangeConfig& config, Rng& rng) {
  // The original's K-means sends its variances with the detection noise in them.
  const bool noise_sent = std::holds_alternative<MethodPayload<KMeans>>(message.payload) && config.of<KMeans>().original;
  const double var = noise_sent ? 0.0 : assumed_variance_m2(message, config);
  return std::visit(
      [&]<class M>(const MethodPayload<M>& p) -> std::optional<Eigen::Vector2d> {
        if (!M::proposes(config.of<M>())) return std::nullopt;
        if (message.stale_variance_m2) return stale_variance_proposal(message, rng);
        return M::sample_proposal(p.value, var, rng);
      },
      message.payload);
}

MessageGeometry message_geometry(const ExchangeMessage& message) {
  return std::visit([]<class M>(const MethodPayload<M>& p) { return M::geometry(p.value); }, message.payload);
}

namespace {

/// p(x | M) where each receiver particle puts the position the message is about: the particle
/// itself, or for a reply T(d; x), where its detection puts the sender.
std::vector<double> message_factor(const ExchangeMessage& message, const ParticleSet& particles, const ExchangeConfig& config) {
  if (!message.reply) return message_likelihood(message, particles, config);
  ParticleSet sender_at = particles;
  std::vector<Eigen::Vector2d> at;
  detection_hypotheses(particles, message.range_m, message.bearing_rad, at);
  for (std::size_t i = 0; i < at.size(); ++i) sender_at.x[i] = at[i].x(), sender_at.y[i] = at[i].y();
  return message_likelihood(message, sender_at, config);
}

/// The gated rule's test (kGatedConfidentSpreadM, kGatedMinDensityRatio): whether a confident
/// receiver finds the message implausible.
bool implausible(const ExchangeMessage& message, const ParticleSet& particles, const std::vector<double>& factor,
                 const ExchangeConfig& config) {
  if (belief_shape(particles).spread_m > kGatedConfidentSpreadM) return false;
  double expected = 0.0, total = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) expected += particles.weight[i] * factor[i], total += particles.weight[i];
  const MessageGeometry g = message_geometry(message);
  ParticleSet at(g.points.size());
  for (std::size_t k = 0; k < g.points.size(); ++k) at.set(k, {g.points[k].x(), g.points[k].y(), 0.0});
  const std::vector<double> peaks = message_likelihood(message, at, config);
  const double peak = peaks.empty() ? 0.0 : *std::max_element(peaks.begin(), peaks.end());
  return total > 0.0 && expected / total < kGatedMinDensityRatio * peak;
}

}  // namespace

bool fuse_belief(const ExchangeMessage& message, ParticleFilter& receiver, const ExchangeConfig& config) {
  ParticleSet& particles = receiver.particles_mut();
  const double r = message.range_m, phi = message.bearing_rad;
  if (config.fusion == FusionRule::kProposalOnly) {
    particles.normalize();
  } else {
    const std::vector<double> factor = message_factor(message, particles, config);
    if (config.fusion == FusionRule::kGated && implausible(message, particles, factor, config)) return false;
    const double epsilon = original_without_epsilon(message, config) ? 0.0 : config.epsilon;
    const bool tempered = config.fusion == FusionRule::kTempered;
    double total = 0.0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
      total += particles.weight[i] *= tempered ? std::pow(factor[i] + epsilon, config.fusion_beta) : factor[i] + epsilon;
    }
    if (!(total > 0.0) || !std::isfinite(total)) {
      // Only the original's fusions, without epsilon, get here: its weights turn NaN, its statistics
      // too, and it recovers by a uniform re-initialisation (docs/original.md).
      receiver.init_global();
      return true;
    }
    // The original's DET fusion resamples as a correction does: only when N_eff is low.
    if (std::holds_alternative<MethodPayload<Fox>>(message.payload) && config.of<Fox>().original) {
      receiver.normalize_and_maybe_resample();
    } else {
      receiver.resample_now();
    }
  }
  const bool proposes = std::visit([&]<class M>(const MethodPayload<M>&) { return M::proposes(config.of<M>()); }, message.payload);
  if (!proposes) return true;
  // Reciprocal sampling (Prorok et al.): with probability alpha a particle is replaced by a sample
  // of the sender's proposal with a uniform heading (for a reply, placed so that it sees the
  // sample where it detected the sender), weight 1 / N.
  Rng& rng = receiver.rng();
  // The original's K-means gives its samples the weight 1 / N in integer arithmetic: 0.
  const bool weightless = config.original.kmeans_reciprocal && message.method() == MethodId::of<KMeans>();
  const double share = 1.0 / static_cast<double>(particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (rng.uniform01() >= config.reciprocal_alpha) continue;
    const auto p = sample_proposal(message, config, rng);
    if (!p) break;
    const double theta = rng.uniform(-std::numbers::pi, std::numbers::pi);
    const Eigen::Vector2d at = message.reply ? Eigen::Vector2d(p->x() - r * std::cos(theta + phi), p->y() - r * std::sin(theta + phi)) : *p;
    particles.set(i, {at.x(), at.y(), theta});
    if (weightless) particles.weight[i] = 0.0;
    // Resampled weights are 1 / N already; without the resampling the sample takes that share.
    else if (config.fusion == FusionRule::kProposalOnly)
      particles.weight[i] = share;
  }
  if (config.fusion == FusionRule::kProposalOnly) particles.normalize();
  return true;
}

}  // namespace cmcl::localization
