#pragma once
// The exception agm throws for bad arguments and bad input. Its message always names the
// offending value (and, for files, the file, line and field) and what was expected.

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace agm {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// 'value' in the fewest digits that read back as exactly it (std::to_chars): "0.42", "1e+300",
// "nan", "-inf". For numbers in messages; std::to_string(double) prints six decimals, so
// 1e300 becomes 301 digits and 1e-30 becomes "0.000000".
[[nodiscard]] inline std::string shortestNumber(double value) {
  char buffer[32];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}
// The same for a float: a reading of 81.83f prints "81.83", not its double 81.83000183105469.
[[nodiscard]] inline std::string shortestNumber(float value) {
  char buffer[32];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// Whether all of 'text' is one finite number (as strtod reads it), put in 'value': the reading
// of an option or a field that shortestNumber's counterpart would print.
[[nodiscard]] inline bool parseFiniteNumber(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && std::isfinite(value);
}

// 'text' for a message that repeats it: as it is up to 'most' + 4 bytes, else its first 'most'
// and its length, so that a 10 MB token in a file does not make a 10 MB error line. Values are
// shown by 60 bytes; paths by kShownPath, as long as a path can be (PATH_MAX).
inline constexpr std::size_t kShownPath = 4096;
[[nodiscard]] inline std::string shownValue(std::string_view text, std::size_t most = 60) {
  if (text.size() <= most + 4) return std::string(text);
  return std::string(text.substr(0, most)) + "... (" + std::to_string(text.size()) + " bytes)";
}

// The first of the named 'fields' that 'accepts' refuses, as "NAME: expected EXPECTED, got
// VALUE"; empty when it takes them all (the options' checks: "...Problem(options)").
template <std::size_t K, class Accepts>
[[nodiscard]] std::string firstRefused(const std::pair<const char*, double> (&fields)[K], Accepts accepts,
                                       const char* expected) {
  for (const auto& [name, value] : fields) {
    if (!accepts(value)) return std::string(name) + ": expected " + expected + ", got " + shortestNumber(value);
  }
  return {};
}

}  // namespace agm
