#include "cli.hpp"
#include "commands.hpp"

#include "cmcl/report/report.hpp"

#include <filesystem>
#include <iostream>

namespace cmcl::apps {

int report_command(const std::vector<std::string>& argv) {
  Command command("cmcl report DIR", "Draws the report of an output folder of cmcl eval again from its DIR/results.csv, into DIR:\n" +
                                         report::outputs_help() + "each where the results call for it (docs/metrics.md, \"Reports\").");
  std::string dir;
  command->add_option("DIR", dir, "output folder of cmcl eval or cmcl eval merge")->type_name("")->required();
  return command.run(argv, [&] {
    for (const auto& file : report::write_report(report::read_results(dir), dir)) std::cout << file << "\n";
    return 0;
  });
}

}  // namespace cmcl::apps
