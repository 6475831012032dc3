#pragma once
// Helpers shared by the fuzz targets: scratch files for readers that only take a path, and a
// way to stop on a broken promise that libFuzzer reports as a crash with the input saved.

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace agm::fuzz {

// A folder of this process's own, made on first use and reused for every input (libFuzzer
// runs one input at a time in a process): in /dev/shm when there is one, since a file written
// to disk for every input would make disk writes the cost of fuzzing, else the temp folder.
// The folder is removed when the process exits normally; after a crash it stays, with the
// files of the input that crashed.
inline const std::filesystem::path& scratchDir() {
  // Never destroyed, so the exit handler below may still use it.
  static const std::filesystem::path* const dir = [] {
    std::error_code ec;
    const bool shm = std::filesystem::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0;
    const std::filesystem::path base = shm ? std::filesystem::path("/dev/shm")
                                           : std::filesystem::temp_directory_path();
    auto* path = new std::filesystem::path(base / ("agm_fuzz_" + std::to_string(::getpid())));
    std::filesystem::create_directories(*path);
    return path;
  }();
  static const bool cleanup = std::atexit([] {
    std::error_code ignored;
    std::filesystem::remove_all(*dir, ignored);
  }) == 0;
  (void)cleanup;
  return *dir;
}

// Writes 'bytes' to the file 'name' in scratchDir() and returns its path.
inline std::string writeScratch(const std::string& name, std::string_view bytes) {
  const std::string path = (scratchDir() / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

// Stops the run with 'what' when 'ok' is false: libFuzzer saves the input as a crash.
inline void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz: broken promise: %s\n", what);
    std::abort();
  }
}

}  // namespace agm::fuzz
