#pragma once
// The table of tests/data/bad/cases.txt, shared by the library test (test_bad_inputs.cpp) and
// the CLI test (tests/cli/test_cli_bad_inputs.cpp).

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace agm::test {

struct BadInputCase {
  std::string reader;   // agm, world, carmen or rosmap.
  std::string file;     // A file of badInputDir(), by its bare name.
  std::string message;  // The exact agm::Error message.
  std::size_t line = 0;  // Where the case is in cases.txt.
};

// gtest prints parameters with this; the case's file says which it is.
inline std::ostream& operator<<(std::ostream& out, const BadInputCase& c) { return out << c.file; }

inline std::filesystem::path badInputDir() {
  return std::filesystem::path(AGM_SOURCE_DIR) / "tests" / "data" / "bad";
}

// The cases of cases.txt in file order. Throws std::runtime_error for a malformed line, so a
// broken table fails loudly rather than testing nothing.
inline std::vector<BadInputCase> loadBadInputCases() {
  const std::filesystem::path table = badInputDir() / "cases.txt";
  std::ifstream in(table);
  if (!in) throw std::runtime_error("cannot open " + table.string());
  std::vector<BadInputCase> cases;
  std::string text;
  for (std::size_t line = 1; std::getline(in, text); ++line) {
    if (text.empty() || text[0] == '#') continue;
    std::istringstream fields(text);
    BadInputCase c;
    c.line = line;
    fields >> c.reader >> c.file >> std::ws;
    std::getline(fields, c.message);
    if (c.reader.empty() || c.file.empty() || c.message.empty()) {
      throw std::runtime_error(table.string() + ":" + std::to_string(line) +
                               ": expected 'READER FILE MESSAGE'");
    }
    cases.push_back(c);
  }
  return cases;
}

// A gtest parameter name for 'c': its file name with every other character than [A-Za-z0-9]
// as '_'.
inline std::string caseName(const BadInputCase& c) {
  std::string name = c.file;
  for (char& ch : name) {
    const bool alnum = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9');
    if (!alnum) ch = '_';
  }
  return name;
}

}  // namespace agm::test
