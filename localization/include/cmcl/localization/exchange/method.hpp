#pragma once
/// What an exchange method is (paper Sec. III-B to III-D, docs/exchange-methods.md): a unit that
/// turns the observer's detection hypotheses into a payload, encodes and decodes it, and gives the
/// receiver the payload's likelihood p(x_B | M) and a proposal for reciprocal sampling.
///
/// A method is a struct of static functions, one header and source in this folder, and one row in
/// `registry.hpp`. The `ExchangeMethodUnit` concept below is the whole interface; everything else
/// (compress_belief, fuse_belief, the codec, the CLI, the tables, the pictures) is written once
/// against it.

#include "cmcl/localization/detection_noise.hpp"
#include "cmcl/localization/exchange/wire.hpp"
#include "cmcl/localization/particles.hpp"
#include "cmcl/core/random.hpp"

#include <Eigen/Core>

#include <concepts>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace cmcl::localization {

/// A method's registry row: how users, tables and the wire name it.
struct MethodInfo {
  std::string_view name;           ///< CLI value and table column: "naive", "compresspp", ...
  std::string_view summary;        ///< one line for --help
  std::uint8_t codec_tag = 0;      ///< byte 3 of the wire format; never reused
  std::size_t element_floats = 0;  ///< float32 values per payload element on the wire
  std::string_view element;        ///< what an element is, for pictures: "points", "DET leaves", ...
  std::string_view size_meaning;   ///< what `--k` sets (empty: the method chooses its own size)
  bool compresses = true;          ///< false for the method that sends every hypothesis
  /// Whether its payload can describe the sender's own position (a reply, docs/messages.md): not
  /// for a payload made of the observer's poses and its measurement in polar form.
  bool replies = true;
  /// A family of methods registered at run time (exchange/external.hpp): a row of the registry,
  /// but no method by itself.
  bool external = false;
};

struct ExternalMethod;

/// What the observer hands a method at a detection (range r, bearing phi): its particle set after
/// low-variance resampling (equal weights) and one hypothesis of the detected robot's position per
/// particle, T(d; x_j) = (x_j + r cos(theta_j + phi), y_j + r sin(theta_j + phi)).
struct CompressInput {
  const ParticleSet& resampled;
  std::span<const Eigen::Vector2d> hypotheses;
  double range_m = 0.0;
  double bearing_rad = 0.0;
  DetectionNoise noise;
  const ExternalMethod* external = nullptr;  ///< the registration, for a method registered at run time
};

/// A payload as geometry, for pictures, figures and `cmcl compress`: weighted representative
/// points (weights sum to 1) and, where the method has them, the boxes or Gaussians behind them.
struct MessageGeometry {
  struct Box {
    Eigen::Vector2d min_m, max_m;
    double density = 0.0;  ///< 1/m^2
  };
  struct Gaussian {
    Eigen::Vector2d mean_m;
    Eigen::Matrix2d covariance_m2;  ///< without detection noise
  };
  std::vector<Eigen::Vector2d> points;
  std::vector<double> weights;
  std::vector<Box> boxes;
  std::vector<Gaussian> gaussians;
};

/// The interface of an exchange method M:
/// - `M::kInfo`, its registry row; `M::Config`, its parameters with the paper's defaults;
///   `M::Payload`, what it sends.
/// - `compress(input, config, rng)`: the observer's side; all randomness from `rng`, the
///   observer's exchange stream.
/// - `likelihood(payload, receiver, noise_variance_m2)`: p(x_i | M) for every receiver particle i,
///   the detection noise (isotropic, m^2) convolved in; without the fusion epsilon.
/// - `proposes(config)`: whether the receiver reciprocal-samples from this method at all;
///   `sample_proposal(payload, noise_variance_m2, rng)`: one position, nothing for an empty payload.
/// - `geometry(payload)`: the payload as representatives (and boxes or Gaussians).
/// - `size(payload)`: its element count; `encode` writes the elements (kInfo.element_floats
///   float32 each), `decode` reads `count` of them and throws MessageError on invalid values.
/// - optional `set_size(config, k)`: the `--k` knob, when kInfo.size_meaning is not empty.
template <class M>
concept ExchangeMethodUnit = requires(const typename M::Payload& payload, const typename M::Config& config, const CompressInput& input,
                                      const ParticleSet& receiver, double noise_variance_m2, Rng& rng, ByteWriter& writer,
                                      ByteReader& reader, std::size_t count) {
  { M::kInfo } -> std::convertible_to<MethodInfo>;
  { M::compress(input, config, rng) } -> std::same_as<typename M::Payload>;
  { M::likelihood(payload, receiver, noise_variance_m2) } -> std::same_as<std::vector<double>>;
  { M::proposes(config) } -> std::same_as<bool>;
  { M::sample_proposal(payload, noise_variance_m2, rng) } -> std::same_as<std::optional<Eigen::Vector2d>>;
  { M::geometry(payload) } -> std::same_as<MessageGeometry>;
  { M::size(payload) } -> std::same_as<std::size_t>;
  { M::encode(payload, writer) } -> std::same_as<void>;
  { M::decode(reader, count) } -> std::same_as<typename M::Payload>;
};

/// Mahalanobis distance^2 beyond which a Gaussian term (< e^-32 of its peak) is left out of a
/// likelihood; far below the epsilon that every fused factor gets.
inline constexpr double kGaussianCutoff = 64.0;

/// Index drawn with probability proportional to weight(i), i < n; one uniform draw.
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

}  // namespace cmcl::localization
