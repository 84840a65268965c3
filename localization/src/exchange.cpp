#include "cmcl/localization/exchange.hpp"

#include "cmcl/localization/clustering.hpp"
#include "cmcl/localization/det_tree.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <cmath>
#include <numbers>
#include <numeric>

namespace cmcl::localization {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
/// Mahalanobis distance^2 beyond which a Gaussian term (< e^-32 of its peak) is left out; far
/// below the epsilon that every fused factor gets.
constexpr double kCutoff = 64.0;

struct MethodName {
  ExchangeMethod method;
  const char* name;
};
constexpr MethodName kNames[] = {{ExchangeMethod::kNone, "mcl"},         {ExchangeMethod::kNaive, "naive"},
                                 {ExchangeMethod::kThinning, "thinning"}, {ExchangeMethod::kFox, "fox"},
                                 {ExchangeMethod::kProrok, "prorok"},     {ExchangeMethod::kKMeans, "kmeans"},
                                 {ExchangeMethod::kCompressPP, "compresspp"}};

PointSet2 to_matrix(std::span<const Eigen::Vector2d> points) {
  PointSet2 m(static_cast<Eigen::Index>(points.size()), 2);
  for (std::size_t i = 0; i < points.size(); ++i) m.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  return m;
}

PointsPayload points_payload(std::span<const Eigen::Vector2d> hypotheses, std::span<const std::size_t> indices) {
  PointsPayload p;
  p.points.reserve(indices.size());
  for (std::size_t i : indices) p.points.push_back(hypotheses[i].cast<float>());
  return p;
}

/// K distinct indices of [0, n) drawn uniformly without replacement (partial Fisher-Yates).
std::vector<std::size_t> sample_without_replacement(std::size_t n, std::size_t k, Rng& rng) {
  std::vector<std::size_t> all(n);
  std::iota(all.begin(), all.end(), std::size_t{0});
  k = std::min(k, n);
  for (std::size_t i = 0; i < k; ++i) std::swap(all[i], all[i + rng.uniform_index(n - i)]);
  all.resize(k);
  return all;
}

/// Index drawn with probability proportional to `weights`.
template <class Weight>
std::size_t pick_by_weight(std::size_t n, Weight&& weight, Rng& rng) {
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) total += weight(i);
  double u = rng.uniform01() * total;
  for (std::size_t i = 0; i < n; ++i) {
    if (u < weight(i)) return i;
    u -= weight(i);
  }
  return n - 1;
}

}  // namespace

const char* method_name(ExchangeMethod method) {
  for (const auto& m : kNames) {
    if (m.method == method) return m.name;
  }
  return "unknown";
}

bool parse_method(const std::string& name, ExchangeMethod& method) {
  for (const auto& m : kNames) {
    if (name == m.name) {
      method = m.method;
      return true;
    }
  }
  return false;
}

std::vector<Eigen::Vector2d> detection_hypotheses(const ParticleSet& observer, double range_m, double bearing_rad) {
  std::vector<Eigen::Vector2d> out(observer.size());
  for (std::size_t j = 0; j < observer.size(); ++j) {
    const double a = observer.theta[j] + bearing_rad;
    out[j] = {observer.x[j] + range_m * std::cos(a), observer.y[j] + range_m * std::sin(a)};
  }
  return out;
}

ExchangeMessage compress_belief(ExchangeMethod method, const ParticleSet& observer, double range_m, double bearing_rad,
                                std::uint16_t sender, std::uint16_t receiver, double time_s, const ExchangeConfig& config,
                                Rng& rng) {
  ExchangeMessage msg;
  msg.method = method;
  msg.sender = sender;
  msg.receiver = receiver;
  msg.time_s = time_s;
  msg.range_m = static_cast<float>(range_m);
  msg.bearing_rad = static_cast<float>(bearing_rad);

  // Every method works on equal weights: resample a copy of the observer's set (low variance).
  ParticleSet resampled = observer, scratch;
  resampled.normalize();
  low_variance_resample(resampled, rng, scratch);
  const auto hypotheses = detection_hypotheses(resampled, range_m, bearing_rad);
  const double sigma_r = config.noise.sigma_range_rel * range_m;

  switch (method) {
    case ExchangeMethod::kNaive: {
      std::vector<std::size_t> all(hypotheses.size());
      std::iota(all.begin(), all.end(), std::size_t{0});
      msg.payload = points_payload(hypotheses, all);
      break;
    }
    case ExchangeMethod::kThinning:
      msg.payload = points_payload(hypotheses, sample_without_replacement(hypotheses.size(), static_cast<std::size_t>(config.thinning_k), rng));
      break;
    case ExchangeMethod::kCompressPP: {
      const auto coreset = compresspp_kt(to_matrix(hypotheses), config.compresspp, rng());
      msg.payload = points_payload(hypotheses, coreset);
      break;
    }
    case ExchangeMethod::kFox:
      msg.payload = build_density_tree(hypotheses, config.fox_max_leaves, config.fox_min_leaf);
      break;
    case ExchangeMethod::kProrok:
      msg.payload = prorok_clusters(resampled, hypotheses, config.prorok_k, sigma_r * sigma_r,
                                    config.noise.sigma_bearing_rad * config.noise.sigma_bearing_rad);
      break;
    case ExchangeMethod::kKMeans:
      msg.payload = kmeans_clusters(hypotheses, config.kmeans_k, config.kmeans_iterations, rng);
      break;
    case ExchangeMethod::kNone:
      break;
  }
  return msg;
}

