#pragma once
/// What one robot sends another when it detects it (paper Sec. III-B to III-D): the observer's
/// belief about the detected robot's position, compressed by one of six methods.

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace cmcl::localization {

/// The exchange methods; `kNone` is single-robot MCL (no message is ever sent).
enum class ExchangeMethod : std::uint8_t { kNone = 0, kNaive = 1, kThinning = 2, kFox = 3, kProrok = 4, kKMeans = 5, kCompressPP = 6 };

/// "mcl", "naive", "thinning", "fox", "prorok", "kmeans", "compresspp".
const char* method_name(ExchangeMethod method);
/// The method of a name above; false when the name is unknown.
bool parse_method(const std::string& name, ExchangeMethod& method);

/// Equal-weight hypotheses of the detected robot's position (naive, thinning, Compress++), m.
struct PointsPayload {
  std::vector<Eigen::Vector2f> points;
};

/// A leaf of Fox et al.'s density estimation tree: an axis-aligned box and its density, 1/m^2.
struct DetLeaf {
  Eigen::Vector2f min_m;
  Eigen::Vector2f max_m;
  float density = 0.0f;
};
struct DetPayload {
  std::vector<DetLeaf> leaves;
};

/// One of Prorok et al.'s cluster abstractions: the cluster's centroid pose, its weight, and the
/// mean and variance of the (range, bearing) of its hypotheses seen from the centroid, detection
/// noise included.
struct ProrokCluster {
  Eigen::Vector3f centroid;      ///< x m, y m, theta rad
  float weight = 0.0f;
  Eigen::Vector2f mean;          ///< range m, bearing rad
  Eigen::Vector2f variance;      ///< range m^2, bearing rad^2
};
struct ProrokPayload {
  std::vector<ProrokCluster> clusters;
};

/// A K-means cluster of hypotheses: mean, full covariance (xx, xy, yy) and weight.
struct GaussianCluster {
  Eigen::Vector2f mean_m;
  Eigen::Vector3f covariance_m2;  ///< xx, xy, yy (without detection noise)
  float weight = 0.0f;
};
struct KMeansPayload {
  std::vector<GaussianCluster> clusters;
};

/// A message as both robots see it; `encode_message` turns it into bytes.
struct ExchangeMessage {
  ExchangeMethod method = ExchangeMethod::kNaive;
  std::uint16_t sender = 0;
  std::uint16_t receiver = 0;
  double time_s = 0.0;            ///< detection time
  float range_m = 0.0f;           ///< the detection, observer frame
  float bearing_rad = 0.0f;
  std::variant<PointsPayload, DetPayload, ProrokPayload, KMeansPayload> payload;
};

}  // namespace cmcl::localization
