#include "agm/sim/world.hpp"

namespace agm::sim {

const char* kindName(const Obstacle& obstacle) {
  switch (obstacle.index()) {
    case 0: return "wall";
    case 1: return "box";
    case 2: return "circle";
    default: return "polygon";
  }
}

}  // namespace agm::sim
