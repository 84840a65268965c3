#pragma once
/// Omnidirectional ("forward, sideways, rotation") motion model (paper Sec. III-A, Table II).

#include "cmcl/localization/particles.hpp"
#include "cmcl/core/random.hpp"

#include <array>
#include <vector>

namespace cmcl::localization {

/// Each component of the relative motion u = (f, s, r) gets zero-mean Gaussian noise with
/// standard deviation alpha_i * |u_i|, independently per particle.
struct OmniMotionModel {
  std::array<double, 3> alpha{0.05, 0.05, 0.05};  ///< forward, sideways, rotation (Table II)

  /// Moves every particle by a noisy copy of `u` (expressed in the robot frame): three normal
  /// draws per particle, forward, sideways, rotation, particle after particle. `noise` is a
  /// scratch buffer, reused between calls.
  void sample(ParticleSet& particles, const Pose2& u, Rng& rng, std::vector<double>& noise) const {
    const double sf = alpha[0] * std::abs(u.x), ss = alpha[1] * std::abs(u.y), sr = alpha[2] * std::abs(u.theta);
    noise.resize(3 * particles.size());
    rng.normals(noise);
    // After a resampling the copies sit side by side: their heading's cosine and sine are asked once.
    RepeatedCosSin heading;
    for (std::size_t i = 0; i < particles.size(); ++i) {
      const Pose2 noisy{u.x + sf * noise[3 * i], u.y + ss * noise[3 * i + 1], u.theta + sr * noise[3 * i + 2]};
      double c, s;
      heading(particles.theta[i], c, s);
      particles.set(i, particles.pose(i).compose(noisy, c, s));
    }
  }
};

}  // namespace cmcl::localization
