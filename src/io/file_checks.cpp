#include "file_checks.hpp"

#include "agm/core/error.hpp"
#include "agm/io/agm_file.hpp"
#include "read_file.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace agm::io::detail {
namespace {

constexpr std::string_view view(const std::array<char, 4>& magic) { return {magic.data(), magic.size()}; }

// The first 4 bytes of a file as text, with unprintable bytes as \xNN.
std::string magicText(std::string_view bytes) {
  std::string text;
  for (std::size_t i = 0; i < 4 && i < bytes.size(); ++i) {
    const auto c = static_cast<unsigned char>(bytes[i]);
    if (c >= 0x20 && c < 0x7F) {
      text += static_cast<char>(c);
    } else {
      char code[5];
      std::snprintf(code, sizeof code, "\\x%02X", c);
      text += code;
    }
  }
  return "'" + text + "'";
}

}  // namespace

std::string hex32(std::uint32_t v) {
  char text[11];
  std::snprintf(text, sizeof text, "0x%08X", v);
  return text;
}

std::string readWholeFile(const std::string& path, const char* what) {
  return readRegularFile(path, what);
}

void checkMagicAndVersion(std::string_view bytes, const std::array<char, 4>& magic,
                          const std::string& path, const char* kind) {
  const std::string_view expected = view(magic);
  if (bytes.size() < 4 || bytes.substr(0, 4) != expected) {
    // The other kind of agm file is named for what it is, with the loader that reads it.
    const bool want_tree = expected == view(MapFileHeader::kMagic);
    if (bytes.size() >= 4 && bytes.substr(0, 4) == view(want_tree ? kUniformMagic : MapFileHeader::kMagic)) {
      throw Error(path + ": holds " +
                  (want_tree ? "a uniform grid (magic 'AGMU'); load it with loadUniformGrid"
                             : "an adaptive tree (magic 'AGMT'); load it with loadMap") +
                  ", expected " + kind);
    }
    if (bytes.size() < 4) {
      throw Error(path + ": truncated: " + std::to_string(bytes.size()) +
                  " bytes is too short for " + kind + " (expected the magic " +
                  magicText(expected) + " and a header)");
    }
    throw Error(path + ": not " + std::string(kind) + ": starts with " + magicText(bytes) +
                ", expected the magic " + magicText(expected));
  }
  if (bytes.size() < 6) {
    throw Error(path + ": truncated: " + std::to_string(bytes.size()) +
                " bytes end inside the format version");
  }
  const auto version = static_cast<std::uint16_t>(static_cast<std::uint8_t>(bytes[4]) |
                                                  static_cast<std::uint8_t>(bytes[5]) << 8);
  if (version > kMapFileVersion) {
    throw Error(path + ": format version " + std::to_string(version) +
                " is newer than this agm reads (up to " + std::to_string(kMapFileVersion) +
                "); update agm to load it");
  }
  if (version == 0) throw Error(path + ": format version 0 is invalid; expected 1");
}

}  // namespace agm::io::detail
