/// cmcl: the command-line interface of the testbed (docs/cli.md).

#include "cmcl_revision.hpp"
#include "commands.hpp"
#include "dispatch.hpp"

#include <iostream>
#include <string>
#include <vector>

namespace {

using cmcl::apps::Subcommand;

constexpr Subcommand kCommands[] = {
    {"map", "map info|export|plan     inspect, rasterize and plan on maps", cmcl::apps::map_command},
    {"scenario", "scenario check|generate|perturb  validate, generate and perturb scenario files", cmcl::apps::scenario_command},
    {"sim", "sim SCENARIO -o DIR      simulate without localization", cmcl::apps::sim_command},
    {"run", "run SCENARIO --method M -o DIR   run the filters in the loop", cmcl::apps::run_command},
    {"export", "export bag DIR           a run folder as a ROS 2 bag (MCAP)", cmcl::apps::export_command},
    {"compress", "compress POINTS.csv --method M -o OUT.csv   compress a 2-D point set", cmcl::apps::compress_command},
    {"figure", "figure clustering -o DIR the paper's Fig. 6 experiment", cmcl::apps::figure_command},
    {"eval", "eval --suite paper -o DIR             the paper's experiment and tables (eval merge: shards)", cmcl::apps::eval_command},
    {"report", "report DIR               draw an evaluation's tables and figures again from its results", cmcl::apps::report_command},
};

constexpr cmcl::apps::CommandGroup kCmcl{
    "cmcl",
    "  --version                print the version and source revision\n\n"
    "cmcl: a deterministic testbed for resource-aware collaborative Monte Carlo localization. Every command has --help.\n",
    kCommands};

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 1 && args[0] == "--version") {
    std::cout << "cmcl 0.1.0 (" << CMCL_REVISION << ")\n";
    return 0;
  }
  if (args.size() == 1 && args[0] == "help") return cmcl::apps::dispatch(kCmcl, {"--help"});
  return cmcl::apps::dispatch(kCmcl, args);
}
