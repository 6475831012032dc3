#pragma once
// What a query or a traversal tells about one leaf of a map.

#include "agm/core/cell_code.hpp"
#include "agm/core/cell_key.hpp"
#include "agm/core/log_odds.hpp"
#include "agm/core/occupancy.hpp"

#include <Eigen/Geometry>

#include <cstdint>

namespace agm {

template <int N>
struct LeafInfo {
  CellCode<N> code;             // The paper's code X1..Xn of the leaf; depth() is n.
  CellKey min_key;              // Its minimum finest cell.
  std::int64_t cells = 1;       // Its side in finest cells (k^(tree depth - n)).
  LogOdds value;                // Shared by every finest cell inside it.
  Occupancy occupancy = Occupancy::Unknown;
  Eigen::AlignedBox2d bounds;   // Its square, metres.

  [[nodiscard]] int depth() const { return code.depth(); }
  [[nodiscard]] bool containsKey(CellKey key) const {
    return key.x >= min_key.x && key.y >= min_key.y && key.x - min_key.x < cells &&
           key.y - min_key.y < cells;
  }
};

}  // namespace agm
