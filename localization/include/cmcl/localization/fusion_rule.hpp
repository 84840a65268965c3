#pragma once
/// How a receiver fuses a message (docs/exchange-methods.md, "Fusion rules"); the paper's is the product.

namespace cmcl::localization {

enum class FusionRule {
  kProduct,       ///< w *= p(x | M) + epsilon, resample, reciprocal sampling (the paper's)
  kProposalOnly,  ///< no reweighting: reciprocal sampling only
  kTempered,      ///< w *= (p(x | M) + epsilon)^beta, resample, reciprocal sampling
  kGated,         ///< product, but a confident receiver skips a message its belief finds implausible
};

/// The gated rule's consistency test: a receiver whose belief spread (belief_shape) is at most
/// kGatedConfidentSpreadM skips a message when the message's density at its particles, averaged
/// by weight, is below kGatedMinDensityRatio of the density's peak (the largest at the message's
/// own representatives): as improbable as a Gaussian's density beyond its 99 % ellipse.
inline constexpr double kGatedConfidentSpreadM = 0.5;
inline constexpr double kGatedMinDensityRatio = 0.01;

}  // namespace cmcl::localization
