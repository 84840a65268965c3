#include "cmcl/localization/original_fusion.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace cmcl::localization {
namespace {

/// The points of a point method's payload.
const PointPayload& points_of(const ExchangeMessage& message) {
  return std::visit(
      []<class M>(const MethodPayload<M>& p) -> const PointPayload& {
        if constexpr (std::is_base_of_v<PointSampleMethod, M>) {
          return p.value;
        } else {
          throw std::invalid_argument("a stale variance on a message of " + std::string(M::kInfo.name) + ", not a point method");
        }
      },
      message.payload);
}

/// The original's point fusion with the stale variance v_x as the kernel's (docs/original.md, B1).
std::vector<double> stale_variance_likelihood(const ExchangeMessage& message, const ParticleSet& receiver) {
  const PointPayload& payload = points_of(message);
  const double vx = (*message.stale_variance_m2)[0];
  if (vx <= 0.0) return std::vector<double>(receiver.size(), 0.0);  // exp(-d^2 / 0)
  return PointSampleMethod::kernel_means(payload, receiver, vx);
}

}  // namespace

std::optional<Eigen::Vector2d> stale_variance_proposal(const ExchangeMessage& message, Rng& rng) {
  const PointPayload& payload = points_of(message);
  if (payload.points.empty()) return std::nullopt;
  const double vx = (*message.stale_variance_m2)[0], vy = (*message.stale_variance_m2)[1];
  const Eigen::Vector2d d = payload.points[rng.uniform_index(payload.points.size())].cast<double>();
  const double nx = rng.normal(), ny = rng.normal();
  return d + Eigen::Vector2d(std::sqrt(std::abs(vx * std::cos(vy))) * nx, std::sqrt(std::abs(vx * std::sin(vy))) * ny);
}

std::optional<std::vector<double>> original_likelihood(const ExchangeMessage& message, const ParticleSet& receiver,
                                                       const ExchangeConfig& config) {
  if (message.stale_variance_m2) return stale_variance_likelihood(message, receiver);
  if (const auto* p = std::get_if<MethodPayload<KMeans>>(&message.payload); p && config.of<KMeans>().original) {
    auto factor = original_kmeans_likelihood(p->value, receiver);
    return factor ? *factor : std::vector<double>(receiver.size(), std::numeric_limits<double>::quiet_NaN());
  }
  if (const auto* p = std::get_if<MethodPayload<Prorok>>(&message.payload); p && config.of<Prorok>().original) {
    return prorok_original_likelihood(p->value, receiver);
  }
  return std::nullopt;
}

bool original_without_epsilon(const ExchangeMessage& message, const ExchangeConfig& config) {
  return (std::holds_alternative<MethodPayload<KMeans>>(message.payload) && config.of<KMeans>().original) ||
         (std::holds_alternative<MethodPayload<Prorok>>(message.payload) && config.of<Prorok>().original);
}

}  // namespace cmcl::localization
