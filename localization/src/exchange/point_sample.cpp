#include "cmcl/localization/exchange/point_sample.hpp"

#include "cmcl/localization/kernel_thinning.hpp"

#include <cmath>
#include <numbers>

namespace cmcl::localization {

PointPayload PointSampleMethod::select(std::span<const Eigen::Vector2d> hypotheses, std::span<const std::size_t> indices) {
  Payload p;
  p.points.reserve(indices.size());
  for (std::size_t i : indices) p.points.push_back(hypotheses[i].cast<float>());
  return p;
}

std::vector<double> PointSampleMethod::kernel_means(const Payload& payload, const ParticleSet& receiver, double variance_m2) {
  const std::size_t n = receiver.size();
  if (payload.points.empty()) return std::vector<double>(n, 0.0);
  PointSet2 q(static_cast<Eigen::Index>(payload.points.size()), 2);
  for (std::size_t j = 0; j < payload.points.size(); ++j) {
    q.row(static_cast<Eigen::Index>(j)) = payload.points[j].cast<double>().transpose();
  }
  PointSet2 p(static_cast<Eigen::Index>(n), 2);
  p.col(0) = Eigen::Map<const Eigen::VectorXd>(receiver.x.data(), static_cast<Eigen::Index>(n));
  p.col(1) = Eigen::Map<const Eigen::VectorXd>(receiver.y.data(), static_cast<Eigen::Index>(n));
  return gaussian_kernel_means(p, q, 2.0 * variance_m2);
}

std::vector<double> PointSampleMethod::likelihood(const Payload& payload, const ParticleSet& receiver, double noise_variance_m2) {
  std::vector<double> factor = kernel_means(payload, receiver, noise_variance_m2);
  if (payload.points.empty()) return factor;
  const double norm = 1.0 / (2.0 * std::numbers::pi * noise_variance_m2);
  for (double& f : factor) f *= norm;
  return factor;
}

std::optional<Eigen::Vector2d> PointSampleMethod::sample_proposal(const Payload& payload, double noise_variance_m2, Rng& rng) {
  if (payload.points.empty()) return std::nullopt;
  const double sigma = std::sqrt(noise_variance_m2);
  const Eigen::Vector2d d = payload.points[rng.uniform_index(payload.points.size())].cast<double>();
  const double nx = rng.normal(), ny = rng.normal();
  return d + sigma * Eigen::Vector2d(nx, ny);
}

MessageGeometry PointSampleMethod::geometry(const Payload& payload) {
  MessageGeometry g;
  g.points.reserve(payload.points.size());
  for (const auto& q : payload.points) g.points.push_back(q.cast<double>());
  g.weights.assign(payload.points.size(), 1.0 / static_cast<double>(payload.points.size()));
  return g;
}

void PointSampleMethod::encode(const Payload& payload, ByteWriter& writer) {
  for (const auto& p : payload.points) writer.f32(p.x()), writer.f32(p.y());
}

PointPayload PointSampleMethod::decode(ByteReader& reader, std::size_t count) {
  Payload p;
  p.points.resize(count);
  for (auto& q : p.points) q.x() = reader.f32(), q.y() = reader.f32();
  return p;
}

}  // namespace cmcl::localization
