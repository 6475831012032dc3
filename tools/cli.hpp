#pragma once
// The agm command as a function, so that the binary's main() and the tests run the same code:
// the tests call it in their own process instead of starting the binary for every case.

#include <ostream>
#include <string>
#include <vector>

namespace agm::cli {

// Runs `agm args...` ('args' without the program's name), printing to 'out' and 'err' as the
// binary prints to stdout and stderr. Returns the exit code: 0 done, 1 the command failed (one
// line "agm: error: ..." on 'err'), 2 bad flags or a missing input.
int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace agm::cli
