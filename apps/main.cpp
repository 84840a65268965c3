/// cmcl: the command-line interface of the testbed (docs/cli.md).

#include "cmcl_revision.hpp"
#include "commands.hpp"

#include <iostream>
#include <string>
#include <vector>

namespace {

constexpr const char* kUsage =
    "cmcl: a deterministic testbed for resource-aware collaborative Monte Carlo localization\n\n"
    "usage: cmcl <command> [arguments]\n\n"
    "commands:\n"
    "  map info|export|plan     inspect, rasterize and plan on maps\n"
    "  scenario check|generate  validate and generate scenario files\n"
    "  sim SCENARIO -o DIR      simulate without localization\n"
    "  run SCENARIO --method M -o DIR   run the filters in the loop\n"
    "  compress POINTS.csv --method M -o OUT.csv   compress a 2-D point set\n"
    "  figure clustering -o DIR the paper's Fig. 6 experiment\n"
    "  eval --suite paper -o DIR             the paper's experiment and tables (eval merge: shards)\n"
    "  report DIR               draw an evaluation's tables and figures again from its results\n"
    "  --version                print the version and source revision\n\n"
    "Every command has --help.\n";

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string& command = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kUsage;
    return 0;
  }
  if (command == "--version") {
    std::cout << "cmcl 0.1.0 (" << CMCL_REVISION << ")\n";
    return 0;
  }
  if (command == "map") return cmcl::apps::map_command(rest);
  if (command == "scenario") return cmcl::apps::scenario_command(rest);
  if (command == "sim") return cmcl::apps::sim_command(rest);
  if (command == "run") return cmcl::apps::run_command(rest);
  if (command == "compress") return cmcl::apps::compress_command(rest);
  if (command == "figure") return cmcl::apps::figure_command(rest);
  if (command == "eval") return cmcl::apps::eval_command(rest);
  if (command == "report") return cmcl::apps::report_command(rest);
  std::cerr << "error: unknown command '" << command << "'\n\n" << kUsage;
  return 2;
}
