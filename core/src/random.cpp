#include "cmcl/core/random.hpp"

#include <algorithm>
#include <array>

namespace cmcl {

void Rng::normals(std::span<double> out) {
  std::size_t i = 0;
  if (!out.empty() && has_spare_) {
    out[i++] = spare_;
    has_spare_ = false;
  }
  // Marsaglia's polar method as normal() runs it, a block of candidate pairs at a time: the
  // same two uniforms per candidate in the same order, the same rejections, the same arithmetic.
  constexpr std::size_t kPairs = 64;
  std::array<double, kPairs> u, v, s;
  std::array<std::uint8_t, kPairs> accepted_at;
  while (i < out.size()) {
    const auto state = std::to_array(s_);
    for (std::size_t k = 0; k < kPairs; ++k) {
      u[k] = 2.0 * uniform01() - 1.0;
      v[k] = 2.0 * uniform01() - 1.0;
    }
    std::size_t accepted = 0;
    for (std::size_t k = 0; k < kPairs; ++k) {
      s[k] = u[k] * u[k] + v[k] * v[k];
      accepted_at[accepted] = static_cast<std::uint8_t>(k);
      accepted += static_cast<std::size_t>(s[k] < 1.0 && s[k] != 0.0);
    }
    std::size_t used = kPairs;  // candidates consumed, rejected ones included
    for (std::size_t a = 0; a < accepted; ++a) {
      const std::size_t k = accepted_at[a];
      const double factor = std::sqrt(-2.0 * std::log(s[k]) / s[k]);
      out[i++] = u[k] * factor;
      if (i == out.size()) {
        spare_ = v[k] * factor;
        has_spare_ = true;
      } else {
        out[i++] = v[k] * factor;
      }
      if (i == out.size()) {
        used = k + 1;
        break;
      }
    }
    if (used < kPairs) {
      // Rewind to the block's start and draw only the consumed candidates' uniforms again.
      std::copy(state.begin(), state.end(), s_);
      for (std::size_t n = 0; n < 2 * used; ++n) (*this)();
    }
  }
}

}  // namespace cmcl
