#pragma once
/// Standard thinning (docs/exchange-methods.md#thinning): K hypotheses drawn uniformly without
/// replacement (paper Sec. III-C).

#include "cmcl/localization/exchange/point_sample.hpp"

namespace cmcl::localization {

struct Thinning : PointSampleMethod {
  static constexpr MethodInfo kInfo{.name = "thinning",
                                    .summary = "K hypotheses drawn without replacement",
                                    .codec_tag = 2,
                                    .element_floats = 2,
                                    .element = "points",
                                    .size_meaning = "points sent (default 64)"};
  struct Config {
    int k = 64;  ///< points sent
  };
  static Payload compress(const CompressInput& input, const Config& config, Rng& rng);
  static void set_size(Config& config, int k) { config.k = k; }
};

/// K distinct indices of [0, n) drawn uniformly without replacement (partial Fisher-Yates).
std::vector<std::size_t> sample_without_replacement(std::size_t n, std::size_t k, Rng& rng);

}  // namespace cmcl::localization
