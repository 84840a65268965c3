#pragma once
// Vectors of eight lanes (GCC's and Clang's vector extension) for the loops that
// CMCL_VECTOR_CLONES compiles once per instruction set: each clone lowers them to its own
// registers, and every lane computes what a scalar loop would. And the walk over the flags such
// a loop writes.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace cmcl::localization::lanes {

using Doubles = double __attribute__((vector_size(64)));
using Int64s = std::int64_t __attribute__((vector_size(64)));
using Uint32s = std::uint32_t __attribute__((vector_size(32)));
constexpr std::size_t kLanes = 8;

inline void load(Doubles& v, const double* from) { std::memcpy(&v, from, sizeof v); }

/// f(i) for every i, in order, where flags[i] != 0; eight flags at a time are skipped when all 0.
template <class F>
void for_each_set(const std::vector<std::uint8_t>& flags, F&& f) {
  const std::size_t n = flags.size();
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t eight;
    std::memcpy(&eight, flags.data() + i, sizeof eight);
    if (eight == 0) continue;
    for (std::size_t j = i; j < i + 8; ++j)
      if (flags[j]) f(j);
  }
  for (; i < n; ++i)
    if (flags[i]) f(i);
}

}  // namespace cmcl::localization::lanes
