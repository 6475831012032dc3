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
  explicit AtomicFile(std::string path);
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

 private:
  void discard() noexcept;

  std::string path_;
  std::string tmp_path_;
  int fd_ = -1;
  int slot_ = -1;  // In the signal handler's table of temporaries, or -1.
  std::unique_ptr<detail::FdStreamBuf> buffer_;
  std::unique_ptr<std::ostream> out_;
  bool committed_ = false;
};

// Writes 'bytes' to 'path' atomically (see AtomicFile). Throws agm::Error on failure.
void writeFileAtomically(const std::string& path, std::string_view bytes);

// Throws agm::Error when 'path' exists and is not a regular file (a link, a device, a FIFO, a
// folder): what AtomicFile refuses, for checking every output before work starts.
void checkWritableOutput(const std::string& path);

}  // namespace agm::io
