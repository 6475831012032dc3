#pragma once
// The one pi of agm, and the conversions between radians (what the library computes in) and
// degrees (what people read and type).

namespace agm {

inline constexpr double kPi = 3.14159265358979323846;

[[nodiscard]] constexpr double degrees(double radians) { return radians * (180.0 / kPi); }
[[nodiscard]] constexpr double radians(double degrees) { return degrees * (kPi / 180.0); }

}  // namespace agm
