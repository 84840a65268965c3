#include "cmcl/eval/experiment.hpp"

#include "cmcl/localization/exchange.hpp"
#include "cmcl/scenarios/scenario_io.hpp"
#include "cmcl/sim/event_log.hpp"
#include "cmcl/sim/localization_runner.hpp"
#include "cmcl/sim/simulation.hpp"
#include "cmcl/world/map_error.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace cmcl::eval {
namespace fs = std::filesystem;

std::string EvaluationTask::key() const {
  return scenario + "__" + std::string(method.name()) + "__r" + std::to_string(repeat);
}

std::vector<std::string> suite_files(const std::string& suite, const std::string& paper_suite_dir) {
  const fs::path root = suite == "paper" ? fs::path(paper_suite_dir) : fs::path(suite);
  std::vector<std::string> files;
  if (fs::is_regular_file(root)) {
    // An index file: "scenarios:" then "  - relative/path.yaml" lines.
    std::ifstream in(root);
    for (std::string line; std::getline(in, line);) {
      const auto dash = line.find("- ");
      if (dash == std::string::npos || line.find_first_not_of(' ') != dash) continue;
      files.push_back((root.parent_path() / line.substr(dash + 2)).string());
    }
  } else if (fs::is_directory(root)) {
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      if (entry.is_regular_file() && entry.path().extension() == ".yaml" && entry.path().filename() != "index.yaml") {
        files.push_back(entry.path().string());
      }
    }
  } else {
    throw world::InputError(suite, "--suite", "expected 'paper', a folder of scenario files or an index.yaml");
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw world::InputError(suite, "--suite", "no scenario files found");
  return files;
}

std::vector<EvaluationTask> make_tasks(const std::vector<std::string>& files, const std::vector<localization::MethodId>& methods,
                                       int repeats, bool quick, int shard_index, int shard_count) {
  std::vector<EvaluationTask> tasks;
  std::set<std::string> environments_seen;
  for (const auto& file : files) {
    const scenarios::Scenario s = scenarios::load_scenario(file);
    const std::string environment =
        s.environment == "env1" || s.environment == "env2" || s.environment == "env3" ? s.environment : fs::path(s.map_path).stem().string();
    if (quick && !environments_seen.insert(environment).second) continue;
    for (const auto method : methods) {
      for (int r = 0; r < (quick ? 1 : repeats); ++r) tasks.push_back({file, s.name, environment, method, r});
    }
  }
  std::vector<EvaluationTask> shard;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(shard_count)) == shard_index) shard.push_back(tasks[i]);
  }
  return shard;
}

void record_log(const std::string& scenario_file, const std::string& log_path) {
  if (fs::exists(log_path)) return;
  const scenarios::Scenario s = scenarios::load_scenario(scenario_file);
  const sim::SimWorld world(s);
  sim::Simulation simulation(world, s.seed);
  std::vector<std::string> names;
  for (const auto& r : s.robots) names.push_back(r.name);
  const std::string partial = log_path + ".partial";
  {
    sim::EventLogWriter log(partial, {1, static_cast<std::uint32_t>(s.steps_per_second), s.seed, names});
    simulation.run(log);
    log.close();
  }
  fs::rename(partial, log_path);  // complete logs only, so an interrupted run resumes cleanly
}

std::vector<Sample> run_samples(const sim::LocalizationRunner& runner, int robot) {
  const auto& truth = runner.ground_truth(robot);
  const auto& estimate = runner.estimates(robot);
  std::vector<Sample> out;
  out.reserve(truth.size());
  for (std::size_t k = 0; k < truth.size(); ++k) out.push_back({truth[k].t_s, truth[k].pose, estimate[k].pose});
  return out;
}

