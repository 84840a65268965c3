/// cmcl: the command-line interface of the testbed (docs/cli.md).

#include "commands.hpp"

#include <string>
#include <vector>

int main(int argc, char** argv) { return cmcl::apps::cmcl_command(std::vector<std::string>(argv + 1, argv + argc)); }
