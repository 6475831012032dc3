#include "agm/io/ros_map.hpp"

#include "agm/core/error.hpp"
#include "agm/core/grid_config.hpp"
#include "agm/io/atomic_file.hpp"
#include "crc32.hpp"
#include "read_file.hpp"
#include "yaml_reader.hpp"

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>

#include <sys/mman.h>
#include <unistd.h>

#include <array>
#include <cassert>
#include <cctype>
#include <cstdint>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_set>

namespace agm::io {
namespace fs = std::filesystem;

namespace {

// What the C library's stderr (file descriptor 2) receives while this object lives, kept in an
// anonymous memory file (memfd: nothing is written to any folder) instead. libpng reports a
// stream it cannot decode on stderr itself ("libpng error: IDAT: invalid distance code") before
// OpenCV gives up; captured, that line becomes part of agm's one error line. stderr is
// process-wide: another thread's writes during the capture are held too, and given back by
// release() (so nothing is lost, only delayed). If the capture cannot be set up, stderr is left
// as it is.
class StderrCapture {
 public:
  StderrCapture() {
    std::fflush(stderr);
    file_ = memfd_create("agm-stderr", MFD_CLOEXEC);
    if (file_ < 0) return;
    saved_ = dup(STDERR_FILENO);
    if (saved_ < 0 || dup2(file_, STDERR_FILENO) < 0) restore();
  }
  ~StderrCapture() {
    restore();
    if (file_ >= 0) close(file_);
  }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  // Ends the capture and returns what was written meanwhile (at most 64 kB of it).
  std::string release() {
    restore();
    std::string text;
    if (file_ < 0) return text;
    char buffer[4096];
    for (off_t at = 0; text.size() < 65536;) {
      const ssize_t got = pread(file_, buffer, sizeof buffer, at);
      if (got <= 0) break;
      text.append(buffer, static_cast<std::size_t>(got));
      at += got;
    }
    return text;
  }
  // Gives what was captured back to stderr, as if it had not been held.
  static void replay(const std::string& text) {
    if (!text.empty()) std::fwrite(text.data(), 1, text.size(), stderr);
  }

