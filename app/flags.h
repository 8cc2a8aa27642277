// One flag parser for every command (on Boost.Program_options): a command lists its flags in a
// table {name, value, default, meaning}; Args gives typed values with the table's default, so each
// default is written once, and ConfigError messages name the flag.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace apibrm::app {

struct Flag {
  std::string name;        // "--n-min"
  std::string value;       // "N" (shown in help); "" for a switch
  std::string fallback;    // the default as text ("100"); "" when there is none
  std::string meaning;
  bool repeatable = false; // --set KEY=VALUE may come several times
};

class Args {
 public:
  // Parses args against flags (plus --help). positional: "" (none allowed), or a name, optional when
  // it starts with '['. ConfigError names an unknown flag, a missing value or an unexpected word.
  Args(const std::string& command, const std::vector<Flag>& flags, const std::string& positional,
       const std::vector<std::string>& args);
  // For commands with raw_flags: nothing parsed.
  explicit Args(std::vector<std::string> raw) : raw_(std::move(raw)) {}

  bool given(const std::string& flag) const { return values_.count(flag) > 0; }
  bool help() const { return help_; }
  bool on(const std::string& flag) const;              // a switch
  std::string text(const std::string& flag) const;     // the last value, or the default
  long integer(const std::string& flag) const;         // ConfigError "--n-min 1.5: must be an integer"
  double number(const std::string& flag) const;        // NaN when neither given nor defaulted
  std::vector<std::string> all(const std::string& flag) const;  // every value of a repeatable flag
  const std::string& positional() const { return positional_; }
  const std::vector<std::string>& raw() const { return raw_; }

 private:
  const Flag& spec(const std::string& flag) const;
  std::string command_;
  std::vector<Flag> flags_;
  std::map<std::string, std::vector<std::string>> values_;
  std::string positional_;
  std::vector<std::string> raw_;
  bool help_ = false;
};

// Strict number parsing for flag values (the whole text, finite).
long parse_integer(const std::string& flag, const std::string& text);
double parse_number(const std::string& flag, const std::string& text);

}  // namespace apibrm::app
