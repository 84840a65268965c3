#pragma once
/// Compress++ (docs/exchange-methods.md#compresspp, docs/compress-plus-plus.md): a kernel-thinning
/// coreset of about sqrt(n) hypotheses, the paper's method (Sec. III-D, Alg. 1).

#include "cmcl/localization/exchange/point_sample.hpp"
#include "cmcl/localization/kernel_thinning.hpp"

namespace cmcl::localization {

struct CompressPP : PointSampleMethod {
  static constexpr MethodInfo kInfo{.name = "compresspp",
                                    .summary = "Compress++ kernel-thinning coreset of about sqrt(n) points (the paper's)",
                                    .codec_tag = 6,
                                    .element_floats = 2,
                                    .element = "points",
                                    .size_meaning = "points sent at most, a power of two (default about sqrt(n))"};
  using Config = CompressPPConfig;  ///< g = 3, lambda^2 = 1 m^2, delta = 0.5, 4 bins
  static Payload compress(const CompressInput& input, const Config& config, Rng& rng);
  static void set_size(Config& config, int k) { config.max_points = k; }
};

}  // namespace cmcl::localization
