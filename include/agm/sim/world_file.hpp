#pragma once
// World files (worlds/*.yaml; the schema is in worlds/README.md). Reading is strict: an
// unknown key, a missing field, a wrong type, a non-positive size, a degenerate polygon, an
// obstacle outside the map, a start pose or waypoint inside an obstacle, or an image that is
// missing or not a PGM/PNG throws agm::Error naming the file, line and column, the field and
// what was expected, e.g. "worlds/x.yaml:12:5: field 'obstacles[3].radius': expected a
// positive number, got '-1'".

#include "agm/sim/world.hpp"

#include <string>

namespace agm::sim {

// Reads the world file at 'path'. Relative paths inside it ('image') are relative to its folder.
[[nodiscard]] World loadWorld(const std::string& path);

// Parses 'text' as a world file called 'file_name' in messages; relative paths inside it are
// relative to 'base_dir'.
[[nodiscard]] World parseWorld(const std::string& text, const std::string& file_name,
                               const std::string& base_dir = ".");

}  // namespace agm::sim
