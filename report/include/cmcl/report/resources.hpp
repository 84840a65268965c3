#pragma once
/// What localization costs (the "resource-aware" of the paper): success against bytes and compute
/// per message across the points of a sweep (pareto.png, cost.png, sweep.md) and the paper's
/// Table IV built from the loop's timings (cost.md).

#include "cmcl/eval/experiment.hpp"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace cmcl::report {

/// Markdown: per method and environment, compression and decoding-plus-fusion time per message
/// and filter time per update, measured inside the loop, beside the micro-benchmarks and the
/// paper's Table IV.
std::string cost_markdown(const std::vector<eval::EvaluationResult>& results);

/// Markdown: per sweep point and method, the success rate with its Wilson 95 % interval, bytes,
/// elements and compute per message; then every point's success table.
std::string sweep_markdown(const std::vector<eval::EvaluationResult>& results);

/// Success against bytes per message: log axis, one line per method across the points, 95 %
/// intervals, the paper's points marked (pareto.png).
cv::Mat pareto_figure(const std::vector<eval::EvaluationResult>& results);
/// The same against compression plus fusion time per message (cost.png).
cv::Mat cost_figure(const std::vector<eval::EvaluationResult>& results);
/// The same against the filter's update time per step, MCL included (compute.png): what a beam
/// budget or adaptive particle counts buy (docs/scenario-format.md, "Compute").
cv::Mat compute_figure(const std::vector<eval::EvaluationResult>& results);

}  // namespace cmcl::report
