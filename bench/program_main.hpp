#pragma once
// The main() of the bench programs (agm_table1, agm_explore_compare): prints 'usage' for -h or
// --help, else runs 'run', and turns an exception into "NAME: error: WHAT" on stderr and exit
// status 1.

#include "agm/core/error.hpp"

#include <exception>
#include <iostream>
#include <string>

namespace agm::bench {

// The number an option was given, or agm::Error naming it ("--resolution: expected a number,
// got 'x'"; std::stod's own message would be "stod").
inline double numberArg(const std::string& flag, const std::string& text) {
  double value = 0.0;
  if (!parseFiniteNumber(text, value)) throw Error(flag + ": expected a number, got '" + shownValue(text) + "'");
  return value;
}

inline int runProgram(const char* name, const char* usage, int argc, char** argv, int (*run)(int, char**)) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      std::cout << usage;
      return 0;
    }
  }
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace agm::bench
