#include "agm/io/format.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace agm::io {

std::string formatFixed(double value, int decimals) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::array<char, 512> text{};
  std::snprintf(text.data(), text.size(), "%.*f", decimals, value);
  return text.data();
}

std::string formatBytes(std::uint64_t bytes) {
  if (bytes < 1000) return std::to_string(bytes) + " B";
  const double b = static_cast<double>(bytes);
  // Below 999.95 kB the one-decimal figure rounds to less than 1000.0.
  if (b < 999.95e3) return formatFixed(b / 1e3, 1) + " kB";
  if (b < 999.995e6) return formatFixed(b / 1e6, 2) + " MB";
  return formatFixed(b / 1e9, 2) + " GB";
}

std::string formatSizeRatio(double baseline, double size) {
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!positive(baseline) || !positive(size)) return "-";
  if (size == baseline) return "same size";
  return size < baseline ? formatFixed(baseline / size, 1) + "x smaller" : formatFixed(size / baseline, 1) + "x larger";
}

}  // namespace agm::io
