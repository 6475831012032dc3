#pragma once
// AdaptiveGrid<N>: the paper's multiway-tree occupancy map (N = 9), or a quadtree (N = 4), or
// any N = k * k. A leaf covers a square of k^m x k^m finest cells that all hold the same
// value; a leaf is split (children inherit its value) only when an update would give one of
// its finest cells a different value, and a block of N equal leaves merges back into its
// parent at once, so the tree is always fully merged. Cells stop splitting at the finest
// resolution, which the paper sets to half the robot's size (GridConfig::robot_size).
//
// Storage: inner levels' blocks hold 4-byte Nodes (node.hpp); the blocks of finest cells,
// which are always leaves, hold bare LogOdds in an arena of their own (finest_block.hpp: 14 bits
// a cell for N = 9, 2 bytes otherwise). On a mapped floor three quarters of all nodes are finest
// cells, so this makes most of the tree a half or less of 4-byte nodes.

#include "agm/core/always_inline.hpp"
#include "agm/core/block_arena.hpp"
#include "agm/core/branching.hpp"
#include "agm/core/cell_code.hpp"
#include "agm/core/cell_key.hpp"
#include "agm/core/error.hpp"
#include "agm/core/finest_block.hpp"
#include "agm/core/grid_config.hpp"
#include "agm/core/lattice.hpp"
#include "agm/core/leaf_info.hpp"
#include "agm/core/log_odds.hpp"
#include "agm/core/node.hpp"
#include "agm/core/unsigned_divider.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <optional>
#include <string>
#include <vector>

namespace agm {

template <int N>
class AdaptiveGridAccessor;
template <int N>
class AdaptiveGridCursor;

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
  explicit AdaptiveGrid(const GridConfig& config) : config_(config) {
    config_.validate();
    config_.resolution = config_.resolvedResolution(kSide);
    lattice_ = Lattice(config_.origin, config_.resolution);
    rules_ = OccupancyRules(config_.occupancy);
    max_depth_ = config_.max_depth > 0 ? std::min(config_.max_depth, kMaxDepth) : kMaxDepth;
    max_blocks_ = std::min<std::size_t>(maxBlocksFor(config_.max_nodes), Node::kMaxBlocks);
    const double side = std::max(config_.size.x(), config_.size.y());
    depth_ = 0;
    while (config_.resolution * static_cast<double>(power(kSide, depth_)) < side * (1.0 - 1e-12)) {
      if (++depth_ > max_depth_) {
        throw Error("GridConfig: a " + shortestNumber(side) + " m map at resolution " +
                    shortestNumber(config_.resolution) + " m needs depth " +
                    std::to_string(depth_) + ", past the limit " + std::to_string(max_depth_));
      }
    }
    setDepth(depth_);
    growth_depth_ = max_depth_;
    while (config_.max_extent > 0.0 && growth_depth_ > depth_ &&
           config_.resolution * static_cast<double>(power(kSide, growth_depth_)) >
               config_.max_extent * (1.0 + 1e-12)) {
      --growth_depth_;
    }
    rebuildLookup();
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
  [[nodiscard]] std::int64_t rootCells() const { return root_cells_; }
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
  // would pass the depth limit or GridConfig::max_extent.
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
      if (depth_ + steps + 1 > growth_depth_) return false;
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
    return updateContained(key, delta);
  }
  // As update(), without the bounds check or growth, for loops whose keys are known to be
  // inside (as the scan inserter's are). Precondition: contains(key).
  bool updateContained(CellKey key, LogOddsDelta delta) {
    return modify(key, [&](LogOdds old) { return rules_.apply(old, delta); });
  }
  // Sets the finest cell 'key' to 'value' (e.g. when importing a map). Same errors as update.
  bool set(CellKey key, LogOdds value) {
    requireInside(key);
    return modify(key, [&](LogOdds) { return value; });
  }

  // Removes everything; the map keeps its config and its current extent.
  void clear() {
    inners_.clear();
    leaves_.clear();
    root_ = Node();
    ++epoch_;
    rebuildLookup();
  }

  // ---- Queries ------------------------------------------------------------------------
  // Unknown outside the map.
  [[nodiscard]] LogOdds logOdds(CellKey key) const {
    return contains(key) ? valueAt(key) : LogOdds::unknown();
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
    Path path;
    const LogOdds value = findAlong(path, local(key));
    CellCode<N> code;
    for (int level = 1; level <= path.level; ++level) code = code.child(path.pos[static_cast<std::size_t>(level)].child);
    return makeLeaf(code, pathMinKey(path), levelCells(path.level), value);
  }
  [[nodiscard]] std::optional<LeafInfo<N>> leafAt(const Eigen::Vector2d& point) const {
    const auto key = lattice_.tryKeyAt(point);
    return key ? leafAt(*key) : std::nullopt;
  }

