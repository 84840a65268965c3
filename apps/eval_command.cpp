#include "cmcl_revision.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "progress.hpp"

#include "cmcl/eval/experiment.hpp"
#include "cmcl/eval/report.hpp"
#include "cmcl/localization/exchange.hpp"
#include "cmcl/world/map_error.hpp"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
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

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Every result stored under `dir`/evaluations.
std::vector<eval::EvaluationResult> stored_results(const fs::path& dir) {
  std::vector<eval::EvaluationResult> all;
  const fs::path folder = dir / "evaluations";
  if (!fs::is_directory(folder)) throw world::InputError(dir.string(), "", "no evaluations folder: not an output of cmcl eval");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(folder)) {
    if (e.path().extension() == ".csv") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    auto rows = eval::parse_results_csv(slurp(f), f.string());
    all.insert(all.end(), rows.begin(), rows.end());
  }
  return all;
}

/// Runs `work(i)` for i in [0, n) on `jobs` threads, taking items in order.
void parallel_for(std::size_t n, int jobs, const std::function<void(std::size_t)>& work) {
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  const auto worker = [&] {
    for (std::size_t i; (i = next++) < n;) {
      try {
        work(i);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        next = n;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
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
    const fs::path dir = prepare_output_dir(args);
    fs::create_directories(dir / "evaluations");
    fs::create_directories(dir / "logs");

    const auto files = eval::suite_files(*suite, CMCL_PAPER_SUITE_DIR);
    const auto tasks = eval::make_tasks(files, methods, static_cast<int>(repeats), args.flag("--quick"), shard_index, shard_count);
    std::vector<eval::EvaluationTask> todo;
    for (const auto& t : tasks) {
      if (!fs::exists(dir / "evaluations" / (t.key() + ".csv"))) todo.push_back(t);
    }
    std::cerr << tasks.size() << " evaluations, " << tasks.size() - todo.size() << " already done, " << jobs << " jobs\n";

    // The sensor data of each scenario, recorded once.
    std::vector<std::string> needed;
    for (const auto& t : todo) {
      if (std::find(needed.begin(), needed.end(), t.scenario_file) == needed.end()) needed.push_back(t.scenario_file);
    }
    const auto log_of = [&](const std::string& file) { return (dir / "logs" / (fs::path(file).stem().string() + ".log")).string(); };
    parallel_for(needed.size(), static_cast<int>(jobs), [&](std::size_t i) { eval::record_log(needed[i], log_of(needed[i])); });

    Progress progress("eval");
    std::mutex progress_mutex;
    std::size_t done = 0;
    parallel_for(todo.size(), static_cast<int>(jobs), [&](std::size_t i) {
      const auto& task = todo[i];
      const auto results = eval::evaluate(task, log_of(task.scenario_file), CMCL_REVISION);
      std::string text = eval::results_csv_header() + "\n";
      for (const auto& r : results) text += eval::results_csv_row(r) + "\n";
      const fs::path file = dir / "evaluations" / (task.key() + ".csv");
      std::ofstream((file.string() + ".partial")) << text;
      fs::rename(file.string() + ".partial", file);  // complete results only, for resuming
      const std::lock_guard lock(progress_mutex);
      ++done;
      progress.update(static_cast<double>(done), static_cast<double>(todo.size()),
                      std::to_string(done) + "/" + std::to_string(todo.size()) + " " + task.key() + ",");
    });
    progress.finish();

    // The report covers the tasks of this run (a shard covers its part only).
    std::vector<eval::EvaluationResult> results;
    for (const auto& t : tasks) {
      const fs::path f = dir / "evaluations" / (t.key() + ".csv");
      auto rows = eval::parse_results_csv(slurp(f), f.string());
      results.insert(results.end(), rows.begin(), rows.end());
    }
    eval::write_report(results, dir.string());
    std::cout << eval::success_table_markdown(results) << "\nwrote " << (dir / "table.md").string() << " in " << progress.elapsed_s()
              << " s\n";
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
    fs::create_directories(dir / "evaluations");
    std::vector<eval::EvaluationResult> all;
    for (const auto& in : inputs) {
      for (auto& r : stored_results(in)) all.push_back(std::move(r));
    }
    // One file per task, as cmcl eval writes them, so the merged folder resumes like any other.
    std::map<std::string, std::string> by_task;
    for (const auto& r : all) {
      auto& text = by_task[r.task.key()];
      if (text.empty()) text = eval::results_csv_header() + "\n";
      text += eval::results_csv_row(r) + "\n";
    }
    for (const auto& [key, text] : by_task) std::ofstream(dir / "evaluations" / (key + ".csv")) << text;
    eval::write_report(all, dir.string());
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
