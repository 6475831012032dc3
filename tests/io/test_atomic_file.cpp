// Tests for src/io/atomic_file.hpp: the file is complete or absent, never half-written, and
// no temporary is left behind whatever happens.

#include "agm/io/atomic_file.hpp"

#include "io_test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace agm::io {
namespace {

using test::errorOf;
using test::expectContains;
using test::readText;
using test::TempDir;
namespace fs = std::filesystem;

TEST(AtomicFile, WritesBytesExactly) {
  const TempDir dir;
  const std::string bytes("a\0b\r\n\xff", 6);
  writeFileAtomically(dir / "f.bin", bytes);
  EXPECT_EQ(readText(dir / "f.bin"), bytes);
  EXPECT_FALSE(fs::exists(dir / "f.bin.tmp"));
}

// The names a folder holds, sorted.
std::vector<std::string> namesIn(const std::string& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(AtomicFile, ReplacesAnExistingFileAndLeavesAUsersTmpFileAlone) {
  const TempDir dir;
  dir.write("f.txt", "old contents that are longer");
  dir.write("f.txt.tmp", "the user's own file");  // Not ours: the old fixed temporary name.
  writeFileAtomically(dir / "f.txt", "new");
  EXPECT_EQ(readText(dir / "f.txt"), "new");
  EXPECT_EQ(readText(dir / "f.txt.tmp"), "the user's own file");
  EXPECT_EQ(namesIn(dir.path()), (std::vector<std::string>{"f.txt", "f.txt.tmp"}));
}

TEST(AtomicFile, TemporariesHaveUniqueNamesBesideTheTarget) {
  const TempDir dir;
  AtomicFile a(dir / "f.txt");
  AtomicFile b(dir / "f.txt");
  EXPECT_NE(a.temporaryPath(), b.temporaryPath());
  for (const AtomicFile* f : {&a, &b}) {
    EXPECT_EQ(fs::path(f->temporaryPath()).parent_path(), fs::path(dir.path()));
    EXPECT_EQ(fs::path(f->temporaryPath()).filename().string().rfind("f.txt.", 0), 0u);
  }
}

// Issue 14, item 4: a symbolic link planted where the output (or the old fixed temporary)
// goes must never make agm write to the link's target.
TEST(AtomicFile, NeverWritesThroughASymbolicLink) {
  const TempDir dir;
  dir.write("victim.txt", "precious");
  fs::create_symlink(dir / "victim.txt", dir / "out.txt");
  expectContains(errorOf([&] { writeFileAtomically(dir / "out.txt", "x"); }),
                 {"output '" + (dir / "out.txt") + "' is a symbolic link", "expected a regular file"});
  EXPECT_EQ(readText(dir / "victim.txt"), "precious");
  EXPECT_TRUE(fs::is_symlink(dir / "out.txt"));
  // A link at the old temporary name is ignored: the temporary has a fresh name (O_EXCL).
  fs::create_symlink(dir / "victim.txt", dir / "new.txt.tmp");
  writeFileAtomically(dir / "new.txt", "mine");
  EXPECT_EQ(readText(dir / "new.txt"), "mine");
  EXPECT_EQ(readText(dir / "victim.txt"), "precious");
  EXPECT_TRUE(fs::is_symlink(dir / "new.txt.tmp"));
}

TEST(AtomicFile, RefusesToReplaceAFifoOrADevice) {
  const TempDir dir;
  const std::string fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expectContains(errorOf([&] { writeFileAtomically(fifo, "x"); }),
                 {"output '" + fifo + "' is a FIFO (named pipe)"});
  EXPECT_TRUE(fs::is_fifo(fifo));
  expectContains(errorOf([&] { writeFileAtomically("/dev/null", "x"); }),
                 {"output '/dev/null' is a character device"});
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  expectContains(errorOf([&] { checkWritableOutput(fifo); }), {"is a FIFO"});
  EXPECT_EQ(namesIn(dir.path()), (std::vector<std::string>{"pipe"}));
}

TEST(AtomicFile, OutputKeepsTheModeOfTheFileItReplaces) {
  const TempDir dir;
  dir.write("f.sh", "old");
  fs::permissions(dir / "f.sh", fs::perms(0750));
  writeFileAtomically(dir / "f.sh", "new");
  EXPECT_EQ(fs::status(dir / "f.sh").permissions() & fs::perms::all, fs::perms(0750));
  // A new file gets 0666 less the umask, as any file the process creates (not mkstemp's 0600).
  const mode_t previous = ::umask(027);
  writeFileAtomically(dir / "g.txt", "new");
  ::umask(previous);
  EXPECT_EQ(fs::status(dir / "g.txt").permissions() & fs::perms::all, fs::perms(0640));
}

// A temporary is removed when the process is killed by SIGTERM or SIGINT while writing, and
// the process still dies of the signal.
TEST(AtomicFile, SignalRemovesTheTemporaries) {
  for (const int signal_number : {SIGTERM, SIGINT}) {
    const TempDir dir;
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      AtomicFile file(dir / "map.agm");
      file.stream() << "half a map";
      file.stream().flush();
      (void)::raise(signal_number);
      std::_Exit(0);  // Not reached: the signal kills the child.
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFSIGNALED(status));
    if (WIFSIGNALED(status)) {
      EXPECT_EQ(WTERMSIG(status), signal_number);
    }
    EXPECT_TRUE(namesIn(dir.path()).empty()) << "left: " << namesIn(dir.path()).front();
  }
}

TEST(AtomicFile, NothingAppearsBeforeCommit) {
  const TempDir dir;
  dir.write("f.txt", "old");
  AtomicFile file(dir / "f.txt");
  file.stream() << "new";
  file.stream().flush();
  EXPECT_EQ(readText(dir / "f.txt"), "old");  // Readers still see the old file.
  EXPECT_TRUE(fs::exists(file.temporaryPath()));
  file.commit();
  EXPECT_EQ(readText(dir / "f.txt"), "new");
  EXPECT_FALSE(fs::exists(file.temporaryPath()));
}

TEST(AtomicFile, AbandonedWriteLeavesTheOldFileAndNoTemporary) {
  const TempDir dir;
  dir.write("f.txt", "old");
  try {
    AtomicFile file(dir / "f.txt");
    file.stream() << "half of the new";
    throw std::runtime_error("writer failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(readText(dir / "f.txt"), "old");
  EXPECT_FALSE(fs::exists(dir / "f.txt.tmp"));
}

TEST(AtomicFile, MissingFolderIsAnError) {
  const TempDir dir;
  const std::string path = dir / "absent/f.txt";
  expectContains(errorOf([&] { writeFileAtomically(path, "x"); }),
                 {"cannot create a temporary for '" + path + "' in '" + (dir / "absent") + "'",
                  "No such file or directory", "writable folder"});
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(AtomicFile, AFolderIsRefusedAndNothingIsLeft) {
  const TempDir dir;
  fs::create_directories(dir / "taken/inside");
  expectContains(errorOf([&] { writeFileAtomically(dir / "taken", "x"); }),
                 {"output '" + (dir / "taken") + "' is a folder; expected a file name"});
  EXPECT_EQ(namesIn(dir.path()), (std::vector<std::string>{"taken"}));
  EXPECT_TRUE(fs::is_directory(dir / "taken/inside"));
}

// ---- Sets of files ------------------------------------------------------------------------

TEST(AtomicFileSet, CommitPutsEveryFileInPlace) {
  const TempDir dir;
  dir.write("a.txt", "old a");
  AtomicFileSet files;
  files.write(dir / "a.txt", "new a");
  files.add(dir / "b.txt") << "new " << 'b';
  // Nothing is in place before commit(): the old file is still there, the new one absent.
  EXPECT_EQ(readText(dir / "a.txt"), "old a");
  EXPECT_FALSE(fs::exists(dir / "b.txt"));
  files.commit();
  EXPECT_EQ(readText(dir / "a.txt"), "new a");
  EXPECT_EQ(readText(dir / "b.txt"), "new b");
  EXPECT_EQ(namesIn(dir.path()), (std::vector<std::string>{"a.txt", "b.txt"}));
}

TEST(AtomicFileSet, AFailureBeforeCommitLeavesTheOldSetAndNoTemporary) {
  const TempDir dir;
  dir.write("a.txt", "old a");
  dir.write("b.txt", "old b");
  fs::create_directory(dir / "c.txt");  // A folder where the third file should go.
  {
    AtomicFileSet files;
    files.write(dir / "a.txt", "new a");
    files.write(dir / "b.txt", "new b");
    expectContains(errorOf([&] { files.write(dir / "c.txt", "new c"); }), {"c.txt", "is a folder"});
  }  // Destroyed without commit().
  EXPECT_EQ(readText(dir / "a.txt"), "old a");
  EXPECT_EQ(readText(dir / "b.txt"), "old b");
  EXPECT_EQ(namesIn(dir.path()), (std::vector<std::string>{"a.txt", "b.txt", "c.txt"}));
}

TEST(AtomicFileSet, RefusesTheSameFileTwice) {
  const TempDir dir;
  AtomicFileSet files;
  files.write(dir / "a.txt", "one");
  expectContains(errorOf([&] { files.write(dir / "a.txt", "two"); }), {"a.txt", "named twice"});
  files.commit();
  EXPECT_EQ(readText(dir / "a.txt"), "one");
}

TEST(OutputFolder, RemovesTheFoldersItMadeUnlessKept) {
  const TempDir dir;
  const fs::path deep = dir.path() / "new" / "deeper";
  {
    const OutputFolder made(deep.string());
    EXPECT_TRUE(fs::is_directory(deep));
  }
  EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{});  // "new" was made too: gone.
  {
    OutputFolder made(deep.string() + "/");
    made.keep();
  }
  EXPECT_TRUE(fs::is_directory(deep));
}

TEST(OutputFolder, NeverRemovesAFolderThatExistedOrHoldsFiles) {
  const TempDir dir;
  { const OutputFolder existing(dir.path().string()); }
  EXPECT_TRUE(fs::is_directory(dir.path()));
  {
    const OutputFolder made((dir.path() / "out").string());
    std::ofstream(dir.path() / "out" / "someone's.txt") << "kept";
  }
  EXPECT_EQ(readText((dir.path() / "out" / "someone's.txt").string()), "kept");
}

TEST(OutputFolder, NamesAFileInTheWay) {
  const TempDir dir;
  dir.write("file", "x");
  expectContains(errorOf([&] { const OutputFolder made(dir / "file"); }), {"output folder", "file", "is a file"});
  expectContains(errorOf([&] { const OutputFolder made(dir / "file/below"); }), {"cannot make output folder"});
}

TEST(CheckWritableOutput, RefusesAnOutputThatIsAnInput) {
  const TempDir dir;
  const std::string input = dir.write("in.yaml", "x");
  fs::create_hard_link(input, dir / "link.yaml");
  expectContains(errorOf([&] { checkWritableOutput(dir / "link.yaml", {input}); }),
                 {"link.yaml", "is the input", "in.yaml"});
  expectContains(errorOf([&] { checkWritableOutput(dir / "./in.yaml", {input}); }), {"is the input"});
  checkWritableOutput(dir / "other.yaml", {input});  // A new name is fine.
}

}  // namespace
}  // namespace agm::io
