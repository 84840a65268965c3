#pragma once
// Runs the cmcl binary in a shell and captures its exit code, stdout and stderr.

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "temp_dir.hpp"

namespace cmcl::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs `CMCL_BINARY args` (args are passed to the shell as written).
inline CommandResult run_cmcl(const std::string& args) {
  TempDir capture;
  const std::string out = capture.file("out"), err = capture.file("err");
  const std::string command = std::string(CMCL_BINARY) + " " + args + " >" + out + " 2>" + err + " </dev/null";
  const int status = std::system(command.c_str());
  const auto slurp = [](const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

}  // namespace cmcl::testing
