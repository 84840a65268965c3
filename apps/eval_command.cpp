#include "cmcl_revision.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "dispatch.hpp"
#include "progress.hpp"

#include "cmcl/report/report.hpp"
#include "cmcl/report/resources.hpp"
#include "cmcl/report/tables.hpp"
#include "cmcl/eval/suite.hpp"

#include <charconv>
#include <filesystem>
#include <optional>
#include <iostream>
#include <sstream>
#include <thread>

#ifndef CMCL_PAPER_SUITE_DIR
#error "CMCL_PAPER_SUITE_DIR must name the bundled paper suite"
#endif

namespace cmcl::apps {
namespace {

using localization::MethodId;

/// "all" or a comma-separated list of method names.
std::vector<MethodId> parse_methods(const std::string& list) {
  if (list == "all") return MethodId::all();
  std::vector<MethodId> methods;
  std::stringstream s(list);
  for (std::string name; std::getline(s, name, ',');) {
    const auto m = MethodId::parse(name);
    if (!m)
      throw UsageError("--methods: expected all or a comma-separated list of " + localization::method_names() + ", got '" + name + "'");
    methods.push_back(*m);
  }
  if (methods.empty()) throw UsageError("--methods: expected at least one method");
  return methods;
}

/// "I/N" with 1 <= I <= N as (I, N); nothing for anything else.
std::optional<std::pair<int, int>> parse_shard(const std::string& value) {
  const auto slash = value.find('/');
  if (slash == std::string::npos) return std::nullopt;
  int i = 0, n = 0;
  const char* end = value.data() + value.size();
  const auto a = std::from_chars(value.data(), value.data() + slash, i);
  const auto b = std::from_chars(value.data() + slash + 1, end, n);
  if (a.ec != std::errc() || a.ptr != value.data() + slash || b.ec != std::errc() || b.ptr != end || i < 1 || i > n) return std::nullopt;
  return std::pair{i, n};
}

/// The same rule as a CLI11 check of --shard.
const CLI::Validator& shard_check() {
  static const CLI::Validator check(
      [](const std::string& value) { return parse_shard(value) ? std::string() : "expected I/N with 1 <= I <= N, got '" + value + "'"; },
      "");
  return check;
}

int run_eval(const std::vector<std::string>& argv) {
  Command command(
      "cmcl eval --suite paper -o DIR [--methods all|LIST] [--repeats R] [--jobs J] [--threads T] [--quick] [--shard I/N]\n"
      "                [--set KEY=VALUE]... [--sweep KEY=V1,V2,...]...",
      "Runs the paper's experiment: every scenario x method x repeat, the repeats using different\n"
      "localization seeds on the same recorded sensor data. Resumable: finished evaluations in\n"
      "DIR/evaluations are kept and skipped. Writes DIR/results.csv (one row per evaluated robot),\n"
      "DIR/exchanges.csv (every message of every evaluation, each scored against the truth: its\n"
      "truth mass, the sender's, its MMD and the receiver's mass after it; docs/metrics.md) and\n"
      "the report drawn from it (`cmcl report DIR` draws it again), where the results call for each:\n" +
          report::outputs_help() +
          "--suite takes paper, a folder of scenario files or an index.yaml. `cmcl eval merge DIR... -o\n"
          "DIR` combines shards.\n\n"
          "--set and --sweep change the evaluation: KEY is budget (payload elements per message for\n"
          "every method with a size; Compress++ sends the largest power of two not above it),\n"
          "reciprocal_alpha (0 ... 1), or a scenario key path such as particles, exchange.fusion\n"
          "(product, proposal_only, tempered with exchange.fusion_beta, gated),\n"
          "channel.drop_probability, robots[*].lidar.beams or robots[1].camera.sigma_range_rel, read\n"
          "as if written in every scenario file. --sweep runs every combination of its values; each\n"
          "row of results.csv carries the values in columns named by the keys, and sweep.md has the\n"
          "tables per point.");
  eval::SuiteSpec spec;
  spec.paper_suite_dir = CMCL_PAPER_SUITE_DIR;
  spec.revision = CMCL_REVISION;
  spec.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::filesystem::path dir;
  std::string methods = "all", shard = "1/1";
  std::vector<std::string> sets, sweeps;
  command->add_option("--suite", spec.suite, "paper, a folder or an index.yaml")->type_name("S")->required();
  command.add_output_dir(dir, true);  // run_suite creates it once every point and scenario has been read
  command->add_option("--methods", methods, "all (default) or e.g. mcl,compresspp")->type_name("LIST");
  command->add_option("--repeats", spec.repeats, "repeats per scenario and method (default 5)")->type_name("R")->check(CLI::Range(1, 1000));
  command->add_option("--jobs", spec.jobs, "parallel workers (default: the number of cores)")->type_name("J")->check(CLI::Range(1, 256));
  command->add_option("--threads", spec.threads, "weighting threads per filter (default 1; results do not depend on it)")
      ->type_name("T")
      ->check(CLI::Range(1, 256));
  command->add_flag("--quick", spec.quick, "one scenario per environment, one repeat");
  command->add_option("--shard", shard, "run only the I-th of N disjoint parts (1 <= I <= N)")->type_name("I/N")->check(shard_check());
  command->add_option("--set", sets, "a setting for every evaluation (repeatable)")->type_name("KEY=VALUE");
  command->add_option("--sweep", sweeps, "evaluate at each value (repeatable: every combination)")->type_name("KEY=V1,V2,...");
  command->add_option("--max-evaluations", spec.max_evaluations, "refuse to plan more evaluations than this (default 100000)")
      ->type_name("N")
      ->check(CLI::PositiveNumber);
  return command.run(argv, [&] {
    spec.methods = parse_methods(methods);
    spec.output_dir = dir.string();
    std::vector<eval::Setting> fixed;
    for (const auto& s : sets) fixed.push_back(eval::parse_setting(s, "--set"));
    std::vector<std::vector<eval::Setting>> swept;
    for (const auto& s : sweeps) swept.push_back(eval::parse_sweep(s));
    spec.points = eval::sweep_points(fixed, swept);
    const auto [index, count] = *parse_shard(shard);
    spec.shard_index = index - 1;
    spec.shard_count = count;
    Progress progress("eval");
    const auto results = eval::run_suite(spec, [&](const eval::SuiteProgress& p) {
      if (p.done == 0) {
        for (const auto& why : p.redone) std::cerr << "redoing a broken evaluation: " << why << "\n";
        std::cerr << p.tasks << " evaluations, " << p.already_done << " already done, " << spec.jobs << " jobs\n";
        return;
      }
      const std::size_t todo = p.tasks - p.already_done;
      progress.update(static_cast<double>(p.done), static_cast<double>(todo),
                      std::to_string(p.done) + "/" + std::to_string(todo) + " " + p.last + ",");
    });
    progress.finish();
    report::write_report(results, dir.string());
    if (spec.points.size() > 1) {
      const std::string sweep = report::sweep_markdown(results);
      std::cout << sweep.substr(0, sweep.find("\n## ", 1)) << "\nwrote " << (dir / "sweep.md").string();
    } else {
      std::cout << report::success_table_markdown(results) << "\nwrote " << (dir / "table.md").string();
    }
    std::cout << " in " << progress.elapsed_s() << " s\n";
    return 0;
  });
}

int merge(const std::vector<std::string>& argv) {
  Command command("cmcl eval merge DIR... -o DIR",
                  "Combines the evaluations of several cmcl eval outputs (e.g. --shard parts) into one report.");
  std::vector<std::string> inputs;
  std::filesystem::path dir;
  command->add_option("DIR", inputs, "outputs of cmcl eval")->type_name("")->required();
  command.add_output_dir(dir);
  return command.run(argv, [&] {
    const auto all = eval::merge_suites(inputs, dir.string());
    report::write_report(all, dir.string());
    std::cout << report::success_table_markdown(all) << "\nwrote " << (dir / "table.md").string() << "\n";
    return 0;
  });
}

}  // namespace

int eval_command(const std::vector<std::string>& args) {
  static constexpr Subcommand kSubcommands[] = {
      {"merge", "merge DIR... -o DIR   combine the evaluations of several outputs (e.g. --shard parts)", merge},
  };
  return dispatch({"cmcl eval", "", kSubcommands, run_eval}, args);
}

}  // namespace cmcl::apps
