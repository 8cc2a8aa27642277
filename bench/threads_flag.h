// --threads N for the bench programs, as on `apibrm run` (core/parallel.h): N ≥ 1 threads, 0 (the
// default) every core. Taken out of argv before Google Benchmark reads its own flags; a bad value
// is one line on stderr and exit code 2. Returns the thread count in use, for the table's header.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/parallel.h"

namespace apibrm::bench {

inline int take_threads_flag(int& argc, char** argv) {
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const char* value = nullptr;
    if (std::strncmp(argv[i], "--threads=", 10) == 0) {
      value = argv[i] + 10;
    } else if (std::strcmp(argv[i], "--threads") == 0) {
      value = i + 1 < argc ? argv[++i] : "";
    } else {
      argv[kept++] = argv[i];
      continue;
    }
    char* end = nullptr;
    const long n = std::strtol(value, &end, 10);
    if (*value == '\0' || *end != '\0' || n < 0 || n > 1024) {
      std::fprintf(stderr, "--threads %s: must be an integer between 0 (every core) and 1024\n", value);
      std::exit(2);
    }
    set_threads(static_cast<int>(n));
  }
  argc = kept;
  argv[argc] = nullptr;
  return threads();
}

}  // namespace apibrm::bench
