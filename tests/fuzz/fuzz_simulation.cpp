// libFuzzer target: world VALUES, not syntax, run through Box2D. Each input picks the numbers
// of a small world (map, obstacles, robot, lidar, rates, trajectory) from a palette of
// extremes (0, 1e-310, 1e-30, the limits of sim/limits.hpp and just past them, 1e30, 1e300)
// or as raw doubles, writes them as a world file and reads it with parseWorld. A world the
// reader accepts must then simulate without a Box2D assertion, a sanitizer report or a
// non-finite scan or pose; one it refuses must be refused with agm::Error. (Issue 14, item 1.)
#include "agm/core/error.hpp"
#include "agm/sim/limits.hpp"
#include "agm/sim/simulator.hpp"
#include "agm/sim/world_file.hpp"

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

double pick(FuzzedDataProvider& in) {
  namespace L = agm::sim::limits;
  static constexpr double kPalette[] = {
      0.0, 1e-310, 1e-30, 1e-3, 0.005, L::kMinFeature, L::kMinFeature * 0.999, 0.21, 0.42, 1.0,
      2.0, 3.0, 5.0, 8.0, 10.0, L::kMaxMountingOffset * 1.001, 100.0, L::kMaxRange,
      L::kMaxRange * 1.001, L::kMaxLidarRate, L::kMaxPhysicsRate, L::kMaxPhysicsRate * 1.5,
      L::kMaxCoordinate, L::kMaxCoordinate * 1.001, 1e30, 1e300, 6.283185307179586, 0.1, 1e5};
  const int how = in.ConsumeIntegralInRange<int>(0, 3);
  if (how == 0) return in.ConsumeFloatingPoint<double>();
  const double value = kPalette[in.ConsumeIntegralInRange<std::size_t>(0, std::size(kPalette) - 1)];
  return how == 3 ? -value : value;
}

std::string num(double value) { return agm::shortestNumber(value); }

std::string point(FuzzedDataProvider& in) { return "[" + num(pick(in)) + ", " + num(pick(in)) + "]"; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  std::string text = "name: fuzz\nmap:\n  size: " + point(in) + "\n";
  if (in.ConsumeBool()) text += "  origin: " + point(in) + "\n";
  const int obstacles = in.ConsumeIntegralInRange<int>(0, 6);
  if (obstacles > 0) text += "obstacles:\n";
  for (int i = 0; i < obstacles; ++i) {
    switch (in.ConsumeIntegralInRange<int>(0, 3)) {
      case 0:
        text += "  - {type: wall, thickness: " + num(pick(in)) + ", points: [" + point(in) + ", " +
                point(in) + "]}\n";
        break;
      case 1:
        text += "  - {type: box, centre: " + point(in) + ", size: " + point(in) + ", angle: " +
                num(pick(in)) + "}\n";
        break;
      case 2:
        text += "  - {type: circle, centre: " + point(in) + ", radius: " + num(pick(in)) + "}\n";
        break;
      default:
        text += "  - {type: polygon, points: [" + point(in) + ", " + point(in) + ", " + point(in) + "]}\n";
        break;
    }
  }
  text += "robot:\n  start: [" + num(pick(in)) + ", " + num(pick(in)) + ", " + num(pick(in)) + "]\n";
  if (in.ConsumeBool()) text += "  diameter: " + num(pick(in)) + "\n";
  if (in.ConsumeBool()) text += "  max_speed: " + num(pick(in)) + "\n";
  if (in.ConsumeBool()) text += "  max_turn_rate: " + num(pick(in)) + "\n";
  if (in.ConsumeBool()) text += "  max_accel: " + num(pick(in)) + "\n";
  text += "lidar:\n  beams: " + std::to_string(in.ConsumeIntegralInRange<int>(-1, 20001)) + "\n";
  if (in.ConsumeBool()) text += "  range_min: " + num(pick(in)) + "\n";
  if (in.ConsumeBool()) text += "  range_max: " + num(pick(in)) + "\n";
  if (in.ConsumeBool()) text += "  rate: " + num(pick(in)) + "\n";
  if (in.ConsumeBool()) text += "  fov: " + num(pick(in)) + "\n";
  if (in.ConsumeBool()) text += "  angle_min: " + num(pick(in)) + "\n";
  if (in.ConsumeBool()) text += "  range_noise: " + num(pick(in)) + "\n";
  if (in.ConsumeBool()) text += "  bearing_noise: " + num(pick(in)) + "\n";
  if (in.ConsumeBool()) {
    text += "  mounting: [" + num(pick(in)) + ", " + num(pick(in)) + ", " + num(pick(in)) + "]\n";
  }
  text += "trajectory:\n  waypoints: [" + point(in) + "]\n";
  if (in.ConsumeBool()) text += "  tolerance: " + num(pick(in)) + "\n";
  if (in.ConsumeBool()) text += "  blocked_timeout: " + num(pick(in)) + "\n";
  if (in.ConsumeBool()) text += "  lookahead: " + num(pick(in)) + "\n";
  if (in.ConsumeBool()) text += "  turn_in_place: " + num(pick(in)) + "\n";
  if (in.ConsumeBool()) text += "  speed_gain: " + num(pick(in)) + "\n";
  if (in.ConsumeBool()) text += "  turn_gain: " + num(pick(in)) + "\n";
  if (in.ConsumeBool()) text += "  corner_cut: " + num(pick(in)) + "\n";
  if (in.ConsumeBool()) text += "physics_rate: " + num(pick(in)) + "\n";

  agm::sim::World world;
  try {
    world = agm::sim::parseWorld(text, "fuzz.yaml", ".");
  } catch (const agm::Error&) {
    return 0;  // Refused, with a message: fine.
  }
  // AGM_FUZZ_PRINT=1 shows the world of an input being replayed (Box2D's asserts print none).
  if (std::getenv("AGM_FUZZ_PRINT") != nullptr) std::fputs(text.c_str(), stderr);
  // Accepted: Box2D must take it. The first scan needs no physics step; a few more follow when
  // a scan costs at most 200 steps, so that one input stays within the fuzzer's time limit.
  agm::sim::Simulator simulator(world);
  const double steps_per_scan = world.physics_rate / world.lidar.rate;
  const int scans = steps_per_scan <= 200.0 ? 4 : 1;
  for (int i = 0; i < scans; ++i) {
    const auto record = simulator.next();
    if (!record) break;
    if (!record->true_pose.isFinite()) {
      std::fprintf(stderr, "fuzz_simulation: non-finite pose\n%s", text.c_str());
      std::abort();
    }
    for (const float range : record->scan.ranges) {
      if (!std::isfinite(range) || range < 0.0f ||
          static_cast<double>(range) > world.lidar.range_max * (1.0 + 1e-6)) {
        std::fprintf(stderr, "fuzz_simulation: range %g outside [0, range_max]\n%s",
                     static_cast<double>(range), text.c_str());
        std::abort();
      }
    }
  }
  return 0;
}
