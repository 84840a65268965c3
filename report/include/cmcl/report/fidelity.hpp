#pragma once
/// Tables and figures of the messages' fidelity (docs/metrics.md, "Fidelity"): how much of the
/// truth each method's messages keep, the thinning law 1 - (1 - w)^K as the instrument's check,
/// and whether keeping more of it turns into localization, per group, sweep point and method.

#include "cmcl/eval/experiment.hpp"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace cmcl::report {

/// Whether any result has a received message scored against the truth.
bool has_fidelity(const std::vector<eval::EvaluationResult>& results);

/// Markdown: per group, the mean sender and message truth mass and MMD per method and point; the
/// thinning law on the single-message thinning runs; per point, Compress++ against every other
/// method on the same units (truth mass, receiver mass 1 s after, success), with intervals
/// resampling whole scenarios.
std::string fidelity_markdown(const std::vector<eval::EvaluationResult>& results);

/// fidelity.png: per group, the mean message truth mass per method against the swept setting
/// (or the point), the sender's beside it; below, thinning's share of messages carrying the truth
/// against 1 - (1 - w)^K.
cv::Mat fidelity_figure(const std::vector<eval::EvaluationResult>& results);

/// fidelity_success.png: per group, success (Wilson 95 % bars) and the receiver's mass near its
/// truth 1 s after the message per method against the swept setting (or the point).
cv::Mat fidelity_success_figure(const std::vector<eval::EvaluationResult>& results);

}  // namespace cmcl::report
