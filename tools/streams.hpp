#pragma once
// Where a command prints: the process's stdout and stderr in the binary, strings in the tests
// (which call agm::cli::run in their own process).

#include <ostream>

namespace agm::cli {

struct Streams {
  std::ostream& out;  // The summary and what was written.
  std::ostream& err;  // Warnings and the one error line.
};

}  // namespace agm::cli
