#pragma once
/// Tables and figures of the experiment: the paper's Table III layout, the bandwidth table,
/// success-rate bars (Fig. 7) and convergence curves (Fig. 9).

#include "cmcl/eval/experiment.hpp"
#include "cmcl/report/statistics.hpp"

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace cmcl::report {

/// The method of the registry of that name (the names of results rows); throws
/// std::invalid_argument for another.
localization::MethodId method_named(const std::string& name);

/// `v` printed with the printf format `f` (one double); "-" when it is not finite.
std::string format_number(const char* f, double v);
/// A success rate with its Wilson 95 % interval: "75.0% [30-95]".
std::string rate_text(int successes, int runs);
/// The methods of the results, in table order (MCL first).
std::vector<std::string> methods_of(const std::vector<eval::EvaluationResult>& results);
/// The labels of the results' sweep points, in the order of their values (numbers by value).
std::vector<std::string> points_of(const std::vector<eval::EvaluationResult>& results);

/// Markdown: success rate with its Wilson 95 % interval (mean convergence time, s) and ATE (rad/m after convergence) per
/// environment and method, with an average column, beside the paper's Table III.
std::string success_table_markdown(const std::vector<eval::EvaluationResult>& results);
/// Markdown: every pair of methods compared on the units both ran, with the exact McNemar test
/// (Holm-adjusted over the pairs) and a seeded bootstrap interval of the difference.
std::string paired_comparisons_markdown(const std::vector<eval::EvaluationResult>& results);
/// Markdown: every method of `results` against the same method of `reference` (another output
/// folder: a setting changed) on the units both hold, paired as above, Holm-adjusted over the methods.
std::string against_markdown(const std::vector<eval::EvaluationResult>& results, const std::vector<eval::EvaluationResult>& reference,
                             const std::string& reference_name);
/// Markdown: bytes per message per method beside the paper's figures.
std::string bandwidth_markdown(const std::vector<eval::EvaluationResult>& results);
/// Fig. 7: success rate per environment and method (success_rate.png).
cv::Mat success_rate_figure(const std::vector<eval::EvaluationResult>& results);
/// Fig. 9: the fraction of runs within the thresholds against time since the first message, a
/// panel per environment (convergence.png); throws std::invalid_argument without results.
cv::Mat convergence_figure(const std::vector<eval::EvaluationResult>& results);

}  // namespace cmcl::report
