#pragma once
// The three states a cell of an occupancy map can be in.

#include <cstdint>

namespace agm {

// Unknown: never observed, or observed but neither probably free nor probably occupied.
enum class Occupancy : std::uint8_t { Unknown = 0, Free = 1, Occupied = 2 };

[[nodiscard]] constexpr const char* toString(Occupancy occupancy) {
  switch (occupancy) {
    case Occupancy::Free: return "free";
    case Occupancy::Occupied: return "occupied";
    default: return "unknown";
  }
}

}  // namespace agm
