#pragma once
// The paper's cell numbering: a cell at depth n has the code X1 X2 ... Xn, one digit per
// level, each digit naming a child of its parent. For N = 9 (k = 3), digit = 3 * row + col,
// row 0 at the minimum y and col 0 at the minimum x: 0 1 2 is the bottom row, 6 7 8 the top.
// The same rule, digit = k * row + col, gives N = 4 (a quadtree) and N = 16.

#include "agm/core/branching.hpp"
#include "agm/core/cell_key.hpp"
#include "agm/core/error.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <string>

namespace agm {

template <int N>
class CellCode {
 public:
  static constexpr int kSide = sideOfBranching(N);
  static_assert(kSide >= 2, "CellCode<N>: N must be a square k * k with k >= 2");
  static constexpr int kMaxDepth = maxDepthForSide(kSide);

  // The root cell (depth 0, no digits).
  constexpr CellCode() = default;

  // Parses the paper's notation, e.g. "152". Digits above 9 (N = 16) are written a..f.
  [[nodiscard]] static CellCode fromString(const std::string& digits) {
    CellCode code;
    for (char c : digits) {
      int digit = -1;
      if (c >= '0' && c <= '9') digit = c - '0';
      if (c >= 'a' && c <= 'z') digit = 10 + (c - 'a');
      if (digit < 0 || digit >= N) {
        throw Error("CellCode<" + std::to_string(N) + ">: '" + digits +
                    "' is not a code: expected digits 0.." + std::to_string(N - 1));
      }
      code = code.child(digit);
    }
    return code;
  }

  // The code of the cell at 'depth' that holds the finest-level cell 'local'. 'local' is
  // counted from the root's minimum corner in cells of the finest level 'finest_depth'.
  [[nodiscard]] static CellCode fromLocalKey(CellKey local, int finest_depth, int depth) {
    CellCode code;
    for (int level = 1; level <= depth; ++level) {
      const auto cells = power(kSide, finest_depth - level);
      const int col = static_cast<int>((local.x / cells) % kSide);
      const int row = static_cast<int>((local.y / cells) % kSide);
      code = code.child(row * kSide + col);
    }
    return code;
  }

  [[nodiscard]] constexpr int depth() const { return depth_; }
  [[nodiscard]] constexpr bool isRoot() const { return depth_ == 0; }
  // The whole code as one base-N number (X1 is the most significant digit).
  [[nodiscard]] constexpr std::uint64_t value() const { return value_; }

  // Digit X_i of the paper, 'i' in [1, depth()].
  [[nodiscard]] constexpr int digit(int i) const {
    return static_cast<int>((value_ / static_cast<std::uint64_t>(power(N, depth_ - i))) % N);
  }

  // Child 'i' in [0, N). Throws when the code would pass kMaxDepth.
  [[nodiscard]] CellCode child(int i) const {
    if (i < 0 || i >= N) {
      throw Error("CellCode<" + std::to_string(N) + ">::child: index " + std::to_string(i) +
                  " is outside [0, " + std::to_string(N - 1) + "]");
    }
    if (depth_ >= kMaxDepth) {
      throw Error("CellCode<" + std::to_string(N) + ">::child: depth " +
                  std::to_string(depth_ + 1) + " is past the limit " + std::to_string(kMaxDepth));
    }
    return CellCode(value_ * N + static_cast<std::uint64_t>(i), depth_ + 1);
  }

  // The parent; the root is its own parent.
  [[nodiscard]] constexpr CellCode parent() const {
    return depth_ == 0 ? *this : CellCode(value_ / N, depth_ - 1);
  }

  // The minimum corner of this cell in cells of its own depth, from the root's corner.
  [[nodiscard]] constexpr CellKey localKey() const {
    CellKey key;
    for (int i = 1; i <= depth_; ++i) {
      key.x = key.x * kSide + digit(i) % kSide;
      key.y = key.y * kSide + digit(i) / kSide;
    }
    return key;
  }

  // The paper's equation (1), generalised from k = 3 to any k: the centre of this cell in
  // an a x b map whose minimum corner is (0, 0) is
  //   x = a (1/2 + sum_i lambda_i / k^i),  y = b (1/2 + sum_i phi_i / k^i),
  // where lambda_i = col_i - (k - 1) / 2 and phi_i = row_i - (k - 1) / 2. For k = 3 these are
  // the paper's -1, 0, 1; for k = 2 they are -1/2 and 1/2.
  [[nodiscard]] Eigen::Vector2d centre(double a, double b) const {
    double x = 0.5, y = 0.5, scale = 1.0;
    const double middle = (kSide - 1) / 2.0;
    for (int i = 1; i <= depth_; ++i) {
      scale /= kSide;
      x += scale * (digit(i) % kSide - middle);
      y += scale * (digit(i) / kSide - middle);
    }
    return {a * x, b * y};
  }

  // The paper's notation, e.g. "152"; the root is "" (empty).
  [[nodiscard]] std::string toString() const {
    std::string text;
    for (int i = 1; i <= depth_; ++i) {
      const int d = digit(i);
      text += static_cast<char>(d < 10 ? '0' + d : 'a' + (d - 10));
    }
    return text;
  }

  constexpr bool operator==(const CellCode& o) const {
    return value_ == o.value_ && depth_ == o.depth_;
  }
  constexpr bool operator!=(const CellCode& o) const { return !(*this == o); }

 private:
  constexpr CellCode(std::uint64_t value, int depth) : value_(value), depth_(depth) {}

  std::uint64_t value_ = 0;
  int depth_ = 0;
};

}  // namespace agm
