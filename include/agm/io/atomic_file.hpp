#pragma once
// Writing a file so that it is either complete or absent: the bytes go to 'PATH.tmp', which
// is flushed to disk and then renamed onto 'PATH'. A rename within one folder is atomic on
// POSIX file systems, so a reader (or a crash) never sees half a file under 'PATH'.

#include <fstream>
#include <string>
#include <string_view>

namespace agm::io {

// A file being written atomically. Write to stream(), then call commit(); if the object is
// destroyed without a successful commit() (an exception, an early return), the temporary is
// removed and 'path' is left as it was. Two AtomicFile objects must not target the same path
// at the same time, since they would share the temporary.
class AtomicFile {
 public:
  // Opens 'path'.tmp for binary writing, replacing any stale temporary. Throws agm::Error
  // naming the temporary if it cannot be created (e.g. the folder does not exist).
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  [[nodiscard]] std::ostream& stream() { return out_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& temporaryPath() const { return tmp_path_; }

  // Flushes and closes the temporary, syncs it to disk and renames it onto path(). Throws
  // agm::Error naming the file if any write failed or the rename fails; the temporary is
  // removed in that case. Must be called at most once.
  void commit();

 private:
  std::string path_;
  std::string tmp_path_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes 'bytes' to 'path' atomically (see AtomicFile). Throws agm::Error on failure.
void writeFileAtomically(const std::string& path, std::string_view bytes);

}  // namespace agm::io
