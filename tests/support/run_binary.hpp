#pragma once
// Runs the cmcl binary in a shell and captures its exit code, stdout and stderr.

#include <cstdio>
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
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, file_bytes(out), file_bytes(err)};
}

}  // namespace cmcl::testing
