#include "cmcl_revision.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "progress.hpp"

#include "cmcl/eval/report.hpp"
#include "cmcl/eval/suite.hpp"

#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#ifndef CMCL_PAPER_SUITE_DIR
#error "CMCL_PAPER_SUITE_DIR must name the bundled paper suite"
#endif

namespace cmcl::apps {
namespace {

namespace fs = std::filesystem;
using localization::MethodId;

std::vector<MethodId> parse_methods(const std::string& list) {
  if (list == "all") return MethodId::all();
  std::vector<MethodId> methods;
  std::stringstream s(list);
  for (std::string name; std::getline(s, name, ',');) {
    const auto m = MethodId::parse(name);
    if (!m) {
      throw UsageError("--methods: expected all or a comma-separated list of " + localization::method_names() + ", got '" + name + "'");
    }
    methods.push_back(*m);
  }
  if (methods.empty()) throw UsageError("--methods: expected at least one method");
  return methods;
}

int run_eval(const std::vector<std::string>& argv) {
  const CommandSpec spec{
      "cmcl eval --suite paper -o DIR [--methods all|LIST] [--repeats R] [--jobs J] [--quick] [--shard I/N]",
      "Runs the paper's experiment: every scenario x method x repeat, the repeats using different\n"
      "localization seeds on the same recorded sensor data. Resumable: finished evaluations in\n"
      "DIR/evaluations are kept and skipped. Writes DIR/results.csv, table.md, bandwidth.md,\n"
      "success_rate.png and convergence.png. --suite takes paper, a folder of scenario files or an\n"
      "index.yaml. `cmcl eval merge DIR... -o DIR` combines shards.",
      {},
      {{"--suite", "S", "paper, a folder or an index.yaml (required)"},
       {"-o", "DIR", "output folder (required)"},
       {"--output", "DIR", "same as -o"},
       {"--methods", "LIST", "all (default) or e.g. mcl,compresspp"},
       {"--repeats", "R", "repeats per scenario and method (default 5)"},
       {"--jobs", "J", "parallel workers (default: the number of cores)"},
       {"--threads", "T", "weighting threads per filter (default 1; results do not depend on it)"},
       {"--quick", "", "one scenario per environment, one repeat"},
       {"--shard", "I/N", "run only the I-th of N disjoint parts (1 <= I <= N)"}}};
  return run_command(spec, with_short_output_option(argv), [](const Args& args) {
    const auto suite = args.value("--suite");
    if (!suite) throw UsageError("missing --suite S");
    const auto methods = parse_methods(args.value_or("--methods", "all"));
    const auto repeats = args.integer("--repeats").value_or(5);
    if (repeats < 1 || repeats > 1000) throw UsageError("--repeats: expected 1 to 1000");
    const auto jobs = args.integer("--jobs").value_or(std::max(1u, std::thread::hardware_concurrency()));
    if (jobs < 1 || jobs > 256) throw UsageError("--jobs: expected 1 to 256");
    int shard_index = 0, shard_count = 1;
    if (const auto shard = args.value("--shard")) {
      const auto slash = shard->find('/');
      try {
        if (slash == std::string::npos) throw std::invalid_argument("no slash");
        shard_index = std::stoi(shard->substr(0, slash)) - 1;
        shard_count = std::stoi(shard->substr(slash + 1));
      } catch (const std::exception&) {
        throw UsageError("--shard: expected I/N, got '" + *shard + "'");
      }
      if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count) throw UsageError("--shard: expected 1 <= I <= N, got '" + *shard + "'");
    }
    const auto threads = args.integer("--threads").value_or(1);
    if (threads < 1 || threads > 256) throw UsageError("--threads: expected 1 to 256");
    eval::SuiteSpec suite_spec{*suite, CMCL_PAPER_SUITE_DIR, prepare_output_dir(args).string(), methods, static_cast<int>(repeats),
                               args.flag("--quick"), static_cast<int>(jobs), static_cast<int>(threads), shard_index, shard_count,
                               CMCL_REVISION};
    Progress progress("eval");
    const auto results = eval::run_suite(suite_spec, [&](const eval::SuiteProgress& p) {
      if (p.done == 0) {
        std::cerr << p.tasks << " evaluations, " << p.already_done << " already done, " << jobs << " jobs\n";
        return;
      }
      const std::size_t todo = p.tasks - p.already_done;
      progress.update(static_cast<double>(p.done), static_cast<double>(todo),
                      std::to_string(p.done) + "/" + std::to_string(todo) + " " + p.last + ",");
    });
    progress.finish();
    std::cout << eval::success_table_markdown(results) << "\nwrote " << (fs::path(suite_spec.output_dir) / "table.md").string() << " in "
              << progress.elapsed_s() << " s\n";
    return 0;
  });
}

int merge(const std::vector<std::string>& argv) {
  const CommandSpec spec{"cmcl eval merge DIR... -o DIR",
                         "Combines the evaluations of several cmcl eval outputs (e.g. --shard parts) into one report.",
                         {},
                         {{"-o", "DIR", "output folder (required)"}, {"--output", "DIR", "same as -o"}}};
  // Positionals are any number of folders: split them off before parsing the options.
  std::vector<std::string> inputs, options;
  const auto rewritten = with_short_output_option(argv);
  for (std::size_t i = 0; i < rewritten.size(); ++i) {
    if (rewritten[i] == "--output" && i + 1 < rewritten.size()) {
      options.push_back(rewritten[i]);
      options.push_back(rewritten[++i]);
    } else if (rewritten[i].rfind("--", 0) == 0) {
      options.push_back(rewritten[i]);
    } else {
      inputs.push_back(rewritten[i]);
    }
  }
  return run_command(spec, options, [&](const Args& args) {
    if (inputs.empty()) throw UsageError("missing DIR... to merge");
    const fs::path dir = prepare_output_dir(args);
    const auto all = eval::merge_suites(inputs, dir.string());
    std::cout << eval::success_table_markdown(all) << "\nwrote " << (dir / "table.md").string() << "\n";
    return 0;
  });
}

}  // namespace

int eval_command(const std::vector<std::string>& args) {
  if (!args.empty() && args[0] == "merge") return merge({args.begin() + 1, args.end()});
  return run_eval(args);
}

}  // namespace cmcl::apps
