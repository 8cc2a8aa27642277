#include "core/error.h"

#include <filesystem>
#include <sstream>

namespace apibrm {

ConfigError ConfigError::option(const std::string& name, const std::string& rest) {
  ConfigError e(flag_of(name) + rest);
  e.option_ = name;
  e.rest_ = rest;
  return e;
}

std::string ConfigError::in_python() const { return option_.empty() ? std::string(what()) : option_ + rest_; }

std::string flag_of(const std::string& option) {
  std::string flag = "--" + option;
  for (char& c : flag)
    if (c == '_') c = '-';
  return flag;
}

void require_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  const auto type = std::filesystem::status(path, ec).type();
  if (type == std::filesystem::file_type::not_found) throw MissingFileError(path + ": no such file (" + what + ")");
  if (type == std::filesystem::file_type::directory) throw InputError(path + ": a folder, not a file (" + what + ")");
  if (type != std::filesystem::file_type::not_found && type != std::filesystem::file_type::regular && !ec)
    throw InputError(path + ": not a regular file (" + what + ")");
}

namespace {
std::string value_text(double value, const std::string& allowed) {
  std::ostringstream msg;
  msg.precision(17);
  msg << " = " << value << ": must be " << allowed;
  return msg.str();
}
}  // namespace

void require(bool ok, const std::string& field, double value, const std::string& allowed) {
  if (!ok) throw ConfigError(field + value_text(value, allowed));
}

void require_option(bool ok, const std::string& option, double value, const std::string& allowed) {
  if (!ok) throw ConfigError::option(option, value_text(value, allowed));
}

}  // namespace apibrm