 private:
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    dup2(saved_, STDERR_FILENO);
    close(saved_);
    saved_ = -1;
  }
  int file_ = -1;
  int saved_ = -1;
};

// libpng's reason in captured stderr text ("libpng error: IDAT: invalid distance code" gives
// "IDAT: invalid distance code"), or "" when it gave none.
std::string libpngReason(const std::string& captured) {
  const std::string tag = "libpng error: ";
  const std::size_t at = captured.find(tag);
  if (at == std::string::npos) return "";
  const std::size_t from = at + tag.size();
  std::string reason = captured.substr(from, captured.find('\n', from) - from);
  if (reason.size() > 200) reason.resize(200);
  for (char& c : reason) {
    if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
  }
  return reason;
}

// 'text' without its "libpng error: " lines.
std::string withoutLibpngErrors(const std::string& text) {
  std::string kept;
  for (std::size_t from = 0; from < text.size();) {
    const std::size_t end = std::min(text.find('\n', from), text.size() - 1) + 1;
    if (text.compare(from, 14, "libpng error: ") != 0) kept.append(text, from, end - from);
    from = end;
  }
  return kept;
}

// The whole text of 'path', or agm::Error saying it is missing or unreadable.
// Refuses FIFOs, devices and oversized files before reading (read_file.hpp).
std::string readText(const std::string& path, const std::string& what, std::uint64_t max_bytes) {
  return detail::readRegularFile(path, what, max_bytes);
}

// The image named by 'image' in the YAML at 'yaml_path', as map_server resolves it, plus the
// fallback for absolute paths from another machine.
std::string resolveImagePath(const std::string& yaml_path, const std::string& image) {
  const fs::path folder = fs::path(yaml_path).parent_path();
  const fs::path named(image);
  if (named.is_relative()) return (folder / named).string();
  std::error_code ec;
  if (fs::exists(named, ec)) return named.string();
  // Maps saved with map_saver on another computer carry that computer's absolute path
  // (ROBOTIS' map_office_raw.yaml names /home/logbot/catkin_ws/src/maps/map_office_raw.pgm).
  // The image almost always travels beside the YAML, so look for its file name there.
  const fs::path beside = folder / named.filename();
  if (fs::exists(beside, ec)) return beside.string();
  return named.string();
}

// 'text' for a message: printable ASCII kept, anything else as '?', at most 16 characters.
std::string shown(std::string_view text) {
  std::string out;
  for (const char c : text.substr(0, 16)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  return out;
}

// Checks the header of a PNM image ('P' and a digit) before OpenCV decodes it, so that a bad
// header gets a message naming what is wrong and a header promising more pixels than the file
// holds is refused before anything is allocated. Other files (PNG) are left to OpenCV.
// 'fail' throws with the problem appended to the image's name.
// A PGM's header, as checkPnmHeader() read it.
struct PgmHeader {
  char kind = '5';  // '5' binary, '2' ASCII.
  std::uint64_t width = 0, height = 0, maxval = 0;
  std::size_t data = 0;  // Where the samples start.
};

template <class Fail>
std::optional<PgmHeader> checkPnmHeader(std::string_view bytes, Fail&& fail) {
  if (bytes.size() < 2 || bytes[0] != 'P' || bytes[1] < '1' || bytes[1] > '7') return std::nullopt;
  const char kind = bytes[1];
  if (kind != '5' && kind != '2') {
    const std::string what = kind == '1' || kind == '4'   ? "a black-and-white PBM"
                             : kind == '3' || kind == '6' ? "a colour PPM"
                                                          : "a PAM";
    fail("is " + what + " (magic 'P" + kind + "'); expected an 8-bit grey PGM (magic 'P5' or 'P2')");
  }
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; };
  std::size_t at = 2;
  // The next header number, after white space and '#' comments.
  auto number = [&](const std::string& field) -> std::uint64_t {
    while (at < bytes.size() && (space(bytes[at]) || bytes[at] == '#')) {
      if (bytes[at] == '#') {
        while (at < bytes.size() && bytes[at] != '\n' && bytes[at] != '\r') ++at;
      } else {
        ++at;
      }
    }
    if (at >= bytes.size()) fail("has a truncated PGM header: it ends before the " + field);
    std::size_t end = at;
    while (end < bytes.size() && !space(bytes[end])) ++end;
    const std::string_view token = bytes.substr(at, end - at);
    std::uint64_t value = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || ptr != token.data() + token.size() || token.front() == '+') {
      fail("has a bad PGM header: expected the " + field + " as a non-negative integer, got '" +
           shown(token) + "'");
    }
    at = end;
    return value;
  };
  const std::uint64_t width = number("width");
  const std::uint64_t height = number("height");
  const std::uint64_t maxval = number("maxval");
  if (width == 0 || height == 0 || width > (1u << 30) || height > (1u << 30)) {
    fail("has a PGM header of " + std::to_string(width) + " x " + std::to_string(height) +
         " pixels; expected 1 to 2^30 pixels a side");
  }
  if (maxval == 0 || maxval > 255) {
    fail("has a PGM maxval of " + std::to_string(maxval) +
         (maxval > 255 ? " (a 16-bit image)" : "") + "; expected an 8-bit grey PGM (maxval 1 to 255)");
  }
  if (at >= bytes.size()) fail("has a truncated PGM header: no white space after the maxval");
  ++at;  // The one white-space character that ends the header.
  const std::uint64_t pixels = width * height;
  const std::uint64_t after = bytes.size() - at;
  // P5 holds a byte a pixel; P2 at least a digit and a separator a pixel.
  const std::uint64_t needed = kind == '5' ? pixels : 2 * pixels - 1;
  if (after < needed) {
    fail("is truncated: its PGM header promises " + std::to_string(width) + " x " +
         std::to_string(height) + " pixels, which need " + std::string(kind == '2' ? "at least " : "") +
         std::to_string(needed) + " bytes after the header, but the file has " + std::to_string(after));
  }
  return PgmHeader{kind, width, height, maxval, at};
}

