#pragma once
// What agm's binary files (.agm trees, uniform grids) share: the magics, reading a whole file,
// and the first checks of a file's start, with messages that name the file and the problem.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace agm::io::detail {

inline constexpr std::array<char, 4> kUniformMagic = {'A', 'G', 'M', 'U'};
inline constexpr std::size_t kCrcBytes = 4;  // Every file ends with a u32 CRC-32.

// "0x0123ABCD", for checksums in messages.
[[nodiscard]] std::string hex32(std::uint32_t v);

// The whole file 'path' (read_file.hpp's readRegularFile). Throws agm::Error "'what' 'path'
// does not exist" (or is a folder, a FIFO, a device, over 1 GiB, or cannot be read).
[[nodiscard]] std::string readWholeFile(const std::string& path, const char* what);

// Checks that 'bytes' start with 'magic' (MapFileHeader::kMagic or kUniformMagic) and a format version this build reads (1 up to
// kMapFileVersion). Throws agm::Error naming 'path' when the file is too short, is the other
// kind of agm file (saying which loader to use), is not an agm file ('kind' says what was
// expected, e.g. "an .agm map file"), or has a newer or invalid version.
void checkMagicAndVersion(std::string_view bytes, const std::array<char, 4>& magic,
                          const std::string& path, const char* kind);

}  // namespace agm::io::detail
