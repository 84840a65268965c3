#pragma once
/// Tables and figures of teams (docs/metrics.md, "Teams"): every delocalized robot's success, the
/// team's (all its delocalized robots localized) and the shared network's load, per team size,
/// sweep point and method.

#include "cmcl/eval/experiment.hpp"

#include <opencv2/core.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace cmcl::report {

/// Whether the results hold a team: a scenario of more than two robots, or more than one
/// delocalized robot in one evaluation.
bool has_teams(const std::vector<eval::EvaluationResult>& results);

/// Markdown: per team size, point and method, the runs, the delocalized robots' success and the
/// team success with Wilson 95 % intervals, and the network's mean load, messages dropped and
/// longest queue delay.
std::string team_markdown(const std::vector<eval::EvaluationResult>& results);

/// Team success and network load against the team size, side by side (team_size.png).
cv::Mat team_size_figure(const std::vector<eval::EvaluationResult>& results);
/// The one setting whose value differs between the points, when there is one and its values are
/// numbers: its key and its value at each point's label.
std::optional<std::pair<std::string, std::map<std::string, double>>> swept_setting(const std::vector<eval::EvaluationResult>& results);

/// With several sweep points that differ in one numeric setting: "team_<key>.png", the key's
/// characters other than letters and digits as '_'; nothing otherwise.
std::optional<std::string> swept_key_file_name(const std::vector<eval::EvaluationResult>& results);
/// The same against that setting; throws std::invalid_argument without one.
cv::Mat team_sweep_figure(const std::vector<eval::EvaluationResult>& results);

}  // namespace cmcl::report
