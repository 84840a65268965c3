#include "dispatch.hpp"
#include "cli.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>

namespace cmcl::apps {

std::string group_usage(const CommandGroup& group) {
  std::string names;
  for (const Subcommand& sub : group.subcommands) names += (names.empty() ? "" : "|") + std::string(sub.name);
  std::string text = "usage: " + std::string(group.path) + " <" + names + "> ...\n\n";
  for (const Subcommand& sub : group.subcommands) text += "  " + std::string(sub.synopsis) + "\n";
  return text + (group.note.empty() ? "" : "\n" + std::string(group.note));
}

int dispatch(const CommandGroup& group, const std::vector<std::string>& args) {
  const std::string usage = group_usage(group);
  const bool names_subcommand = !args.empty() && std::any_of(group.subcommands.begin(), group.subcommands.end(),
                                                             [&](const Subcommand& s) { return s.name == args[0]; });
  if (group.default_run && !names_subcommand) return group.default_run(args);
  CLI::App app(std::string(group.path));
  app.require_subcommand(1, 1);
  std::vector<std::pair<const Subcommand*, CLI::App*>> apps;
  for (const Subcommand& sub : group.subcommands) {
    CLI::App* sub_app = app.add_subcommand(std::string(sub.name), std::string(sub.synopsis));
    // Everything after the name is the subcommand's own, its --help included.
    sub_app->set_help_flag();
    sub_app->prefix_command();
    apps.emplace_back(&sub, sub_app);
  }
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::cout << usage;
    return 0;
  } catch (const CLI::ParseError& e) {
    if (ErrorsThrown::active()) {
      throw UsageError(args.empty()                 ? "expected a command: " + usage
                       : args[0].rfind("-", 0) == 0 ? "unknown option '" + args[0] + "'"
                                                    : "unknown command '" + std::string(group.path) + " " + args[0] + "'");
    }
    if (args.empty()) {
      std::cerr << usage;
    } else if (args[0].rfind("-", 0) == 0) {
      std::cerr << "error: unknown option '" << args[0] << "'\n\n" << usage;
    } else {
      std::cerr << "error: unknown command '" << group.path << " " << args[0] << "'\n\n" << usage;
    }
    return 2;
  }
  for (const auto& [sub, sub_app] : apps) {
    if (sub_app->parsed()) return sub->run(sub_app->remaining());
  }
  std::cerr << usage;
  return 2;
}

}  // namespace cmcl::apps
