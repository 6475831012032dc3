#pragma once
// AdaptiveGrid<N>: the paper's multiway-tree occupancy map (N = 9), or a quadtree (N = 4), or
// any N = k * k. A leaf covers a square of k^m x k^m finest cells that all hold the same
// value; a leaf is split (children inherit its value) only when an update would give one of
// its finest cells a different value, and a block of N equal leaves merges back into its
// parent at once, so the tree is always fully merged. Cells stop splitting at the finest
// resolution, which the paper sets to half the robot's size (GridConfig::robot_size).

#include "agm/core/block_arena.hpp"
#include "agm/core/branching.hpp"
#include "agm/core/cell_code.hpp"
#include "agm/core/cell_key.hpp"
#include "agm/core/error.hpp"
#include "agm/core/grid_config.hpp"
#include "agm/core/lattice.hpp"
#include "agm/core/leaf_info.hpp"
#include "agm/core/log_odds.hpp"
#include "agm/core/node.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

namespace agm {

template <int N>
class AdaptiveGridAccessor;

template <int N>
class AdaptiveGrid {
 public:
  static constexpr int kBranching = N;
  static constexpr int kSide = sideOfBranching(N);
  static_assert(kSide >= 2, "AdaptiveGrid<N>: N must be a square k * k with k >= 2");
  static constexpr int kMaxDepth = maxDepthForSide(kSide);
  using Accessor = AdaptiveGridAccessor<N>;

  // Throws agm::Error naming the field when 'config' is invalid or needs more than the depth
  // limit. The root is the smallest square of side resolution * k^depth covering a x b.
  explicit AdaptiveGrid(const GridConfig& config)
      : config_(config), arena_(1) {
    config_.validate();
    config_.resolution = config_.resolvedResolution(kSide);
    lattice_ = Lattice(config_.origin, config_.resolution);
    rules_ = OccupancyRules(config_.occupancy);
    max_depth_ = config_.max_depth > 0 ? std::min(config_.max_depth, kMaxDepth) : kMaxDepth;
    arena_ = BlockArena<N>(config_.max_nodes <= 1 ? 0 : (config_.max_nodes - 1) / N);
    const double side = std::max(config_.size.x(), config_.size.y());
    depth_ = 0;
    while (config_.resolution * static_cast<double>(power(kSide, depth_)) < side * (1.0 - 1e-12)) {
      if (++depth_ > max_depth_) {
        throw Error("GridConfig: a " + std::to_string(side) + " m map at resolution " +
                    std::to_string(config_.resolution) + " m needs depth " +
                    std::to_string(depth_) + ", past the limit " + std::to_string(max_depth_));
      }
    }
  }

  // ---- Geometry -------------------------------------------------------------------------
  [[nodiscard]] const GridConfig& config() const { return config_; }
  [[nodiscard]] const Lattice& lattice() const { return lattice_; }
  [[nodiscard]] const OccupancyRules& rules() const { return rules_; }
  [[nodiscard]] double resolution() const { return config_.resolution; }
  // Levels below the root; the finest cells are at this depth.
  [[nodiscard]] int depth() const { return depth_; }
  [[nodiscard]] int maxDepth() const { return max_depth_; }
  // The root's minimum finest cell, and its side in finest cells (k^depth).
  [[nodiscard]] CellKey rootMinKey() const { return root_min_; }
  [[nodiscard]] std::int64_t rootCells() const { return power(kSide, depth_); }
  [[nodiscard]] Eigen::AlignedBox2d bounds() const { return lattice_.boxOf(root_min_, rootCells()); }

  [[nodiscard]] bool contains(CellKey key) const {
    const std::int64_t cells = rootCells();
    return key.x >= root_min_.x && key.y >= root_min_.y &&
           std::int64_t{key.x} - root_min_.x < cells && std::int64_t{key.y} - root_min_.y < cells;
  }
  [[nodiscard]] bool contains(const Eigen::Vector2d& point) const {
    const auto key = lattice_.tryKeyAt(point);
    return key && contains(*key);
  }

  // The leaf code of the finest cell 'key'. Precondition: contains(key).
  [[nodiscard]] CellCode<N> codeOf(CellKey key) const {
    return CellCode<N>::fromLocalKey(local(key), depth_, depth_);
  }

