#include "agm/core/cell_code.hpp"

#include <gtest/gtest.h>

#include <random>

namespace agm {
namespace {

TEST(CellCode, PaperExampleChildrenOf152) {
  const auto code = CellCode<9>::fromString("152");
  EXPECT_EQ(code.depth(), 3);
  EXPECT_EQ(code.digit(1), 1);
  EXPECT_EQ(code.digit(2), 5);
  EXPECT_EQ(code.digit(3), 2);
  for (int i = 0; i < 9; ++i) {
    const auto child = code.child(i);
    EXPECT_EQ(child.toString(), "152" + std::to_string(i));
    EXPECT_EQ(child.parent(), code);
  }
}

TEST(CellCode, NumbersChildrenLeftToRightBottomRowFirst) {
  // Digit 3*row + col: 0 1 2 along the bottom, 6 7 8 along the top.
  const double a = 9.0, b = 9.0;
  EXPECT_TRUE(CellCode<9>::fromString("0").centre(a, b).isApprox(Eigen::Vector2d(1.5, 1.5)));
  EXPECT_TRUE(CellCode<9>::fromString("2").centre(a, b).isApprox(Eigen::Vector2d(7.5, 1.5)));
  EXPECT_TRUE(CellCode<9>::fromString("6").centre(a, b).isApprox(Eigen::Vector2d(1.5, 7.5)));
  EXPECT_TRUE(CellCode<9>::fromString("4").centre(a, b).isApprox(Eigen::Vector2d(4.5, 4.5)));
}

TEST(CellCode, EquationOneForAllDepthTwoCells) {
  // Hand computation: the depth-2 cell (X1, X2) spans column 3*col(X1) + col(X2) of 9, so its
  // centre is a * (column + 1/2) / 9, and likewise for rows with b.
  const double a = 50.0, b = 30.0;
  for (int x1 = 0; x1 < 9; ++x1) {
    for (int x2 = 0; x2 < 9; ++x2) {
      const auto code = CellCode<9>().child(x1).child(x2);
      const int column = 3 * (x1 % 3) + x2 % 3;
      const int row = 3 * (x1 / 3) + x2 / 3;
      const Eigen::Vector2d expected(a * (column + 0.5) / 9.0, b * (row + 0.5) / 9.0);
      EXPECT_NEAR(code.centre(a, b).x(), expected.x(), 1e-12) << code.toString();
      EXPECT_NEAR(code.centre(a, b).y(), expected.y(), 1e-12) << code.toString();
    }
  }
}

TEST(CellCode, PaperLambdaValues) {
  // Equation (1) term by term for 152 in a 27 x 27 map: lambda = (0, 1, 1), phi = (-1, 0, -1).
  const double x = 27.0 * (0.5 + 0.0 / 3 + 1.0 / 9 + 1.0 / 27);
  const double y = 27.0 * (0.5 - 1.0 / 3 + 0.0 / 9 - 1.0 / 27);
  const Eigen::Vector2d centre = CellCode<9>::fromString("152").centre(27.0, 27.0);
  EXPECT_DOUBLE_EQ(centre.x(), x);
  EXPECT_DOUBLE_EQ(centre.y(), y);
}

template <class Code>
class CellCodeTyped : public ::testing::Test {};
using Codes = ::testing::Types<CellCode<4>, CellCode<9>, CellCode<16>>;
TYPED_TEST_SUITE(CellCodeTyped, Codes);

TYPED_TEST(CellCodeTyped, PointToCodeToCentreRoundTrip) {
  using Code = TypeParam;
  constexpr int k = Code::kSide;
  const int depth = 4;
  const double a = 12.0, b = 7.0;
  const double cells = static_cast<double>(power(k, depth));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const double px = u(rng) * a, py = u(rng) * b;
    const CellKey local{static_cast<std::int32_t>(px / a * cells),
                        static_cast<std::int32_t>(py / b * cells)};
    const Code code = Code::fromLocalKey(local, depth, depth);
    EXPECT_EQ(code.localKey(), local);
    const Eigen::Vector2d centre = code.centre(a, b);
    // The centre is the middle of the cell that holds the point.
    EXPECT_LE(std::abs(centre.x() - px), a / cells / 2 + 1e-9);
    EXPECT_LE(std::abs(centre.y() - py), b / cells / 2 + 1e-9);
    EXPECT_EQ(Code::fromString(code.toString()), code);
    // Prefixes are the codes of the ancestors.
    EXPECT_EQ(Code::fromLocalKey(local, depth, 2), code.parent().parent());
  }
}

TYPED_TEST(CellCodeTyped, RejectsBadDigitsAndDepth) {
  using Code = TypeParam;
  EXPECT_THROW((void)Code().child(Code::kSide * Code::kSide), Error);
  EXPECT_THROW((void)Code().child(-1), Error);
  EXPECT_THROW((void)Code::fromString("1x"), Error);
  Code deep;
  for (int i = 0; i < Code::kMaxDepth; ++i) deep = deep.child(1);
  EXPECT_THROW((void)deep.child(0), Error);
}

TEST(CellCode, MessagesNameTheValue) {
  try {
    (void)CellCode<9>::fromString("19");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'19'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace agm
