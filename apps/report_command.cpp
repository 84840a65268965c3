#include "cli.hpp"
#include "commands.hpp"

#include "cmcl/core/output_file.hpp"
#include "cmcl/report/report.hpp"
#include "cmcl/report/tables.hpp"

#include <filesystem>
#include <iostream>

namespace cmcl::apps {

int report_command(const std::vector<std::string>& argv) {
  Command command("cmcl report DIR", "Draws the report of an output folder of cmcl eval again from its DIR/results.csv, into DIR:\n" +
                                         report::outputs_help() + "each where the results call for it (docs/metrics.md, \"Reports\").");
  std::string dir, against;
  command->add_option("DIR", dir, "output folder of cmcl eval or cmcl eval merge")->type_name("")->required();
  command
      ->add_option("--against", against,
                   "also write DIR/against.md: every method against itself in the output folder REF (another setting of the same "
                   "scenarios), paired on the units both hold")
      ->type_name("REF");
  return command.run(argv, [&] {
    // Both folders are read before anything is written: a bad REF leaves DIR as it was.
    const auto results = report::read_results(dir);
    const auto reference = against.empty() ? report::Results{} : report::read_results(against);
    for (const auto& file : report::write_report(results, dir)) std::cout << file << "\n";
    if (!against.empty()) {
      const auto file = std::filesystem::path(dir) / "against.md";
      write_file(file, "# " + dir + " against " + against + "\n\n" + report::against_markdown(results, reference, against));
      std::cout << file.string() << "\n";
    }
    return 0;
  });
}

}  // namespace cmcl::apps