  // ---- Updates --------------------------------------------------------------------------
  // Grows the root (by k per step; for odd k the old root becomes the centre child, digit
  // (N - 1) / 2) until it holds 'key'. Returns false, changing nothing, when growth is off or
  // would pass the depth limit.
  bool tryGrowToContain(CellKey key) {
    if (contains(key)) return true;
    if (!config_.allow_growth) return false;
    int steps = 0;
    for (CellKey min = root_min_; ; ++steps) {
      const std::int64_t cells = power(kSide, depth_ + steps);
      if (key.x >= min.x && key.y >= min.y && key.x - std::int64_t{min.x} < cells &&
          key.y - std::int64_t{min.y} < cells) {
        break;
      }
      if (depth_ + steps + 1 > max_depth_) return false;
      const auto next = grownMin(min, cells, key);
      if (!next) return false;
      min = *next;
    }
    for (int i = 0; i < steps; ++i) growOnce(key);
    return true;
  }

  // Adds 'delta' to the finest cell holding 'point', clamped. Returns whether a value changed.
  // Throws agm::Error (changing nothing) for a non-finite point, or one outside the map when
  // growth is off or would pass the depth limit.
  bool update(const Eigen::Vector2d& point, LogOddsDelta delta) {
    return update(lattice_.keyAt(point), delta);
  }
  bool update(CellKey key, LogOddsDelta delta) {
    requireInside(key);
    return modify(key, [&](LogOdds old) { return rules_.apply(old, delta); });
  }
  // Sets the finest cell 'key' to 'value' (e.g. when importing a map). Same errors as update.
  bool set(CellKey key, LogOdds value) {
    requireInside(key);
    return modify(key, [&](LogOdds) { return value; });
  }

  // Removes everything; the map keeps its config and its current extent.
  void clear() {
    arena_.clear();
    root_ = Node();
  }

  // ---- Queries ------------------------------------------------------------------------
  // Unknown outside the map.
  [[nodiscard]] LogOdds logOdds(CellKey key) const {
    return contains(key) ? nodeAt(findLeafSlot(key)).value() : LogOdds::unknown();
  }
  [[nodiscard]] LogOdds logOdds(const Eigen::Vector2d& point) const {
    const auto key = lattice_.tryKeyAt(point);
    return key ? logOdds(*key) : LogOdds::unknown();
  }
  template <class Where>
  [[nodiscard]] double probability(const Where& where) const { return logOdds(where).probability(); }
  template <class Where>
  [[nodiscard]] Occupancy occupancy(const Where& where) const { return rules_.classify(logOdds(where)); }

  // The leaf holding 'key' (or 'point'); nullopt outside the map.
  [[nodiscard]] std::optional<LeafInfo<N>> leafAt(CellKey key) const {
    if (!contains(key)) return std::nullopt;
    const CellKey l = local(key);
    CellCode<N> code;
    std::uint32_t slot = kRootSlot;
    std::int64_t cells = rootCells();
    for (int level = 1; nodeAt(slot).isInner(); ++level) {
      cells /= kSide;
      const int digit = static_cast<int>((l.y / cells) % kSide * kSide + (l.x / cells) % kSide);
      code = code.child(digit);
      slot = nodeAt(slot).block() * static_cast<std::uint32_t>(N) + static_cast<std::uint32_t>(digit);
    }
    const CellKey min{static_cast<std::int32_t>(root_min_.x + l.x / cells * cells),
                      static_cast<std::int32_t>(root_min_.y + l.y / cells * cells)};
    return makeLeaf(code, min, cells, nodeAt(slot).value());
  }
  [[nodiscard]] std::optional<LeafInfo<N>> leafAt(const Eigen::Vector2d& point) const {
    const auto key = lattice_.tryKeyAt(point);
    return key ? leafAt(*key) : std::nullopt;
  }

  // Calls visitor(const LeafInfo<N>&) for every leaf, depth first, children in digit order.
  template <class Visitor>
  void forEachLeaf(Visitor&& visitor) const {
    visitLeaves(root_, CellCode<N>(), root_min_, rootCells(), nullptr, visitor);
  }
  // As forEachLeaf, but only leaves whose square overlaps 'box' (metres); subtrees outside it
  // are skipped whole.
  template <class Visitor>
  void forEachLeafIn(const Eigen::AlignedBox2d& box, Visitor&& visitor) const {
    visitLeaves(root_, CellCode<N>(), root_min_, rootCells(), &box, visitor);
  }

