#include "agm/sensor/cast_ray.hpp"

#include <gtest/gtest.h>

#include <random>

namespace agm {
namespace {

template <class Map>
void buildWallAt(Map& map, double x) {
  for (double y = 0.05; y < 2.0; y += 0.1) map.set(map.lattice().keyAt({x, y}), LogOdds::fromSteps(3000));
}

TEST(CastRay, FindsTheFirstOccupiedCellOnBothMaps) {
  GridConfig config;
  config.size = {8.1, 8.1};
  config.resolution = 0.1;
  AdaptiveGrid<9> tree(config);
  UniformGrid flat(config);
  for (std::int32_t y = 0; y < 81; ++y)
    for (std::int32_t x = 0; x < 81; ++x) {
      tree.set(CellKey{x, y}, LogOdds::fromSteps(-2000));
      flat.set(CellKey{x, y}, LogOdds::fromSteps(-2000));
    }
  buildWallAt(tree, 6.05);
  buildWallAt(flat, 6.05);
  for (const auto* hit_name : {"tree", "flat"}) {
    const auto hit = std::string(hit_name) == "tree"
                         ? castRay(tree, Eigen::Vector2d(0.55, 1.05), Eigen::Vector2d(1.0, 0.0), 8.0)
                         : castRay(flat, Eigen::Vector2d(0.55, 1.05), Eigen::Vector2d(1.0, 0.0), 8.0);
    ASSERT_TRUE(hit) << hit_name;
    EXPECT_EQ(hit->key, (CellKey{60, 10})) << hit_name;
    EXPECT_NEAR(hit->distance, 6.0 - 0.55, 1e-9) << hit_name;  // Enters the cell at x = 6.0.
  }
  EXPECT_FALSE(castRay(tree, Eigen::Vector2d(0.55, 1.05), Eigen::Vector2d(1.0, 0.0), 5.0));
  EXPECT_FALSE(castRay(tree, Eigen::Vector2d(0.55, 5.05), Eigen::Vector2d(1.0, 0.0), 8.0));
  // Zero direction: no ray.
  EXPECT_FALSE(castRay(tree, Eigen::Vector2d(0.55, 1.05), Eigen::Vector2d(0.0, 0.0), 8.0));
}

TEST(CastRay, TreeAndFlatGridAgreeOnRandomRays) {
  GridConfig config;
  config.size = {8.1, 8.1};
  config.resolution = 0.1;
  AdaptiveGrid<9> tree(config);
  UniformGrid flat(config);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> cell(0, 80), kind(0, 9);
  for (std::int32_t y = 0; y < 81; ++y)
    for (std::int32_t x = 0; x < 81; ++x) {
      if (x > 30 && y > 30) continue;  // Leave an unknown quarter.
      // Free cells of seven values, so free squares stay inner nodes that castRay passes by
      // their summaries, not leaves.
      const LogOdds value = LogOdds::fromSteps(kind(rng) == 0 ? 3000 : -2000 - 100 * (kind(rng) % 7));
      if (kind(rng) < 8 && (x / 9 + y / 9) % 3 != 0) continue;
      tree.set(CellKey{x, y}, value);
      flat.set(CellKey{x, y}, value);
    }
  std::uniform_real_distribution<double> coord(-1.0, 9.0), angle(-3.2, 3.2);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d origin(coord(rng), coord(rng));
    const double a = angle(rng);
    const Eigen::Vector2d direction(std::cos(a), std::sin(a));
    for (bool unknown_blocks : {false, true}) {
      const auto t = castRay(tree, origin, direction, 6.0, CastOptions{unknown_blocks});
      const auto f = castRay(flat, origin, direction, 6.0, CastOptions{unknown_blocks});
      ASSERT_EQ(t.has_value(), f.has_value()) << i;
      if (t) {
        EXPECT_EQ(t->key, f->key);
        EXPECT_DOUBLE_EQ(t->distance, f->distance);
      }
    }
  }
}

}  // namespace
}  // namespace agm
