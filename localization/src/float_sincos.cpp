#include "cmcl/localization/float_sincos.hpp"

#include "cmcl/localization/vector_clones.hpp"

#include <array>
#include <cmath>
#include <cstdint>

namespace cmcl::localization {
namespace {

// Reduction t = k pi/2 + r, |r| <= pi/4 (Cody and Waite): pi/2 split into a head of 33
// significant bits, so k * head is exact for small k, and a tail (fdlibm's pio2_1, pio2_1t).
constexpr double kTwoOverPi = 6.36619772367581382433e-01;
constexpr double kHalfPiHead = 1.57079632673412561417e+00;
constexpr double kHalfPiTail = 6.07710050650619224932e-11;
/// Adding and subtracting 1.5 * 2^52 rounds a double below 2^51 to the nearest integer.
constexpr double kRoundingShift = 6755399441055744.0;

// Minimax polynomials of sin and cos on [-pi/4, pi/4] (fdlibm's __kernel_sin and __kernel_cos).
constexpr std::array<double, 6> kSin{-1.66666666666666324348e-01, 8.33333333332248946124e-03,  -1.98412698298579493134e-04,
                                     2.75573137070700676789e-06,  -2.50507602534068634195e-08, 1.58969099521155010221e-10};
constexpr std::array<double, 6> kCos{4.16666666666666019037e-02,  -1.38888888888741095749e-03, 2.48015872894767294178e-05,
                                     -2.75573143513906633035e-07, 2.08757232129817482790e-09,  -1.13596475577881948265e-11};

/// The approximation's error bound, relative and absolute, with the library's (1 ULP) added:
/// the reduction's tail leaves about 1e-26 absolute, the polynomials a few ULPs.
constexpr double kRelativeBound = 0x1p-46, kAbsoluteBound = 0x1p-80;
constexpr double kLargestReduced = 8.0;

/// 1 if every double within the bound of v rounds to the float f = float(v), else 0 (an integer,
/// so that the loop combines the tests without a branch).
inline std::uint32_t surely_rounds_to(double v, float f) {
  const double bound = std::abs(v) * kRelativeBound + kAbsoluteBound;
  return static_cast<std::uint32_t>(static_cast<float>(v - bound) == f) & static_cast<std::uint32_t>(static_cast<float>(v + bound) == f);
}

CMCL_VECTOR_CLONES void approximate(const double* theta, std::size_t n, float* cos_out, float* sin_out, std::uint32_t* sure_out) {
  for (std::size_t i = 0; i < n; ++i) {
    const double t = theta[i];
    const double k = (t * kTwoOverPi + kRoundingShift) - kRoundingShift;
    const double r = (t - k * kHalfPiHead) - k * kHalfPiTail;
    const double z = r * r;
    const double sin_r = r + r * z * (kSin[0] + z * (kSin[1] + z * (kSin[2] + z * (kSin[3] + z * (kSin[4] + z * kSin[5])))));
    const double cos_r = (1.0 - 0.5 * z) + z * z * (kCos[0] + z * (kCos[1] + z * (kCos[2] + z * (kCos[3] + z * (kCos[4] + z * kCos[5])))));
    // The quadrant k mod 4 picks and signs: (cos, sin) = (cos_r, sin_r), (-sin_r, cos_r),
    // (-cos_r, -sin_r), (sin_r, -cos_r). Bitwise operators, so the loop has no branch.
    const double k_mod_4 = k - 4.0 * ((k * 0.25 + kRoundingShift) - kRoundingShift);  // -2 .. 2
    const double quadrant = k_mod_4 < 0.0 ? k_mod_4 + 4.0 : k_mod_4;
    const bool odd = (quadrant == 1.0) | (quadrant == 3.0);
    const double c = odd ? sin_r : cos_r, s = odd ? cos_r : sin_r;
    const bool negate_cos = (quadrant == 1.0) | (quadrant == 2.0), negate_sin = quadrant >= 2.0;
    const double cos_t = negate_cos ? -c : c, sin_t = negate_sin ? -s : s;
    const auto cos_f = static_cast<float>(cos_t), sin_f = static_cast<float>(sin_t);
    cos_out[i] = cos_f;
    sin_out[i] = sin_f;
    // False for NaN too.
    sure_out[i] =
        static_cast<std::uint32_t>(std::abs(t) <= kLargestReduced) & surely_rounds_to(cos_t, cos_f) & surely_rounds_to(sin_t, sin_f);
  }
}

}  // namespace

void float_cos_sin(const double* theta, std::size_t n, float* cos_out, float* sin_out) {
  constexpr std::size_t kBlock = 256;
  std::array<std::uint32_t, kBlock> sure;
  for (std::size_t begin = 0; begin < n; begin += kBlock) {
    const std::size_t m = std::min(kBlock, n - begin);
    approximate(theta + begin, m, cos_out + begin, sin_out + begin, sure.data());
    for (std::size_t i = 0; i < m; ++i) {
      if (sure[i]) continue;
      cos_out[begin + i] = static_cast<float>(std::cos(theta[begin + i]));
      sin_out[begin + i] = static_cast<float>(std::sin(theta[begin + i]));
    }
  }
}

}  // namespace cmcl::localization
