#pragma once
/// The receiver's side of the original implementation's behaviours (docs/original.md): the
/// factors and proposals that `fuse_belief` takes instead of the paper's where an
/// OriginalBehaviours switch asks for them.

#include "cmcl/localization/exchange.hpp"

#include <optional>
#include <vector>

namespace cmcl::localization {

/// The original's factors for `message` where `config` asks for them: the stale-variance kernel
/// of the point methods, K-means' mixture without its norm (NaN everywhere for an empty
/// cluster, as the original's weights turn), Prorok's with unwrapped bearings; nothing where the
/// paper's apply.
std::optional<std::vector<double>> original_likelihood(const ExchangeMessage& message, const ParticleSet& receiver,
                                                       const ExchangeConfig& config);

/// The original's reciprocal copy of a message with a stale variance (v_x, v_y): a uniformly
/// chosen point plus N(0, |v_x cos v_y|) in x and N(0, |v_x sin v_y|) in y.
std::optional<Eigen::Vector2d> stale_variance_proposal(const ExchangeMessage& message, Rng& rng);

/// Whether the original adds no epsilon to this message's factors (its K-means and Prorok).
bool original_without_epsilon(const ExchangeMessage& message, const ExchangeConfig& config);

}  // namespace cmcl::localization
