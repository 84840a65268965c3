#pragma once
/// Tables and figures of the experiment: the paper's Table III layout, the bandwidth table,
/// success-rate bars (Fig. 7) and convergence curves (Fig. 9).

#include "cmcl/eval/experiment.hpp"
#include "cmcl/eval/statistics.hpp"

#include <string>
#include <vector>

namespace cmcl::eval {

/// Markdown: success rate with its Wilson 95 % interval (mean convergence time, s) and ATE (rad/m after convergence) per
/// environment and method, with an average column, beside the paper's Table III.
std::string success_table_markdown(const std::vector<EvaluationResult>& results);
/// Markdown: every pair of methods compared on the units both ran, with the exact McNemar test
/// (Holm-adjusted over the pairs) and a seeded bootstrap interval of the difference.
std::string paired_comparisons_markdown(const std::vector<EvaluationResult>& results);
/// Markdown: bytes per message per method beside the paper's figures.
std::string bandwidth_markdown(const std::vector<EvaluationResult>& results);
/// Writes results.csv, table.md, bandwidth.md, success_rate.png and convergence.png into `dir`.
void write_report(const std::vector<EvaluationResult>& results, const std::string& dir);

}  // namespace cmcl::eval
