#pragma once
// Helpers shared by the agm::io tests: a scratch folder per test and a way to check what an
// agm::Error says.

#include "agm/core/error.hpp"
#include "test_files.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <string_view>
#include <system_error>

namespace agm::io::test {

// The shared datasets folder (/work/shared/datasets in the team's checkout).
inline std::filesystem::path datasets() {
  return std::filesystem::path(AGM_SHARED_DIR) / "datasets";
}

// A file in the shared datasets folder, as a path string.
inline std::string sharedPath(const char* relative) { return (datasets() / relative).string(); }

// The whole contents of a file: the tests' one reader (tests/test_files.hpp).
using agm::test::readText;

// A fresh, empty folder for the running test, removed again when the test ends.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("agm_io_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  [[nodiscard]] std::string operator/(const std::string& name) const {
    return (path_ / name).string();
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

  // Writes 'text' to the file 'name' in this folder and returns its path.
  std::string write(const std::string& name, std::string_view text) const {
    const std::string file = *this / name;
    std::ofstream out(file, std::ios::binary);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    return file;
  }

 private:
  std::filesystem::path path_;
};

// The message of the agm::Error that 'action' throws, or a test failure if it throws none.
template <typename Action>
std::string errorOf(Action&& action) {
  try {
    action();
  } catch (const agm::Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an agm::Error";
  return "";
}

// Expects 'message' to contain every one of 'parts'.
inline void expectContains(const std::string& message, std::initializer_list<std::string> parts) {
  for (const std::string& part : parts) {
    EXPECT_NE(message.find(part), std::string::npos)
        << "'" << message << "' does not contain '" << part << "'";
  }
}

}  // namespace agm::io::test