  // Calls visitor(const LeafInfo<N>&) for every leaf, depth first, children in digit order.
  template <class Visitor>
  void forEachLeaf(Visitor&& visitor) const {
    visitLeaves(root_, 0, CellCode<N>(), root_min_, rootCells(), nullptr, visitor);
  }
  // As forEachLeaf, but only leaves whose square overlaps 'box' (metres); subtrees outside it
  // are skipped whole.
  template <class Visitor>
  void forEachLeafIn(const Eigen::AlignedBox2d& box, Visitor&& visitor) const {
    visitLeaves(root_, 0, CellCode<N>(), root_min_, rootCells(), &box, visitor);
  }

  // Whether any finest cell of kind 'occupancy' lies in 'box' (metres), answered from the
  // inner nodes' summaries: subtrees that hold none are skipped whole, and a subtree inside
  // 'box' that holds some answers at once. Unobserved area counts as Unknown.
  [[nodiscard]] bool anyIn(const Eigen::AlignedBox2d& box, Occupancy occupancy) const {
    return anyIn(root_, 0, root_min_, rootCells(), box, Summary::of(occupancy));
  }

  // How many times a leaf was split into N children, and N leaves merged into one, since the
  // map was made (for statistics: InsertStats reports the change per scan).
  [[nodiscard]] std::uint64_t splitCount() const { return splits_; }
  [[nodiscard]] std::uint64_t mergeCount() const { return merges_; }

  // Every inner node owns one block of N children.
  [[nodiscard]] std::size_t innerCount() const { return inners_.blocksInUse() + leaves_.blocksInUse(); }
  [[nodiscard]] std::size_t nodeCount() const { return 1 + N * innerCount(); }
  [[nodiscard]] std::size_t leafCount() const { return nodeCount() - innerCount(); }
  // Blocks of finest cells (finest_block.hpp) and of inner levels (4 bytes a node) in use.
  [[nodiscard]] std::size_t finestBlocks() const { return leaves_.blocksInUse(); }
  [[nodiscard]] std::size_t upperBlocks() const { return inners_.blocksInUse(); }
  [[nodiscard]] std::size_t freeBlocks() const { return inners_.freeBlocks() + leaves_.freeBlocks(); }
  // The true bytes of the map: the object itself plus its arenas' heap capacity.
  [[nodiscard]] std::size_t memoryBytes() const {
    return sizeof(*this) + inners_.heapBytes() + leaves_.heapBytes() + lookup_.capacity() * sizeof(Node);
  }

  // Rewrites the arena in depth-first order with no free blocks and no spare capacity:
  // queries get cache locality and memoryBytes() drops to the tree's true size.
  void compact() {
    BlockArena<N, Node> inners;
    FinestArena leaves;
    inners.reserveBlocks(inners_.blocksInUse());
    leaves.reserveBlocks(leaves_.blocksInUse());
    root_ = copyInto(inners, leaves, root_, 0);
    inners_.swap(inners);
    leaves_.swap(leaves);
    ++epoch_;
    rebuildLookup();
  }

  // Compacts the arenas (see compact()) when their free blocks exceed 1/16 of those in use,
  // so a map that merges as it is built does not keep the blocks it no longer needs, and on
  // every 128th call, so blocks split apart over time come back into depth-first order (a
  // compaction costs about what one scan does). The scan inserter calls it after every scan.
  // Like any merge, it advances the structure epoch.
  void reclaim() {
    const std::size_t used = inners_.blocksInUse() + leaves_.blocksInUse();
    if (freeBlocks() * 16 > used + 16 || (++reclaims_ % 128) == 0) compact();
  }

  [[nodiscard]] Accessor accessor() const { return Accessor(*this); }
  // A read-write cursor for runs of nearby updates (the scan inserter's): see
  // adaptive_grid_accessor.hpp.
  [[nodiscard]] AdaptiveGridCursor<N> cursor() { return AdaptiveGridCursor<N>(*this); }

  // ---- Structure, for walks that descend the tree themselves (walkRay) -------------------
  [[nodiscard]] Node rootNode() const { return root_; }
  // Child 'i' (a digit) of the inner node 'node' at 'level'; a finest cell comes back as a leaf.
  // Forced inline: the tree's ray walk calls it a step, and g++ 12 made it a call.
  [[nodiscard]] AGM_MEMBER_INLINE Node childOf(Node node, int level, int i) const {
    return level + 1 == depth_ ? Node::leaf(finest(node.block(), i)) : inners_.at(node.block(), i);
  }
  // The side of a node at 'level' in finest cells: k^(depth - level).
  [[nodiscard]] std::int64_t levelCells(int level) const { return level_cells_[static_cast<std::size_t>(level)]; }
  // Advanced by every change that may release blocks (a merge) or replace the root (growth,
  // clear(), compact()): a walk holding nodes of an older epoch must find them again.
  [[nodiscard]] std::uint64_t structureEpoch() const { return epoch_; }
  // Which of the k columns (rows) of a square of side k * child_cells holds the offset
  // 'offset' in [0, k * child_cells): k - 1 comparisons instead of a division.
  static int childIndex(std::int64_t offset, std::int64_t child_cells) {
    int index = 0;
    std::int64_t edge = child_cells;
    for (int i = 1; i < kSide; ++i, edge += child_cells) index += offset >= edge;
    return index;
  }

