#pragma once
// agm::core: the maps, their cells and their values. Depends only on the standard library
// and Eigen.
#include "agm/core/adaptive_grid.hpp"
#include "agm/core/cell_code.hpp"
#include "agm/core/cell_key.hpp"
#include "agm/core/error.hpp"
#include "agm/core/grid_config.hpp"
#include "agm/core/lattice.hpp"
#include "agm/core/log_odds.hpp"
#include "agm/core/map_agreement.hpp"
#include "agm/core/occupancy.hpp"
#include "agm/core/uniform_grid.hpp"
