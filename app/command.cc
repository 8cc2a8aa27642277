#include "app/command.h"

#include <algorithm>
#include <utility>
#include <sstream>

namespace apibrm::app {

namespace {
std::vector<Command>& table() {
  static std::vector<Command> t;
  return t;
}

// Wraps text at `width` columns, every line after the first indented by `indent` spaces.
std::string wrap(const std::string& text, size_t indent, size_t width) {
  std::istringstream words(text);
  std::string word, out, line;
  while (words >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > width - indent) {
      out += line + "\n" + std::string(indent, ' ');
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return out + line;
}

std::string flag_label(const Flag& f) { return f.name + (f.value.empty() ? "" : " " + f.value); }

// `text` as Markdown code in a table cell.
std::string code(const std::string& text);

// A Markdown table cell: '|' escaped.
std::string cell(const std::string& text) {
  std::string out;
  for (char ch : text) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

std::string code(const std::string& text) {
  std::string out(1, '`');
  out.append(cell(text));
  out.push_back('`');
  return out;
}

const Flag& help_flag() {
  static const Flag f{"--help", "", "", "print this help and exit"};
  return f;
}
}  // namespace

RegisterCommand::RegisterCommand(Command c) {
  auto& t = table();
  t.push_back(std::move(c));
  // run, simulate, svr first; then the checks.
  auto key = [](const Command& x) { return std::make_pair(x.name.rfind("check", 0) == 0, x.name); };
  std::sort(t.begin(), t.end(), [&](const Command& a, const Command& b) { return key(a) < key(b); });
}

const std::vector<Command>& commands() { return table(); }

const Command* find_command(const std::string& name) {
  for (const Command& c : table())
    if (c.name == name) return &c;
  return nullptr;
}

std::string usage_line(const Command& c) {
  return "usage: apibrm " + c.name + (c.positional.empty() ? "" : " " + c.positional) + (c.flags.empty() ? "" : " [flags]");
}

std::string overview_help(const std::string& group) {
  std::ostringstream out;
  if (group.empty()) {
    out << "apibrm: API-BRMe (approximate policy iteration with the epsilon-insensitive Bellman residual), its\n"
           "benchmarks and the theory checks of the thesis.\n\nusage: apibrm COMMAND [arguments]\n\ncommands:\n";
  } else {
    out << "usage: apibrm " << group << " NAME [arguments]\n\n" << group << " commands:\n";
  }
  for (const Command& c : table()) {
    if (!group.empty() && c.name.rfind(group + " ", 0) != 0) continue;
    std::string label = "  " + c.name;
    label.resize(std::max<size_t>(label.size() + 2, 28), ' ');
    out << label << wrap(c.summary, 28, 100) << "\n";
  }
  out << "\n'apibrm help COMMAND' or 'apibrm COMMAND --help' shows a command's flags and defaults; 'apibrm --version' the version.\n";
  if (group.empty()) out << "'apibrm run' with no config runs the default experiment: offline API-BRMe on the 8-state chain walk.\n";
  return out.str();
}

std::string command_help(const Command& c) {
  std::ostringstream out;
  out << "apibrm " << c.name << ": " << c.summary << "\n" << usage_line(c) << "\n";
  if (!c.details.empty()) out << "\n" << wrap(c.details, 0, 100) << "\n";
  if (c.flags.empty()) return out.str();
  out << "\nflags:\n";
  std::vector<Flag> flags = c.flags;
  if (!c.raw_flags) flags.push_back(help_flag());
  for (const Flag& f : flags) {
    std::string label = "  " + flag_label(f);
    label.resize(std::max<size_t>(label.size() + 2, 30), ' ');
    std::string meaning = f.meaning;
    if (!f.fallback.empty()) meaning += " (default: " + f.fallback + ")";
    if (f.repeatable) meaning += " (repeatable)";
    out << label << wrap(meaning, 30, 100) << "\n";
  }
  return out.str();
}

std::string commands_markdown() {
  std::ostringstream out;
  for (const Command& c : table()) {
    out << "### `apibrm " << c.name << "`\n\n" << c.summary << "\n\n```\n" << usage_line(c) << "\n```\n\n";
    if (!c.details.empty()) out << c.details << "\n\n";
    if (c.flags.empty()) continue;
    out << "| flag | default | meaning |\n|---|---|---|\n";
    for (const Flag& f : c.flags)
      out << "| `" << cell(flag_label(f)) << "` | " << (f.fallback.empty() ? std::string("–") : code(f.fallback)) << " | "
          << cell(f.meaning) << (f.repeatable ? " (repeatable)" : "") << " |\n";
    out << "\n";
  }
  return out.str();
}

}  // namespace apibrm::app
