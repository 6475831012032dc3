// The README's Table 1 block is what `agm map worlds/office50.yaml --compare` prints: no figure
// in it is typed by hand. scripts/readme_table1.sh writes the block and docs/office50_summary.json
// from one run (scripts/demo.sh calls it).
//  - ReadmeTable1.IsTheTableOfTheRecordedRun (fast): the block is exactly mapping::formatTable1 of
//    the figures recorded in docs/office50_summary.json, so a hand edit, a stale block or a
//    change of the table's format fails.
//  - ReadmeTable1.RecordedFiguresAreWhatTheCommandMeasures (slow, label 'slow'): runs the
//    command and checks every figure that does not depend on the machine (bytes, nodes,
//    leaves, depth, agreement, scans, beams) against the recorded ones; build times vary.
#include "agm/mapping/report.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_files.hpp"
#include "json_reader.hpp"

namespace agm {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = AGM_SOURCE_DIR;
const fs::path kRecorded = kSourceDir / "docs" / "office50_summary.json";

test::Json readJson(const fs::path& path) { return test::JsonParser(test::readText(path)).parse(); }

// The text between "<!-- table1:begin -->\n```\n" and "```\n<!-- table1:end -->" in the README.
std::string readmeBlock() {
  const std::string readme = test::readText(kSourceDir / "README.md");
  const std::string begin = "<!-- table1:begin -->\n```\n", end = "```\n<!-- table1:end -->";
  const std::size_t from = readme.find(begin);
  if (from == std::string::npos) return "README.md: no '<!-- table1:begin -->' followed by a ``` line";
  const std::size_t to = readme.find(end, from + begin.size());
  if (to == std::string::npos) return "README.md: no ``` line followed by '<!-- table1:end -->'";
  return readme.substr(from + begin.size(), to - from - begin.size());
}

// The rows of a summary.json's "maps", in the order the command wrote them.
std::vector<mapping::MapFigures> rowsOf(const test::Json& summary) {
  std::vector<mapping::MapFigures> rows;
  for (const auto& [label, map] : summary["maps"].members) {
    mapping::MapFigures row;
    row.label = map["label"].text;
    row.memory_bytes = map["memory_bytes"].count();
    if (map.has("file_bytes")) row.file_bytes = map["file_bytes"].count();
    if (map.has("ml_file_bytes")) row.ml_file_bytes = map["ml_file_bytes"].count();
    if (map.has("nodes")) row.nodes = map["nodes"].count();
    if (map.has("leaves")) row.leaves = map["leaves"].count();
    if (map.has("depth")) row.depth = static_cast<int>(map["depth"].count());
    row.build_seconds = map["build_seconds"].number;
    if (map.has("agreement")) row.agreement = map["agreement"].number;
    rows.push_back(row);
  }
  return rows;
}

TEST(ReadmeTable1, IsTheTableOfTheRecordedRun) {
  const test::Json summary = readJson(kRecorded);
  EXPECT_EQ(summary["source"].text, "worlds/office50.yaml");
  EXPECT_EQ(summary["tree"].text, "9");
  EXPECT_EQ(summary["maps"].members.size(), 3u);  // --compare: the flat grid and both trees.
  EXPECT_EQ(readmeBlock(), mapping::formatTable1(mapping::kCliTable1Title, rowsOf(summary)))
      << "run `bash scripts/readme_table1.sh OUT` after `agm map worlds/office50.yaml --compare -o OUT`";
}

TEST(ReadmeTable1, RecordedFiguresAreWhatTheCommandMeasures) {
  const fs::path out = fs::temp_directory_path() / ("agm_readme_table1_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string command = "cd " + test::quoted(kSourceDir.string()) + " && " + test::quoted(AGM_CLI_PATH) +
                              " map worlds/office50.yaml --compare -o " + test::quoted(out.string()) +
                              " >/dev/null 2>&1 </dev/null";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
  const test::Json run = readJson(out / "summary.json"), recorded = readJson(kRecorded);
  for (const char* key : {"source", "tree", "model", "pose"}) EXPECT_EQ(run[key].text, recorded[key].text) << key;
  for (const char* key : {"scans", "beams", "resolution_m"}) EXPECT_EQ(run[key].number, recorded[key].number) << key;
  const std::vector<mapping::MapFigures> now = rowsOf(run), then = rowsOf(recorded);
  ASSERT_EQ(now.size(), then.size());
  for (std::size_t i = 0; i < now.size(); ++i) {
    SCOPED_TRACE(now[i].label);
    EXPECT_EQ(now[i].label, then[i].label);
    EXPECT_EQ(now[i].memory_bytes, then[i].memory_bytes);
    EXPECT_EQ(now[i].file_bytes, then[i].file_bytes);
    EXPECT_EQ(now[i].ml_file_bytes, then[i].ml_file_bytes);
    EXPECT_EQ(now[i].nodes, then[i].nodes);
    EXPECT_EQ(now[i].leaves, then[i].leaves);
    EXPECT_EQ(now[i].depth, then[i].depth);
    EXPECT_EQ(now[i].agreement, then[i].agreement);
  }
  // The command wrote the table it printed; with the recorded build times it is the README's.
  EXPECT_TRUE(fs::exists(out / "table1.txt"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace agm
