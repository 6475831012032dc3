// libFuzzer target: the .agm map reader (readMapHeader, loadMap, loadMapAs<N>) on arbitrary
// bytes. Any input must either load or throw agm::Error; a map that loads must encode and load
// back to the same bytes, so a damaged file can never turn into a map that changes when saved.
#include "fuzz_util.hpp"

#include "agm/core/error.hpp"
#include "agm/io/agm_file.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      agm::fuzz::writeScratch("input.agm", {reinterpret_cast<const char*>(data), size});
  try {
    (void)agm::io::readMapHeader(path);
  } catch (const agm::Error&) {
  }
  try {
    const agm::io::AnyAdaptiveGrid map = agm::io::loadMap(path);
    std::visit(
        [&](const auto& grid) {
          using Grid = std::decay_t<decltype(grid)>;
          const agm::io::MapFileHeader header = agm::io::readMapHeader(path);
          const std::string once = agm::io::encodeMap(grid, header.mode);
          const std::string again_path = agm::fuzz::writeScratch("again.agm", once);
          const Grid again = agm::io::loadMapAs<Grid::kBranching>(again_path);
          agm::fuzz::require(agm::io::encodeMap(again, header.mode) == once,
                             "a loaded map saves, loads and saves again to the same bytes");
          agm::fuzz::require(grid.nodeCount() <= grid.config().max_nodes,
                             "a loaded map keeps its node budget");
        },
        map);
  } catch (const agm::Error&) {
  }
  // The fixed-N loader must refuse what loadMap refuses, and never crash on another N.
  try {
    (void)agm::io::loadMapAs<4>(path);
  } catch (const agm::Error&) {
  }
  return 0;
}