  // Whether any finest cell of kind 'occupancy' lies in 'box' (metres), answered from the
  // inner nodes' summaries: subtrees that hold none are skipped whole, and a subtree inside
  // 'box' that holds some answers at once. Unobserved area counts as Unknown.
  [[nodiscard]] bool anyIn(const Eigen::AlignedBox2d& box, Occupancy occupancy) const {
    return anyIn(root_, root_min_, rootCells(), box, Summary::of(occupancy));
  }

  // How many times a leaf was split into N children, and N leaves merged into one, since the
  // map was made (for statistics: InsertStats reports the change per scan).
  [[nodiscard]] std::uint64_t splitCount() const { return splits_; }
  [[nodiscard]] std::uint64_t mergeCount() const { return merges_; }

  [[nodiscard]] std::size_t innerCount() const { return arena_.blocksInUse(); }
  [[nodiscard]] std::size_t nodeCount() const { return 1 + N * arena_.blocksInUse(); }
  [[nodiscard]] std::size_t leafCount() const { return nodeCount() - innerCount(); }
  [[nodiscard]] std::size_t freeBlocks() const { return arena_.freeBlocks(); }
  // The true bytes of the map: the object itself plus its arena's heap capacity.
  [[nodiscard]] std::size_t memoryBytes() const { return sizeof(*this) + arena_.heapBytes(); }

  // Rewrites the arena in depth-first order with no free blocks and no spare capacity:
  // queries get cache locality and memoryBytes() drops to the tree's true size.
  void compact() {
    BlockArena<N> fresh(maxBlocksFor(config_.max_nodes));
    fresh.reserveBlocks(arena_.blocksInUse());
    root_ = copyInto(fresh, root_);
    arena_.swap(fresh);
  }

  [[nodiscard]] Accessor accessor() const { return Accessor(*this); }

  // ---- Serialisation support -------------------------------------------------------------
  // Calls visitor(bool inner, LogOdds value) for every node in depth-first pre-order, children
  // in digit order ('value' is unknown for inner nodes).
  template <class Visitor>
  void visitPreorder(Visitor&& visitor) const { preorder(root_, visitor); }

  // Rebuilds a tree from a pre-order stream: source() returns std::pair<bool inner, LogOdds>
  // for the next node. Throws agm::Error for an inner node at the finest depth; merges any
  // block of equal leaves the stream holds.
  template <class Source>
  [[nodiscard]] static AdaptiveGrid fromPreorder(const GridConfig& config, int depth,
                                                 CellKey root_min, Source&& source) {
    AdaptiveGrid grid(config);
    if (depth < grid.depth_ || depth > grid.max_depth_) {
      throw Error("AdaptiveGrid: stored depth " + std::to_string(depth) + " is outside [" +
                  std::to_string(grid.depth_) + ", " + std::to_string(grid.max_depth_) + "]");
    }
    if (std::int64_t{root_min.x} + power(kSide, depth) > std::numeric_limits<std::int32_t>::max() ||
        std::int64_t{root_min.y} + power(kSide, depth) > std::numeric_limits<std::int32_t>::max()) {
      throw Error("AdaptiveGrid: stored root corner does not fit 32-bit keys");
    }
    grid.depth_ = depth;
    grid.root_min_ = root_min;
    grid.root_ = grid.buildFrom(source, 0);
    return grid;
  }

 private:
  friend class AdaptiveGridAccessor<N>;
  static constexpr std::uint32_t kRootSlot = 0xFFFFFFFFu;

  static std::size_t maxBlocksFor(std::size_t max_nodes) {
    return max_nodes <= 1 ? 0 : (max_nodes - 1) / N;
  }

  [[nodiscard]] CellKey local(CellKey key) const {
    return {key.x - root_min_.x, key.y - root_min_.y};
  }
  [[nodiscard]] const Node& nodeAt(std::uint32_t slot) const {
    return slot == kRootSlot ? root_ : arena_.at(slot / N, static_cast<int>(slot % N));
  }
  [[nodiscard]] Node& nodeAt(std::uint32_t slot) {
    return slot == kRootSlot ? root_ : arena_.at(slot / N, static_cast<int>(slot % N));
  }
  [[nodiscard]] std::uint8_t summaryOf(Node node) const {
    return node.isInner() ? node.summary() : Summary::of(rules_.classify(node.value()));
  }

