#pragma once
/// Headings' cosines and sines rounded to float, as the beam-end model uses them (docs/models.md,
/// "Beam-end observation model"): the values of float(std::cos(t)) and float(std::sin(t)), to the bit, several
/// at a time.

#include <cstddef>

namespace cmcl::localization {

/// cos_out[i] = float(std::cos(theta[i])) and sin_out[i] = float(std::sin(theta[i])) for i < n.
/// A vectorised approximation, accurate to a few double ULPs, is kept where the interval of its
/// error bound rounds to one float (then that float is the library's too, whose result lies in
/// the interval); the rest (about 1 in 10^4, and every |theta| > 8 or NaN) call std::cos and
/// std::sin.
void float_cos_sin(const double* theta, std::size_t n, float* cos_out, float* sin_out);

}  // namespace cmcl::localization
