#include "map_runs.hpp"

#include <map>
#include <mutex>
#include <tuple>

namespace agm::bench {

void insertAll(OctomapSlice& map, const Dataset& data) {
  for (const ScanRecord& record : data.records) map.insertScan(record.true_pose, record.scan, data.insert);
}

void insertAll(TextbookGrid& map, const Dataset& data) {
  for (const ScanRecord& record : data.records) {
    map.insertScan(record.true_pose, record.scan, data.insert.no_return_free_length);
  }
}

TextbookShape textbookShape(const Dataset& data, double resolution) {
  const UniformGrid like(data.config(resolution));
  return {like.config().origin.x(), like.config().origin.y(), like.width(), like.height(), like.resolution()};
}

namespace {

template <class Map, class Make>
const Map& cached(const std::string& name, double resolution, Make&& make) {
  static std::mutex mutex;
  static std::map<std::pair<std::string, double>, std::unique_ptr<Map>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[{name, resolution}];
  if (!slot) slot = make(dataset(name));
  return *slot;
}

}  // namespace

const UniformGrid& builtUniform(const std::string& name, double resolution) {
  return cached<UniformGrid>(name, resolution, [&](const Dataset& data) {
    auto map = std::make_unique<UniformGrid>(data.config(resolution));
    insertAll(*map, data);
    return map;
  });
}

const TextbookGrid& builtTextbook(const std::string& name, double resolution) {
  return cached<TextbookGrid>(name, resolution, [&](const Dataset& data) {
    auto map = std::make_unique<TextbookGrid>(textbookShape(data, resolution));
    insertAll(*map, data);
    return map;
  });
}

template <int N>
const AdaptiveGrid<N>& builtTree(const std::string& name, double resolution) {
  return cached<AdaptiveGrid<N>>(name, resolution, [&](const Dataset& data) {
    auto map = std::make_unique<AdaptiveGrid<N>>(data.config(resolution));
    insertAll(*map, data);
    map->compact();
    return map;
  });
}

template const AdaptiveGrid<9>& builtTree<9>(const std::string&, double);
template const AdaptiveGrid<4>& builtTree<4>(const std::string&, double);

const OctomapSlice& builtOctomap(const std::string& name, double resolution) {
  return cached<OctomapSlice>(name, resolution, [&](const Dataset& data) {
    auto map = std::make_unique<OctomapSlice>(data.config(resolution).resolution);
    insertAll(*map, data);
    return map;
  });
}

}  // namespace agm::bench

#include "agm/io/agm_file.hpp"

namespace agm::bench {

template <int N>
FileSizes agmFileSizes(const AdaptiveGrid<N>& map) {
  return {static_cast<std::size_t>(io::serializedSize(map, io::SaveMode::Lossless)),
          static_cast<std::size_t>(io::serializedSize(map, io::SaveMode::MaxLikelihood))};
}
template FileSizes agmFileSizes<9>(const AdaptiveGrid<9>&);
template FileSizes agmFileSizes<4>(const AdaptiveGrid<4>&);

std::size_t uniformRawBytes(const UniformGrid& grid) {
  return static_cast<std::size_t>(io::serializedSize(grid));
}

std::size_t uniformPgmBytes(const UniformGrid& grid) {
  // map_saver's P5 PGM: the text header, then one byte per cell.
  const std::string header = "P5\n" + std::to_string(grid.width()) + " " + std::to_string(grid.height()) + "\n255\n";
  return header.size() + grid.cellCount();
}

}  // namespace agm::bench
