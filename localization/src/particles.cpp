#include "cmcl/localization/particles.hpp"

#include <cmath>

namespace cmcl::localization {

double ParticleSet::normalize() {
  double sum = 0.0;
  for (double w : weight) sum += w;
  if (!(sum > 0.0) || !std::isfinite(sum)) {
    reset_weights();
    return sum;
  }
  const double inv = 1.0 / sum;
  for (double& w : weight) w *= inv;
  return sum;
}

double ParticleSet::effective_size() const {
  double sum2 = 0.0;
  for (double w : weight) sum2 += w * w;
  return sum2 > 0.0 ? 1.0 / sum2 : 0.0;
}

void ParticleSet::reset_weights() {
  const double w = size() ? 1.0 / static_cast<double>(size()) : 0.0;
  for (double& v : weight) v = w;
}

}  // namespace cmcl::localization
