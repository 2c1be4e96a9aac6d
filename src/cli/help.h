#pragma once
// `bench COMMAND --help`: the command's section of docs/cli.md (compiled in), so that the page
// and the program say the same. The section of `bench NAME` is the text block under the heading
// "## `bench NAME`"; a {name} in it is filled in from `fill` (tables the program has).
#include <map>
#include <string>
#include <vector>

namespace bench {

// The help of `command` with its {names} filled in; throws when docs/cli.md has no section for it.
std::string commandHelp(const std::string& command, const std::map<std::string, std::string>& fill = {});

// The commands docs/cli.md has a section for, in its order.
std::vector<std::string> helpCommands();

// When any argument after the command is --help: prints commandHelp and returns true.
bool printHelp(int argc, char** argv, const std::string& command, const std::map<std::string, std::string>& fill = {});

}  // namespace bench
