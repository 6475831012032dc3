#pragma once
// Small file and shell helpers the CLI tests share.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace agm::test {

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// 'arg' quoted for /bin/sh, whatever it holds.
inline std::string quoted(const std::string& arg) {
  std::string q = "'";
  for (const char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace agm::test