// The samples of a PGM whose header checkPnmHeader() accepted, as they are in the file (not
// scaled: RosMap::classify divides by maxval, as Netpbm defines a sample's brightness). OpenCV
// is not used for PGM because it scales P2 samples to 255 but not P5 ones, and clamps samples
// above maxval; here a sample above maxval is an error naming its pixel.
template <class Fail>
cv::Mat decodePgm(std::string_view bytes, const PgmHeader& h, Fail&& fail) {
  cv::Mat image(static_cast<int>(h.height), static_cast<int>(h.width), CV_8UC1);
  const auto above = [&](std::uint64_t value, std::uint64_t i) {
    fail("has a sample of " + std::to_string(value) + " at column " + std::to_string(i % h.width) +
         ", row " + std::to_string(i / h.width) + " (from the top), above its maxval " +
         std::to_string(h.maxval) + "; expected samples 0 to maxval (Netpbm)");
  };
  const std::uint64_t pixels = h.width * h.height;
  std::uint8_t* out = image.ptr<std::uint8_t>(0);  // A new Mat is continuous.
  if (h.kind == '5') {
    for (std::uint64_t i = 0; i < pixels; ++i) {
      const auto v = static_cast<std::uint8_t>(bytes[h.data + i]);
      if (v > h.maxval) above(v, i);
      out[i] = v;
    }
    return image;
  }
  std::size_t at = h.data;
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; };
  for (std::uint64_t i = 0; i < pixels; ++i) {
    while (at < bytes.size() && (space(bytes[at]) || bytes[at] == '#')) {
      if (bytes[at] == '#') {
        while (at < bytes.size() && bytes[at] != '\n' && bytes[at] != '\r') ++at;
      } else {
        ++at;
      }
    }
    if (at >= bytes.size()) {
      fail("is truncated: its PGM header promises " + std::to_string(pixels) + " samples, the file holds " +
           std::to_string(i));
    }
    std::size_t end = at;
    while (end < bytes.size() && !space(bytes[end])) ++end;
    const std::string_view token = bytes.substr(at, end - at);
    std::uint64_t value = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || ptr != token.data() + token.size()) {
      fail("has a bad PGM sample at column " + std::to_string(i % h.width) + ", row " +
           std::to_string(i / h.width) + " (from the top): expected a number 0 to " +
           std::to_string(h.maxval) + ", got '" + std::string(token.substr(0, 20)) + "'");
    }
    if (value > h.maxval) above(value, i);
    out[i] = static_cast<std::uint8_t>(value);
    at = end;
  }
  return image;
}

// A PNG's chunks (length, type, data, CRC-32) walked before OpenCV decodes the file: libpng
// prints its own complaint about a truncated or damaged PNG on the C stderr, where the muting
// below does not reach, before agm's one-line error. Calls 'fail' for a chunk that runs past
// the end, fails its CRC, a first chunk that is not IHDR, or no IEND.
template <class Fail>
void checkPngChunks(const std::string& bytes, Fail&& fail) {
  constexpr std::uint64_t kMaxPngBytes = std::uint64_t{1} << 26;  // 8192 x 8192 grey, 410 m square at 5 cm.
  auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  auto typeOf = [&](std::size_t at) {
    std::string type = bytes.substr(at, 4);
    for (char& c : type) {
      if (!std::isalpha(static_cast<unsigned char>(c))) c = '?';
    }
    return type;
  };
  constexpr std::size_t kSignature = 8;
  std::size_t at = kSignature;
  for (int index = 1;; ++index) {
    const std::size_t left = bytes.size() - at;
    if (left < 12) {
      fail("is a truncated PNG: it ends " + std::to_string(left) + " bytes into chunk " + std::to_string(index) +
           " (a chunk takes at least 12) before the IEND chunk; expected a whole PNG file");
    }
    const std::uint32_t length = be32(at);
    const std::string type = typeOf(at + 4);
    if (length > left - 12) {
      fail("is a truncated PNG: chunk " + std::to_string(index) + " ('" + type + "') holds " + std::to_string(length) +
           " bytes, " + std::to_string(left - 12) + " remain; expected a whole PNG file");
    }
    if (crc32(std::string_view(bytes).substr(at + 4, 4 + length)) != be32(at + 8 + length)) {
      fail("is a damaged PNG: chunk " + std::to_string(index) + " ('" + type +
           "') does not match its CRC-32; expected a whole PNG file");
    }
    if (index == 1 && type != "IHDR") fail("is not a valid PNG: its first chunk is '" + type + "', expected 'IHDR'");
    if (index == 1 && length != 13) {
      fail("is not a valid PNG: its IHDR chunk holds " + std::to_string(length) + " bytes, expected 13");
    }
    if (index == 1) {
      // A PNG compresses a map of one colour a thousandfold: what it decodes to is refused
      // before it is decoded, so a small file cannot make agm allocate gigabytes (a PGM holds
      // its bytes). OpenCV decodes a palette to three channels, 16-bit samples to two bytes.
      const std::uint64_t width = be32(at + 8), height = be32(at + 12);
      const auto depth = static_cast<unsigned char>(bytes[at + 16]);
      const auto colour = static_cast<unsigned char>(bytes[at + 17]);
      const std::uint64_t channels = colour == 2 || colour == 3 ? 3 : colour == 4 ? 2 : colour == 6 ? 4 : 1;
      const std::uint64_t decoded = width * height * channels * (depth > 8 ? 2 : 1);
      if (width == 0 || height == 0) {
        fail("is a PNG of " + std::to_string(width) + " x " + std::to_string(height) +
             " pixels; expected a map image with pixels");
      }
      if (decoded > kMaxPngBytes) {
        fail("is a PNG of " + std::to_string(width) + " x " + std::to_string(height) + " pixels (" +
             std::to_string(decoded) + " bytes decoded), more than the 2^26 (67108864) bytes a PNG map may "
             "decode to; expected a smaller map image");
      }
    }
    if (type == "IEND") return;
    at += 12 + length;
  }
}

