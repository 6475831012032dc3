#pragma once
// The main() of the bench programs (agm_table1, agm_explore_compare): runs 'run', and turns an
// exception into "NAME: error: WHAT" on stderr and exit status 1.

#include <exception>
#include <iostream>

namespace agm::bench {

inline int runProgram(const char* name, int argc, char** argv, int (*run)(int, char**)) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace agm::bench
