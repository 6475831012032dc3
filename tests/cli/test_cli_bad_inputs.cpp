// The `agm` command on the bad-input corpus (tests/data/bad/cases.txt): for every case, each
// command that reads such a file must exit 1 and print exactly one line, "agm: error: " and
// the reader's message, on stderr and nothing on stdout, and must leave no output file: not a
// partial one, and not a changed one where the user already had a file.
#include "bad_input_cases.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_files.hpp"
#include "cli_run.hpp"

namespace agm {
namespace {

namespace fs = std::filesystem;
using test::BadInputCase;

using Outcome = test::CliRun;
using test::readText;
using test::writeText;

using test::Scratch;

// Runs agm with 'args' in the folder 'cwd', in this process (agm::cli::run).
Outcome runAgm(const Scratch& /*scratch*/, const fs::path& cwd, const std::vector<std::string>& args) {
  return test::runAgmInProcess(cwd, args);
}

std::vector<std::string> filesUnder(const fs::path& dir) {
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    files.push_back(fs::relative(entry.path(), dir).string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The commands that read a file of 'reader' kind, writing into 'out'; and for each, the
// output it would write (a file, or a folder for map and log).
struct Command {
  std::vector<std::string> args;
  fs::path output;
};

std::vector<Command> commandsFor(const BadInputCase& c, const fs::path& out) {
  // info reads the header before the map; render and export (--ros, --octomap) load the map
  // alike, so one of them stands for all.
  if (c.reader == "agm") {
    return {{{"info", c.file}, {}},
            {{"export", c.file, "--ros", (out / "map").string()}, out / "map.pgm"}};
  }
  if (c.reader == "world") return {{{"map", c.file, "-o", (out / "run").string()}, out / "run"}};
  if (c.reader == "carmen") return {{{"log", c.file, "-o", (out / "run").string()}, out / "run"}};
  if (c.reader == "rosmap") return {{{"import", c.file, "-o", (out / "map.agm").string()}, out / "map.agm"}};
  ADD_FAILURE() << "unknown reader '" << c.reader << "'";
  return {};
}

class CliBadInput : public ::testing::TestWithParam<BadInputCase> {};

TEST_P(CliBadInput, ExitsOneWithOneLineAndWritesNothing) {
  const BadInputCase& c = GetParam();
  SCOPED_TRACE("tests/data/bad/cases.txt:" + std::to_string(c.line) + ": " + c.file);
  const Scratch scratch;
  for (const Command& command : commandsFor(c, scratch.out())) {
    SCOPED_TRACE("agm " + command.args[0]);
    // The user already has the output from an earlier run (for map and log, a map.agm in
    // the output folder): it must survive untouched, and nothing may be added beside it.
    std::vector<std::string> before;
    fs::path precious;
    if (!command.output.empty()) {
      const bool folder = command.args[0] == "map" || command.args[0] == "log";
      precious = folder ? command.output / "map.agm" : command.output;
      fs::create_directories(precious.parent_path());
      writeText(precious, "a map the user saved");
      before = filesUnder(scratch.out());
    }
    const Outcome run = runAgm(scratch, test::badInputDir(), command.args);
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_EQ(run.err, "agm: error: " + c.message + "\n");
    EXPECT_TRUE(std::all_of(run.err.begin(), run.err.end(), [](char ch) {
      return ch == '\n' || (static_cast<unsigned char>(ch) >= 0x20 && ch != 0x7f);
    })) << "a control byte in: " << run.err;
    EXPECT_EQ(run.out, "");
    EXPECT_EQ(filesUnder(scratch.out()), before) << "a failed command wrote output";
    if (!precious.empty()) {
      EXPECT_EQ(readText(precious), "a map the user saved");
    }
    fs::remove_all(scratch.out());
    fs::create_directories(scratch.out());
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, CliBadInput, ::testing::ValuesIn(test::loadBadInputCases()),
                         [](const auto& info) { return test::caseName(info.param); });

// A missing input is a usage error: exit 2, one line.
TEST(CliBadInputs, MissingInputFileIsAUsageError) {
  const Scratch scratch;
  const Outcome run = runAgm(scratch, scratch.out(), {"info", "no_such_map.agm"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err.rfind("agm: error: ", 0), 0u) << run.err;
  EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << run.err;
}

// Output that cannot be written fails with one line and leaves nothing, not even a temporary.
// A missing output folder is made, so the unwritable one here is under a file.
TEST(CliBadInputs, UnwritableOutputLeavesNothing) {
  const Scratch scratch;
  const fs::path bad = test::badInputDir();
  const fs::path file = scratch.out() / "not_a_folder";
  writeText(file, "precious");
  const Outcome import = runAgm(scratch, bad, {"import", "ros_map_ok.yaml", "-o", (file / "map.agm").string()});
  EXPECT_EQ(import.exit_code, 1);
  EXPECT_EQ(import.err.rfind("agm: error: ", 0), 0u) << import.err;
  EXPECT_EQ(import.err.find('\n'), import.err.size() - 1) << import.err;
  const Outcome render = runAgm(scratch, bad, {"render", "agm_ok.agm", "-o", (file / "map.png").string()});
  EXPECT_EQ(render.exit_code, 1);
  EXPECT_EQ(render.err.find('\n'), render.err.size() - 1) << render.err;
  EXPECT_EQ(filesUnder(scratch.out()), std::vector<std::string>{"not_a_folder"});
  EXPECT_EQ(readText(file), "precious");
  // An output folder that is a file is refused before anything is written into it.
  writeText(scratch.out() / "tiny.log",
            "FLASER 4 1.0 1.5 2.0 2.5 0.5 0.5 0.1 0.5 0.5 0.1 1000.0 host 0.5\n"
            "FLASER 4 1.0 1.5 2.0 2.5 0.6 0.5 0.1 0.6 0.5 0.1 1000.1 host 0.6\n");
  const Outcome log = runAgm(scratch, scratch.out(), {"log", "tiny.log", "-o", file.string()});
  EXPECT_EQ(log.exit_code, 1);
  EXPECT_NE(log.err.find("is a file"), std::string::npos) << log.err;
  EXPECT_EQ(readText(file), "precious");
}

}  // namespace
}  // namespace agm
