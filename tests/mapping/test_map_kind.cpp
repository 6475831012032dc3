// MapKind's names and labels: the --tree names a user types and Table 1's row labels, written
// out here by hand, each kind's name parsing back to the kind, and the paper's k per tree.
#include "agm/mapping/map_kind.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace agm::mapping {
namespace {

TEST(MapKind, NamesAndLabelsAreTheCommandsAndTableOnes) {
  EXPECT_EQ(mapKindName(MapKind::Tree9), "9");
  EXPECT_EQ(mapKindName(MapKind::Tree4), "4");
  EXPECT_EQ(mapKindName(MapKind::Uniform), "uniform");
  EXPECT_EQ(mapKindLabel(MapKind::Tree9), "adaptive N=9");
  EXPECT_EQ(mapKindLabel(MapKind::Tree4), "quadtree N=4");
  EXPECT_EQ(mapKindLabel(MapKind::Uniform), "uniform grid");
  // Table 1's order: the flat grid, then the paper's tree, then the quadtree.
  EXPECT_EQ(kMapKinds[0], MapKind::Uniform);
  EXPECT_EQ(kMapKinds[1], MapKind::Tree9);
  EXPECT_EQ(kMapKinds[2], MapKind::Tree4);
}

TEST(MapKind, EveryNameParsesBackAndNothingElseDoes) {
  std::set<std::string> names;
  for (const MapKind kind : kMapKinds) {
    names.emplace(mapKindName(kind));
    EXPECT_EQ(parseMapKind(mapKindName(kind)), kind);
  }
  EXPECT_EQ(names.size(), kMapKinds.size());
  for (const char* other : {"", "16", "Uniform", "9 ", "adaptive N=9", "quadtree"}) {
    EXPECT_FALSE(parseMapKind(other).has_value()) << "'" << other << "'";
  }
  static_assert(parseMapKind("4") == MapKind::Tree4);
}

TEST(MapKind, SplitSideIsTheBranchingsSquareRoot) {
  EXPECT_EQ(splitSide(MapKind::Tree9) * splitSide(MapKind::Tree9), 9);
  EXPECT_EQ(splitSide(MapKind::Tree4) * splitSide(MapKind::Tree4), 4);
  EXPECT_EQ(splitSide(MapKind::Uniform), 3);  // The paper's rule for the flat grid too.
}

}  // namespace
}  // namespace agm::mapping