  void requireInside(CellKey key) {
    if (tryGrowToContain(key)) return;
    const Eigen::Vector2d centre = lattice_.centreOf(key);
    throw Error("AdaptiveGrid: point " + Lattice::toString(centre) + " is outside the map " +
                boxToString(bounds()) +
                (config_.allow_growth ? " and growing to it would pass the depth limit " +
                                            std::to_string(max_depth_)
                                      : " and growth is off (GridConfig::allow_growth)"));
  }
  static std::string boxToString(const Eigen::AlignedBox2d& box) {
    return "[" + Lattice::toString(box.min()) + " .. " + Lattice::toString(box.max()) + "]";
  }

  // The root corner after one growth step towards 'key', or nullopt past 32-bit keys.
  static std::optional<CellKey> grownMin(CellKey min, std::int64_t cells, CellKey key) {
    auto axis = [&](std::int32_t lo, std::int32_t target) -> std::int64_t {
      int position;  // Which column (row) of the new root the old root takes.
      if constexpr (kSide % 2 == 1) {
        position = (kSide - 1) / 2;
      } else {
        position = target < lo ? kSide - 1 : 0;
      }
      return std::int64_t{lo} - position * cells;
    };
    const std::int64_t x = axis(min.x, key.x), y = axis(min.y, key.y);
    const std::int64_t span = cells * kSide;
    constexpr std::int64_t kLo = std::numeric_limits<std::int32_t>::min();
    constexpr std::int64_t kHi = std::numeric_limits<std::int32_t>::max();
    if (x < kLo || y < kLo || x + span > kHi || y + span > kHi) return std::nullopt;
    return CellKey{static_cast<std::int32_t>(x), static_cast<std::int32_t>(y)};
  }

  void growOnce(CellKey towards) {
    const std::int64_t cells = rootCells();
    const CellKey min = *grownMin(root_min_, cells, towards);
    const int col = static_cast<int>((root_min_.x - std::int64_t{min.x}) / cells);
    const int row = static_cast<int>((root_min_.y - std::int64_t{min.y}) / cells);
    const Node old_root = root_;
    const std::uint32_t block = arena_.allocate(Node());
    arena_.at(block, row * kSide + col) = old_root;
    root_ = Node::inner(block, 0);
    root_min_ = min;
    ++depth_;
    settle(kRootSlot);
  }

  // Merges the block under inner node 'slot' if its N children are equal leaves, else
  // refreshes its summary. Returns true when the node changed (so its parent may change).
  bool settle(std::uint32_t slot) {
    const Node parent = nodeAt(slot);
    const std::uint32_t block = parent.block();
    const Node* children = arena_.blockData(block);
    const Node first = children[0];
    std::uint8_t summary = summaryOf(first);
    bool equal = first.isLeaf();
    for (int i = 1; i < N; ++i) {
      equal = equal && children[i] == first;
      summary |= summaryOf(children[i]);
    }
    if (equal) {
      arena_.release(block);
      ++merges_;
      nodeAt(slot) = first;
      return true;
    }
    if (summary == parent.summary()) return false;
    nodeAt(slot) = Node::inner(block, summary);
    return true;
  }

  // Applies 'change' (LogOdds -> LogOdds) to the finest cell 'key', splitting leaves on the way
  // down only when the change alters the value, and merging or refreshing summaries on the way
  // back up only as far as something changed. Precondition: contains(key).
  template <class Change>
  bool modify(CellKey key, Change&& change) {
    std::array<int, kMaxDepth + 1> digits{};
    CellKey l = local(key);
    for (int level = depth_; level >= 1; --level) {
      digits[level] = (l.y % kSide) * kSide + (l.x % kSide);
      l.x /= kSide;
      l.y /= kSide;
    }
    std::array<std::uint32_t, kMaxDepth + 1> path{};
    std::uint32_t slot = kRootSlot;
    for (int level = 0; level < depth_; ++level) {
      Node node = nodeAt(slot);
      if (node.isLeaf()) {
        if (change(node.value()) == node.value()) return false;  // The whole leaf is unaffected.
        const std::uint32_t block = arena_.allocate(node);  // Children inherit the value.
        ++splits_;
        node = Node::inner(block, summaryOf(node));
        nodeAt(slot) = node;
      }
      path[static_cast<std::size_t>(level)] = slot;
      slot = node.block() * static_cast<std::uint32_t>(N) +
             static_cast<std::uint32_t>(digits[static_cast<std::size_t>(level + 1)]);
    }
    Node& cell = nodeAt(slot);
    const LogOdds next = change(cell.value());
    if (next == cell.value()) return false;
    cell = Node::leaf(next);
    for (int level = depth_ - 1; level >= 0; --level) {
      if (!settle(path[static_cast<std::size_t>(level)])) break;
    }
    return true;
  }

