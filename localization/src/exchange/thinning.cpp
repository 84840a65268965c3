#include "cmcl/localization/exchange/thinning.hpp"

#include <numeric>

namespace cmcl::localization {

std::vector<std::size_t> sample_without_replacement(std::size_t n, std::size_t k, Rng& rng) {
  std::vector<std::size_t> all(n);
  std::iota(all.begin(), all.end(), std::size_t{0});
  k = std::min(k, n);
  for (std::size_t i = 0; i < k; ++i) std::swap(all[i], all[i + rng.uniform_index(n - i)]);
  all.resize(k);
  return all;
}

PointPayload Thinning::compress(const CompressInput& input, const Config& config, Rng& rng) {
  return select(input.hypotheses, sample_without_replacement(input.hypotheses.size(), static_cast<std::size_t>(config.k), rng));
}

}  // namespace cmcl::localization
