/// The command tree of cmcl (docs/cli.md), for the executable and the Python module alike.

#include "cmcl_revision.hpp"
#include "commands.hpp"
#include "dispatch.hpp"

#include <iostream>
#include <string>
#include <vector>

namespace cmcl::apps {
namespace {

constexpr Subcommand kCommands[] = {
    {"map", "map info|export|plan     inspect, rasterize and plan on maps", map_command},
    {"scenario", "scenario check|generate|perturb  validate, generate and perturb scenario files", scenario_command},
    {"sim", "sim SCENARIO -o DIR      simulate without localization", sim_command},
    {"run", "run SCENARIO --method M -o DIR   run the filters in the loop", run_command},
    {"export", "export bag DIR           a run folder as a ROS 2 bag (MCAP)", export_command},
    {"compress", "compress POINTS.csv --method M -o OUT.csv   compress a 2-D point set", compress_command},
    {"figure", "figure clustering -o DIR the paper's Fig. 6 experiment", figure_command},
    {"eval", "eval --suite paper -o DIR             the paper's experiment and tables (eval merge: shards)", eval_command},
    {"report", "report DIR               draw an evaluation's tables and figures again from its results", report_command},
};

constexpr CommandGroup kCmcl{
    "cmcl",
    "  --version                print the version and source revision\n\n"
    "cmcl: a deterministic testbed for resource-aware collaborative Monte Carlo localization. Every command has --help.\n",
    kCommands};

}  // namespace

int cmcl_command(const std::vector<std::string>& args) {
  if (args.size() == 1 && args[0] == "--version") {
    std::cout << "cmcl 0.1.0 (" << CMCL_REVISION << ")\n";
    return 0;
  }
  if (args.size() == 1 && args[0] == "help") return dispatch(kCmcl, {"--help"});
  return dispatch(kCmcl, args);
}

}  // namespace cmcl::apps
