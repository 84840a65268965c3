#include "cli.hpp"
#include "cmcl/core/csv.hpp"
#include "cmcl/core/output_file.hpp"
#include "cmcl/render/video.hpp"
#include <sstream>
#include "commands.hpp"
#include "dispatch.hpp"

#include "cmcl/report/clustering_figure.hpp"
#include "cmcl/core/input_error.hpp"

#include <fstream>
#include <iostream>

namespace cmcl::apps {
namespace {

int clustering(const std::vector<std::string>& argv) {
  Command command("cmcl figure clustering -o DIR [--seed S] [--seeds N]",
                  "The paper's Fig. 6 experiment: four blobs on a diamond, with and without a centre blob,\n"
                  "summarised by 8 representatives per method. Writes DIR/clustering_with_centre.png,\n"
                  "DIR/clustering_without_centre.png and DIR/clustering_points.csv for seed S, and\n"
                  "DIR/clustering_coverage.md with each method's blob coverage over N seeds.");
  std::filesystem::path dir;
  std::uint64_t seed = 0;
  int seeds = 20;
  command.add_output_dir(dir);
  command->add_option("--seed", seed, "seed of the pictured sets (default 0)")->type_name("S")->check(seed_check());
  command->add_option("--seeds", seeds, "seeds for the coverage table (default 20)")->type_name("N")->check(CLI::Range(1, 100000));
  return command.run(argv, [&] {
    // Coordinates as printf's %g, six significant digits.
    const auto number = [](double v) {
      char b[32];
      std::snprintf(b, sizeof b, "%g", v);
      return std::string(b);
    };
    std::string points_csv = csv::line({"case", "set", "x", "y"});
    std::string table = "# Fig. 6: blobs covered by 8 representatives\n\nSeeds: " + std::to_string(seeds) +
                        ". A blob is covered when a representative lies within 0.25 m of its 1 x 1 m square.\n\n"
                        "| method | case | runs covering every blob | mean blobs covered |\n|---|---|---|---|\n";
    for (const bool with_centre : {true, false}) {
      const std::string name = with_centre ? "with_centre" : "without_centre";
      const auto input = report::make_clustering_case(with_centre, seed);
      const std::string png = (dir / ("clustering_" + name + ".png")).string();
      render::save_png(png, report::draw_clustering_case(input, seed));
      for (const auto& p : input.points) points_csv += csv::line({name, "input", number(p.x()), number(p.y())});
      for (const auto method : report::figure_methods()) {
        for (const auto& p : report::clustering_representatives(method, input, seed)) {
          points_csv += csv::line({name, std::string(method.name()), number(p.x()), number(p.y())});
        }
        int full = 0;
        double mean = 0;
        for (std::uint64_t s = 0; s < static_cast<std::uint64_t>(seeds); ++s) {
          const auto c = report::make_clustering_case(with_centre, s);
          const int covered = report::covered_blobs(c, report::clustering_representatives(method, c, s));
          full += covered == static_cast<int>(c.blob_centres.size());
          mean += covered;
        }
        char row[160];
        std::snprintf(row, sizeof row, "| %s | %s | %d of %lld | %.2f of %zu |\n", std::string(method.name()).c_str(), name.c_str(), full,
                      static_cast<long long>(seeds), mean / static_cast<double>(seeds), input.blob_centres.size());
        table += row;
      }
      std::cout << png << "\n";
    }
    cmcl::write_file(dir / "clustering_points.csv", points_csv);
    cmcl::write_file(dir / "clustering_coverage.md", table);
    std::cout << table;
    return 0;
  });
}

}  // namespace

int figure_command(const std::vector<std::string>& args) {
  static constexpr Subcommand kSubcommands[] = {
      {"clustering", "clustering -o DIR   the paper's Fig. 6: clustering with and without a centre blob", clustering},
  };
  return dispatch({"cmcl figure", "Each figure has --help.\n", kSubcommands}, args);
}

}  // namespace cmcl::apps
