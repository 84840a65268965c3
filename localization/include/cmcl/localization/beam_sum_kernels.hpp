#pragma once
/// The beam-end model's inner loop (beam_end_model.hpp, docs/benchmarks.md): for one particle,
/// the sum over beams of the field's quantized values at the beams' end cells. One
/// portable version and, on x86-64, AVX2 and AVX-512 versions with explicit 32-bit gathers from
/// the 16-bit field; all sum integers, so every version gives the same sum.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace cmcl::localization {

/// What the sum reads: robot-frame end points, and the field of per-cell values of the beam-end
/// model (a quantized squared clipped distance, or a quantized -log likelihood in its robust
/// form; BeamEndModel), row-major, `width * height` cells plus one of padding.
struct BeamSumInput {
  const float* ex = nullptr;
  const float* ey = nullptr;
  std::size_t beams = 0;
  const std::uint16_t* field = nullptr;
  int width = 0;
  int height = 0;
  std::uint32_t off_map = 0;  ///< counted for an end point off the map; 16 bits, as the field's values
};

/// Sum for a particle at (px, py) cells with heading cos and sin divided by the resolution
/// (cr, sr). End points are rotated and translated in float, without FMA, in the order
/// gx = px + cr * ex - sr * ey, gy = py + sr * ex + cr * ey.
using BeamSumKernel = std::uint32_t (*)(const BeamSumInput& in, float px, float py, float cr, float sr);

struct NamedBeamSumKernel {
  const char* name;
  BeamSumKernel sum;
};

/// The versions this CPU can run, the portable one first.
std::vector<NamedBeamSumKernel> supported_beam_sum_kernels();

/// The fastest of them (the last).
BeamSumKernel fastest_beam_sum_kernel();

}  // namespace cmcl::localization