// The image's samples, and in 'maxval' the value of white (a PGM's maxval; 255 for a PNG).
cv::Mat readGreyImage(const std::string& yaml_path, const std::string& image_field,
                      const std::string& image_path, int& maxval) {
  std::error_code ec;
  // The field and the path as messages show them (a 10 MB name is not repeated whole).
  const std::string context = yaml_path + ": field 'image' ('" + shownValue(image_field) + "')";
  const std::string shown_path = shownValue(image_path, kShownPath);
  if (!fs::exists(image_path, ec)) {
    std::string message = context + ": image file '" + shown_path + "' does not exist";
    if (fs::path(image_field).is_absolute()) {
      message += " (nor does '" +
                 shownValue((fs::path(yaml_path).parent_path() / fs::path(image_field).filename()).string(), kShownPath) +
                 "' beside the YAML)";
    }
    throw Error(message);
  }
  // readText refuses a folder, a FIFO or a device by the image's path; the message says which
  // YAML and field named it.
  const std::string bytes = [&] {
    try {
      return readText(image_path, "image", detail::kMaxInputBytes);
    } catch (const Error& e) {
      throw Error(context + ": " + e.what());
    }
  }();
  auto fail = [&](const std::string& problem) { throw Error(context + ": '" + shown_path + "' " + problem); };
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    fail("is larger than 2 GiB; expected a map image OpenCV can decode");
  }
  if (bytes.empty()) fail("is empty; expected an 8-bit grey PGM or PNG image");
  maxval = 255;
  if (const std::optional<PgmHeader> pgm = checkPnmHeader(bytes, fail)) {
    maxval = static_cast<int>(pgm->maxval);
    return decodePgm(bytes, *pgm, fail);
  }
  // Only PGM and PNG are read: OpenCV would take JPEG, TIFF or WebP too, whose headers are not
  // checked here, so a small file of another kind could still claim gigapixels.
  if (bytes.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) != 0) {
    throw Error(context + ": cannot decode '" + shown_path + "'; expected an 8-bit grey PGM or PNG image");
  }
  checkPngChunks(bytes, fail);
  cv::Mat image;
  std::string decoder_reason;
  {
    // OpenCV reports an image it cannot decode on std::cerr and in its log, and libpng on the C
    // library's stderr; the Error below says it once, in agm's words, with libpng's reason.
    // All three are held while decoding (OpenCV's log level and both streams are process-wide,
    // so they are restored at once, even on an exception).
    StderrCapture captured;
    namespace logging = cv::utils::logging;
    std::ostringstream muted;
    struct Restore {
      std::streambuf* cerr;
      logging::LogLevel level;
      ~Restore() {
        std::cerr.rdbuf(cerr);
        logging::setLogLevel(level);
      }
    } restore{std::cerr.rdbuf(muted.rdbuf()), logging::setLogLevel(logging::LOG_LEVEL_ERROR)};
    try {
      const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8UC1,
                           const_cast<char*>(bytes.data()));
      image = cv::imdecode(buffer, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception&) {
      image = cv::Mat();
    }
    const std::string text = captured.release();
    // libpng's error goes into the Error when the image did not decode; anything else (its
    // warnings, another thread's output) is given back.
    if (image.empty()) decoder_reason = libpngReason(text);
    StderrCapture::replay(image.empty() ? withoutLibpngErrors(text) : text);
  }
  if (image.empty()) {
    throw Error(context + ": cannot decode '" + shown_path + "'" +
                (decoder_reason.empty() ? "" : " (libpng: " + decoder_reason + ")") +
                "; expected an 8-bit grey PGM or PNG image");
  }
  if (image.depth() != CV_8U || image.channels() != 1) {
    throw Error(context + ": '" + shown_path + "' has " + std::to_string(image.channels()) +
                " channel(s) of " + std::to_string(8 * image.elemSize1()) +
                " bit(s); expected an 8-bit grey (single-channel) PGM or PNG image");
  }
  return image;
}

