#include "flat_explorer.hpp"

#include "agm/core/uniform_grid.hpp"
#include "agm/planning/smooth_path.hpp"
#include "agm/sensor/beam_model.hpp"
#include "agm/sensor/scan_inserter.hpp"
#include "agm/explore/explore_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <queue>
#include <utility>
#include <vector>

namespace agm::bench {
namespace {

// The flat grid as the explorer reads it: which cells are clear positions for a disc of
// 'radius', where the frontier is, and the nearest frontier by a Dijkstra search.
class FrontierGrid {
 public:
  FrontierGrid(const UniformGrid& grid, double radius) : grid_(grid), width_(grid.width()), height_(grid.height()) {
    // A disc at a cell's centre clears every cell square whose centre is at least
    // radius + res / sqrt(2) away (a square's nearest point is at most res / sqrt(2) nearer).
    const double res = grid.resolution();
    const double keep = radius + std::sqrt(0.5) * res;
    reach_ = static_cast<int>(std::ceil(keep / res));
    for (int dy = -reach_; dy <= reach_; ++dy) {
      for (int dx = -reach_; dx <= reach_; ++dx) {
        if ((dx * dx + dy * dy) * res * res < keep * keep) disc_.emplace_back(dx, dy);
      }
    }
  }

  [[nodiscard]] std::size_t index(std::int32_t x, std::int32_t y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
  }
  [[nodiscard]] bool inside(std::int32_t x, std::int32_t y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  [[nodiscard]] Occupancy at(std::int32_t x, std::int32_t y) const { return grid_.occupancy(CellKey{x, y}); }
  [[nodiscard]] Eigen::Vector2d centre(std::size_t i) const {
    return grid_.lattice().centreOf(CellKey{static_cast<std::int32_t>(i % static_cast<std::size_t>(width_)),
                                            static_cast<std::int32_t>(i / static_cast<std::size_t>(width_))});
  }
  [[nodiscard]] std::optional<CellKey> cellOf(const Eigen::Vector2d& p) const {
    const auto key = grid_.lattice().tryKeyAt(p);
    if (!key || !inside(key->x, key->y)) return std::nullopt;
    return key;
  }

  // No occupied cell (nor the grid's edge) within the disc at cell (x, y)'s centre.
  [[nodiscard]] bool discClear(std::int32_t x, std::int32_t y) const {
    for (const auto& [dx, dy] : disc_) {
      if (!inside(x + dx, y + dy) || at(x + dx, y + dy) == Occupancy::Occupied) return false;
    }
    return true;
  }
  // The disc swept from 'a' to 'b', sampled half a cell apart; with 'known', every sample's cell
  // must be free as well (the planner keeps to mapped space).
  [[nodiscard]] bool segmentClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, bool known) const {
    const double step = 0.5 * grid_.resolution();
    const int samples = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int i = 0; i <= samples; ++i) {
      const auto key = cellOf(a + (b - a) * (static_cast<double>(i) / samples));
      if (!key || (known && at(key->x, key->y) != Occupancy::Free) || !discClear(key->x, key->y)) return false;
    }
    return true;
  }

  // Clear free cells, stamped once for a search: every occupied cell blocks the disc round it.
  void markClear() {
    const std::size_t n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    clear_.assign(n, 0);
    for (std::int32_t y = 0; y < height_; ++y) {
      for (std::int32_t x = 0; x < width_; ++x) {
        const bool edge = x < reach_ || y < reach_ || x >= width_ - reach_ || y >= height_ - reach_;
        clear_[index(x, y)] = at(x, y) == Occupancy::Free && (!edge || discClear(x, y));
      }
    }
    for (std::int32_t y = 0; y < height_; ++y) {
      for (std::int32_t x = 0; x < width_; ++x) {
        if (at(x, y) != Occupancy::Occupied) continue;
        for (const auto& [dx, dy] : disc_) {
          if (inside(x + dx, y + dy)) clear_[index(x + dx, y + dy)] = 0;
        }
      }
    }
  }
  [[nodiscard]] bool clear(std::size_t i) const { return clear_[i] != 0; }

