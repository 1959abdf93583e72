#pragma once
// The one list of rdfl's commands: the dispatch of main.cc, its usage text and the tests
// that run every command (test/integration/cli_*_test.cc) all read it, so a new command
// cannot be missing from any of them.
#include <string>
#include <vector>

namespace rdfl::cli {

struct CommandEntry {
  const char* name;
  int (*run)(const std::vector<std::string>& args);
  const char* summary;  // one line of `rdfl --help`
};

// In the order of `rdfl --help`.
const std::vector<CommandEntry>& Commands();

// nullptr for an unknown name.
const CommandEntry* FindCommand(const std::string& name);

// "domains, train, ...": every command's name, for "accepted:" lists.
std::string CommandNameList();

// The "commands:" block of `rdfl --help`, one aligned line per command.
std::string CommandUsage();

}  // namespace rdfl::cli
