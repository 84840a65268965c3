#pragma once
/// The cmcl subcommands; each takes the arguments after its name and returns the exit code.

#include "cli.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace cmcl::apps {

int map_command(const std::vector<std::string>& args);
int scenario_command(const std::vector<std::string>& args);
int sim_command(const std::vector<std::string>& args);
int run_command(const std::vector<std::string>& args);
int compress_command(const std::vector<std::string>& args);
int figure_command(const std::vector<std::string>& args);
int eval_command(const std::vector<std::string>& args);

/// Creates the folder named by -o/--output (a UsageError when missing, an InputError when it cannot be made).
std::filesystem::path prepare_output_dir(const Args& args);
/// Rewrites "-o" as "--output" (the parser knows only long options).
std::vector<std::string> with_short_output_option(std::vector<std::string> args);

}  // namespace cmcl::apps
