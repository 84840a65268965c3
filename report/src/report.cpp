#include "cmcl/report/report.hpp"
#include "cmcl/report/fidelity.hpp"
#include "cmcl/report/resources.hpp"
#include "cmcl/report/tables.hpp"
#include "cmcl/report/teams.hpp"

#include "cmcl/core/input_error.hpp"
#include "cmcl/core/output_file.hpp"
#include "cmcl/eval/results_table.hpp"
#include "cmcl/render/video.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace cmcl::report {
namespace {

bool always(const Results& results) { return !results.empty(); }
/// A sweep's tables are per point (sweep.md); pooled over the points they would mean nothing.
bool one_point(const Results& results) {
  return !results.empty() &&
         std::all_of(results.begin(), results.end(), [&](const auto& r) { return r.task.point == results.front().task.point; });
}
bool several_points(const Results& results) { return points_of(results).size() > 1; }
bool teams(const Results& results) { return !results.empty() && has_teams(results); }
bool fidelity(const Results& results) { return has_fidelity(results); }
bool teams_swept(const Results& results) { return teams(results) && swept_key_file_name(results).has_value(); }

const Output kOutputs[] = {
    {"table.md", "the paper's Table III: success with 95 % intervals, convergence time and ATE per environment, paired tests", one_point,
     [](const Results& r) -> Content {
       return "# Localization of the delocalized robot\n\n" + success_table_markdown(r) + "\n" + paired_comparisons_markdown(r);
     }},
    {"bandwidth.md", "bytes per message per method and environment, beside the paper's", one_point,
     [](const Results& r) -> Content { return "# Bandwidth\n\n" + bandwidth_markdown(r); }},
    {"success_rate.png", "Fig. 7: success rate per environment and method", one_point,
     [](const Results& r) -> Content { return success_rate_figure(r); }},
    {"convergence.png", "Fig. 9: the share of runs within 0.3 m / 0.3 rad against time since the first message", one_point,
     [](const Results& r) -> Content { return convergence_figure(r); }},
    {"cost.md", "the paper's Table IV: compression, fusion and filter update times measured in the loop", always,
     [](const Results& r) -> Content { return "# Cost inside the loop\n\n" + cost_markdown(r); }},
    {"sweep.md", "per sweep point and method: success, bytes, elements and compute per message; each point's tables", several_points,
     [](const Results& r) -> Content { return "# Sweep\n\n" + sweep_markdown(r); }},
    {"pareto.png", "success against bytes per message, one line per method across the points", always,
     [](const Results& r) -> Content { return pareto_figure(r); }},
    {"cost.png", "success against compression plus fusion time per message", always,
     [](const Results& r) -> Content { return cost_figure(r); }},
    {"compute.png",
     "sweeps: success against the filter's update time per step, one line per method across the points; below, the particle count over "
     "time where KLD-sampling varies it",
     several_points, [](const Results& r) -> Content { return compute_figure(r); }},
    {"fidelity.md", "the messages' truth mass and MMD per method, the thinning law, Compress++ against each method paired", fidelity,
     [](const Results& r) -> Content { return "# Fidelity of the messages\n\n" + fidelity_markdown(r); }},
    {"fidelity.png", "the messages' truth mass per method against the swept setting; thinning against 1 - (1 - w)^K", fidelity,
     [](const Results& r) -> Content { return fidelity_figure(r); }},
    {"fidelity_success.png", "success and the receiver's mass near its truth 1 s after the message, against the swept setting", fidelity,
     [](const Results& r) -> Content { return fidelity_success_figure(r); }},
    {"team.md", "teams: robot and team success and the network's load per team size, point and method", teams,
     [](const Results& r) -> Content { return "# Teams\n\n" + team_markdown(r); }},
    {"team_size.png", "teams: team success and network load against the team size", teams,
     [](const Results& r) -> Content { return team_size_figure(r); }},
    {"team_KEY.png", "teams: the same against the one numeric setting a sweep varies", teams_swept,
     [](const Results& r) -> Content { return team_sweep_figure(r); }, swept_key_file_name},
};

}  // namespace

std::span<const Output> outputs() { return kOutputs; }

std::vector<std::string> write_report(Results results, const std::string& dir) {
  eval::sort_results(results);
  std::vector<std::string> written;
  for (const Output& output : kOutputs) {
    if (!output.wanted(results)) continue;
    const std::string file = output.file_name ? output.file_name(results).value_or(std::string(output.file)) : std::string(output.file);
    const std::filesystem::path path = std::filesystem::path(dir) / file;
    const Content content = output.make(results);
    if (const auto* text = std::get_if<std::string>(&content)) {
      write_file(path, *text);
    } else {
      render::save_png(path.string(), std::get<cv::Mat>(content));
    }
    written.push_back(path.string());
  }
  return written;
}

std::string outputs_help() {
  std::size_t width = 0;
  for (const Output& output : kOutputs) width = std::max(width, output.file.size());
  std::string out;
  for (const Output& output : kOutputs) {
    out += "  " + std::string(output.file) + std::string(width + 2 - output.file.size(), ' ') + std::string(output.what) + "\n";
  }
  return out;
}

Results read_results(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / "results.csv").string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot read the results (expected the output folder of cmcl eval)");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Results results = eval::parse_results_csv(text, path);
  if (results.empty()) throw InputError(path, "", "no results rows");
  eval::ScenarioDefinitions definitions;
  for (const auto& r : results) definitions.check(r, path);
  return results;
}

}  // namespace cmcl::report
