#pragma once
/// exp(x) for x <= 0 by a table-driven routine written to be auto-vectorised (std::exp cannot
/// be): exp(x) = 2^(k/64) e^r with k = round(64 x / ln 2), |r| <= ln 2 / 128, and a degree-5
/// Taylor polynomial for e^r (truncation error < 4e-17 relative; total error about 2 ulp). It
/// uses only IEEE +, -, * and integer bit operations, so its results do not depend on the C
/// library or the instruction set. Used by the Gaussian kernels of Compress++ and the Gaussian
/// mixture fit.

#include <bit>
#include <cstdint>

namespace cmcl::localization {
namespace fast_exp {

// 2^(j/64), j = 0 ... 63, correctly rounded.
alignas(64) constexpr double kExp2Table[64] = {
    0x1.0000000000000p+0, 0x1.02c9a3e778061p+0, 0x1.059b0d3158574p+0, 0x1.0874518759bc8p+0, 0x1.0b5586cf9890fp+0, 0x1.0e3ec32d3d1a2p+0,
    0x1.11301d0125b51p+0, 0x1.1429aaea92de0p+0, 0x1.172b83c7d517bp+0, 0x1.1a35beb6fcb75p+0, 0x1.1d4873168b9aap+0, 0x1.2063b88628cd6p+0,
    0x1.2387a6e756238p+0, 0x1.26b4565e27cddp+0, 0x1.29e9df51fdee1p+0, 0x1.2d285a6e4030bp+0, 0x1.306fe0a31b715p+0, 0x1.33c08b26416ffp+0,
    0x1.371a7373aa9cbp+0, 0x1.3a7db34e59ff7p+0, 0x1.3dea64c123422p+0, 0x1.4160a21f72e2ap+0, 0x1.44e086061892dp+0, 0x1.486a2b5c13cd0p+0,
    0x1.4bfdad5362a27p+0, 0x1.4f9b2769d2ca7p+0, 0x1.5342b569d4f82p+0, 0x1.56f4736b527dap+0, 0x1.5ab07dd485429p+0, 0x1.5e76f15ad2148p+0,
    0x1.6247eb03a5585p+0, 0x1.6623882552225p+0, 0x1.6a09e667f3bcdp+0, 0x1.6dfb23c651a2fp+0, 0x1.71f75e8ec5f74p+0, 0x1.75feb564267c9p+0,
    0x1.7a11473eb0187p+0, 0x1.7e2f336cf4e62p+0, 0x1.82589994cce13p+0, 0x1.868d99b4492edp+0, 0x1.8ace5422aa0dbp+0, 0x1.8f1ae99157736p+0,
    0x1.93737b0cdc5e5p+0, 0x1.97d829fde4e50p+0, 0x1.9c49182a3f090p+0, 0x1.a0c667b5de565p+0, 0x1.a5503b23e255dp+0, 0x1.a9e6b5579fdbfp+0,
    0x1.ae89f995ad3adp+0, 0x1.b33a2b84f15fbp+0, 0x1.b7f76f2fb5e47p+0, 0x1.bcc1e904bc1d2p+0, 0x1.c199bdd85529cp+0, 0x1.c67f12e57d14bp+0,
    0x1.cb720dcef9069p+0, 0x1.d072d4a07897cp+0, 0x1.d5818dcfba487p+0, 0x1.da9e603db3285p+0, 0x1.dfc97337b9b5fp+0, 0x1.e502ee78b3ff6p+0,
    0x1.ea4afa2a490dap+0, 0x1.efa1bee615a27p+0, 0x1.f50765b6e4540p+0, 0x1.fa7c1819e90d8p+0,
};

// Table bits minus j << 46, so that adding (k << 46) for k = 64 e + j gives 2^(j/64) 2^e.
struct Exp2TableBits {
  std::uint64_t bits[64];
  constexpr Exp2TableBits() : bits{} {
    for (std::uint64_t j = 0; j < 64; ++j) bits[j] = std::bit_cast<std::uint64_t>(kExp2Table[j]) - (j << 46);
  }
};
constexpr Exp2TableBits kExp2Bits{};

// exp(-708) ~ 3.3e-308 is the smallest value whose 2^e scale is a normal double; anything at or
// below is stored as 0 (the libm value would be a subnormal or 0: no decision can depend on it).
constexpr double kMinExponent = -708.0;

// exp(x) for kMinExponent <= x <= 0.
inline double exp_core(double x) {
  constexpr double k64OverLn2 = 0x1.71547652b82fep+6;
  constexpr double kLn2Over64Hi = 0x1.62e42ff000000p-7;  // 32 bits: k * hi is exact
  constexpr double kLn2Over64Lo = -0x1.718432a1b0e26p-41;
  constexpr double kShift = 0x1.8p52;  // adding it rounds to an integer kept in the low bits
  const double kd = x * k64OverLn2 + kShift;
  const double k = kd - kShift;
  const double r = (x - k * kLn2Over64Hi) - k * kLn2Over64Lo;
  const std::uint64_t u = std::bit_cast<std::uint64_t>(kd);
  const double scale = std::bit_cast<double>(kExp2Bits.bits[u & 63] + (u << 46));
  double p = 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  return scale * p;
}

}  // namespace fast_exp

}  // namespace cmcl::localization
