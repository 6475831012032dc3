#include "agm/io/atomic_file.hpp"

#include "agm/core/error.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <streambuf>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace agm::io {
namespace detail {

// An output stream buffer over a file descriptor: 64 KiB at a time through write(2).
class FdStreamBuf final : public std::streambuf {
 public:
  explicit FdStreamBuf(int fd) : fd_(fd), buffer_(1 << 16) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  [[nodiscard]] bool failed() const { return failed_; }
  [[nodiscard]] int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    const char* p = pbase();
    while (!failed_ && p < pptr()) {
      const ssize_t n = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
      if (n < 0) {
        if (errno == EINTR) continue;
        failed_ = true;
        error_ = errno;
        break;
      }
      p += n;
    }
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return !failed_;
  }

  int fd_;
  std::vector<char> buffer_;
  bool failed_ = false;
  int error_ = 0;
};

}  // namespace detail

namespace {

// The temporaries a signal handler must remove: fixed slots of fixed size, claimed and released
// with atomics, so the handler reads them without locks or allocation.
constexpr int kSlots = 64;
constexpr std::size_t kSlotBytes = 4096;
char g_paths[kSlots][kSlotBytes];
std::atomic<bool> g_live[kSlots];
std::atomic<bool> g_claimed[kSlots];

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void removeTemporariesAndDie(int signal_number) {
  for (int i = 0; i < kSlots; ++i) {
    if (g_live[i].load(std::memory_order_acquire)) (void)::unlink(g_paths[i]);
  }
  // Die of the signal as if no handler were installed, so the exit status says so.
  std::signal(signal_number, SIG_DFL);
  (void)std::raise(signal_number);
}

void installHandlersOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (const int s : kSignals) {
      struct sigaction old {};
      if (::sigaction(s, nullptr, &old) != 0) continue;
      // A program that handles (or ignores) the signal itself keeps its handler.
      if (old.sa_handler != SIG_DFL || (old.sa_flags & SA_SIGINFO) != 0) continue;
      struct sigaction action {};
      action.sa_handler = &removeTemporariesAndDie;
      sigemptyset(&action.sa_mask);
      for (const int blocked : kSignals) sigaddset(&action.sa_mask, blocked);
      (void)::sigaction(s, &action, nullptr);
    }
  });
}

// Claims a slot for 'path'; -1 when the path is too long or all slots are taken (the temporary
// is then still removed on every failure, only not on a signal).
int registerTemporary(const std::string& path) {
  if (path.size() + 1 > kSlotBytes) return -1;
  installHandlersOnce();
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (g_claimed[i].compare_exchange_strong(expected, true)) {
      std::memcpy(g_paths[i], path.c_str(), path.size() + 1);
      g_live[i].store(true, std::memory_order_release);
      return i;
    }
  }
  return -1;
}

void releaseTemporary(int slot) {
  if (slot < 0) return;
  g_live[slot].store(false, std::memory_order_release);
  g_claimed[slot].store(false, std::memory_order_release);
}

// What 'path' is when it exists and is not a regular file ("a symbolic link"), else null.
const char* nonRegularKind(const std::string& path) {
  struct stat info {};
  if (::lstat(path.c_str(), &info) != 0) return nullptr;  // Absent (or unreachable: open says).
  if (S_ISREG(info.st_mode)) return nullptr;
  if (S_ISLNK(info.st_mode)) return "a symbolic link";
  if (S_ISDIR(info.st_mode)) return "a folder";
  if (S_ISFIFO(info.st_mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(info.st_mode)) return "a character device";
  if (S_ISBLK(info.st_mode)) return "a block device";
  if (S_ISSOCK(info.st_mode)) return "a socket";
  return "not a regular file";
}

// The empty path: a temporary '.XXXXXX' would be made, then renamed to ''.
void refuseEmpty(const std::string& path) {
  if (path.empty()) throw Error("the output path is empty; expected a file name");
}

void refuseNonRegular(const std::string& path) {
  refuseEmpty(path);
  if (const char* kind = nonRegularKind(path)) {
    if (std::strcmp(kind, "a folder") == 0) {
      throw Error("output '" + path + "' is a folder; expected a file name");
    }
    throw Error("output '" + path + "' is " + kind +
                "; expected a regular file or a new name (agm writes only regular files it "
                "replaces by rename, never through a link or onto a device)");
  }
}

// The mode a new file gets here: 0666 less the umask. Linux shows the umask in
// /proc/self/status; elsewhere it is read by setting it and putting it back at once.
mode_t newFileMode() {
  mode_t mask = 022;
  bool known = false;
  if (std::FILE* status = std::fopen("/proc/self/status", "r")) {
    char line[256];
    unsigned value = 0;
    while (std::fgets(line, sizeof line, status)) {
      if (std::sscanf(line, "Umask: %o", &value) == 1) {
        mask = static_cast<mode_t>(value);
        known = true;
        break;
      }
    }
    std::fclose(status);
  }
  if (!known) {
    mask = ::umask(022);
    (void)::umask(mask);
  }
  return static_cast<mode_t>(0666 & ~mask);
}

// Asks the OS to put the folder 'path' on disk, so that the rename survives a power cut.
// Failure is not reported: some file systems do not support syncing a folder.
void syncFolder(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    (void)::fsync(fd);
    (void)::close(fd);
  }
}

}  // namespace

