#include "cmcl/localization/original_fusion.hpp"

#include "cmcl/localization/kernel_thinning.hpp"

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
  if (vx <= 0.0 || payload.points.empty()) return std::vector<double>(receiver.size(), 0.0);  // exp(-d^2 / 0)
  PointSet2 q(static_cast<Eigen::Index>(payload.points.size()), 2), p(static_cast<Eigen::Index>(receiver.size()), 2);
  for (std::size_t j = 0; j < payload.points.size(); ++j)
    q.row(static_cast<Eigen::Index>(j)) = payload.points[j].cast<double>().transpose();
  p.col(0) = Eigen::Map<const Eigen::VectorXd>(receiver.x.data(), static_cast<Eigen::Index>(receiver.size()));
  p.col(1) = Eigen::Map<const Eigen::VectorXd>(receiver.y.data(), static_cast<Eigen::Index>(receiver.size()));
  return gaussian_kernel_means(p, q, 2.0 * vx);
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