std::vector<EvaluationResult> evaluate(const EvaluationTask& task, const std::string& log_path, const std::string& revision) {
  const auto start = std::chrono::steady_clock::now();
  const scenarios::Scenario scenario = scenarios::load_scenario(task.scenario_file);
  const sim::EventLogReader log(log_path);
  const world::Map map = world::load_map(scenario.map_path);
  const auto localization_map = sim::make_localization_map(map.grid);
  sim::RunnerConfig config;
  config.filter.particles = scenarios::particle_count(scenario);
  config.method = task.method;
  // Repeats differ in the localization seed only; the sensor data are the recorded ones.
  const std::uint64_t seed = localization::derive_seed(scenario.seed, "repeat", static_cast<std::uint64_t>(task.repeat));
  sim::LocalizationRunner runner(scenario, localization_map, config, seed);
  log.replay(runner);

  std::vector<EvaluationResult> out;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    if (scenario.robots[i].filter_init != scenarios::FilterInit::kDelocalized) continue;
    const int robot = static_cast<int>(i);
    EvaluationResult r;
    r.task = task;
    r.robot = scenario.robots[i].name;
    r.seed = seed;
    r.revision = revision;
    const std::vector<Sample> samples = run_samples(runner, robot);
    r.received_message = runner.first_message_s(robot).has_value();
    r.metrics = compute_metrics(samples, runner.first_message_s(robot).value_or(0.0));
    for (const auto& e : runner.exchanges()) {
      if (e.receiver == robot && e.delivered_s) ++r.exchanges, r.bytes_total += e.bytes;
    }
    // Within the thresholds once per second after t0.
    std::size_t k = 0;
    for (int tau = 0; tau <= kCurveSeconds && !samples.empty(); ++tau) {
      const double t = r.metrics.t0_s + tau;
      if (t > samples.back().t_s + 1e-9) break;
      while (k + 1 < samples.size() && samples[k + 1].t_s <= t + 1e-9) ++k;
      r.within_per_second += within(samples[k], {}) ? '1' : '0';
    }
    out.push_back(std::move(r));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (auto& r : out) r.wall_s = wall;
  return out;
}

namespace {

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}
std::string optional_number(const std::optional<double>& v) { return v ? number(*v) : std::string(); }

}  // namespace

std::string results_csv_header() {
  return "scenario,environment,method,repeat,robot,seed,received_message,success,t0_s,convergence_time_s,ate_position_m,"
         "ate_heading_rad,mean_position_error_m,final_position_error_m,exchanges,bytes_total,wall_s,revision,within_per_second";
}

std::string results_csv_row(const EvaluationResult& r) {
  std::ostringstream s;
  s << r.task.scenario << "," << r.task.environment << "," << r.task.method.name() << "," << r.task.repeat << ","
    << r.robot << "," << r.seed << "," << (r.received_message ? 1 : 0) << "," << (r.metrics.success ? 1 : 0) << ","
    << number(r.metrics.t0_s) << "," << optional_number(r.metrics.convergence_s) << "," << optional_number(r.metrics.ate_position_m)
    << "," << optional_number(r.metrics.ate_heading_rad) << "," << number(r.metrics.mean_position_error_m) << ","
    << number(r.metrics.final_position_error_m) << "," << r.exchanges << "," << r.bytes_total << "," << number(r.wall_s) << ","
    << r.revision << "," << r.within_per_second;
  return s.str();
}

std::vector<EvaluationResult> parse_results_csv(const std::string& text, const std::string& file) {
  std::vector<EvaluationResult> out;
  std::istringstream in(text);
  std::string line;
  int number_of_line = 0;
  while (std::getline(in, line)) {
    ++number_of_line;
    if (line.empty() || line.rfind("scenario,", 0) == 0) continue;
    std::vector<std::string> f;
    std::stringstream fs_(line);
    for (std::string x; std::getline(fs_, x, ',');) f.push_back(x);
    if (!line.empty() && line.back() == ',') f.push_back("");
    if (f.size() != 19) throw std::runtime_error(file + ":" + std::to_string(number_of_line) + ": expected 19 columns, got " + std::to_string(f.size()));
    try {
      EvaluationResult r;
      r.task.scenario = f[0];
      r.task.environment = f[1];
      const auto method = localization::MethodId::parse(f[2]);
      if (!method) throw std::runtime_error("unknown method " + f[2]);
      r.task.method = *method;
      r.task.repeat = std::stoi(f[3]);
      r.robot = f[4];
      r.seed = std::stoull(f[5]);
      r.received_message = f[6] == "1";
      r.metrics.success = f[7] == "1";
      r.metrics.t0_s = std::stod(f[8]);
      const auto opt = [](const std::string& v) { return v.empty() ? std::optional<double>() : std::optional<double>(std::stod(v)); };
      r.metrics.convergence_s = opt(f[9]);
      r.metrics.ate_position_m = opt(f[10]);
      r.metrics.ate_heading_rad = opt(f[11]);
      r.metrics.mean_position_error_m = std::stod(f[12]);
      r.metrics.final_position_error_m = std::stod(f[13]);
      r.exchanges = std::stoull(f[14]);
      r.bytes_total = std::stoull(f[15]);
      r.wall_s = std::stod(f[16]);
      r.revision = f[17];
      r.within_per_second = f[18];
      out.push_back(std::move(r));
    } catch (const std::exception& e) {
      throw std::runtime_error(file + ":" + std::to_string(number_of_line) + ": " + e.what());
    }
  }
  return out;
}

}  // namespace cmcl::eval
