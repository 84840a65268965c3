// Wall time of a whole cmcl process: start, run a command that draws nothing, exit. The media
// plugin (cmcl/render/media.hpp) keeps OSMesa and OpenCV's codecs out of such commands.

#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace {

/// Runs CMCL_BINARY with `args`, stdout and stderr to /dev/null, and waits for it.
void run_cmcl(std::vector<std::string> args) {
  args.insert(args.begin(), CMCL_BINARY);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t quiet;
  posix_spawn_file_actions_init(&quiet);
  posix_spawn_file_actions_addopen(&quiet, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&quiet, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, CMCL_BINARY, &quiet, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&quiet);
  if (error != 0) throw std::runtime_error("cannot start " + std::string(CMCL_BINARY));
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("cmcl failed");
}

void BM_CmclVersion(benchmark::State& state) {
  for (auto _ : state) run_cmcl({"--version"});
}
BENCHMARK(BM_CmclVersion)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CmclScenarioCheck(benchmark::State& state) {
  for (auto _ : state) run_cmcl({"scenario", "check", CMCL_SOURCE_DIR "/scenarios/demo.yaml"});
}
BENCHMARK(BM_CmclScenarioCheck)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
