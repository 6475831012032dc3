// libFuzzer target: the world-file parser (parseWorld) on arbitrary text. It must return a
// world or throw agm::Error; 'image' paths resolve against an empty scratch folder.
#include "fuzz_util.hpp"

#include "agm/core/error.hpp"
#include "agm/sim/world_file.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)agm::sim::parseWorld(text, "fuzz.yaml", agm::fuzz::scratchDir().string());
  } catch (const agm::Error&) {
  }
  return 0;
}
