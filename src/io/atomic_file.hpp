#pragma once
// The public header moved to agm/io/atomic_file.hpp; kept so agm_io's sources include it as before.
#include "agm/io/atomic_file.hpp"
