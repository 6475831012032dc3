#pragma once
// The exploration baseline: Yamauchi's nearest-frontier explorer (1997) on a flat grid, in the
// same simulator as agm::explore. Written apart from the tree's code: a UniformGrid for the
// map, frontier cells (free cells with an unknown 4-neighbour) grouped 8-connected into
// regions, one Dijkstra search over the clear free cells from the robot to the nearest clear
// cell within the robot's clearance of a region long enough to count, that search's path
// smoothed by line of sight, and a new choice when the map blocks the rest of the path. It
// runs in agm::explore's ExploreLoop (the simulator, dwelling, settling, retries, scoring)
// with the same options, so the two explorers differ only in the map and the choice of goals.

#include "agm/explore/explorer.hpp"
#include "agm/sim/world.hpp"

#include <functional>

namespace agm::bench {

// Explores 'world' (its trajectory ignored) into a flat grid of 'resolution'. The result's
// 'expanded' counts the Dijkstra searches' settled cells; 'goals' the frontier goals chosen.
[[nodiscard]] explore::ExploreResult exploreNearestFrontier(
    const sim::World& world, double resolution, const explore::ExploreOptions& options,
    const std::function<void(const explore::ExploreProgress&)>& progress = {});

}  // namespace agm::bench