// 'text' as a YAML double-quoted scalar: every character stands for itself except '"' and
// '\\', which are escaped, and control bytes, which are written as \xNN.
std::string yamlQuoted(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else if (byte < 0x20 || byte == 0x7F) {
      char code[5];
      std::snprintf(code, sizeof code, "\\x%02X", byte);
      quoted += code;
    } else {
      quoted += c;
    }
  }
  return quoted + "\"";
}

// Shortest text that reads back as exactly 'value'.

}  // namespace

Occupancy RosMap::classify(int col, int row_from_bottom) const {
  assert(col >= 0 && col < width() && row_from_bottom >= 0 && row_from_bottom < height());
  const int v = image.at<std::uint8_t>(height() - 1 - row_from_bottom, col);
  const double white = maxval;  // A sample's brightness is v / maxval (Netpbm).
  const double p = negate ? v / white : (white - v) / white;
  if (p > occupied_thresh) return Occupancy::Occupied;
  if (p < free_thresh) return Occupancy::Free;
  return Occupancy::Unknown;
}

RosMap readRosMap(const std::string& yaml_path) {
  const std::string text = readText(yaml_path, "map YAML", detail::kMaxTextInputBytes);
  // The world reader's YAML helper: messages "FILE:LINE:COL: field 'NAME': ...", and a key
  // given twice is refused (yaml-cpp would answer with the first). Keys map_server does not
  // read are ignored, as map_server ignores them.
  const agm::detail::YamlValue root = agm::detail::parseYaml(text, yaml_path);
  if (!root.isMap()) {
    root.expected("a YAML mapping with the fields image, resolution and origin");
  }
  agm::detail::YamlMap fields = root.map();

  RosMap map;
  map.yaml_path = yaml_path;

  const agm::detail::YamlValue resolution = fields.required("resolution");
  if (!resolution.present()) resolution.expected("metres per pixel, e.g. 0.05");
  map.resolution = resolution.number();
  if (!(map.resolution > 0.0)) resolution.expected("a positive number of metres per pixel");
  // A millimetre to 1000 km a pixel (GridConfig::kMaxResolution): 1e-300 or 1e300 were taken.
  if (!(map.resolution >= 0.001 && map.resolution <= GridConfig::kMaxResolution)) {
    resolution.expected("0.001 to 1e6 metres per pixel");
  }

  const agm::detail::YamlValue origin = fields.required("origin");
  if (!origin.present()) origin.expected("[x, y, yaw] in metres and radians");
  const std::vector<double> xyz = origin.numbers(3);  // [x, y, yaw]
  map.origin_x = xyz[0];
  map.origin_y = xyz[1];
  map.origin_yaw = xyz[2];
  for (int i = 0; i < 2; ++i) {
    if (!(std::abs(xyz[static_cast<std::size_t>(i)]) <= GridConfig::kMaxOrigin)) {
      origin.list()[static_cast<std::size_t>(i)].fail("expected a coordinate within 1e9 m of 0, got " +
                                                      shortestNumber(xyz[static_cast<std::size_t>(i)]));
    }
  }
  if (std::abs(map.origin_yaw) > 1e-9) {
    origin.list()[2].fail("expected a yaw of 0 (agm grids are axis-aligned), got " + shortestNumber(map.origin_yaw));
  }

  if (const auto negate = fields.optional("negate")) map.negate = negate->flag();
  const auto occupied = fields.optional("occupied_thresh");
  const auto free = fields.optional("free_thresh");
  if (occupied) map.occupied_thresh = occupied->number();
  if (free) map.free_thresh = free->number();
  // A threshold that was not given is blamed on the map itself.
  const agm::detail::YamlValue& occupied_at = occupied ? *occupied : root;
  const agm::detail::YamlValue& free_at = free ? *free : root;
  if (map.occupied_thresh < 0.0 || map.occupied_thresh > 1.0) occupied_at.expected("a probability in [0, 1]");
  if (map.free_thresh < 0.0 || map.free_thresh > 1.0) free_at.expected("a probability in [0, 1]");
  // Equal thresholds are allowed: they are what the Willow Garage map ships with (0.5 and 0.5),
  // and they simply leave no pixel unknown. Only free above occupied is contradictory.
  if (map.free_thresh > map.occupied_thresh) {
    free_at.expected("free_thresh <= occupied_thresh (" + shortestNumber(map.occupied_thresh) + ")");
  }
  if (const auto mode = fields.optional("mode")) {
    map.mode = mode->string();
    if (map.mode != "trinary" && map.mode != "scale" && map.mode != "raw") mode->expected("trinary, scale or raw");
  }

  const agm::detail::YamlValue image = fields.required("image");
  if (!image.present()) image.expected("the file name of a PGM or PNG image");
  const std::string image_field = image.string();
  map.image_path = resolveImagePath(yaml_path, image_field);
  map.image = readGreyImage(yaml_path, image_field, map.image_path, map.maxval);
  return map;
}

