#pragma once
// Whole-file reads and writes for the tests (every test folder's helpers use these two).

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace agm::test {

// The whole contents of the file at 'path' (empty when it cannot be read).
inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Writes 'text' to 'path', replacing what was there.
inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

}  // namespace agm::test
