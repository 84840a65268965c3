#pragma once
/// Command-line parsing shared by the cmcl subcommands.

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace cmcl::apps {

/// Wrong command-line use: printed with the subcommand's usage, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One option of a subcommand.
struct OptionSpec {
  std::string name;         ///< "--clearance"
  std::string value_name;   ///< "R"; empty for a flag
  std::string help;
};

/// A subcommand's interface: its usage line, positional arguments and options.
struct CommandSpec {
  std::string usage;        ///< "cmcl map plan MAP --from X,Y --to X,Y [options]"
  std::string summary;      ///< one line of what it does
  std::vector<std::string> positionals;  ///< names, all required
  std::vector<OptionSpec> options;
  std::string help_text() const;
};

/// Parsed arguments. Throws UsageError for unknown options, missing values or positionals.
class Args {
 public:
  Args(const CommandSpec& spec, const std::vector<std::string>& argv);

  bool help() const { return help_; }
  const std::string& positional(std::size_t i) const { return positionals_.at(i); }
  bool flag(const std::string& name) const { return values_.count(name) != 0; }
  std::optional<std::string> value(const std::string& name) const;
  std::string value_or(const std::string& name, const std::string& fallback) const;
  /// Typed values; a malformed one is a UsageError naming the option.
  std::optional<double> number(const std::string& name) const;
  std::optional<long long> integer(const std::string& name) const;
  std::optional<std::uint64_t> seed(const std::string& name) const;
  /// "X,Y" as two numbers.
  std::optional<std::pair<double, double>> pair(const std::string& name) const;

 private:
  bool help_ = false;
  std::vector<std::string> positionals_;
  std::map<std::string, std::string> values_;
};

/// The exchange methods from the registry, one per line with its summary (MCL first when `with_mcl`).
std::string methods_help(bool with_mcl);

/// Creates the folder named by -o/--output (a UsageError when missing, an InputError when it cannot be made).
std::filesystem::path prepare_output_dir(const Args& args);
/// Rewrites "-o" as "--output" (the parser knows only long options).
std::vector<std::string> with_short_output_option(std::vector<std::string> args);

/// Runs `body` and maps errors to exit codes: usage and input errors print one line and give 2.
int run_command(const CommandSpec& spec, const std::vector<std::string>& argv, const std::function<int(const Args&)>& body);

}  // namespace cmcl::apps