  // Frontier cells (free, with an unknown 4-neighbour) of regions (8-connected) of at least
  // 'min_cells' cells: 1 where such a cell is, else 0.
  [[nodiscard]] std::vector<std::uint8_t> frontier(std::size_t min_cells) const {
    const std::size_t n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    std::vector<std::uint8_t> edge(n, 0), kept(n, 0), seen(n, 0);
    for (std::int32_t y = 0; y < height_; ++y) {
      for (std::int32_t x = 0; x < width_; ++x) {
        if (at(x, y) != Occupancy::Free) continue;
        const std::int32_t nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
        for (int k = 0; k < 4; ++k) {
          if (inside(nx[k], ny[k]) && at(nx[k], ny[k]) == Occupancy::Unknown) edge[index(x, y)] = 1;
        }
      }
    }
    std::vector<std::size_t> region, stack;
    for (std::size_t start = 0; start < n; ++start) {
      if (!edge[start] || seen[start]) continue;
      region.clear();
      stack.assign(1, start);
      seen[start] = 1;
      while (!stack.empty()) {
        const std::size_t i = stack.back();
        stack.pop_back();
        region.push_back(i);
        const auto x = static_cast<std::int32_t>(i % static_cast<std::size_t>(width_));
        const auto y = static_cast<std::int32_t>(i / static_cast<std::size_t>(width_));
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            if (!inside(x + dx, y + dy)) continue;
            const std::size_t j = index(x + dx, y + dy);
            if (edge[j] && !seen[j]) {
              seen[j] = 1;
              stack.push_back(j);
            }
          }
        }
      }
      if (region.size() >= min_cells) {
        for (const std::size_t i : region) kept[i] = 1;
      }
    }
    return kept;
  }

  // 'mask' grown by the disc: the cells from whose centre the disc reaches a marked cell.
  [[nodiscard]] std::vector<std::uint8_t> grown(const std::vector<std::uint8_t>& mask) const {
    std::vector<std::uint8_t> out(mask.size(), 0);
    for (std::int32_t y = 0; y < height_; ++y) {
      for (std::int32_t x = 0; x < width_; ++x) {
        if (!mask[index(x, y)]) continue;
        for (const auto& [dx, dy] : disc_) {
          if (inside(x + dx, y + dy)) out[index(x + dx, y + dy)] = 1;
        }
      }
    }
    return out;
  }

  struct Search {
    std::optional<std::size_t> goal;
    std::vector<Eigen::Vector2d> path;  // Cell centres, start first.
    std::size_t expanded = 0;
  };
  // Dijkstra over the clear cells (8-connected) from 'start' to the nearest cell that 'wanted'
  // accepts; markClear() first.
  [[nodiscard]] Search nearest(std::size_t start, const std::function<bool(std::size_t)>& wanted) const {
    Search search;
    const std::size_t n = clear_.size();
    std::vector<double> cost(n, std::numeric_limits<double>::infinity());
    std::vector<std::int64_t> parent(n, -1);
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    cost[start] = 0.0;
    open.emplace(0.0, start);
    const double res = grid_.resolution();
    while (!open.empty()) {
      const auto [c, i] = open.top();
      open.pop();
      if (c > cost[i]) continue;
      ++search.expanded;
      if (wanted(i)) {
        search.goal = i;
        break;
      }
      const auto x = static_cast<std::int32_t>(i % static_cast<std::size_t>(width_));
      const auto y = static_cast<std::int32_t>(i / static_cast<std::size_t>(width_));
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || !inside(x + dx, y + dy)) continue;
          const std::size_t j = index(x + dx, y + dy);
          if (!clear_[j]) continue;
          // A diagonal step keeps to cells whose two side neighbours are clear as well.
          if (dx != 0 && dy != 0 && (!clear_[index(x + dx, y)] || !clear_[index(x, y + dy)])) continue;
          const double next = c + res * (dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0);
          if (!(next < cost[j])) continue;
          cost[j] = next;
          parent[j] = static_cast<std::int64_t>(i);
          open.emplace(next, j);
        }
      }
    }
    if (!search.goal) return search;
    for (std::int64_t i = static_cast<std::int64_t>(*search.goal); i >= 0; i = parent[static_cast<std::size_t>(i)]) {
      search.path.push_back(centre(static_cast<std::size_t>(i)));
    }
    std::reverse(search.path.begin(), search.path.end());
    return search;
  }

 private:
  const UniformGrid& grid_;
  std::int32_t width_, height_;
  int reach_ = 1;
  std::vector<std::pair<int, int>> disc_;
  std::vector<std::uint8_t> clear_;
};

}  // namespace