void checkWritableOutput(const std::string& path, const std::vector<std::string>& inputs) {
  refuseEmpty(path);
  std::error_code error;
  if (path.back() == '/' ||
      (!std::filesystem::is_symlink(path, error) && std::filesystem::is_directory(path, error))) {
    throw Error("output '" + path + "' is a folder, expected a file");
  }
  refuseNonRegular(path);
  for (const std::string& input : inputs) {
    if (!input.empty() && std::filesystem::equivalent(path, input, error) && !error) {
      throw Error("output '" + path + "' is the input '" + input +
                  "'; expected a different file, so that the input is not overwritten");
    }
  }
}

AtomicFile::AtomicFile(std::string path, const std::string& suffix) : path_(std::move(path)) {
  refuseNonRegular(path_);
  std::string name = path_ + ".XXXXXX" + suffix;
  fd_ = ::mkostemps(name.data(), static_cast<int>(suffix.size()), O_CLOEXEC);
  if (fd_ < 0) {
    const std::filesystem::path folder = std::filesystem::path(path_).parent_path();
    throw Error("cannot create a temporary for '" + path_ + "' in '" +
                (folder.empty() ? std::string(".") : folder.string()) + "': " +
                std::strerror(errno) + "; expected a writable folder");
  }
  tmp_path_ = name;
  slot_ = registerTemporary(tmp_path_);
  // mkstemp creates 0600; the output gets the mode of the file it replaces, or a new file's.
  struct stat old {};
  (void)::fchmod(fd_, ::stat(path_.c_str(), &old) == 0 ? (old.st_mode & 07777) : newFileMode());
  buffer_ = std::make_unique<detail::FdStreamBuf>(fd_);
  out_ = std::make_unique<std::ostream>(buffer_.get());
}

AtomicFile::~AtomicFile() {
  if (!committed_) discard();
}

void AtomicFile::discard() noexcept {
  if (fd_ >= 0) {
    (void)::close(fd_);
    fd_ = -1;
  }
  if (!tmp_path_.empty()) (void)::unlink(tmp_path_.c_str());
  releaseTemporary(slot_);
  slot_ = -1;
}

void AtomicFile::finish() {
  if (finished_) return;
  if (committed_ || fd_ < 0) throw Error("'" + path_ + "': the file was already committed or discarded");
  out_->flush();
  const bool written = static_cast<bool>(*out_) && !buffer_->failed();
  const int write_error = buffer_->error();
  const bool synced = written && ::fsync(fd_) == 0;
  const bool closed = ::close(fd_) == 0;
  fd_ = -1;
  if (!written || !closed) {
    discard();
    throw Error("writing '" + tmp_path_ + "' (the temporary for '" + path_ + "') failed" +
                (write_error != 0 ? std::string(": ") + std::strerror(write_error) : std::string()) +
                "; expected the disk to accept all bytes");
  }
  (void)synced;  // A file system without fsync still got every byte.
  finished_ = true;
}

void AtomicFile::commit() {
  finish();
  try {
    refuseNonRegular(path_);  // Something may have been put there while we wrote.
  } catch (...) {
    discard();
    throw;
  }
  if (::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    const int error = errno;
    discard();
    throw Error("cannot rename '" + tmp_path_ + "' to '" + path_ + "': " + std::strerror(error));
  }
  committed_ = true;
  releaseTemporary(slot_);
  slot_ = -1;
  const std::filesystem::path folder = std::filesystem::path(path_).parent_path();
  syncFolder(folder.empty() ? std::string(".") : folder.string());
}

std::ostream& AtomicFileSet::add(const std::string& path) {
  refuseTwice(path);
  files_.push_back(std::make_unique<AtomicFile>(path));
  return files_.back()->stream();
}

void AtomicFileSet::refuseTwice(const std::string& path) const {
  for (const auto& file : files_) {
    if (file->path() == path) throw Error("output '" + path + "' is named twice in one set of outputs");
  }
}

std::string AtomicFileSet::addNamed(const std::string& path) {
  refuseTwice(path);
  files_.push_back(std::make_unique<AtomicFile>(path, std::filesystem::path(path).extension().string()));
  return files_.back()->temporaryPath();
}

void AtomicFileSet::write(const std::string& path, std::string_view bytes) {
  add(path).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void AtomicFileSet::commit() {
  // Every file on disk first; only then the renames, which do not fail in a folder we could
  // create files in (short of the disk failing or someone racing us).
  for (const auto& file : files_) file->finish();
  for (const auto& file : files_) file->commit();
  files_.clear();
}

void checkOutputFolder(const std::string& dir) {
  if (dir.empty()) throw Error("the output folder path is empty; expected a folder name");
  std::error_code error;
  if (std::filesystem::exists(dir, error) && !std::filesystem::is_directory(dir, error)) {
    throw Error("output folder '" + dir + "' is a file, expected a folder");
  }
}

OutputFolder::OutputFolder(const std::string& dir) {
  namespace fs = std::filesystem;
  checkOutputFolder(dir);
  std::error_code error;
  // The folders that are missing, outermost first, so that they are removed innermost first.
  fs::path at = fs::path(dir).lexically_normal();
  if (!at.has_filename()) at = at.parent_path();  // "out/" is the folder "out".
  for (; !at.empty() && !fs::exists(at, error); at = at.parent_path()) {
    made_.insert(made_.begin(), at.string());
    if (at == at.parent_path()) break;
  }
  fs::create_directories(dir, error);
  if (error) {
    made_.clear();
    throw Error("cannot make output folder '" + dir + "': " + error.message());
  }
}

OutputFolder::~OutputFolder() {
  std::error_code ignored;
  for (auto made = made_.rbegin(); made != made_.rend(); ++made) {
    std::filesystem::remove(*made, ignored);  // Only if empty: remove() never removes content.
  }
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  AtomicFile file(path);
  file.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.commit();
}

}  // namespace agm::io
