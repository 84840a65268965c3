#pragma once
/// The command tree of cmcl (docs/cli.md): a group (cmcl itself, `map`, `scenario`, `figure`,
/// `eval`) is a CLI11 app with one subcommand per entry of its table; CLI11 picks the subcommand,
/// whose own `Command` (cli.hpp) then parses the arguments after its name.

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace cmcl::apps {

/// One subcommand of a group.
struct Subcommand {
  std::string_view name;
  std::string_view synopsis;                         ///< its arguments and what it does: a line of the group's usage
  int (*run)(const std::vector<std::string>& args);  ///< takes the arguments after the name, returns the exit code
};

/// A group of subcommands.
struct CommandGroup {
  std::string_view path;  ///< "cmcl scenario"
  std::string_view note;  ///< printed after the list of subcommands
  std::span<const Subcommand> subcommands;
  /// The group's own command, run when the first argument names no subcommand (`cmcl eval
  /// --suite ...`, `cmcl eval --help`); null: that is a usage error.
  int (*default_run)(const std::vector<std::string>& args) = nullptr;
};

/// The group's usage: "usage: PATH <a|b|c> ...", one line per subcommand, then the note.
std::string group_usage(const CommandGroup& group);

/// Runs the subcommand `args` names. No argument: the usage on stderr, exit 2; --help: the usage,
/// exit 0; a name that is no subcommand: an error with the usage, exit 2.
int dispatch(const CommandGroup& group, const std::vector<std::string>& args);

}  // namespace cmcl::apps
