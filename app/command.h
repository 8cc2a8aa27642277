// The command table of `apibrm`: every command is one entry {name, summary, usage, flags, run},
// registered from its own file (app/<command>.cc). `apibrm --help`, `apibrm help COMMAND`,
// `apibrm COMMAND --help` and the command section of docs/REFERENCE.md are all printed from the
// table, so the help cannot drift from what the commands accept.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "app/flags.h"

namespace apibrm::app {

struct Command {
  std::string name;        // "run", "check rate"
  std::string summary;     // one line for `apibrm --help`
  std::string positional;  // "CONFIG.toml", "[CONFIG.toml]" (optional), or "" (none)
  std::vector<Flag> flags; // every flag with its default and meaning; --help is added to each
  std::string details;     // a paragraph for `apibrm help COMMAND` (what it computes, what it writes)
  std::function<int(const Args&)> run;
  bool raw_flags = false;  // the command parses its own flags (apibrm svr keeps LIBSVM's; -h is shrinking)
};

// Adds a command to the table at static-initialisation time (one per app/<command>.cc).
struct RegisterCommand {
  explicit RegisterCommand(Command c);
};

// The table, sorted by name.
const std::vector<Command>& commands();
const Command* find_command(const std::string& name);

// "usage: apibrm NAME POSITIONAL [flags]".
std::string usage_line(const Command& c);
// `apibrm --help` (every command with its summary) and `apibrm help check` (the check commands).
std::string overview_help(const std::string& group = "");
// `apibrm help COMMAND`: usage, details and every flag with its default and meaning.
std::string command_help(const Command& c);
// The command section of docs/REFERENCE.md (Markdown).
std::string commands_markdown();

}  // namespace apibrm::app