void writeRosMap(const RosMap& map, const std::string& out_base) {
  // A base of "" or "dir/" would write the hidden files ".pgm" and ".yaml".
  const std::string name = fs::path(out_base).filename().string();
  if (name.empty() || name == "." || name == "..") {
    throw Error("writeRosMap('" + out_base + "'): expected a base path that ends in a name (OUT/NAME, for NAME.pgm and NAME.yaml)");
  }
  if (map.image.empty() || map.image.type() != CV_8UC1) {
    throw Error("writeRosMap('" + out_base +
                "'): expected a non-empty 8-bit single-channel image in the map");
  }
  if (!(map.resolution > 0.0) || !std::isfinite(map.resolution)) {
    throw Error("writeRosMap('" + out_base + "'): expected a positive resolution, got " +
                shortestNumber(map.resolution));
  }
  const int width = map.width();
  const int height = map.height();

  // The PGM header, then the rows top to bottom, as in the picture.
  std::string pgm = "P5\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n";
  const std::size_t header = pgm.size();
  pgm.resize(header + static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  std::size_t at = header;
  for (int row = 0; row < height; ++row) {
    const int row_from_bottom = height - 1 - row;
    for (int col = 0; col < width; ++col) {
      pgm[at++] = static_cast<char>(mapSaverValue(map.classify(col, row_from_bottom)));
    }
  }

  const std::string pgm_path = out_base + ".pgm";
  // The thresholds are map_saver's, not the input's, because the pixels are now 0/205/254:
  // under e.g. Willow Garage's 0.5/0.5, 205 would read back as free.
  // Quoted, so that a name with '#', ': ', '*', '&', '[' or a leading space reads back as is.
  std::string yaml = "image: " + yamlQuoted(fs::path(pgm_path).filename().string()) + "\n";
  yaml += "resolution: " + shortestNumber(map.resolution) + "\n";
  yaml += "origin: [" + shortestNumber(map.origin_x) + ", " + shortestNumber(map.origin_y) + ", " +
          shortestNumber(map.origin_yaw) + "]\n";
  yaml += "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n";

  // Both or neither: a failure leaves the old pair, never a new image beside an old origin.
  AtomicFileSet files;
  files.write(pgm_path, pgm);
  files.write(out_base + ".yaml", yaml);
  files.commit();
}

}  // namespace agm::io
