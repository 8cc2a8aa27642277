#include "core/error.h"

#include <filesystem>
#include <sstream>

namespace apibrm {

void require_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  const auto type = std::filesystem::status(path, ec).type();
  if (type == std::filesystem::file_type::directory) throw InputError(path + ": a folder, not a file (" + what + ")");
  if (type != std::filesystem::file_type::not_found && type != std::filesystem::file_type::regular && !ec)
    throw InputError(path + ": not a regular file (" + what + ")");
}

void require(bool ok, const std::string& field, double value, const std::string& allowed) {
  if (ok) return;
  std::ostringstream msg;
  msg.precision(17);
  msg << field << " = " << value << ": must be " << allowed;
  throw ConfigError(msg.str());
}

}  // namespace apibrm