std::vector<double> message_likelihood(const ExchangeMessage& message, const ParticleSet& receiver, const ExchangeConfig& config) {
  const std::size_t n = receiver.size();
  std::vector<double> factor(n, 0.0);
  const double var = config.noise.isotropic_variance_m2(message.range_m);
  if (const auto* points = std::get_if<PointsPayload>(&message.payload)) {
    // Eq. (naive / thinning / Compress++): (1/K) sum_j N(x; d_j, var I).
    if (points->points.empty()) return factor;
    PointSet2 q(static_cast<Eigen::Index>(points->points.size()), 2);
    for (std::size_t j = 0; j < points->points.size(); ++j) q.row(static_cast<Eigen::Index>(j)) = points->points[j].cast<double>().transpose();
    PointSet2 p(static_cast<Eigen::Index>(n), 2);
    p.col(0) = Eigen::Map<const Eigen::VectorXd>(receiver.x.data(), static_cast<Eigen::Index>(n));
    p.col(1) = Eigen::Map<const Eigen::VectorXd>(receiver.y.data(), static_cast<Eigen::Index>(n));
    factor = gaussian_kernel_means(p, q, 2.0 * var);
    const double norm = 1.0 / (kTwoPi * var);
    for (double& f : factor) f *= norm;
  } else if (const auto* det = std::get_if<DetPayload>(&message.payload)) {
    for (std::size_t i = 0; i < n; ++i) factor[i] = tree_density(*det, {receiver.x[i], receiver.y[i]});
  } else if (const auto* prorok = std::get_if<ProrokPayload>(&message.payload)) {
    // sum_k W_k N((rho, beta)(x; C_k); mu_k, Sigma_k), bearing differences wrapped. A cluster
    // whose range term alone exceeds kCutoff contributes < exp(-kCutoff / 2) of its peak: skipped.
    for (std::size_t i = 0; i < n; ++i) {
      double f = 0.0;
      for (const auto& c : prorok->clusters) {
        const double vr = c.variance.x(), vb = c.variance.y();
        const double dx = receiver.x[i] - c.centroid.x(), dy = receiver.y[i] - c.centroid.y();
        const double dr = std::sqrt(dx * dx + dy * dy) - c.mean.x();
        if (dr * dr / vr > kCutoff) continue;
        const double db = wrap_angle(std::atan2(dy, dx) - c.centroid.z() - c.mean.y());
        f += c.weight * std::exp(-0.5 * (dr * dr / vr + db * db / vb)) / (kTwoPi * std::sqrt(vr * vb));
      }
      factor[i] = f;
    }
  } else if (const auto* kmeans = std::get_if<KMeansPayload>(&message.payload)) {
    // sum_k W_k N(x; c_k, Sigma_k + var I).
    for (const auto& c : kmeans->clusters) {
      Eigen::Matrix2d s;
      s << c.covariance_m2.x() + var, c.covariance_m2.y(), c.covariance_m2.y(), c.covariance_m2.z() + var;
      const Eigen::Matrix2d inv = s.inverse();
      const double norm = c.weight / (kTwoPi * std::sqrt(s.determinant()));
      for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d d(receiver.x[i] - c.mean_m.x(), receiver.y[i] - c.mean_m.y());
        const double q = d.dot(inv * d);
        if (q <= kCutoff) factor[i] += norm * std::exp(-0.5 * q);
      }
    }
  }
  return factor;
}

