#pragma once
// CRC-32 as in zlib, PNG and gzip (reflected polynomial 0xEDB88320, initial value and final
// xor 0xFFFFFFFF), so a file's checksum can be verified with any standard tool. Written here
// because a 1 KB table is cheaper than a dependency on zlib for one function.

#include <cstdint>
#include <string_view>

namespace agm::io {

// The CRC-32 of 'bytes'. To checksum data in pieces, pass the previous result as 'crc':
// crc32(b, crc32(a)) == crc32(a + b). crc32("123456789") is 0xCBF43926, the standard check.
[[nodiscard]] std::uint32_t crc32(std::string_view bytes, std::uint32_t crc = 0);

}  // namespace agm::io
