#pragma once
// Running the agm command from a test: in this process through agm::cli::run (what the
// binary's main() calls; no process start, no OpenCV loading per case), or as the binary
// itself for the few smoke tests that check what only a real process shows.

#include "cli.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli_files.hpp"

namespace agm::test {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs `agm args...` in this process from the folder 'cwd' (so relative paths resolve as they
// would for a user there), and returns its exit code and what it printed.
inline CliRun runAgmInProcess(const std::filesystem::path& cwd, const std::vector<std::string>& args) {
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(cwd);
  std::ostringstream out, err;
  CliRun run;
  run.exit_code = cli::run(args, out, err);
  std::filesystem::current_path(before);
  run.out = out.str();
  run.err = err.str();
  return run;
}

// Runs the agm binary at 'binary' with 'args' from 'cwd', stdin closed, stdout and stderr
// captured to files in 'capture' (a folder of the test's own).
inline CliRun runAgmBinary(const std::string& binary, const std::filesystem::path& cwd,
                           const std::vector<std::string>& args, const std::filesystem::path& capture) {
  std::string command = "cd " + quoted(cwd.string()) + " && " + quoted(binary);
  for (const std::string& arg : args) command += " " + quoted(arg);
  const std::filesystem::path out = capture / "stdout", err = capture / "stderr";
  command += " >" + quoted(out.string()) + " 2>" + quoted(err.string()) + " </dev/null";
  const int status = std::system(command.c_str());
  CliRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.out = readText(out);
  run.err = readText(err);
  return run;
}

// A fresh folder for one test: 'out' for what the commands write, 'in' for inputs the test
// makes, and 'capture' (beside them, never inspected for outputs) for stdout and stderr.
class Scratch {
 public:
  Scratch() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name) {
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    root_ = std::filesystem::temp_directory_path() / ("agm_test_cli_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(out());
    std::filesystem::create_directories(in());
    std::filesystem::create_directories(root_ / "capture");
  }
  ~Scratch() {
    std::error_code ignored;
    std::filesystem::remove_all(root_, ignored);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  [[nodiscard]] std::filesystem::path root() const { return root_; }
  [[nodiscard]] std::filesystem::path out() const { return root_ / "out"; }
  [[nodiscard]] std::filesystem::path in() const { return root_ / "in"; }
  [[nodiscard]] std::filesystem::path capture() const { return root_ / "capture"; }

 private:
  std::filesystem::path root_;
};


}  // namespace agm::test
