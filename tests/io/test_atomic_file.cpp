// Tests for src/io/atomic_file.hpp: the file is complete or absent, never half-written, and
// no temporary is left behind whatever happens.

#include "agm/io/atomic_file.hpp"

#include "io_test_util.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace agm::io {
namespace {

using test::errorOf;
using test::expectContains;
using test::TempDir;
namespace fs = std::filesystem;

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(AtomicFile, WritesBytesExactly) {
  const TempDir dir;
  const std::string bytes("a\0b\r\n\xff", 6);
  writeFileAtomically(dir / "f.bin", bytes);
  EXPECT_EQ(readAll(dir / "f.bin"), bytes);
  EXPECT_FALSE(fs::exists(dir / "f.bin.tmp"));
}

TEST(AtomicFile, ReplacesAnExistingFileAndAStaleTemporary) {
  const TempDir dir;
  dir.write("f.txt", "old contents that are longer");
  dir.write("f.txt.tmp", "left over from a crash");
  writeFileAtomically(dir / "f.txt", "new");
  EXPECT_EQ(readAll(dir / "f.txt"), "new");
  EXPECT_FALSE(fs::exists(dir / "f.txt.tmp"));
}

TEST(AtomicFile, NothingAppearsBeforeCommit) {
  const TempDir dir;
  dir.write("f.txt", "old");
  AtomicFile file(dir / "f.txt");
  file.stream() << "new";
  file.stream().flush();
  EXPECT_EQ(readAll(dir / "f.txt"), "old");  // Readers still see the old file.
  EXPECT_TRUE(fs::exists(file.temporaryPath()));
  file.commit();
  EXPECT_EQ(readAll(dir / "f.txt"), "new");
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
  EXPECT_EQ(readAll(dir / "f.txt"), "old");
  EXPECT_FALSE(fs::exists(dir / "f.txt.tmp"));
}

TEST(AtomicFile, MissingFolderIsAnError) {
  const TempDir dir;
  const std::string path = dir / "absent/f.txt";
  expectContains(errorOf([&] { writeFileAtomically(path, "x"); }),
                 {"cannot create '" + path + ".tmp'", "writable folder"});
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(AtomicFile, RenameOntoAFolderIsAnErrorAndCleansUp) {
  const TempDir dir;
  fs::create_directories(dir / "taken/inside");  // A non-empty folder cannot be replaced.
  expectContains(errorOf([&] { writeFileAtomically(dir / "taken", "x"); }),
                 {"cannot rename", dir / "taken"});
  EXPECT_FALSE(fs::exists(dir / "taken.tmp"));
  EXPECT_TRUE(fs::is_directory(dir / "taken/inside"));
}

}  // namespace
}  // namespace agm::io
