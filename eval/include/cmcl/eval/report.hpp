#pragma once
/// Tables and figures of the experiment: the paper's Table III layout, the bandwidth table,
/// success-rate bars (Fig. 7) and convergence curves (Fig. 9).

#include "cmcl/eval/experiment.hpp"
#include "cmcl/eval/statistics.hpp"

#include <optional>
#include <string>
#include <vector>

namespace cmcl::eval {

/// The paper's Table III success rate, %, of a method in an environment (env1, env2, env3, or
/// env3_real, its Env3 (real) column); nothing where it has none.
std::optional<double> paper_success_pct(const std::string& method, const std::string& environment);
/// The paper's bytes per message for 10000 particles (Sec. VI-B); nothing where it gives none.
std::optional<double> paper_bytes_per_message(const std::string& method);

/// `v` printed with the printf format `f` (one double); "-" when it is not finite.
std::string format_number(const char* f, double v);
/// A success rate with its Wilson 95 % interval: "75.0% [30-95]".
std::string rate_text(int successes, int runs);
/// The methods of the results, in table order (MCL first).
std::vector<std::string> methods_of(const std::vector<EvaluationResult>& results);
/// The labels of the results' sweep points, in the order of their values (numbers by value).
std::vector<std::string> points_of(const std::vector<EvaluationResult>& results);

/// Markdown: success rate with its Wilson 95 % interval (mean convergence time, s) and ATE (rad/m after convergence) per
/// environment and method, with an average column, beside the paper's Table III.
std::string success_table_markdown(const std::vector<EvaluationResult>& results);
/// Markdown: every pair of methods compared on the units both ran, with the exact McNemar test
/// (Holm-adjusted over the pairs) and a seeded bootstrap interval of the difference.
std::string paired_comparisons_markdown(const std::vector<EvaluationResult>& results);
/// Markdown: bytes per message per method beside the paper's figures.
std::string bandwidth_markdown(const std::vector<EvaluationResult>& results);
/// Writes results.csv (with the settings' columns; throws cmcl::InputError when the results have
/// different settings keys) and the resource report (write_resource_report) into `dir`; then,
/// unless the results are of several sweep points, table.md, bandwidth.md, success_rate.png and
/// convergence.png.
void write_report(const std::vector<EvaluationResult>& results, const std::string& dir);

}  // namespace cmcl::eval
