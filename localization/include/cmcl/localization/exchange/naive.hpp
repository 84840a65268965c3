#pragma once
/// Naive exchange (docs/exchange-methods.md#naive): every hypothesis is sent, the upper bound of
/// fusion quality and of bandwidth (paper Sec. III-C).

#include "cmcl/localization/exchange/point_sample.hpp"

namespace cmcl::localization {

struct Naive : PointSampleMethod {
  static constexpr MethodInfo kInfo{.name = "naive",
                                    .summary = "every hypothesis, uncompressed (the upper bound)",
                                    .codec_tag = 1,
                                    .element_floats = 2,
                                    .element = "points",
                                    .size_meaning = "",
                                    .compresses = false};
  struct Config {};
  static Payload compress(const CompressInput& input, const Config& config, Rng& rng);
};

}  // namespace cmcl::localization