  // ---- Structure edits, for walks that update the tree as they descend (updateAlongRay) --
  // Such a walk holds inner nodes by value on its own stack, splits the leaves it must enter,
  // writes finest cells in place, and settles each node it changed once it leaves it, so a
  // merge never releases a block the walk still holds. Between the edits and the settling the
  // tree is not fully merged and its summaries may be stale; settling every edited node, from
  // the bottom up, restores both. A user updates through update(), set() or a cursor.
  //
  // Splits the leaf that is child 'i' of the inner node 'parent' at 'level' (so the leaf is at
  // level + 1, above the finest cells) into N children holding its value; returns the new
  // inner node. Throws agm::Error, changing nothing, when the node budget is spent.
  // 'child_min' is the child's minimum finest cell, for the lookup table: the walk settles the
  // node later (settleChild writes the table again), but a query during the walk (its update
  // callback may ask for a cell it wrote) must already descend into the split node.
  Node splitChild(Node parent, int level, int i, CellKey child_min) {
    const Node leaf = inners_.at(parent.block(), i);
    const Node inner = Node::inner(splitBlock(leaf, level + 1), summaryOf(leaf));
    inners_.at(parent.block(), i) = inner;
    noteLookup(level + 1, local(child_min), inner);
    return inner;
  }
  // The same for a root that is a leaf (depth >= 1).
  Node splitRoot() {
    root_ = Node::inner(splitBlock(root_, 0), summaryOf(root_));
    rebuildLookup();
    return root_;
  }
  // The N finest cells under 'parent', an inner node at depth() - 1, for writing in place.
  // Valid until the next split or growth.
  [[nodiscard]] FinestBlock<N>& finestCells(Node parent) { return finestBlock(parent.block()); }
  // Re-derives child 'i' of 'parent' (an inner node at 'level') from its children: their common
  // leaf when they are N equal leaves, else a fresh summary. Returns whether it changed.
  bool settleChild(Node parent, int level, int i, CellKey child_min) {
    const Node before = inners_.at(parent.block(), i);
    const Node after = collapse(before.block(), level + 1);
    inners_.at(parent.block(), i) = after;
    noteLookup(level + 1, local(child_min), after);
    if (after.isLeaf()) ++merges_;
    return after != before;
  }
  // The same for the root, when it is an inner node.
  void settleRoot() {
    if (root_.isLeaf()) return;
    root_ = collapse(root_.block(), 0);
    if (root_.isLeaf()) {
      ++merges_;
      rebuildLookup();
    }
  }


