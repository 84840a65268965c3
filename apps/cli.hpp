#pragma once
/// Command-line parsing shared by the cmcl subcommands, on CLI11 (docs/cli.md): each subcommand is
/// a `Command` that declares its options with their value checks; CLI11 parses, checks and writes
/// the help; `Command::run` maps errors to the exit codes of the contract.

#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace cmcl::apps {

/// Wrong command-line use found after parsing: printed with the subcommand's usage, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// While one lives, Command::run and dispatch on this thread throw an error on to their caller
/// (UsageError, cmcl::InputError or what the command threw) instead of printing it and returning
/// its exit code: for a host that reports errors its own way (the Python module, docs/python.md).
class ErrorsThrown {
 public:
  ErrorsThrown();
  ~ErrorsThrown();
  ErrorsThrown(const ErrorsThrown&) = delete;
  ErrorsThrown& operator=(const ErrorsThrown&) = delete;
  /// Whether one lives on this thread.
  static bool active();

 private:
  bool outer_;
};

/// One subcommand: a CLI11 app whose help and usage errors start with `usage`.
class Command {
 public:
  /// `usage` is the synopsis after "usage: ", e.g. "cmcl run SCENARIO --method M -o DIR [options]".
  Command(std::string usage, std::string description);
  Command(const Command&) = delete;
  Command& operator=(const Command&) = delete;

  CLI::App* operator->() { return &app_; }
  CLI::App& app() { return app_; }

  /// -o/--output DIR, required; `run` creates the folder before the body (an InputError, exit 2,
  /// when it cannot), unless `body_creates_it`: a command that checks its whole input before it
  /// writes (`cmcl eval`) creates it then, so a refused command leaves no folder behind.
  CLI::Option* add_output_dir(std::filesystem::path& dir, bool body_creates_it = false);

  /// Parses `argv` and runs `body`. --help prints the help and gives 0; a usage error prints
  /// "error: ...", the usage and a pointer to --help and gives 2; an input error prints its one
  /// line and gives 2; any other error prints it and gives 1. Under ErrorsThrown the errors are
  /// thrown on, a usage error as UsageError.
  int run(const std::vector<std::string>& argv, const std::function<int()>& body);

 private:
  /// Prints the error being handled and gives its exit code.
  int report_error() const;

  std::string usage_;
  CLI::App app_;
  std::filesystem::path* output_dir_ = nullptr;
  bool body_creates_output_dir_ = false;
};

/// A non-negative integer seed (CLI11 alone would wrap "-3" around to 2^64 - 3).
const CLI::Validator& seed_check();

/// "mcl thinning ..." as a CLI11 check of a method name, and the methods one per line with their
/// summaries for a help text (MCL first when `with_mcl`). Both come from the registry.
CLI::Validator method_check(bool with_mcl);
std::string methods_help(bool with_mcl);

}  // namespace cmcl::apps
