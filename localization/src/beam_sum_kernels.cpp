#include "cmcl/localization/beam_sum_kernels.hpp"

#include <algorithm>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define CMCL_X86_KERNELS 1
#include <immintrin.h>
#endif

namespace cmcl::localization {
namespace {

/// Grid coordinates of end points are clamped to [-kShift, width] and [-kShift, height] cells
/// (real ones lie within 12 m beams of the map, 0.05 m cells: 240); NaN goes to -kShift, so the
/// int conversion cannot overflow whatever the scan or the particle (huge, infinite or NaN).
constexpr float kShift = 65536.0f;

/// `v` in [-kShift, hi], NaN as -kShift.
inline float clamp_cells(float v, float hi) { return std::min(std::max(-kShift, v), hi); }

std::uint32_t sum_portable(const BeamSumInput& in, float px, float py, float cr, float sr) {
  std::uint32_t sum = 0;
  const auto max_col = static_cast<float>(in.width), max_row = static_cast<float>(in.height);
  for (std::size_t b = 0; b < in.beams; ++b) {
    const float gx = clamp_cells(px + cr * in.ex[b] - sr * in.ey[b], max_col);
    const float gy = clamp_cells(py + sr * in.ex[b] + cr * in.ey[b], max_row);
    // floor by truncation after the shift (coordinates are clamped above -kShift), then one
    // unsigned comparison per axis.
    const int col = static_cast<int>(gx + kShift) - static_cast<int>(kShift);
    const int row = static_cast<int>(gy + kShift) - static_cast<int>(kShift);
    const bool inside =
        static_cast<unsigned>(col) < static_cast<unsigned>(in.width) && static_cast<unsigned>(row) < static_cast<unsigned>(in.height);
    sum +=
        inside ? in.field[static_cast<std::size_t>(row) * static_cast<std::size_t>(in.width) + static_cast<std::size_t>(col)] : in.off_map;
  }
  return sum;
}

#ifdef CMCL_X86_KERNELS
// The vector versions gather 32-bit words at byte offset 2 * index (scale 2) and keep the low
// 16 bits (x86 is little-endian): the field's padding cell makes the last word readable. Lanes
// off the map are not loaded and count `off_map`. They need no clamp: cvttps of a NaN or of a
// value beyond the int range gives 0x80000000, so every coordinate below -kShift or from the
// field's size up lands outside the bounds, as its clamped value does; coordinates within
// [-kShift, size] are not changed by the clamp.

__attribute__((target("avx2"))) std::uint32_t sum_avx2(const BeamSumInput& in, float px, float py, float cr, float sr) {
  const __m256 vpx = _mm256_set1_ps(px), vpy = _mm256_set1_ps(py), vcr = _mm256_set1_ps(cr), vsr = _mm256_set1_ps(sr);
  const __m256 shift = _mm256_set1_ps(kShift);
  const __m256i vw = _mm256_set1_epi32(in.width), vh = _mm256_set1_epi32(in.height), ishift = _mm256_set1_epi32(static_cast<int>(kShift));
  const __m256i minus_one = _mm256_set1_epi32(-1), low16 = _mm256_set1_epi32(0xFFFF), off = _mm256_set1_epi32(static_cast<int>(in.off_map));
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const int* words = reinterpret_cast<const int*>(in.field);
  __m256i acc = _mm256_setzero_si256();
  for (std::size_t b = 0; b < in.beams; b += 8) {
    const __m256i used = _mm256_cmpgt_epi32(_mm256_set1_epi32(static_cast<int>(std::min<std::size_t>(8, in.beams - b))), lane);
    const __m256 x = _mm256_maskload_ps(in.ex + b, used), y = _mm256_maskload_ps(in.ey + b, used);
    const __m256 gx = _mm256_sub_ps(_mm256_add_ps(vpx, _mm256_mul_ps(vcr, x)), _mm256_mul_ps(vsr, y));
    const __m256 gy = _mm256_add_ps(_mm256_add_ps(vpy, _mm256_mul_ps(vsr, x)), _mm256_mul_ps(vcr, y));
    const __m256i col = _mm256_sub_epi32(_mm256_cvttps_epi32(_mm256_add_ps(gx, shift)), ishift);
    const __m256i row = _mm256_sub_epi32(_mm256_cvttps_epi32(_mm256_add_ps(gy, shift)), ishift);
    // 0 <= col < width and 0 <= row < height, as signed comparisons (AVX2 has no unsigned ones).
    const __m256i inside = _mm256_and_si256(_mm256_and_si256(_mm256_cmpgt_epi32(col, minus_one), _mm256_cmpgt_epi32(vw, col)),
                                            _mm256_and_si256(_mm256_cmpgt_epi32(row, minus_one), _mm256_cmpgt_epi32(vh, row)));
    const __m256i load = _mm256_and_si256(inside, used);
    const __m256i index = _mm256_add_epi32(_mm256_mullo_epi32(row, vw), col);
    const __m256i value = _mm256_and_si256(_mm256_mask_i32gather_epi32(_mm256_setzero_si256(), words, index, load, 2), low16);
    acc = _mm256_add_epi32(acc, _mm256_add_epi32(value, _mm256_and_si256(_mm256_andnot_si256(inside, used), off)));
  }
  alignas(32) std::uint32_t lanes[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(lanes), acc);
  std::uint32_t sum = 0;
  for (const std::uint32_t v : lanes) sum += v;
  return sum;
}

/// The constants of one particle's AVX-512 sum.
struct Avx512Particle {
  __m512 px, py, cr, sr, shift;
  __m512i width, height, ishift, low16, off;
};

/// The field's values at 16 end points: `off_map` for those off the map (it is the gather's
/// source), 0 for lanes not used.
__attribute__((target("avx512f"))) inline __m512i end_values(const Avx512Particle& p, const std::uint16_t* field, __m512 x, __m512 y,
                                                             __mmask16 used) {
  const __m512 gx = _mm512_sub_ps(_mm512_add_ps(p.px, _mm512_mul_ps(p.cr, x)), _mm512_mul_ps(p.sr, y));
  const __m512 gy = _mm512_add_ps(_mm512_add_ps(p.py, _mm512_mul_ps(p.sr, x)), _mm512_mul_ps(p.cr, y));
  const __m512i col = _mm512_sub_epi32(_mm512_cvttps_epi32(_mm512_add_ps(gx, p.shift)), p.ishift);
  const __m512i row = _mm512_sub_epi32(_mm512_cvttps_epi32(_mm512_add_ps(gy, p.shift)), p.ishift);
  const __mmask16 inside = _mm512_cmplt_epu32_mask(col, p.width) & _mm512_cmplt_epu32_mask(row, p.height) & used;
  const __m512i index = _mm512_add_epi32(_mm512_mullo_epi32(row, p.width), col);
  return _mm512_and_si512(_mm512_mask_i32gather_epi32(_mm512_maskz_mov_epi32(used, p.off), inside, index, field, 2), p.low16);
}

__attribute__((target("avx512f"))) std::uint32_t sum_avx512(const BeamSumInput& in, float px, float py, float cr, float sr) {
  const Avx512Particle p{_mm512_set1_ps(px),           _mm512_set1_ps(py),
                         _mm512_set1_ps(cr),           _mm512_set1_ps(sr),
                         _mm512_set1_ps(kShift),       _mm512_set1_epi32(in.width),
                         _mm512_set1_epi32(in.height), _mm512_set1_epi32(static_cast<int>(kShift)),
                         _mm512_set1_epi32(0xFFFF),    _mm512_set1_epi32(static_cast<int>(in.off_map))};
  __m512i acc = _mm512_setzero_si512();
  std::size_t b = 0;
  for (; b + 16 <= in.beams; b += 16)
    acc = _mm512_add_epi32(acc, end_values(p, in.field, _mm512_loadu_ps(in.ex + b), _mm512_loadu_ps(in.ey + b), 0xFFFF));
  if (b < in.beams) {
    const auto used = static_cast<__mmask16>((1u << (in.beams - b)) - 1u);
    acc = _mm512_add_epi32(acc,
                           end_values(p, in.field, _mm512_maskz_loadu_ps(used, in.ex + b), _mm512_maskz_loadu_ps(used, in.ey + b), used));
  }
  alignas(64) std::uint32_t lanes[16];
  _mm512_store_si512(lanes, acc);
  std::uint32_t sum = 0;
  for (const std::uint32_t v : lanes) sum += v;
  return sum;
}
#endif

}  // namespace

std::vector<NamedBeamSumKernel> supported_beam_sum_kernels() {
  std::vector<NamedBeamSumKernel> kernels{{"portable", sum_portable}};
#ifdef CMCL_X86_KERNELS
  if (__builtin_cpu_supports("avx2")) kernels.push_back({"avx2", sum_avx2});
  if (__builtin_cpu_supports("avx512f")) kernels.push_back({"avx512f", sum_avx512});
#endif
  return kernels;
}

BeamSumKernel fastest_beam_sum_kernel() {
  static const BeamSumKernel fastest = supported_beam_sum_kernels().back().sum;
  return fastest;
}

}  // namespace cmcl::localization