  // ---- Serialisation support -------------------------------------------------------------
  // Calls visitor(bool inner, LogOdds value) for every node in depth-first pre-order, children
  // in digit order ('value' is unknown for inner nodes).
  template <class Visitor>
  void visitPreorder(Visitor&& visitor) const { preorder(root_, 0, visitor); }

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
    grid.setDepth(depth);
    grid.root_min_ = root_min;
    grid.root_ = grid.buildFrom(source, 0);
    grid.rebuildLookup();
    return grid;
  }


 private:
  friend class AdaptiveGridAccessor<N>;
  friend class AdaptiveGridCursor<N>;
  static constexpr std::uint32_t kRootBlock = 0xFFFFFFFFu;
  // Where a Node lives: the root, or child 'child' of block 'block' of the inner arena.
  // Trivially constructible, so the path array of every update costs nothing to make.
  struct Pos {
    std::uint32_t block;
    int child;
  };
  static constexpr Pos kRootPos{kRootBlock, 0};
  // One FinestBlock a block: its N cells are read and written through it.
  using FinestArena = BlockArena<1, FinestBlock<N>>;
  [[nodiscard]] FinestBlock<N>& finestBlock(std::uint32_t block) { return leaves_.at(block, 0); }
  [[nodiscard]] const FinestBlock<N>& finestBlock(std::uint32_t block) const { return leaves_.at(block, 0); }
  [[nodiscard]] LogOdds finest(std::uint32_t block, int i) const { return finestBlock(block).get(i); }

  static std::size_t maxBlocksFor(std::size_t max_nodes) {
    return max_nodes <= 1 ? 0 : (max_nodes - 1) / N;
  }

  [[nodiscard]] CellKey local(CellKey key) const {
    return {key.x - root_min_.x, key.y - root_min_.y};
  }
  [[nodiscard]] Node& nodeAt(Pos pos) { return pos.block == kRootBlock ? root_ : inners_.at(pos.block, pos.child); }
  [[nodiscard]] Node nodeAt(Pos pos) const { return pos.block == kRootBlock ? root_ : inners_.at(pos.block, pos.child); }
  [[nodiscard]] std::uint8_t summaryOf(Node node) const {
    return node.isInner() ? node.summary() : Summary::of(rules_.classify(node.value()));
  }

  // ---- The one descent ------------------------------------------------------------------
  // A remembered descent from the root: where each node on the way to the last leaf found
  // lives, and its square's minimum cell (local to the root's corner). A query or update near
  // the last one climbs to the deepest remembered ancestor whose square holds the new cell and
  // descends from there, instead of from the root (the idea of Bonxai's accessor and of a
  // ray walker's descent stack). Splits keep every remembered position valid (blocks are
  // indices, not pointers); merges, growth, clear() and compact() advance epoch_, and a path
  // from another epoch starts again at the root. Trivially constructible: a fresh path costs
  // nothing until it is used.
  struct Path {
    int level = -1;  // The last leaf's level, or -1: not started.
    std::uint64_t epoch = 0;
    std::array<Pos, kMaxDepth + 1> pos;
    std::array<CellKey, kMaxDepth + 1> min;
  };

  void setDepth(int depth) {
    depth_ = depth;
    root_cells_ = power(kSide, depth);
    for (int level = 0; level <= kMaxDepth; ++level) {
      level_cells_[static_cast<std::size_t>(level)] = level <= depth ? power(kSide, depth - level) : 0;
    }
  }
  [[nodiscard]] CellKey pathMinKey(const Path& path) const {
    const CellKey min = path.min[static_cast<std::size_t>(path.level)];
    return {root_min_.x + min.x, root_min_.y + min.y};
  }
  [[nodiscard]] bool holds(const Path& path, int level, CellKey l) const {
    const CellKey min = path.min[static_cast<std::size_t>(level)];
    const auto cells = static_cast<std::uint64_t>(levelCells(level));
    return static_cast<std::uint64_t>(std::int64_t{l.x} - min.x) < cells &&
           static_cast<std::uint64_t>(std::int64_t{l.y} - min.y) < cells;
  }
  // Climbs 'path' to the deepest remembered node whose square holds the local cell 'l' (the
  // root when the path is new or stale).
  void climb(Path& path, CellKey l) const {
    if (path.level < 0 || path.epoch != epoch_) {
      path.level = 0;
      path.epoch = epoch_;
      path.pos[0] = kRootPos;
      path.min[0] = CellKey{0, 0};
      return;
    }
    while (path.level > 0 && !holds(path, path.level, l)) --path.level;
  }
  // One level down from the inner node 'node' at path.level, towards 'l'.
  void descend(Path& path, Node node, CellKey l) const {
    const auto level = static_cast<std::size_t>(path.level);
    const std::int64_t cells = level_cells_[level + 1];
    const CellKey min = path.min[level];
    const int col = childIndex(l.x - min.x, cells);
    const int row = childIndex(l.y - min.y, cells);
    path.pos[level + 1] = Pos{node.block(), row * kSide + col};
    path.min[level + 1] = CellKey{static_cast<std::int32_t>(min.x + col * cells),
                                  static_cast<std::int32_t>(min.y + row * cells)};
    ++path.level;
  }
  // Moves 'path' to the leaf holding the local cell 'l' and returns its value.
  // Precondition: 'l' is inside the root.
  [[nodiscard]] LogOdds findAlong(Path& path, CellKey l) const {
    // The last leaf was a finest cell and 'l' lies in its block (a scan's neighbouring returns
    // mostly do): one load, no climb. The block stays where it is until a merge, which
    // advances the epoch.
    if (path.level == depth_ && depth_ > 0 && path.epoch == epoch_) {
      const CellKey min = path.min[static_cast<std::size_t>(depth_ - 1)];
      const auto dx = static_cast<std::uint64_t>(std::int64_t{l.x} - min.x);
      const auto dy = static_cast<std::uint64_t>(std::int64_t{l.y} - min.y);
      if (dx < kSide && dy < kSide) {
        Pos& pos = path.pos[static_cast<std::size_t>(depth_)];
        pos.child = static_cast<int>(dy) * kSide + static_cast<int>(dx);
        path.min[static_cast<std::size_t>(depth_)] = l;
        return finest(pos.block, pos.child);
      }
      // Or in a neighbouring block under the same node two levels up (a k^2 square): one node
      // and one cell to load, without the general climb and descent.
      if (depth_ >= 2) {
        const std::size_t up = static_cast<std::size_t>(depth_ - 2);
        const CellKey square = path.min[up];
        const std::int64_t ox = std::int64_t{l.x} - square.x, oy = std::int64_t{l.y} - square.y;
        if (static_cast<std::uint64_t>(ox) < kSide * kSide && static_cast<std::uint64_t>(oy) < kSide * kSide) {
          const int col = childIndex(ox, kSide), row = childIndex(oy, kSide);
          Pos& parent = path.pos[up + 1];
          parent.child = row * kSide + col;
          path.min[up + 1] = CellKey{square.x + col * kSide, square.y + row * kSide};
          const Node node = inners_.at(parent.block, parent.child);
          if (node.isLeaf()) {
            path.level = depth_ - 1;
            return node.value();
          }
          Pos& pos = path.pos[static_cast<std::size_t>(depth_)];
          pos = Pos{node.block(), static_cast<int>(oy - row * kSide) * kSide + static_cast<int>(ox - col * kSide)};
          path.min[static_cast<std::size_t>(depth_)] = l;
          return finest(pos.block, pos.child);
        }
      }
    }
    climb(path, l);
    for (;;) {
      if (path.level == depth_) {
        if (depth_ == 0) return root_.value();
        const Pos pos = path.pos[static_cast<std::size_t>(depth_)];
        return finest(pos.block, pos.child);
      }
      const Node node = nodeAt(path.pos[static_cast<std::size_t>(path.level)]);
      if (node.isLeaf()) return node.value();
      descend(path, node, l);
    }
  }

  // A single query: the descent of findAlong() without remembering it, since a random point
  // query has nothing to reuse and the path's stores would double its cost.
  [[nodiscard]] LogOdds valueAt(CellKey key) const {
    const CellKey l = local(key);
    std::int64_t x = l.x, y = l.y;
    Node node = root_;
    int level = 0;
    if (lookup_level_ > 0) {
      const std::uint64_t qx = lookup_divider_.divide(static_cast<std::uint32_t>(x));
      const std::uint64_t qy = lookup_divider_.divide(static_cast<std::uint32_t>(y));
      node = lookup_[qy * lookup_side_ + qx];
      const std::int64_t cells = level_cells_[static_cast<std::size_t>(lookup_level_)];
      x -= static_cast<std::int64_t>(qx) * cells;
      y -= static_cast<std::int64_t>(qy) * cells;
      level = lookup_level_;
    }
    for (; node.isInner(); ++level) {
      const std::int64_t cells = level_cells_[static_cast<std::size_t>(level + 1)];
      const int col = childIndex(x, cells), row = childIndex(y, cells);
      x -= col * cells;
      y -= row * cells;
      const int digit = row * kSide + col;
      if (level + 1 == depth_) return finest(node.block(), digit);
      node = inners_.at(node.block(), digit);
    }
    return node.value();
  }
  // ---- The lookup table --------------------------------------------------------------
  // A point query (valueAt) is a chain of dependent loads, one a level. It starts instead from
  // a dense table of the nodes at one level, so it skips the levels above: three fewer on a
  // 50 m office at 5 cm, for 4 bytes per node of that level (2.9 kB there). The table's
  // squares have at least k^kLookupLevels finest cells a side (81 for k = 3, 64 for k = 2;
  // 27 and 32 in a tree shallow enough, lookupLevelForDepth), and the table at most
  // k^kLookupLevels entries a side (26 kB and 16 kB), so a map whose root is far larger than
  // what it holds (a wide max_extent, a hostile file) does not pay for a table in proportion to
  // its root: it skips fewer levels instead.
  //
  // An entry is the node of its square, or the leaf above it that holds the square. A leaf
  // above that level splits into leaves of its own value and equal leaves merge into one of
  // theirs, so an entry changes only when its own node is split or merged (noteLookup, from
  // every split and settle of a node at that level); the table is rebuilt when the blocks or
  // the depth change (compact(), growth, clear(), loading) and when the root turns from a leaf
  // into an inner node or back. Its entries' summaries may be stale: only the inner bit, the
  // block and a leaf's value are read from it.
  static constexpr int kLookupLevels = [] {
    int levels = 1;
    for (std::int64_t side = kSide; side < 64; side *= kSide) ++levels;
    return levels;
  }();
  // The deepest level a shallow tree's finer table may take: at most 27 entries a side (27 x 27
  // for k = 3, 16 x 16 for k = 2: 2.9 kB and 1 kB).
  static constexpr int kLookupFinerLevels = [] {
    int levels = 0;
    for (std::int64_t side = kSide; side <= 27; side *= kSide) ++levels;
    return levels;
  }();

  // The level the table holds for the current depth; 0: too shallow for one.
  [[nodiscard]] int lookupLevelForDepth() const {
    // A shallow tree's table may go one level deeper, to squares of 27 (32) cells, while it
    // stays within kLookupFinerLevels: small maps skip two levels instead of one.
    const int finer = depth_ - kLookupLevels + 1;
    if (finer <= kLookupFinerLevels) return std::max(0, finer);
    return std::max(0, std::min(depth_ - kLookupLevels, kLookupLevels));
  }
  // Never throws: a table that cannot be allocated is left out (the queries then descend from
  // the root), so no edit fails half done for its sake.
  void rebuildLookup() noexcept {
    const int level = root_.isLeaf() ? 0 : lookupLevelForDepth();
    std::vector<Node> table;
    std::uint64_t side = 0;
    if (level > 0) {
      side = static_cast<std::uint64_t>(power(kSide, level));
      try {
        table.assign(static_cast<std::size_t>(side * side), root_);
      } catch (const std::bad_alloc&) {
        table.clear();
      }
      if (!table.empty()) fillLookup(table, side, level, root_, 0, 0, 0);
    }
    lookup_.swap(table);
    lookup_level_ = lookup_.empty() ? 0 : level;
    lookup_side_ = lookup_.empty() ? 0 : side;
    if (lookup_level_ > 0) {
      lookup_divider_ = UnsignedDivider(static_cast<std::uint32_t>(level_cells_[static_cast<std::size_t>(level)]));
    }
  }
  // Writes the entries of 'table' (side 'side', of the nodes at 'table_level') under the inner
  // node 'node' at 'level' (< table_level), whose square's first entry is (qx, qy).
  void fillLookup(std::vector<Node>& table, std::uint64_t side, int table_level, Node node, int level,
                  std::uint64_t qx, std::uint64_t qy) const noexcept {
    const auto span = static_cast<std::uint64_t>(power(kSide, table_level - level - 1));
    for (int i = 0; i < N; ++i) {
      const Node child = inners_.at(node.block(), i);  // level + 1 <= table_level < depth_.
      const std::uint64_t cx = qx + static_cast<std::uint64_t>(i % kSide) * span;
      const std::uint64_t cy = qy + static_cast<std::uint64_t>(i / kSide) * span;
      if (child.isInner() && level + 1 < table_level) {
        fillLookup(table, side, table_level, child, level + 1, cx, cy);
        continue;
      }
      for (std::uint64_t y = cy; y < cy + span; ++y) {
        std::fill_n(table.begin() + static_cast<std::ptrdiff_t>(y * side + cx), span, child);
      }
    }
  }
  // The node at 'level' (>= 1) whose square starts at the local cell 'min' is now 'node'. One
  // comparison when the level is not the table's (lookup_level_ is 0 without a table): the
  // walk settles a node per level it leaves.
  void noteLookup(int level, CellKey min, Node node) {
    if (level != lookup_level_) return;
    const auto qx = lookup_divider_.divide(static_cast<std::uint32_t>(min.x));
    const auto qy = lookup_divider_.divide(static_cast<std::uint32_t>(min.y));
    lookup_[static_cast<std::size_t>(qy * lookup_side_ + qx)] = node;
  }
  // The same for a node on 'path' (the root too: its turning from a leaf into an inner node or
  // back makes or drops the table).
  void noteLookupOnPath(const Path& path, int level, Node node) {
    if (level == 0) {
      if (node.isInner() == (lookup_level_ == 0) && lookupLevelForDepth() > 0) rebuildLookup();
      return;
    }
    noteLookup(level, path.min[static_cast<std::size_t>(level)], node);
  }

  // Both arenas share the node budget.
  void requireBudget() const {
    const std::size_t used = inners_.blocksInUse() + leaves_.blocksInUse();
    if (used >= max_blocks_) {
      throw Error("AdaptiveGrid: node budget exhausted: " + std::to_string(1 + used * N) +
                  " nodes in use, limit " + std::to_string(1 + max_blocks_ * N) + " (GridConfig::max_nodes)");
    }
  }
  // A block for the children of 'leaf', a leaf at 'level', each inheriting its value.
  [[nodiscard]] std::uint32_t splitBlock(Node leaf, int level) {
    requireBudget();
    ++splits_;
    return level + 1 == depth_ ? leaves_.allocate(FinestBlock<N>(leaf.value())) : inners_.allocate(leaf);
  }

  // What an inner node at 'level' whose children are 'block' should be: their common leaf if
  // they are N equal leaves (releasing the block), else itself with a fresh summary.
  Node collapse(std::uint32_t block, int level) {
    std::uint8_t summary = 0;
    if (level + 1 == depth_) {
      // Equality on the block's bits, then the summary without a branch a cell (classify() and
      // Summary::of() have none): settling finest blocks was a tenth of an insert.
      const FinestBlock<N>& cells = finestBlock(block);
      if (cells.allEqual()) {
        const LogOdds value = cells.get(0);
        leaves_.release(block);
        ++epoch_;
        return Node::leaf(value);
      }
      for (int i = 0; i < N; ++i) summary |= Summary::of(rules_.classify(cells.get(i)));
    } else {
      const Node* children = inners_.blockData(block);
      bool equal = children[0].isLeaf();
      for (int i = 0; i < N; ++i) {
        equal = equal && children[i] == children[0];
        summary |= summaryOf(children[i]);
      }
      if (equal) {
        const Node first = children[0];
        inners_.release(block);
        ++epoch_;
        return first;
      }
    }
    return Node::inner(block, summary);
  }

  void requireInside(CellKey key) {
    if (tryGrowToContain(key)) return;
    const Eigen::Vector2d centre = lattice_.centreOf(key);
    throw Error("AdaptiveGrid: point " + Lattice::toString(centre) + " is outside the map " +
                boxToString(bounds()) +
                (!config_.allow_growth ? " and growth is off (GridConfig::allow_growth)"
                 : growth_depth_ < max_depth_
                     ? " and growing to it would pass the extent limit " +
                           shortestNumber(config_.max_extent) + " m (GridConfig::max_extent)"
                     : " and growing to it would pass the depth limit " + std::to_string(max_depth_)));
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

  // One level more on top: the old root becomes a child of a new root whose other children are
  // unknown. Finest cells stay at the bottom, so every block keeps its arena.
  void growOnce(CellKey towards) {
    const std::int64_t cells = rootCells();
    const CellKey min = *grownMin(root_min_, cells, towards);
    const int col = static_cast<int>((root_min_.x - std::int64_t{min.x}) / cells);
    const int row = static_cast<int>((root_min_.y - std::int64_t{min.y}) / cells);
    const Node old_root = root_;
    requireBudget();
    std::uint32_t block;
    if (depth_ == 0) {  // The old root was one finest cell: the new root's children are finest.
      block = leaves_.allocate(FinestBlock<N>(LogOdds::unknown()));
      finestBlock(block).set(row * kSide + col, old_root.value());
    } else {
      block = inners_.allocate(Node());
      inners_.at(block, row * kSide + col) = old_root;
    }
    root_min_ = min;
    setDepth(depth_ + 1);
    root_ = collapse(block, 0);
    ++epoch_;
    rebuildLookup();
  }

  // Applies 'change' (LogOdds -> LogOdds) to the finest cell 'key', splitting leaves on the way
  // down only when the change alters the value, and merging or refreshing summaries on the way
  // back up only as far as something changed. Precondition: contains(key).
  template <class Change>
  bool modify(CellKey key, Change&& change) {
    Path path;
    return modifyAlong(path, local(key), change);
  }
  // As modify(), for the local cell 'l', starting from (and leaving 'path' at) the remembered
  // descent. On a merge the path ends at the merged leaf.
  template <class Change>
  bool modifyAlong(Path& path, CellKey l, Change&& change) {
    if (depth_ == 0) {
      const LogOdds next = change(root_.value());
      if (next == root_.value()) return false;
      root_ = Node::leaf(next);
      return true;
    }
    climb(path, l);
    while (path.level < depth_) {
      const int level = path.level;
      Node node = nodeAt(path.pos[static_cast<std::size_t>(level)]);
      if (node.isLeaf()) {
        if (change(node.value()) == node.value()) return false;  // The whole leaf is unaffected.
        std::uint32_t block;
        try {
          block = splitBlock(node, level);
        } catch (...) {
          settleUp(path, level - 1);
          path.level = -1;
          throw;
        }
        node = Node::inner(block, summaryOf(node));
        // splitBlock may have moved the arena: write through a fresh reference.
        nodeAt(path.pos[static_cast<std::size_t>(level)]) = node;
        noteLookupOnPath(path, level, node);
      }
      descend(path, node, l);
    }
    const Pos pos = path.pos[static_cast<std::size_t>(depth_)];
    FinestBlock<N>& cells = finestBlock(pos.block);
    const LogOdds old = cells.get(pos.child);
    const LogOdds next = change(old);
    if (next == old) return false;
    cells.set(pos.child, next);
    // The common case: the cell keeps its class (so no summary above changes) and differs
    // from a sibling (so nothing merges). Then there is nothing to settle.
    if (rules_.classify(next) == rules_.classify(old) && !cells.allEqual()) return true;
    settleUp(path, depth_ - 1);
    return true;
  }
  // Merges or refreshes the inner nodes on 'path' from 'from' up, while they change; the path
  // then ends at the highest merged leaf.
  void settleUp(Path& path, int from) {
    for (int level = from; level >= 0; --level) {
      const Pos pos = path.pos[static_cast<std::size_t>(level)];
      const Node before = nodeAt(pos);
      const Node after = collapse(before.block(), level);
      nodeAt(pos) = after;
      noteLookupOnPath(path, level, after);
      if (after.isLeaf()) {
        ++merges_;
        path.level = level;
      }
      if (after == before) break;
    }
    path.epoch = epoch_;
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

  static CellKey childMin(CellKey min, int i, std::int64_t child_cells) {
    return {static_cast<std::int32_t>(min.x + (i % kSide) * child_cells),
            static_cast<std::int32_t>(min.y + (i / kSide) * child_cells)};
  }

  template <class Visitor>
  void visitLeaves(Node node, int level, CellCode<N> code, CellKey min, std::int64_t cells,
                   const Eigen::AlignedBox2d* box, Visitor& visitor) const {
    if (box != nullptr && !lattice_.boxOf(min, cells).intersects(*box)) return;
    if (node.isLeaf()) {
      visitor(makeLeaf(code, min, cells, node.value()));
      return;
    }
    const std::int64_t child_cells = cells / kSide;
    for (int i = 0; i < N; ++i) {
      const CellKey child_min = childMin(min, i, child_cells);
      if (level + 1 == depth_) {
        if (box != nullptr && !lattice_.boxOf(child_min, 1).intersects(*box)) continue;
        visitor(makeLeaf(code.child(i), child_min, 1, finest(node.block(), i)));
      } else {
        visitLeaves(inners_.at(node.block(), i), level + 1, code.child(i), child_min, child_cells, box, visitor);
      }
    }
  }

  bool anyIn(Node node, int level, CellKey min, std::int64_t cells, const Eigen::AlignedBox2d& box,
             std::uint8_t bit) const {
    if ((summaryOf(node) & bit) == 0) return false;
    const Eigen::AlignedBox2d square = lattice_.boxOf(min, cells);
    if (!square.intersects(box)) return false;
    if (node.isLeaf() || box.contains(square)) return true;
    const std::int64_t child_cells = cells / kSide;
    for (int i = 0; i < N; ++i) {
      const CellKey child_min = childMin(min, i, child_cells);
      if (level + 1 == depth_) {
        if ((Summary::of(rules_.classify(finest(node.block(), i))) & bit) != 0 &&
            lattice_.boxOf(child_min, 1).intersects(box)) {
          return true;
        }
      } else if (anyIn(inners_.at(node.block(), i), level + 1, child_min, child_cells, box, bit)) {
        return true;
      }
    }
    return false;
  }

  template <class Visitor>
  void preorder(Node node, int level, Visitor& visitor) const {
    if (node.isLeaf()) {
      visitor(false, node.value());
      return;
    }
    visitor(true, LogOdds::unknown());
    for (int i = 0; i < N; ++i) {
      if (level + 1 == depth_) {
        visitor(false, finest(node.block(), i));
      } else {
        preorder(inners_.at(node.block(), i), level + 1, visitor);
      }
    }
  }

  Node copyInto(BlockArena<N, Node>& inners, FinestArena& leaves, Node node, int level) const {
    if (node.isLeaf()) return node;
    if (level + 1 == depth_) {
      const std::uint32_t block = leaves.allocate(finestBlock(node.block()));
      return Node::inner(block, node.summary());
    }
    const std::uint32_t block = inners.allocate(Node());
    for (int i = 0; i < N; ++i) {
      const Node child = copyInto(inners, leaves, inners_.at(node.block(), i), level + 1);
      inners.at(block, i) = child;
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
    requireBudget();
    if (level + 1 == depth_) {
      const std::uint32_t block = leaves_.allocate(FinestBlock<N>());
      for (int i = 0; i < N; ++i) {
        const auto [child_inner, child_value] = source();
        if (child_inner) {
          throw Error("AdaptiveGrid: an inner node at depth " + std::to_string(depth_) +
                      ", but the finest cells are at depth " + std::to_string(depth_));
        }
        finestBlock(block).set(i, child_value);
      }
      return collapse(block, level);
    }
    const std::uint32_t block = inners_.allocate(Node());
    for (int i = 0; i < N; ++i) {
      const Node child = buildFrom(source, level + 1);
      inners_.at(block, i) = child;
    }
    return collapse(block, level);
  }

  GridConfig config_;
  Lattice lattice_;
  OccupancyRules rules_;
  BlockArena<N, Node> inners_;     // Children of nodes above the finest cells' parents.
  FinestArena leaves_;  // Finest cells: always leaves, so bare values.
  Node root_;
  CellKey root_min_{0, 0};
  int depth_ = 0;
  std::int64_t root_cells_ = 1;  // k^depth_, asked on every query.
  std::array<std::int64_t, kMaxDepth + 1> level_cells_{};  // A level's side in finest cells.
  std::uint64_t epoch_ = 0;
  std::uint64_t reclaims_ = 0;  // reclaim() calls, for its compaction every 128th.
  int max_depth_ = kMaxDepth;
  int growth_depth_ = kMaxDepth;  // The deepest the root may grow to: max_depth_ or max_extent.
  std::size_t max_blocks_ = Node::kMaxBlocks;
  std::uint64_t splits_ = 0;
  std::uint64_t merges_ = 0;
  // The lookup table (see rebuildLookup): the nodes at lookup_level_, row by row; empty, and
  // lookup_level_ 0, when the tree is too shallow for one.
  std::vector<Node> lookup_;
  int lookup_level_ = 0;
  std::uint64_t lookup_side_ = 0;
  UnsignedDivider lookup_divider_;  // By the side of a lookup square, in finest cells.
};

}  // namespace agm

#include "agm/core/adaptive_grid_accessor.hpp"
