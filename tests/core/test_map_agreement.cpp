#include "agm/core/adaptive_grid.hpp"
#include "agm/core/map_agreement.hpp"

#include <gtest/gtest.h>

namespace agm {
namespace {

TEST(MapAgreement, CountsKnownCellsOfTheReferenceOnly) {
  GridConfig config;
  config.size = {1.0, 1.0};
  config.resolution = 0.1;
  UniformGrid flat(config);
  AdaptiveGrid<9> tree(config);
  EXPECT_DOUBLE_EQ(agreementWithMap(flat, tree), 1.0);  // Nothing known yet.
  for (std::int32_t x = 0; x < 4; ++x) {
    flat.set(CellKey{x, 0}, LogOdds::fromSteps(-2000));
    tree.set(CellKey{x, 0}, LogOdds::fromSteps(-2000));
  }
  tree.set(CellKey{5, 5}, LogOdds::fromSteps(3000));  // Unknown in the reference: not counted.
  EXPECT_DOUBLE_EQ(agreementWithMap(flat, tree), 1.0);
  tree.set(CellKey{3, 0}, LogOdds::fromSteps(3000));   // One of four known cells disagrees.
  EXPECT_DOUBLE_EQ(agreementWithMap(flat, tree), 0.75);
}

}  // namespace
}  // namespace agm
