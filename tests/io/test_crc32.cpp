// crc32.hpp is private to agm_io; this test looks into src/io.
#include "crc32.hpp"

#include <gtest/gtest.h>

#include <string>

namespace agm::io {
namespace {

TEST(Crc32, StandardCheckValue) {
  // The check value of the CRC-32 catalogue (CRC-32/ISO-HDLC, as zlib computes it).
  EXPECT_EQ(crc32("123456789"), 0xCBF43926u);
}

TEST(Crc32, KnownStrings) {
  EXPECT_EQ(crc32(""), 0u);
  EXPECT_EQ(crc32("The quick brown fox jumps over the lazy dog"), 0x414FA339u);
  EXPECT_EQ(crc32(std::string(1, '\0')), 0xD202EF8Du);
}

TEST(Crc32, PiecesGiveTheCrcOfTheWhole) {
  EXPECT_EQ(crc32("6789", crc32("12345")), crc32("123456789"));
}

}  // namespace
}  // namespace agm::io
