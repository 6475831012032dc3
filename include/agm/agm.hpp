#pragma once
// The header-only part of agm: maps (agm::core) and sensors (agm::sensor). The compiled
// libraries agm::sim and agm::io have their own headers under agm/sim and agm/io.
#include "agm/core.hpp"
#include "agm/sensor.hpp"
