#pragma once
/// Tables and figures of teams (docs/metrics.md, "Teams"): every delocalized robot's success, the
/// team's (all its delocalized robots localized) and the shared network's load, per team size,
/// sweep point and method.

#include "cmcl/eval/experiment.hpp"

#include <string>
#include <vector>

namespace cmcl::eval {

/// Whether the results hold a team: a scenario of more than two robots, or more than one
/// delocalized robot in one evaluation.
bool has_teams(const std::vector<EvaluationResult>& results);

/// Markdown: per team size, point and method, the runs, the delocalized robots' success and the
/// team success with Wilson 95 % intervals, and the network's mean load, messages dropped and
/// longest queue delay.
std::string team_markdown(const std::vector<EvaluationResult>& results);

/// Writes team.md and team_size.png (team success and network load against the team size); with
/// several sweep points of one numeric key, also team_<key>.png against that key.
void write_team_report(const std::vector<EvaluationResult>& results, const std::string& dir);

}  // namespace cmcl::eval
