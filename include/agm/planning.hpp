#pragma once
// agm::planning: clearance tests, path planning and smoothing on the tree.
#include "agm/planning/clearance.hpp"
#include "agm/planning/frontiers.hpp"
#include "agm/planning/plan_path.hpp"
#include "agm/planning/smooth_path.hpp"
