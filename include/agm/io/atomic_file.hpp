#pragma once
// Writing a file so that it is either complete or absent, and never through what is not ours.
// The bytes go to a temporary created beside 'PATH' with a unique name ('PATH.XXXXXX', by
// mkstemp, which opens with O_EXCL: it never opens a file or link someone planted), which is
// flushed to disk and then renamed onto 'PATH'. A rename within one folder is atomic on POSIX
// file systems, so a reader (or a crash) never sees half a file under 'PATH'; rename replaces
// a name, never the target of a link.
//
// 'PATH' itself must be absent or a regular file: a symbolic link, a device, a FIFO or a folder
// there is refused, so agm never replaces a device node or writes where a link points.
// Temporaries are removed on every failure, and on SIGINT, SIGTERM and SIGHUP: the first
// AtomicFile installs handlers for those signals (only where no handler is set), which unlink
// the live temporaries (async-signal-safe: unlink only) and then die of the signal as before.
// Only kill -9 or a power cut can leave a 'PATH.XXXXXX' behind.

#include <memory>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace agm::io {

namespace detail {
class FdStreamBuf;
}

// A file being written atomically. Write to stream(), then call commit(); if the object is
// destroyed without a successful commit() (an exception, an early return), the temporary is
// removed and 'path' is left as it was.
class AtomicFile {
 public:
  // Creates the temporary beside 'path'. Throws agm::Error naming 'path' when it is a link, a
  // device, a FIFO or a folder, and naming the folder when the temporary cannot be created
  // (e.g. the folder does not exist or is not writable).
  // 'suffix' ends the temporary's name ('PATH.XXXXXX.avi' for ".avi"), for writers that choose
  // a format by the name's ending.
  explicit AtomicFile(std::string path, const std::string& suffix = "");
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  [[nodiscard]] std::ostream& stream() { return *out_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& temporaryPath() const { return tmp_path_; }

  // Flushes the temporary, syncs it to disk and renames it onto path(). Throws agm::Error
  // naming the file if any write failed, path() has become something other than a regular
  // file, or the rename fails; the temporary is removed in that case. At most once.
  void commit();

  // The first half of commit(): flushes the temporary, syncs it to disk and closes it, throwing
  // (and removing it) as commit() does when a write failed; commit() then only renames. For
  // sets of files (AtomicFileSet) that are all on disk before any is renamed.
  void finish();

 private:
  void discard() noexcept;

  std::string path_;
  std::string tmp_path_;
  int fd_ = -1;
  int slot_ = -1;  // In the signal handler's table of temporaries, or -1.
  std::unique_ptr<detail::FdStreamBuf> buffer_;
  std::unique_ptr<std::ostream> out_;
  bool committed_ = false;
  bool finished_ = false;
};

// Several files that belong together (a map and its pictures and summary), written so that a
// failure before commit() leaves the old set, or nothing, and no temporary. Each file is an
// AtomicFile; commit() syncs every one to disk before it renames any.
class AtomicFileSet {
 public:
  // A new member of the set; throws as AtomicFile does (refusing what is not a regular file,
  // naming the folder when it is not writable) and when 'path' is already in the set.
  std::ostream& add(const std::string& path);
  void write(const std::string& path, std::string_view bytes);
  // A member that another library writes by name (OpenCV's VideoWriter opens a file name, not a
  // stream): returns the path of its temporary (beside 'path', made by mkstemp), which that
  // writer must have closed before commit(). Nothing is written through the set's stream. The
  // temporary's name ends as 'path' does ('explore.avi.XXXXXX.avi'): OpenCV picks its writer
  // by that ending.
  std::string addNamed(const std::string& path);
  // Puts every file in place. Throws agm::Error naming the file that failed.
  void commit();

 private:
  void refuseTwice(const std::string& path) const;

  std::vector<std::unique_ptr<AtomicFile>> files_;
};

// Throws agm::Error when 'dir' cannot be an output folder: an empty path, or an existing file.
// (OutputFolder checks it too; a command checks it before its outputs' names inside it.)
void checkOutputFolder(const std::string& dir);

// The folder a command writes its outputs in, made with its parents when missing; the folders
// it made are removed again (each only if empty) when it is destroyed, unless keep() was called,
// so that a command that fails leaves no empty folder behind. Throws agm::Error naming 'dir' when
// it is a file or cannot be made.
class OutputFolder {
 public:
  explicit OutputFolder(const std::string& dir);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  void keep() { made_.clear(); }

 private:
  std::vector<std::string> made_;  // Outermost first.
};

// Writes 'bytes' to 'path' atomically (see AtomicFile). Throws agm::Error on failure.
void writeFileAtomically(const std::string& path, std::string_view bytes);

// Throws agm::Error when 'path' exists and is not a regular file (a link, a device, a FIFO, a
// folder) or ends in '/' (what AtomicFile refuses), or is the same file as one of 'inputs' (by
// std::filesystem::equivalent: other spellings and hard links count), for checking every
// output before work starts.
void checkWritableOutput(const std::string& path, const std::vector<std::string>& inputs = {});

}  // namespace agm::io
