#pragma once
// The one way agm reads an input file whole (maps, logs, worlds, ROS YAML and images), so
// that no input can hang it or make it read without end: internal to agm's libraries.
//
// Header-only, because the simulator's world reader (src/sim) uses it too and builds without
// agm_io. It opens the file first, without blocking (O_NONBLOCK: opening a FIFO with no
// writer returns at once instead of waiting for one), and then asks the open descriptor what
// it is (fstat), so nothing can swap the file between the check and the read. Anything but a
// regular file (a folder, a FIFO, /dev/zero or another device, a socket) is refused, and so
// is a file over the size limit, before a byte is read; a file that grows while it is read
// is refused at the limit.

#include "agm/core/error.hpp"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace agm::io::detail {

// The largest input agm reads whole: far above any map, log or image it can use (a tree at its
// node budget is ~0.3 GB on disk), far below what would exhaust a machine's memory.
inline constexpr std::uint64_t kMaxInputBytes = std::uint64_t{1} << 30;  // 1 GiB.
// Text inputs (world files, ROS map YAML) are written by hand or by tools, never this large.
inline constexpr std::uint64_t kMaxTextInputBytes = std::uint64_t{64} << 20;  // 64 MiB.

// "a FIFO (named pipe)", "a folder", ...: what 'mode' (st_mode) is, for messages.
[[nodiscard]] inline const char* fileKind(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a regular file";
}

// Closes a descriptor on every path out.
class ScopedFd {
 public:
  explicit ScopedFd(int fd) : fd_(fd) {}
  ScopedFd(const ScopedFd&) = delete;
  ScopedFd& operator=(const ScopedFd&) = delete;
  ~ScopedFd() {
    if (fd_ >= 0) ::close(fd_);
  }
  [[nodiscard]] int get() const { return fd_; }
  // Hands the descriptor to the caller, who closes it.
  [[nodiscard]] int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }

 private:
  int fd_;
};

// Opens the regular file 'path' for reading, naming it as "<what> '<path>'" in every error:
// "map file 'm.agm' does not exist", "... is a folder; expected a file", "... is a FIFO (named
// pipe); expected a regular file", "... is 2000000000 bytes, more than the 1073741824 agm
// reads" (the size is checked only when 'whole'). Returns the descriptor; 'info' gets its
// fstat.
[[nodiscard]] inline int openRegularFile(const std::string& path, const std::string& what,
                                         std::uint64_t max_bytes, bool whole, struct stat& info) {
  const std::string name = what + " '" + path + "'";
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    const int error = errno;
    if (error == ENOENT || error == ENOTDIR) throw Error(name + " does not exist");
    throw Error("cannot open " + name + ": " + std::strerror(error) + "; expected a readable file");
  }
  ScopedFd guard(fd);  // Closed if a check below throws.
  if (::fstat(fd, &info) != 0) {
    throw Error("cannot examine " + name + ": " + std::strerror(errno));
  }
  if (S_ISDIR(info.st_mode)) throw Error(name + " is a folder; expected a file");
  if (!S_ISREG(info.st_mode)) {
    throw Error(name + " is " + fileKind(info.st_mode) + "; expected a regular file");
  }
  const auto size = static_cast<std::uint64_t>(info.st_size);
  if (whole && size > max_bytes) {
    throw Error(name + " is " + std::to_string(size) + " bytes, more than the " +
                std::to_string(max_bytes) + " agm reads");
  }
  return guard.release();
}

// Reads at most 'max_bytes' of the regular file 'path' (all of it when 'whole'), with
// openRegularFile's errors. When 'whole' is false the file may be longer (readMapHeader reads
// only the header).
[[nodiscard]] inline std::string readRegularFile(const std::string& path, const std::string& what,
                                                 std::uint64_t max_bytes = kMaxInputBytes,
                                                 bool whole = true) {
  const std::string name = what + " '" + path + "'";
  struct stat info {};
  const ScopedFd fd(openRegularFile(path, what, max_bytes, whole, info));
  const auto size = static_cast<std::uint64_t>(info.st_size);
  std::string bytes;
  bytes.resize(static_cast<std::size_t>(size < max_bytes ? size : max_bytes));
  std::size_t got = 0;
  // The size was taken before the read: a file that shrinks ends early, and one that grows is
  // read on, one byte past the limit at most, so that growing past it is seen.
  while (true) {
    if (got == bytes.size()) {
      if (!whole || got > max_bytes) break;
      bytes.resize(got + (got < (std::size_t{1} << 16) ? (std::size_t{1} << 16) : got / 2));
      if (bytes.size() > max_bytes + 1) bytes.resize(static_cast<std::size_t>(max_bytes) + 1);
    }
    const ssize_t n = ::read(fd.get(), bytes.data() + got, bytes.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error("reading " + name + " failed: " + std::strerror(errno));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  bytes.resize(got);
  if (whole && got > max_bytes) {
    throw Error(name + " grew past " + std::to_string(max_bytes) + " bytes while it was read");
  }
  return bytes;
}

}  // namespace agm::io::detail
