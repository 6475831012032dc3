#include "agm/io/atomic_file.hpp"

#include "agm/core/error.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <unistd.h>
#define AGM_IO_HAVE_FSYNC 1
#endif

namespace agm::io {
namespace {

// Asks the OS to put the file (or folder) 'path' on disk. Without it, a power cut shortly
// after the rename could leave the new name pointing at data that never reached the disk.
// Failure to sync is not reported: the write itself succeeded, and some file systems do not
// support syncing a folder.
void syncToDisk(const std::string& path) {
#ifdef AGM_IO_HAVE_FSYNC
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd >= 0) {
    (void)::fsync(fd);
    (void)::close(fd);
  }
#else
  (void)path;
#endif
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_path_(path_ + ".tmp") {
  out_.open(tmp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    throw Error("cannot create '" + tmp_path_ + "' (the temporary for '" + path_ +
                "'): " + std::strerror(errno) + "; expected a writable folder");
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    if (out_.is_open()) out_.close();
    std::error_code ignored;
    std::filesystem::remove(tmp_path_, ignored);
  }
}

void AtomicFile::commit() {
  out_.flush();
  const bool written = static_cast<bool>(out_);
  out_.close();
  if (!written || out_.fail()) {
    std::error_code ignored;
    std::filesystem::remove(tmp_path_, ignored);
    throw Error("writing '" + tmp_path_ + "' (the temporary for '" + path_ +
                "') failed; expected the disk to accept all bytes");
  }
  syncToDisk(tmp_path_);
  std::error_code ec;
  std::filesystem::rename(tmp_path_, path_, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp_path_, ignored);
    throw Error("cannot rename '" + tmp_path_ + "' to '" + path_ + "': " + ec.message());
  }
  committed_ = true;
  const std::filesystem::path folder = std::filesystem::path(path_).parent_path();
  syncToDisk(folder.empty() ? std::string(".") : folder.string());
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  AtomicFile file(path);
  file.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.commit();
}

}  // namespace agm::io
