#pragma once
/// Methods registered at run time (docs/exchange-methods.md, "Methods registered at run time";
/// docs/python.md): a compression written outside the registry, in Python say, that returns a
/// payload of one of two families. The family decides everything after the compression: a
/// "points" payload is equal-weight points, fused and proposed from like thinning's; a "mixture"
/// payload is weighted Gaussians, fused and proposed from like the Gaussian mixture's.
///
/// Each family is a unit of the registry (ExternalPoints, ExternalMixture) with its own wire tag;
/// a registered method is a MethodId of its family's row that carries its registration, so that
/// every table, sweep and picture takes it like a built-in method.

#include "cmcl/localization/exchange/kmeans.hpp"
#include "cmcl/localization/exchange/point_sample.hpp"

#include <atomic>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>

namespace cmcl::localization {

enum class ExternalFamily { kPoints, kMixture };

/// What a registered compression returns: the payload of its family.
using ExternalPayload = std::variant<PointPayload, GaussianMixturePayload>;
/// A registered compression: the observer's hypotheses (after low-variance resampling, so of
/// equal weight), the budget (payload elements asked for: the family's Config::k, which --set
/// budget sets) and the method's own random stream. Throws to fail the run.
using ExternalCompress = std::function<ExternalPayload(std::span<const Eigen::Vector2d> hypotheses, int budget, Rng& rng)>;

/// The registration of a method (registry.hpp: register_method): its name, family and
/// compression. It lives as long as the process.
struct ExternalMethod {
  std::string name;
  std::string summary;
  ExternalFamily family = ExternalFamily::kPoints;
  MethodInfo info;  ///< the family's row with this method's name and summary
  /// The compression; registering the name again replaces it, also while runs use it.
  std::atomic<std::shared_ptr<const ExternalCompress>> compress;
};

/// A registered compression that failed or returned a payload the wire cannot carry: what()
/// reads "method 'NAME': problem".
class ExternalMethodError : public std::runtime_error {
 public:
  ExternalMethodError(const std::string& method, const std::string& problem) : std::runtime_error("method '" + method + "': " + problem) {}
};

/// The family units of the registry: the payload, likelihood, proposal and wire of a family, the
/// compression that of the registered method the input names.
struct ExternalPoints : PointSampleMethod {
  static constexpr MethodInfo kInfo{.name = "points",
                                    .summary = "a registered compression sending equal-weight points",
                                    .codec_tag = 8,
                                    .element_floats = 2,
                                    .element = "points",
                                    .size_meaning = "points sent, the budget handed to the compression (default 64)",
                                    .external = true};
  struct Config {
    int k = 64;  ///< the budget
  };
  static Payload compress(const CompressInput& input, const Config& config, Rng& rng);
  static void set_size(Config& config, int k) { config.k = k; }
};

struct ExternalMixture : GaussianMixtureMethod {
  static constexpr MethodInfo kInfo{.name = "mixture",
                                    .summary = "a registered compression sending weighted Gaussians",
                                    .codec_tag = 9,
                                    .element_floats = 6,
                                    .element = "Gaussians",
                                    .size_meaning = "components, the budget handed to the compression (default 8)",
                                    .external = true};
  struct Config {
    int k = 8;  ///< the budget
  };
  static Payload compress(const CompressInput& input, const Config& config, Rng& rng);
  static void set_size(Config& config, int k) { config.k = k; }
};

}  // namespace cmcl::localization
