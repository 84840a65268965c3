#include "cmcl/localization/exchange/naive.hpp"

#include <numeric>

namespace cmcl::localization {

PointPayload Naive::compress(const CompressInput& input, const Config&, Rng&) {
  std::vector<std::size_t> all(input.hypotheses.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  return select(input.hypotheses, all);
}

}  // namespace cmcl::localization
