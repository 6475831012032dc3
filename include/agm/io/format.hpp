#pragma once
// How agm writes numbers for people: the one place that turns bytes, ratios and measurements
// into text, so the terminal, the pictures' captions, the tables and the README agree.
//
// Bytes use SI prefixes: 1 kB = 1000 B, 1 MB = 10^6 B, 1 GB = 10^9 B (the paper's "3.6 M"
// reads the same way). JSON files carry plain byte counts, never formatted text.

#include <cstdint>
#include <string>

namespace agm::io {

// 'bytes' with an SI prefix: "772 B", "268.3 kB", "4.00 MB", "1.25 GB". The unit is the
// largest one in which the rounded figure stays below 1000, so 999,999 B is "1.00 MB", never
// "1000.0 kB".
[[nodiscard]] std::string formatBytes(std::uint64_t bytes);

// 'value' with exactly 'decimals' digits after the point ("%.*f"); "nan", "inf" and "-inf"
// for values that are not finite. 'decimals' must be in [0, 17].
[[nodiscard]] std::string formatFixed(double value, int decimals);

// Numbers quoted in messages: agm::shortestNumber (agm/core/error.hpp), the one shortest
// round-trip formatter, which every layer can reach.

// How 'size' compares with 'baseline', one decimal: "14.9x smaller" when size < baseline
// (baseline / size), "3.0x larger" when size > baseline (size / baseline), and "same size"
// when they are equal. "-" when either is not a positive finite number.
[[nodiscard]] std::string formatSizeRatio(double baseline, double size);

}  // namespace agm::io
