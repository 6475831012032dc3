#pragma once
// Small file and shell helpers the CLI tests share.

#include "test_files.hpp"

#include <string>

namespace agm::test {

// 'arg' quoted for /bin/sh, whatever it holds.
inline std::string quoted(const std::string& arg) {
  std::string q = "'";
  for (const char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace agm::test
