#pragma once
/// The results table, results.csv and the evaluation files (docs/metrics.md, "Results"): one
/// schema for every column, the evaluation's own (scenario, method, repeat, seed ...) and the
/// robot's summary fields (summary_fields()) alike, then one column per setting of the point.

#include "cmcl/eval/experiment.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace cmcl::eval {

/// One column of results.
struct ResultColumn {
  std::string_view name;
  /// The column of the evaluation itself, or null for a summary field.
  SummaryField::Value (*get)(const EvaluationResult&) = nullptr;
  void (*set)(EvaluationResult&, const std::string&) = nullptr;
  const SummaryField* summary = nullptr;  ///< the summary field, or null
  /// A value that changes from one run to the next (wall times, the revision): left out when
  /// results are compared (scripts/compare-results.sh, the golden test).
  bool varies = false;

  SummaryField::Value value(const EvaluationResult& r) const { return summary ? summary->get(r.summary) : get(r); }
  /// Sets the column from its CSV text; throws std::invalid_argument or std::out_of_range.
  void assign(EvaluationResult& r, const std::string& text) const { summary ? summary->set(r.summary, text) : set(r, text); }
};

/// Every column, in the order of results.csv.
std::span<const ResultColumn> result_columns();

/// A value as results.csv writes it: numbers as %.6g, nothing for none, booleans as 1 / 0.
std::string csv_text(const SummaryField::Value& value);

/// The result with its varying columns zeroed (wall times; the revision is kept): what two
/// evaluations of one task with one seed give identically.
EvaluationResult without_timing(EvaluationResult result);

/// CSV of results: a header and one line per result, without their line ends; the columns of the
/// point's settings, named by their keys, come last (`setting_keys`).
std::string results_csv_header(const std::vector<std::string>& setting_keys = {});
std::string results_csv_row(const EvaluationResult& r);
/// The keys of a point's settings, its columns in results.
std::vector<std::string> setting_keys(const SweepPoint& point);
/// Parses rows written by results_csv_row under their header (which names any setting columns);
/// throws cmcl::InputError "file:line: column: problem" on a bad row.
std::vector<EvaluationResult> parse_results_csv(const std::string& text, const std::string& file);

/// Sorts results as results.csv holds them: by evaluation key, then robot.
void sort_results(std::vector<EvaluationResult>& results);

/// Writes `dir`/results.csv: the results sorted by evaluation and robot, with the settings'
/// columns; throws cmcl::InputError when the results have different settings keys.
void write_results_csv(std::vector<EvaluationResult> results, const std::string& dir);

/// The rows of one evaluation file, checked: this version's header (and setting columns), at least one row, every row
/// of the task `key` and of the scenario `definition` (EvaluationTask::definition; each when given), no robot
/// twice. Throws cmcl::InputError naming the file.
std::vector<EvaluationResult> read_evaluation_file(const std::string& path, const std::string& key = "",
                                                   std::optional<std::uint64_t> definition = std::nullopt);

/// Results of one scenario at one point come from one definition of it (EvaluationTask::definition):
/// remembers the scenario of each (point, name) seen, and where its results were read.
class ScenarioDefinitions {
 public:
  /// Throws cmcl::InputError naming `where` when `r` was evaluated on another scenario of its name
  /// than a result seen before.
  void check(const EvaluationResult& r, const std::string& where);

 private:
  std::map<std::string, std::pair<std::uint64_t, std::string>> seen_;
};

}  // namespace cmcl::eval
