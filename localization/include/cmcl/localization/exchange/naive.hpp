#pragma once
/// Naive exchange (docs/exchange-methods.md#naive): every hypothesis is sent, the upper bound of
/// fusion quality and of bandwidth (paper Sec. III-C).

#include "cmcl/localization/exchange/point_sample.hpp"

namespace cmcl::localization {

struct Naive : PointSampleMethod {
  static constexpr MethodInfo kInfo{"naive", "every hypothesis, uncompressed (the upper bound)", 1, 2, "points", "", false};
  struct Config {};
  static Payload compress(const CompressInput& input, const Config& config, Rng& rng);
};

}  // namespace cmcl::localization
