#pragma once
/// How much of the truth one message keeps (docs/metrics.md, "Fidelity"): the share of the
/// sender's hypotheses and of the message's density near the true position of the robot the
/// message is about, the MMD between the message and the hypotheses it was compressed from, and
/// the receiver's belief mass near its true pose. The simulator knows the truth; a robot never does.

#include "cmcl/core/pose.hpp"
#include "cmcl/core/random.hpp"
#include "cmcl/localization/exchange_message.hpp"
#include "cmcl/localization/particles.hpp"

#include <Eigen/Core>

#include <span>

namespace cmcl::localization {

/// A hypothesis (or the message's density) counts as the truth within this distance of the true
/// position of the robot the message is about.
inline constexpr double kTruthRadiusM = 0.5;
/// A receiver particle counts as the truth within this distance and heading of its true pose.
inline constexpr double kReceiverTruthRadiusM = 0.3;
inline constexpr double kReceiverTruthAngleRad = 0.3;
/// Each side of message_mmd with at most this many elements is taken exactly; a larger side is
/// replaced by this many seeded draws and its terms by unbiased estimates.
inline constexpr std::size_t kExactMmdElements = 4096;

/// The message's density of the position it is about, as sent: the method's geometry (weighted
/// points, Gaussians or boxes, without the receiver's detection noise), Prorok's polar clusters
/// linearised into Cartesian Gaussians (their polar variances hold the detection noise).
MessageGeometry message_density(const ExchangeMessage& message);

/// Share of `hypotheses`, as float32 as a message carries them, within `radius_m` of `truth`.
double hypotheses_mass_within(std::span<const Eigen::Vector2d> hypotheses, const Eigen::Vector2d& truth, double radius_m);

/// The integral of `density` over the disc of `radius_m` about `truth`: point weights inside it,
/// each box's mass times the share of its area inside, each Gaussian's probability inside
/// (exact along one axis, a 256-point rule along the other).
double density_mass_within(const MessageGeometry& density, const Eigen::Vector2d& truth, double radius_m);

/// Probability that N(mean, covariance) (positive semi-definite) lies within `radius_m` of `centre`.
double gaussian_disc_probability(const Eigen::Vector2d& mean, const Eigen::Matrix2d& covariance, const Eigen::Vector2d& centre,
                                 double radius_m);

/// Maximum mean discrepancy between `density` and the equal-weight `hypotheses` under Compress++'s
/// kernel exp(-|x - y|^2 / lambda2) (docs/compress-plus-plus.md), in closed form for points,
/// Gaussians and boxes. A side of more than kExactMmdElements elements is drawn (by weight, with
/// replacement) from `rng`; its own term is then a U-statistic, so that MMD^2 stays unbiased.
/// MMD^2 is clamped at 0 before the square root.
double message_mmd(const MessageGeometry& density, std::span<const Eigen::Vector2d> hypotheses, double lambda2, Rng& rng);

/// The share of the weight of `particles` within kReceiverTruthRadiusM and kReceiverTruthAngleRad of `truth`.
double pose_mass_near(const ParticleSet& particles, const Pose2& truth);

}  // namespace cmcl::localization
