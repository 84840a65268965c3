// The command tree (apps/dispatch.hpp): every group lists its subcommands, picks one by name and
// refuses what names none with its usage and exit code 2.

#include "run_binary.hpp"

#include <gtest/gtest.h>

namespace cmcl::apps {
namespace {

using testing::run_cmcl;

TEST(CommandTree, EveryGroupListsItsSubcommandsAndRefusesOthers) {
  const struct {
    const char* group;
    std::vector<const char*> subcommands;
  } groups[] = {{"", {"map", "scenario", "sim", "run", "compress", "figure", "eval", "report"}},
                {"map", {"info", "export", "plan"}},
                {"scenario", {"check", "generate", "perturb"}},
                {"figure", {"clustering"}}};
  for (const auto& g : groups) {
    SCOPED_TRACE(g.group);
    const std::string prefix = std::string(g.group) + (*g.group ? " " : "");
    const auto help = run_cmcl(prefix + "--help");
    EXPECT_EQ(help.exit_code, 0);
    for (const char* sub : g.subcommands) {
      EXPECT_NE(help.out.find(std::string("  ") + sub), std::string::npos) << sub << "\n" << help.out;
      const auto sub_help = run_cmcl(prefix + sub + " --help");
      EXPECT_EQ(sub_help.exit_code, 0) << sub << ": " << sub_help.err;
    }
    const auto bogus = run_cmcl(prefix + "bogus");
    EXPECT_EQ(bogus.exit_code, 2);
    EXPECT_NE(bogus.err.find("unknown command 'cmcl " + prefix + "bogus'"), std::string::npos) << bogus.err;
    EXPECT_NE(bogus.err.find("usage: cmcl"), std::string::npos) << bogus.err;
    if (*g.group) {
      EXPECT_EQ(run_cmcl(g.group).exit_code, 2);
    }
  }
  EXPECT_EQ(run_cmcl("--bogus").exit_code, 2);
  // eval is a command of its own with one subcommand.
  EXPECT_NE(run_cmcl("eval --help").out.find("usage: cmcl eval --suite"), std::string::npos);
  EXPECT_NE(run_cmcl("eval merge --help").out.find("usage: cmcl eval merge"), std::string::npos);
  EXPECT_EQ(run_cmcl("eval").exit_code, 2);
}

}  // namespace
}  // namespace cmcl::apps
