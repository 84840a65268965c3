#pragma once
/// The cmcl subcommands; each takes the arguments after its name and returns the exit code.

#include <string>
#include <vector>

namespace cmcl::apps {

/// `cmcl ARGS...`: --version, help, or the subcommand ARGS name.
int cmcl_command(const std::vector<std::string>& args);

int map_command(const std::vector<std::string>& args);
int scenario_command(const std::vector<std::string>& args);
int sim_command(const std::vector<std::string>& args);
int run_command(const std::vector<std::string>& args);
int compress_command(const std::vector<std::string>& args);
int figure_command(const std::vector<std::string>& args);
int eval_command(const std::vector<std::string>& args);
int report_command(const std::vector<std::string>& args);
int export_command(const std::vector<std::string>& args);

}  // namespace cmcl::apps
