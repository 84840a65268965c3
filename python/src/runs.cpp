// Scenarios and runs from Python: the command tree as the executable has it, a scenario's facts,
// and one run of the filters in the loop with its outcome as arrays (docs/python.md).

#include "bindings.hpp"
#include "cli.hpp"
#include "cmcl_revision.hpp"
#include "commands.hpp"

#include "cmcl/eval/run.hpp"
#include "cmcl/eval/run_files.hpp"
#include "cmcl/eval/sweep.hpp"
#include "cmcl/scenarios/scenario_io.hpp"
#include "cmcl/viz/run_pictures.hpp"

#include <filesystem>
#include <iostream>
#include <sstream>

namespace cmcl::python {
namespace {

/// `cmcl ARGS...` with its errors thrown and its standard output returned.
std::string cli(const std::vector<std::string>& args) {
  std::ostringstream out;
  int code = 0;
  {
    py::gil_scoped_release release;  // commands may run methods written in Python
    std::streambuf* const previous = std::cout.rdbuf(out.rdbuf());
    try {
      const apps::ErrorsThrown thrown;
      code = apps::cmcl_command(args);
    } catch (...) {
      std::cout.rdbuf(previous);
      throw;
    }
    std::cout.rdbuf(previous);
  }
  if (code != 0) throw std::runtime_error(out.str().empty() ? "cmcl exited with code " + std::to_string(code) : out.str());
  return out.str();
}

py::dict scenario_dict(const std::string& path) {
  scenarios::Scenario s;
  {
    py::gil_scoped_release release;
    s = scenarios::load_scenario(path);
  }
  py::list robots;
  for (const auto& r : s.robots) {
    py::list goals;
    for (const auto& g : r.goals) goals.append(py::make_tuple(g.x(), g.y()));
    py::dict robot;
    robot["name"] = r.name;
    robot["start"] = py::make_tuple(r.start.x, r.start.y, r.start.theta);
    robot["goals"] = goals;
    robot["filter"] = scenarios::filter_init_name(r.filter_init);
    robot["camera"] = r.camera_enabled;
    robot["beams"] = r.lidar.beams;
    robots.append(robot);
  }
  py::dict out;
  out["file"] = s.file;
  out["name"] = s.name;
  out["environment"] = s.environment;
  out["group"] = s.group;
  out["map_path"] = s.map_path;
  out["seed"] = s.seed;
  out["duration_s"] = s.duration_s;
  out["steps_per_second"] = s.steps_per_second;
  out["particles"] = scenarios::particle_count(s);
  out["robots"] = robots;
  out["fingerprint"] = scenarios::fingerprint_text(scenarios::definition_fingerprint(s));
  out["yaml"] = scenarios::write_scenario(s);
  return out;
}

/// Poses as an (N, 4) array of t, x, y, theta.
py::array_t<double> pose_array(const std::vector<sim::TimedPose>& poses) {
  py::array_t<double> out({static_cast<py::ssize_t>(poses.size()), py::ssize_t{4}});
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const double row[4] = {poses[i].t_s, poses[i].pose.x, poses[i].pose.y, poses[i].pose.theta};
    for (int c = 0; c < 4; ++c) out.mutable_at(i, c) = row[c];
  }
  return out;
}

/// One run: the scenario file at the settings (as `cmcl eval --set` reads them), one method.
/// With `output`, the run folder `cmcl run` writes, pictures included.
py::dict run(const std::string& scenario_file, const std::string& method_name, std::optional<std::uint64_t> seed,
             std::optional<int> particles, const std::vector<std::string>& settings, int threads, std::optional<std::string> output) {
  const auto method = localization::MethodId::parse(method_name);
  if (!method) throw py::value_error("method: expected one of " + localization::method_names() + ", got '" + method_name + "'");
  if (particles && (*particles < 1 || *particles > 10000000)) throw py::value_error("particles: expected 1 to 10000000");
  if (threads < 1 || threads > 256) throw py::value_error("threads: expected 1 to 256");
  eval::SweepPoint point;
  for (const auto& s : settings) point.push_back(eval::parse_setting(s, "settings"));
  point = eval::sweep_points(point, {}).front();  // refuses a key given twice

  nlohmann::ordered_json metrics;
  std::string exchanges;
  std::vector<std::string> names;
  std::vector<std::vector<sim::TimedPose>> truth, estimates;
  {
    py::gil_scoped_release release;
    eval::RunSpec spec;
    spec.scenario = eval::load_scenario_at(scenario_file, point);
    spec.exchange = eval::exchange_config(point);
    spec.methods = {*method};
    spec.seed = seed;
    spec.particles = particles;
    spec.threads = threads;
    std::filesystem::path dir;
    if (output) {
      dir = *output;
      std::filesystem::create_directories(dir);
      spec.record_log = (dir / "events.log").string();
    }
    eval::Run r(std::move(spec));
    std::optional<viz::RunPictures> pictures;
    if (output) pictures.emplace(r.world(), r.runner(), *method, dir, viz::FilmOptions{}, true);
    std::vector<sim::EventSink*> sinks;
    if (pictures) sinks.push_back(&*pictures);
    const eval::RunOutcome outcome = r.execute(sinks).front();
    if (pictures) pictures->finish();
    if (output) eval::write_run_folder(dir, r, outcome, CMCL_REVISION);
    metrics = eval::metrics_json(r, outcome, CMCL_REVISION);
    exchanges = eval::exchanges_csv(outcome.exchanges, r.scenario().robots, *method);
    for (const auto& robot : r.scenario().robots) names.push_back(robot.name);
    truth = outcome.ground_truth;
    estimates = outcome.estimates;
  }
  py::dict trajectories;
  for (std::size_t i = 0; i < names.size(); ++i) {
    py::dict t;
    t["truth"] = pose_array(truth[i]);
    t["estimate"] = pose_array(estimates[i]);
    trajectories[py::str(names[i])] = t;
  }
  py::dict out;
  out["metrics"] = metrics.dump();
  out["exchanges"] = exchanges;
  out["trajectories"] = trajectories;
  return out;
}

}  // namespace

void add_runs(py::module_& m) {
  m.def("cli", &cli, py::arg("args"));
  m.def("load_scenario", &scenario_dict, py::arg("path"));
  m.def("run", &run, py::arg("scenario"), py::arg("method"), py::arg("seed"), py::arg("particles"), py::arg("settings"), py::arg("threads"),
        py::arg("output"));
  m.attr("revision") = CMCL_REVISION;
}

}  // namespace cmcl::python
