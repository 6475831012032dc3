// Property test: the tree against a brute-force flat grid fed the same random updates.
#include "agm/core/adaptive_grid.hpp"
#include "agm/core/uniform_grid.hpp"
#include "tree_checks.hpp"

#include <gtest/gtest.h>

#include <random>

namespace agm {
namespace {

GridConfig smallConfig() {
  GridConfig config;
  config.origin = {-1.3, 0.4};
  config.size = {2.7, 2.5};  // 27 x 25 cells of 0.1 m: trees of depth 3 (N = 9) and 5 (N = 4).
  config.resolution = 0.1;
  return config;
}

// One random update sequence. Updates cluster in small squares so that leaves clamp, merge
// and split again, and include sets to arbitrary values (some unknown).
template <class Apply>
void randomSequence(std::mt19937& rng, const UniformGrid& reference, Apply&& apply) {
  std::uniform_int_distribution<int> count(1, 120);
  std::uniform_int_distribution<int> kind(0, 9);
  std::uniform_int_distribution<int> steps(-3000, 3000);
  std::uniform_int_distribution<int> span(1, 9);
  const int updates = count(rng);
  for (int u = 0; u < updates; ++u) {
    const int w = span(rng);
    std::uniform_int_distribution<int> x0(0, reference.width() - 1), y0(0, reference.height() - 1);
    const int cx = x0(rng), cy = y0(rng);
    const int k = kind(rng);
    for (int dy = 0; dy < w; ++dy) {
      for (int dx = 0; dx < w; ++dx) {
        const CellKey key{std::min(cx + dx, reference.width() - 1),
                          std::min(cy + dy, reference.height() - 1)};
        if (k < 4) {
          apply(key, LogOddsDelta::fromProbability(0.4), std::nullopt);
        } else if (k < 7) {
          apply(key, LogOddsDelta::fromProbability(0.7), std::nullopt);
        } else if (k < 9) {
          apply(key, LogOddsDelta{steps(rng)}, std::nullopt);
        } else {
          const int s = steps(rng);
          apply(key, LogOddsDelta{}, s % 5 == 0 ? LogOdds::unknown() : LogOdds::fromSteps(s));
        }
      }
    }
  }
}

TEST(GridProperties, TreesAgreeWithFlatGridOnRandomSequences) {
  std::mt19937 rng(20261213);
  int merged_sequences = 0;
  for (int sequence = 0; sequence < 1500; ++sequence) {
    const GridConfig config = smallConfig();
    UniformGrid flat(config);
    AdaptiveGrid<9> tree9(config);
    AdaptiveGrid<4> tree4(config);
    randomSequence(rng, flat, [&](CellKey key, LogOddsDelta delta, std::optional<LogOdds> value) {
      if (value) {
        const bool changed = flat.set(key, *value);
        ASSERT_EQ(tree9.set(key, *value), changed);
        ASSERT_EQ(tree4.set(key, *value), changed);
      } else {
        const bool changed = flat.update(key, delta);
        ASSERT_EQ(tree9.update(key, delta), changed);
        ASSERT_EQ(tree4.update(key, delta), changed);
      }
    });
    auto accessor9 = tree9.accessor();
    flat.forEachCell([&](CellKey key, LogOdds value) {
      ASSERT_EQ(tree9.logOdds(key), value) << "N=9 cell " << key.x << "," << key.y;
      ASSERT_EQ(tree4.logOdds(key), value) << "N=4 cell " << key.x << "," << key.y;
      ASSERT_EQ(accessor9.logOdds(key), value);
      ASSERT_EQ(tree9.occupancy(key), flat.occupancy(key));
      ASSERT_EQ(tree4.occupancy(key), flat.occupancy(key));
    });
    ASSERT_TRUE(test::isFullyMerged(tree9)) << "sequence " << sequence;
    ASSERT_TRUE(test::isFullyMerged(tree4)) << "sequence " << sequence;
    merged_sequences += tree9.freeBlocks() > 0 ? 1 : 0;
  }
  // The sequences really exercised merging, not only splitting.
  EXPECT_GT(merged_sequences, 100);
}

TEST(GridProperties, SixteenWayTreeAgreesToo) {
  std::mt19937 rng(99);
  for (int sequence = 0; sequence < 300; ++sequence) {
    const GridConfig config = smallConfig();
    UniformGrid flat(config);
    AdaptiveGrid<16> tree(config);
    randomSequence(rng, flat, [&](CellKey key, LogOddsDelta delta, std::optional<LogOdds> value) {
      if (value) {
        flat.set(key, *value);
        tree.set(key, *value);
      } else {
        flat.update(key, delta);
        tree.update(key, delta);
      }
    });
    flat.forEachCell([&](CellKey key, LogOdds value) { ASSERT_EQ(tree.logOdds(key), value); });
    ASSERT_TRUE(test::isFullyMerged(tree));
  }
}

TEST(GridProperties, GrowthKeepsEveryStoredValue) {
  std::mt19937 rng(5);
  for (int sequence = 0; sequence < 200; ++sequence) {
    const GridConfig config = smallConfig();
    UniformGrid flat(config);
    AdaptiveGrid<9> tree9(config);
    AdaptiveGrid<4> tree4(config);
    randomSequence(rng, flat, [&](CellKey key, LogOddsDelta delta, std::optional<LogOdds> value) {
      if (value) {
        flat.set(key, *value);
        tree9.set(key, *value);
        tree4.set(key, *value);
      } else {
        flat.update(key, delta);
        tree9.update(key, delta);
        tree4.update(key, delta);
      }
    });
    // A far point in a random direction grows the root several times.
    std::uniform_real_distribution<double> far(-40.0, 40.0);
    const Eigen::Vector2d point(far(rng), far(rng));
    const int depth9 = tree9.depth();
    tree9.update(point, LogOddsDelta::fromProbability(0.7));
    tree4.update(point, LogOddsDelta::fromProbability(0.7));
    EXPECT_GE(tree9.depth(), depth9);
    EXPECT_EQ(tree9.occupancy(point), Occupancy::Occupied);
    EXPECT_EQ(tree4.occupancy(point), Occupancy::Occupied);
    const CellKey far_key = tree9.lattice().keyAt(point);
    flat.forEachCell([&](CellKey key, LogOdds value) {
      if (key == far_key) return;
      ASSERT_EQ(tree9.logOdds(key), value);
      ASSERT_EQ(tree4.logOdds(key), value);
    });
    ASSERT_TRUE(test::isFullyMerged(tree9));
    ASSERT_TRUE(test::isFullyMerged(tree4));
  }
}

}  // namespace
}  // namespace agm
