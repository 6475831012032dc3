#pragma once
// agm::sensor: scans, poses, ray traversal, inverse sensor models, scan insertion.
#include "agm/core.hpp"
#include "agm/sensor/beam.hpp"
#include "agm/sensor/beam_model.hpp"
#include "agm/sensor/cast_ray.hpp"
#include "agm/sensor/cell_update_set.hpp"
#include "agm/sensor/laser_scan.hpp"
#include "agm/sensor/paper_model.hpp"
#include "agm/sensor/pose2d.hpp"
#include "agm/sensor/ray_param.hpp"
#include "agm/sensor/ray_traversal.hpp"
#include "agm/sensor/scan_inserter.hpp"
