#pragma once
/// The report of an evaluation (docs/metrics.md, "Reports"): every table and figure drawn from its
/// results, as one registered list. `cmcl eval` and `cmcl eval merge` write it after the results;
/// `cmcl report DIR` draws it again from DIR/results.csv. A new table or figure is one entry.

#include "cmcl/eval/experiment.hpp"

#include <opencv2/core.hpp>

#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace cmcl::report {

using Results = std::vector<eval::EvaluationResult>;
/// What an output holds: Markdown or a picture (written as PNG).
using Content = std::variant<std::string, cv::Mat>;

/// One output of the report.
struct Output {
  std::string_view file;  ///< its file name; for team_KEY.png, `file_name` gives it
  std::string_view what;  ///< what it shows, one line (the help of `cmcl eval`, docs/metrics.md)
  bool (*wanted)(const Results&);
  Content (*make)(const Results&);
  std::optional<std::string> (*file_name)(const Results&) = nullptr;  ///< a name that depends on the results
};

/// Every output, in the order they are written.
std::span<const Output> outputs();

/// Writes every output the results want into `dir` (results sorted as in results.csv); returns
/// the files written, in that order.
std::vector<std::string> write_report(Results results, const std::string& dir);

/// The list of outputs for a command's help: one "  FILE  what" line each.
std::string outputs_help();

/// The rows of DIR/results.csv; throws cmcl::InputError naming the file on a bad one.
Results read_results(const std::string& dir);

}  // namespace cmcl::report