explore::ExploreResult exploreNearestFrontier(const sim::World& world, double resolution,
                                              const explore::ExploreOptions& options,
                                              const std::function<void(const explore::ExploreProgress&)>& progress) {
  const double radius = world.robot.diameter / 2.0;
  const double plan_radius = radius + options.clearance_margin;
  GridConfig config;
  config.origin = world.map.origin;
  config.size = world.map.size;
  config.resolution = resolution;
  UniformGrid map(config);
  FrontierGrid cells(map, plan_radius);
  FrontierGrid bare(map, radius);
  const explore::ReachableSpace reachable(world, resolution, radius);
  explore::ExploreLoop loop(world, options);
  explore::ExploreResult& result = loop.result();
  InsertOptions insert;
  insert.no_return_free_length = world.lidar.range_max;
  ScanInserter<BeamModel> inserter(BeamModel(), insert);
  const auto min_cells = static_cast<std::size_t>(std::ceil(options.min_frontier / resolution));

  // Searches 'grid' (clear for 'clearance') for the nearest frontier from 'from' and drives
  // there; false when none is reachable.
  auto goToNearest = [&](FrontierGrid& grid, double clearance, const Eigen::Vector2d& from) {
    grid.markClear();
    // Frontier cells within 1 m of a goal already reached or given up are passed over: the goal
    // near them did not resolve them (a border at the edge of what the lidar can see), and the
    // grown mask would otherwise offer the cell next to each spent goal, one after another. So
    // are those nearer the world's edge than the robot may go: what lies beyond is not the
    // world to map (the tree explorer's goals keep the same distance).
    std::vector<std::uint8_t> raw = grid.frontier(min_cells);
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] && (!world.map.contains(grid.centre(i), plan_radius) || loop.isSpent(grid.centre(i), 1.0))) raw[i] = 0;
    }
    // The goal is the nearest clear cell whose disc reaches a frontier cell: the frontier cells
    // themselves lie on the edge of the known free space and are seldom clear positions.
    const std::vector<std::uint8_t> frontier = grid.grown(raw);
    // A robot that drifted within the clearance of a wall starts from the nearest clear cell
    // within 0.3 m, which it first drives to.
    const auto here = grid.cellOf(from);
    if (!here) return false;
    std::optional<std::size_t> start;
    double best = 0.3;
    const int window = static_cast<int>(std::ceil(0.3 / resolution));
    for (int dy = -window; dy <= window; ++dy) {
      for (int dx = -window; dx <= window; ++dx) {
        if (!grid.inside(here->x + dx, here->y + dy)) continue;
        const std::size_t i = grid.index(here->x + dx, here->y + dy);
        const double d = (grid.centre(i) - from).norm();
        if (grid.clear(i) && d <= best) {
          best = d;
          start = i;
        }
      }
    }
    if (!start) return false;
    auto wanted = [&](std::size_t i) {
      if (!frontier[i]) return false;
      const Eigen::Vector2d g = grid.centre(i);
      return world.map.contains(g, clearance) && !loop.isSpent(g);
    };
    FrontierGrid::Search search = grid.nearest(*start, wanted);
    ++result.plans;
    result.expanded += search.expanded;
    if (!search.goal) return false;
    search.path.front() = from;
    loop.setGoal(search.path.back());
    ++result.goals;
    loop.drive(planning::smoothPath(search.path, [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      return grid.segmentClear(a, b, true);
    }));
    return true;
  };
  // The nearest frontier with the planning margin; when none is reachable so, with the bare
  // radius, as the tree explorer falls back to it (a doorway the map draws a few centimetres
  // wider than the robot: without this the baseline stopped at 34% of Willow Garage and 42% of
  // the TurtleBot3 house once the simulator's walls were as thick as their maps draw them).
  auto chooseGoal = [&](const Eigen::Vector2d& from) {
    if (goToNearest(cells, plan_radius, from)) return true;
    if (!goToNearest(bare, radius, from)) return false;
    ++result.bare_radius_goals;
    return true;
  };
  // The rest of the path, checked with the bare radius as the tree explorer checks it; a blocked
  // path or goal sends the robot to the nearest frontier again (Yamauchi's rule).
  auto check = [&](const Eigen::Vector2d& at) {
    const std::vector<Eigen::Vector2d>& path = loop.path();
    const Eigen::Vector2d goal = *loop.goal();
    const std::size_t next = loop.nextPoint();
    bool clear = cells.cellOf(goal) && map.occupancy(goal) == Occupancy::Free;
    if (clear && next < path.size() && bare.segmentClear(at, at, false)) {
      const std::vector<Eigen::Vector2d> way = loop.wayAhead(at);
      for (std::size_t i = 1; clear && i < way.size(); ++i) clear = bare.segmentClear(way[i - 1], way[i], false);
    }
    for (std::size_t i = next + 1; clear && i < path.size(); ++i) clear = bare.segmentClear(path[i - 1], path[i], false);
    if (clear) return;
    ++result.replans;
    loop.nextGoal(at, false);
  };
  explore::ExploreLoop::Hooks hooks;
  hooks.insert = [&](const ScanRecord& record) { inserter.insertScan(map, record.true_pose, record.scan); };
  hooks.coverage = [&] {
    if (reachable.centres().empty()) return 0.0;
    std::size_t free = 0;
    for (const Eigen::Vector2d& c : reachable.centres()) free += map.occupancy(c) == Occupancy::Free;
    return static_cast<double>(free) / static_cast<double>(reachable.centres().size());
  };
  hooks.choose = chooseGoal;
  hooks.check = check;
  return loop.run(hooks, progress);
}

}  // namespace agm::bench