bool sample_proposal(const ExchangeMessage& message, const ExchangeConfig& config, Rng& rng, Eigen::Vector2d& position) {
  const double sigma = std::sqrt(config.noise.isotropic_variance_m2(message.range_m));
  if (const auto* points = std::get_if<PointsPayload>(&message.payload)) {
    if (points->points.empty()) return false;
    const Eigen::Vector2d d = points->points[rng.uniform_index(points->points.size())].cast<double>();
    const double nx = rng.normal(), ny = rng.normal();
    position = d + sigma * Eigen::Vector2d(nx, ny);
    return true;
  }
  if (const auto* det = std::get_if<DetPayload>(&message.payload)) {
    if (!config.fox_reciprocal || det->leaves.empty()) return false;
    const auto& leaves = det->leaves;
    const std::size_t k = pick_by_weight(
        leaves.size(),
        [&](std::size_t i) {
          const Eigen::Vector2f e = leaves[i].max_m - leaves[i].min_m;
          return static_cast<double>(leaves[i].density) * e.x() * e.y();
        },
        rng);
    const double u = rng.uniform01(), v = rng.uniform01();
    position = leaves[k].min_m.cast<double>() + Eigen::Vector2d(u, v).cwiseProduct((leaves[k].max_m - leaves[k].min_m).cast<double>());
    return true;
  }
  if (const auto* prorok = std::get_if<ProrokPayload>(&message.payload)) {
    if (prorok->clusters.empty()) return false;
    const auto& c = prorok->clusters[pick_by_weight(prorok->clusters.size(), [&](std::size_t i) { return double(prorok->clusters[i].weight); }, rng)];
    const double rho = c.mean.x() + std::sqrt(c.variance.x()) * rng.normal();
    const double beta = c.mean.y() + std::sqrt(c.variance.y()) * rng.normal();
    const double a = c.centroid.z() + beta;
    position = c.centroid.head<2>().cast<double>() + rho * Eigen::Vector2d(std::cos(a), std::sin(a));
    return true;
  }
  if (const auto* kmeans = std::get_if<KMeansPayload>(&message.payload)) {
    if (kmeans->clusters.empty()) return false;
    const auto& c = kmeans->clusters[pick_by_weight(kmeans->clusters.size(), [&](std::size_t i) { return double(kmeans->clusters[i].weight); }, rng)];
    const double var = sigma * sigma;
    Eigen::Matrix2d s;
    s << c.covariance_m2.x() + var, c.covariance_m2.y(), c.covariance_m2.y(), c.covariance_m2.z() + var;
    const Eigen::Matrix2d l = s.llt().matrixL();
    const double nx = rng.normal(), ny = rng.normal();
    position = c.mean_m.cast<double>() + l * Eigen::Vector2d(nx, ny);
    return true;
  }
  return false;
}

void message_representatives(const ExchangeMessage& m, std::vector<Eigen::Vector2d>& points, std::vector<double>& weights) {
  if (const auto* p = std::get_if<PointsPayload>(&m.payload)) {
    for (const auto& q : p->points) points.push_back(q.cast<double>()), weights.push_back(1.0);
  } else if (const auto* det = std::get_if<DetPayload>(&m.payload)) {
    for (const auto& l : det->leaves) {
      const Eigen::Vector2d e = (l.max_m - l.min_m).cast<double>();
      points.push_back(0.5 * (l.min_m + l.max_m).cast<double>());
      weights.push_back(l.density * e.x() * e.y());  // the leaf's probability mass
    }
  } else if (const auto* pr = std::get_if<ProrokPayload>(&m.payload)) {
    for (const auto& c : pr->clusters) {
      const double a = c.centroid.z() + c.mean.y();
      points.push_back(c.centroid.head<2>().cast<double>() + c.mean.x() * Eigen::Vector2d(std::cos(a), std::sin(a)));
      weights.push_back(c.weight);
    }
  } else if (const auto* km = std::get_if<KMeansPayload>(&m.payload)) {
    for (const auto& c : km->clusters) points.push_back(c.mean_m.cast<double>()), weights.push_back(c.weight);
  }
  double total = 0.0;
  for (double w : weights) total += w;
  for (double& w : weights) w /= total;
}

void fuse_belief(const ExchangeMessage& message, ParticleFilter& receiver, const ExchangeConfig& config) {
  ParticleSet& particles = receiver.particles_mut();
  const auto factor = message_likelihood(message, particles, config);
  for (std::size_t i = 0; i < particles.size(); ++i) particles.weight[i] *= factor[i] + config.epsilon;
  receiver.resample_now();
  const bool has_proposal = !std::holds_alternative<DetPayload>(message.payload) || config.fox_reciprocal;
  if (!has_proposal) return;
  // Reciprocal sampling (Prorok et al.): with probability alpha a particle is replaced by a sample
  // of the sender's proposal with a uniform heading.
  Rng& rng = receiver.rng();
  Eigen::Vector2d p;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (rng.uniform01() >= config.reciprocal_alpha) continue;
    if (!sample_proposal(message, config, rng, p)) break;
    particles.set(i, {p.x(), p.y(), rng.uniform(-std::numbers::pi, std::numbers::pi)});
  }
}

}  // namespace cmcl::localization
