#include "app/exit_codes.h"

#include <filesystem>
#include <new>

#include "core/error.h"
#include "core/interrupt.h"

namespace apibrm::app {

int report_error(std::exception_ptr error, std::ostream& err) {
  try {
    std::rethrow_exception(error);
  } catch (const UserError& e) {
    err << "apibrm: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {  // a path that cannot be read, made or used
    err << "apibrm: " << e.path1().string() << ": " << e.code().message() << "\n";
    return 2;
  } catch (const Interrupted& e) {
    err << "apibrm: " << e.what() << "\n";
    return 128 + e.signal();
  } catch (const NumericalError& e) {
    err << "apibrm: numerical failure: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    err << "apibrm: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    err << "apibrm: internal error: " << e.what() << "\n";
    return 1;
  } catch (...) {
    err << "apibrm: internal error: an exception of unknown type\n";
    return 1;
  }
}

}  // namespace apibrm::app
