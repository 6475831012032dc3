#pragma once
// Little-endian encoding of fixed-size numbers, field by field, for agm's binary files, and
// packed 1- and 2-bit fields. The bytes are assembled with shifts rather than by copying
// structs, so the files carry no padding and read the same on hosts of either byte order.

#include "agm/core/error.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace agm::io::detail {

// Appends numbers to a byte string.
class ByteWriter {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
  void u16(std::uint16_t v) { unsignedLe(v, 2); }
  void u32(std::uint32_t v) { unsignedLe(v, 4); }
  void u64(std::uint64_t v) { unsignedLe(v, 8); }
  void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f32(float v) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    u32(bits);
  }
  void f64(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
  }
  void raw(std::string_view bytes) { bytes_.append(bytes); }
  void reserve(std::size_t bytes) { bytes_.reserve(bytes); }

  [[nodiscard]] std::size_t size() const { return bytes_.size(); }
  [[nodiscard]] const std::string& bytes() const { return bytes_; }
  [[nodiscard]] std::string take() { return std::move(bytes_); }

 private:
  void unsignedLe(std::uint64_t v, int count) {
    for (int i = 0; i < count; ++i) bytes_.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
  }
  std::string bytes_;
};

// Reads numbers from a byte string. Every read past the end throws agm::Error with
// "'source': truncated ..." so a short file is reported, never read out of bounds.
class ByteReader {
 public:
  // 'source' names the data in messages (the file path). 'bytes' must outlive the reader.
  ByteReader(std::string_view bytes, std::string source)
      : bytes_(bytes), source_(std::move(source)) {}

  [[nodiscard]] std::uint8_t u8(const char* field) { return static_cast<std::uint8_t>(unsignedLe(1, field)); }
  [[nodiscard]] std::uint16_t u16(const char* field) { return static_cast<std::uint16_t>(unsignedLe(2, field)); }
  [[nodiscard]] std::uint32_t u32(const char* field) { return static_cast<std::uint32_t>(unsignedLe(4, field)); }
  [[nodiscard]] std::uint64_t u64(const char* field) { return unsignedLe(8, field); }
  [[nodiscard]] std::int16_t i16(const char* field) { return static_cast<std::int16_t>(u16(field)); }
  [[nodiscard]] std::int32_t i32(const char* field) { return static_cast<std::int32_t>(u32(field)); }
  [[nodiscard]] float f32(const char* field) {
    const std::uint32_t bits = u32(field);
    float v = 0.0f;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  [[nodiscard]] double f64(const char* field) {
    const std::uint64_t bits = u64(field);
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  // The next 'count' bytes, as a view into the data.
  [[nodiscard]] std::string_view raw(std::size_t count, const char* field) {
    need(count, field);
    const std::string_view view = bytes_.substr(at_, count);
    at_ += count;
    return view;
  }

  [[nodiscard]] std::size_t position() const { return at_; }
  [[nodiscard]] std::size_t remaining() const { return bytes_.size() - at_; }
  [[nodiscard]] const std::string& source() const { return source_; }

  // Throws agm::Error "'source': 'problem'".
  [[noreturn]] void fail(const std::string& problem) const { throw Error(source_ + ": " + problem); }

 private:
  void need(std::size_t count, const char* field) const {
    if (count > remaining()) {
      fail("truncated: " + std::to_string(bytes_.size()) + " bytes end inside the field '" +
           field + "' (at byte " + std::to_string(at_) + ", " + std::to_string(count) +
           " bytes needed)");
    }
  }
  std::uint64_t unsignedLe(int count, const char* field) {
    need(static_cast<std::size_t>(count), field);
    std::uint64_t v = 0;
    for (int i = 0; i < count; ++i) {
      v |= std::uint64_t{static_cast<std::uint8_t>(bytes_[at_ + static_cast<std::size_t>(i)])} << (8 * i);
    }
    at_ += static_cast<std::size_t>(count);
    return v;
  }

  std::string_view bytes_;
  std::string source_;
  std::size_t at_ = 0;
};

// Packs values of 'Bits' bits (1 or 2), most significant first.
template <int Bits>
class BitWriter {
 public:
  void push(std::uint8_t value) {
    const std::size_t slot = count_ % kPerByte;
    if (slot == 0) bytes_.push_back('\0');
    const int shift = 8 - Bits * static_cast<int>(slot + 1);
    bytes_.back() = static_cast<char>(static_cast<std::uint8_t>(bytes_.back()) | (value << shift));
    ++count_;
  }
  [[nodiscard]] std::size_t count() const { return count_; }
  [[nodiscard]] const std::string& bytes() const { return bytes_; }

 private:
  static constexpr std::size_t kPerByte = 8 / Bits;
  std::string bytes_;
  std::size_t count_ = 0;
};

// Reads what BitWriter wrote. next() returns false past 'count' values.
template <int Bits>
class BitReader {
 public:
  BitReader(std::string_view bytes, std::uint64_t count) : bytes_(bytes), count_(count) {}
  bool next(std::uint8_t& value) {
    if (at_ >= count_) return false;
    const int shift = 8 - Bits * static_cast<int>(at_ % kPerByte + 1);
    value = static_cast<std::uint8_t>((static_cast<std::uint8_t>(bytes_[at_ / kPerByte]) >> shift) &
                                      ((1u << Bits) - 1u));
    ++at_;
    return true;
  }
  [[nodiscard]] std::uint64_t consumed() const { return at_; }
  // Whether the unused bits after the last value are all 0, as BitWriter leaves them.
  [[nodiscard]] bool paddingIsZero() const {
    if (count_ % kPerByte == 0) return true;
    const int used = Bits * static_cast<int>(count_ % kPerByte);
    const auto last = static_cast<std::uint8_t>(bytes_[bytes_.size() - 1]);
    return (last & ((1u << (8 - used)) - 1u)) == 0;
  }

 private:
  static constexpr std::uint64_t kPerByte = 8 / Bits;
  std::string_view bytes_;
  std::uint64_t count_;
  std::uint64_t at_ = 0;
};

}  // namespace agm::io::detail
