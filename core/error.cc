#include "core/error.h"

#include <sstream>

namespace apibrm {

void require(bool ok, const std::string& field, double value, const std::string& allowed) {
  if (ok) return;
  std::ostringstream msg;
  msg.precision(17);
  msg << field << " = " << value << ": must be " << allowed;
  throw ConfigError(msg.str());
}

}  // namespace apibrm