  [[nodiscard]] std::uint32_t findLeafSlot(CellKey key) const {
    const CellKey l = local(key);
    std::uint32_t slot = kRootSlot;
    std::int64_t cells = rootCells();
    while (nodeAt(slot).isInner()) {
      cells /= kSide;
      const auto digit = static_cast<std::uint32_t>((l.y / cells) % kSide * kSide + (l.x / cells) % kSide);
      slot = nodeAt(slot).block() * static_cast<std::uint32_t>(N) + digit;
    }
    return slot;
  }

  [[nodiscard]] LeafInfo<N> makeLeaf(CellCode<N> code, CellKey min, std::int64_t cells,
                                     LogOdds value) const {
    LeafInfo<N> leaf;
    leaf.code = code;
    leaf.min_key = min;
    leaf.cells = cells;
    leaf.value = value;
    leaf.occupancy = rules_.classify(value);
    leaf.bounds = lattice_.boxOf(min, cells);
    return leaf;
  }

  template <class Visitor>
  void visitLeaves(Node node, CellCode<N> code, CellKey min, std::int64_t cells,
                   const Eigen::AlignedBox2d* box, Visitor& visitor) const {
    if (box != nullptr && !lattice_.boxOf(min, cells).intersects(*box)) return;
    if (node.isLeaf()) {
      visitor(makeLeaf(code, min, cells, node.value()));
      return;
    }
    const std::int64_t child_cells = cells / kSide;
    for (int i = 0; i < N; ++i) {
      const CellKey child_min{static_cast<std::int32_t>(min.x + (i % kSide) * child_cells),
                              static_cast<std::int32_t>(min.y + (i / kSide) * child_cells)};
      visitLeaves(arena_.at(node.block(), i), code.child(i), child_min, child_cells, box, visitor);
    }
  }

  bool anyIn(Node node, CellKey min, std::int64_t cells, const Eigen::AlignedBox2d& box,
             std::uint8_t bit) const {
    if ((summaryOf(node) & bit) == 0) return false;
    const Eigen::AlignedBox2d square = lattice_.boxOf(min, cells);
    if (!square.intersects(box)) return false;
    if (node.isLeaf() || box.contains(square)) return true;
    const std::int64_t child_cells = cells / kSide;
    for (int i = 0; i < N; ++i) {
      const CellKey child_min{static_cast<std::int32_t>(min.x + (i % kSide) * child_cells),
                              static_cast<std::int32_t>(min.y + (i / kSide) * child_cells)};
      if (anyIn(arena_.at(node.block(), i), child_min, child_cells, box, bit)) return true;
    }
    return false;
  }

  template <class Visitor>
  void preorder(Node node, Visitor& visitor) const {
    if (node.isLeaf()) {
      visitor(false, node.value());
      return;
    }
    visitor(true, LogOdds::unknown());
    for (int i = 0; i < N; ++i) preorder(arena_.at(node.block(), i), visitor);
  }

  Node copyInto(BlockArena<N>& target, Node node) const {
    if (node.isLeaf()) return node;
    const std::uint32_t block = target.allocate(Node());
    for (int i = 0; i < N; ++i) {
      const Node child = copyInto(target, arena_.at(node.block(), i));
      target.at(block, i) = child;
    }
    return Node::inner(block, node.summary());
  }

  template <class Source>
  Node buildFrom(Source& source, int level) {
    const auto [inner, value] = source();
    if (!inner) return Node::leaf(value);
    if (level >= depth_) {
      throw Error("AdaptiveGrid: an inner node at depth " + std::to_string(level) +
                  ", but the finest cells are at depth " + std::to_string(depth_));
    }
    const std::uint32_t block = arena_.allocate(Node());
    for (int i = 0; i < N; ++i) {
      const Node child = buildFrom(source, level + 1);
      arena_.at(block, i) = child;
    }
    Node placeholder = Node::inner(block, 0);
    root_ = placeholder;  // settle() works on a slot; use the root slot as scratch.
    settle(kRootSlot);
    return root_;
  }

  GridConfig config_;
  Lattice lattice_;
  OccupancyRules rules_;
  BlockArena<N> arena_;
  Node root_;
  CellKey root_min_{0, 0};
  int depth_ = 0;
  int max_depth_ = kMaxDepth;
  std::uint64_t splits_ = 0;
  std::uint64_t merges_ = 0;
};

}  // namespace agm

#include "agm/core/adaptive_grid_accessor.hpp"
