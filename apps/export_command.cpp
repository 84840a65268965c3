#include "cmcl_revision.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "dispatch.hpp"

#include "cmcl/core/input_error.hpp"
#include "cmcl/eval/bag_recording.hpp"
#include "cmcl/eval/run.hpp"
#include "cmcl/scenarios/scenario_io.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>

namespace cmcl::apps {
namespace {

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "", "missing: a run folder of cmcl run or cmcl sim has it");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string(), "", std::string("not JSON: ") + e.what());
  }
}

int bag(const std::vector<std::string>& argv) {
  Command command("cmcl export bag DIR",
                  "Writes the run folder DIR (of cmcl run or cmcl sim) as a ROS 2 bag, DIR/run.mcap with\n"
                  "DIR/metadata.yaml (docs/ros.md): its event log is replayed with the folder's scenario,\n"
                  "method, seed and particles, so the bag is the one cmcl run --bag would have written.");
  std::filesystem::path dir;
  command->add_option("DIR", dir, "run folder")->type_name("")->required();
  return command.run(argv, [&] {
    eval::RunSpec spec;
    spec.scenario = scenarios::load_scenario((dir / "scenario.yaml").string());
    const bool localized = std::filesystem::exists(dir / "metrics.json");
    const std::string info_file = (dir / (localized ? "metrics.json" : "sim.json")).string();
    const nlohmann::json info = read_json(info_file);
    // A field that passes `is` (a JSON type test); anything else names the file and the key.
    const auto field = [&](const char* key, bool (nlohmann::json::*is)() const noexcept, const char* expected) -> const nlohmann::json& {
      if (!info.is_object() || !info.contains(key)) throw InputError(info_file, key, "missing");
      const nlohmann::json& value = info.at(key);
      if (!(value.*is)()) throw InputError(info_file, key, value.dump() + ", expected " + expected);
      return value;
    };
    spec.localize = localized;
    spec.seed = field("seed", &nlohmann::json::is_number_unsigned, "a seed").get<std::uint64_t>();
    if (localized) {
      const std::string name = field("method", &nlohmann::json::is_string, "a method's name").get<std::string>();
      const auto method = localization::MethodId::parse(name);
      if (!method) throw InputError(info_file, "method", "unknown method '" + name + "'");
      spec.methods = {*method};
      const auto particles = field("particles", &nlohmann::json::is_number_unsigned, "a particle count").get<std::uint64_t>();
      if (particles < 1 || particles > 10000000)
        throw InputError(info_file, "particles", std::to_string(particles) + ", expected 1 to 10000000");
      spec.particles = static_cast<int>(particles);
    }
    const std::string log_path = (dir / "events.log").string();
    std::shared_ptr<sim::EventLogReader> log;
    try {
      log = std::make_shared<sim::EventLogReader>(log_path);
    } catch (const sim::LogError& e) {
      throw InputError(log_path, "event log", e.what());
    }
    // scenario.yaml names its map by absolute path, so only its fingerprint may differ from the log's.
    eval::check_log_matches(log_path, log->header(), spec.scenario, false);
    spec.replay_events = log;
    eval::Run run(std::move(spec));
    eval::BagRecorder recorder(dir, run, CMCL_REVISION);
    run.execute({&recorder});
    recorder.close();
    std::cout << "wrote " << (dir / "run.mcap").string() << " and " << (dir / "metadata.yaml").string() << "\n";
    return 0;
  });
}

}  // namespace

int export_command(const std::vector<std::string>& args) {
  static constexpr Subcommand kSubcommands[] = {
      {"bag", "bag DIR             a run folder as a ROS 2 bag (MCAP)", bag},
  };
  return dispatch({"cmcl export", "Each export has --help.\n", kSubcommands}, args);
}

}  // namespace cmcl::apps
