// libFuzzer target: the ROS map reader (readRosMap: the YAML and the PGM it names). The input
// is the YAML text, a NUL byte, then the bytes of the image, which is written as 'map.pgm'
// beside the YAML (seeds name it so; a YAML naming anything else reads a missing file). It
// must return a map or throw agm::Error.
#include "fuzz_util.hpp"

#include "agm/core/error.hpp"
#include "agm/io/ros_map.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t split = input.find('\0');
  const std::string_view yaml = input.substr(0, split);
  const std::string_view image =
      split == std::string_view::npos ? std::string_view() : input.substr(split + 1);
  const std::string yaml_path = agm::fuzz::writeScratch("map.yaml", yaml);
  (void)agm::fuzz::writeScratch("map.pgm", image);
  try {
    const agm::io::RosMap map = agm::io::readRosMap(yaml_path);
    agm::fuzz::require(!map.image.empty() && map.image.type() == CV_8UC1,
                       "a map that loads has an 8-bit grey image");
    agm::fuzz::require(map.resolution > 0.0, "a map that loads has a positive resolution");
    for (int row = 0; row < map.height(); ++row) {
      for (int col = 0; col < map.width(); ++col) (void)map.classify(col, row);
    }
  } catch (const agm::Error&) {
  }
  return 0;
}
