// libFuzzer target: insertScan fed arbitrary poses, mountings, scan geometry and ranges (NaN,
// +-inf, huge, negative, denormal) into small maps: the paper's tree (growing, within a small
// max_extent), a quadtree that may not grow, and a flat grid, with both inverse models. It must
// either insert (skipping and counting bad readings) or throw agm::Error for a bad pose or
// scan, and leave every map valid: values inside the clamp range, the node budget kept.
#include "fuzz_util.hpp"

#include "agm/core/adaptive_grid.hpp"
#include "agm/core/error.hpp"
#include "agm/core/uniform_grid.hpp"
#include "agm/sensor/paper_model.hpp"
#include "agm/sensor/scan_inserter.hpp"

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace {

// Mostly the values that break arithmetic, sometimes any double at all.
double pickDouble(FuzzedDataProvider& in) {
  static constexpr double kSpecial[] = {
      0.0, -0.0, 1.0, -1.0, 0.5, 3.0, 8.0, 1e-300, 4.9e-324, 1e6, -1e6, 1e12, -1e12, 1e30, -1e30,
      std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
      std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::quiet_NaN(), 3.14159265358979, -3.14159265358979, 6.28318530718};
  switch (in.ConsumeIntegralInRange<int>(0, 3)) {
    case 0: return in.PickValueInArray(kSpecial);
    case 1: return in.ConsumeFloatingPointInRange<double>(-20.0, 20.0);
    case 2: return in.ConsumeFloatingPoint<double>();
    default: return static_cast<double>(in.ConsumeIntegral<std::int16_t>()) / 64.0;
  }
}

float pickRange(FuzzedDataProvider& in) {
  static constexpr float kSpecial[] = {
      0.0f, -0.0f, -1.0f, 0.05f, 1.0f, 7.99f, 8.0f, 1e6f, 1e12f, 1e30f,
      std::numeric_limits<float>::max(), std::numeric_limits<float>::denorm_min(),
      std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
      std::numeric_limits<float>::quiet_NaN()};
  switch (in.ConsumeIntegralInRange<int>(0, 2)) {
    case 0: return in.PickValueInArray(kSpecial);
    case 1: return in.ConsumeFloatingPointInRange<float>(0.0f, 12.0f);
    default: return in.ConsumeFloatingPoint<float>();
  }
}

agm::GridConfig smallConfig() {
  agm::GridConfig config;
  config.origin = {0.0, 0.0};
  config.size = {8.1, 8.1};
  config.resolution = 0.1;
  config.max_extent = 30.0;    // The root grows to 24.3 m at most, so inputs stay fast.
  config.max_nodes = 200'000;  // And the budget is small enough to be reached.
  return config;
}

template <class Map>
void checkValid(const Map& map) {
  const agm::OccupancyRules& rules = map.rules();
  auto check = [&](agm::LogOdds value) {
    agm::fuzz::require(value.isUnknown() || (value.steps() >= rules.clampMin().steps() &&
                                             value.steps() <= rules.clampMax().steps()),
                       "every value stays inside the clamp range");
  };
  if constexpr (std::is_same_v<Map, agm::UniformGrid>) {
    map.forEachCell([&](agm::CellKey, agm::LogOdds value) { check(value); });
  } else {
    agm::fuzz::require(map.nodeCount() <= map.config().max_nodes, "the node budget holds");
    map.forEachLeaf([&](const auto& leaf) { check(leaf.value); });
  }
}

template <class Map, class Model>
void insertInto(Map& map, const Model& model, const agm::InsertOptions& options,
                const agm::Pose2D& pose, const agm::LaserScan& scan) {
  try {
    agm::ScanInserter<Model> inserter(model, options);
    const agm::InsertStats stats = inserter.insertScan(map, pose, scan);
    agm::fuzz::require(stats.beams == scan.size(), "every beam is counted");
    agm::fuzz::require(stats.beams_used + stats.skipped_invalid + stats.skipped_below_min +
                               stats.skipped_no_return + stats.skipped_outside ==
                           scan.size(),
                       "every beam is used or skipped, once");
  } catch (const agm::Error&) {
    // A non-finite pose or bad scan geometry, or the node budget: the map stays valid.
  }
  checkValid(map);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const agm::Pose2D pose{pickDouble(in), pickDouble(in), pickDouble(in)};
  agm::LaserScan scan;
  scan.mounting = {pickDouble(in) / 16.0, pickDouble(in) / 16.0, pickDouble(in)};
  scan.angle_min = pickDouble(in);
  scan.angle_increment = pickDouble(in) / 64.0;
  scan.range_min = in.ConsumeBool() ? 0.05 : pickDouble(in);
  scan.range_max = in.ConsumeBool() ? 8.0 : pickDouble(in);
  const bool per_beam_angles = in.ConsumeIntegralInRange<int>(0, 7) == 0;
  const bool mismatched_angles = in.ConsumeIntegralInRange<int>(0, 15) == 0;
  agm::InsertOptions options;
  options.no_return_free_length = in.ConsumeBool() ? -1.0 : pickDouble(in);
  const bool paper = in.ConsumeBool();
  const std::size_t beams = in.ConsumeIntegralInRange<std::size_t>(0, 48);
  for (std::size_t i = 0; i < beams && in.remaining_bytes() > 0; ++i) {
    scan.ranges.push_back(pickRange(in));
    if (per_beam_angles) scan.angles.push_back(static_cast<float>(pickDouble(in)));
  }
  if (mismatched_angles) scan.angles.push_back(0.0f);
  // KNOWN BUGS, reported; worked around here until they are fixed (then delete this block):
  // 1. sensor/ray_param.hpp: a ray shorter than about 1e-308 m along an axis makes
  //    RayParam's 1 / delta infinite, its crossing times NaN, and the walk loop forever.
  // 2. sensor/paper_model.hpp: a beam shorter than about 1e-154 m, or an angular width below
  //    about 1e-154 rad, squares to 0, a term becomes 0 / 0 = NaN, and LogOddsDelta::fromValue
  //    converts NaN to long (undefined behaviour).
  // A scan makes such beams only from a range_max, a no-return free length or an
  // angle_increment that small, so those are kept at 0 or at least 1e-100 here.
  auto not_tiny = [](double& value) {
    if (value != 0.0 && std::abs(value) < 1e-100) value = std::copysign(1e-100, value);
  };
  not_tiny(scan.range_max);
  not_tiny(options.no_return_free_length);
  not_tiny(scan.angle_increment);

  const agm::GridConfig config = smallConfig();
  agm::AdaptiveGrid<9> tree(config);
  agm::GridConfig fixed_config = config;
  fixed_config.allow_growth = false;
  agm::AdaptiveGrid<4> quad(fixed_config);
  agm::UniformGrid flat(config);
  // Two scans from the same pose: the second meets leaves the first one split and merged.
  for (int pass = 0; pass < 2; ++pass) {
    if (paper) {
      const agm::PaperModel model;
      insertInto(tree, model, options, pose, scan);
      insertInto(quad, model, options, pose, scan);
      insertInto(flat, model, options, pose, scan);
    } else {
      const agm::BeamModel model;
      insertInto(tree, model, options, pose, scan);
      insertInto(quad, model, options, pose, scan);
      insertInto(flat, model, options, pose, scan);
    }
  }
  agm::fuzz::require(tree.bounds().sizes().x() <= config.max_extent,
                     "the tree grows no further than max_extent");
  return 0;
}
