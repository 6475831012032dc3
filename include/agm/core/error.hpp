#pragma once
// The exception agm throws for bad arguments and bad input. Its message always names the
// offending value (and, for files, the file, line and field) and what was expected.

#include <stdexcept>
#include <string>

namespace agm {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace agm
