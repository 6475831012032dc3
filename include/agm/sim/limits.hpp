#pragma once
// The bounds every simulated World must keep, so that each value handed to Box2D is one it
// accepts and each run's time and memory stay bounded. The world reader (world_file.hpp)
// reports a value past them with its file, line and field; PhysicsWorld and Simulator check
// them again for worlds built in code.
//
// Where the numbers come from (Box2D 2.4, single precision, b2_common.h):
// - b2_linearSlop is 5 mm: shapes, robots and rays shorter than twice that collide or cast
//   unreliably (a zero-length ray, or a zero-area robot whose density becomes infinite, trips
//   an assertion). kMinFeature is 1 cm.
// - a float resolves about a millimetre 10 km from the origin (ulp(16384) = 2 mm), so the
//   map, with the robot's mounting offset and range on top, stays within kMaxCoordinate.
// - a body moves at most b2_maxTranslation (2 m) and b2_maxRotation (pi / 2) a step; faster
//   commands are silently clipped, so max_speed / physics_rate and max_turn_rate /
//   physics_rate must stay below them.
// - the broad phase keeps every pair of overlapping fixtures (8 bytes each, in an int-sized
//   buffer): thousands of shapes piled on one point make it quadratic, and past ~2^28 pairs it
//   overflows. kMaxOverlappingPairs bounds it.

#include "agm/core/angle.hpp"

#include <cstddef>

namespace agm::sim::limits {

inline constexpr double kMinFeature = 0.01;         // Metres: robot, shapes, range_max.
inline constexpr double kMaxCoordinate = 10000.0;   // Metres from (0, 0).
inline constexpr double kMaxMountingOffset = 10.0;  // Metres from the robot's centre.
inline constexpr double kMaxRange = 1000.0;         // lidar.range_max, metres.
inline constexpr int kMaxBeams = 10000;             // A scan; real 2D lidars have <= ~6,500.
// Noise sigmas. More bearing noise than pi is a random bearing, and 1e308 made a ray's end
// infinite (found by fuzz_simulation); more range noise than the longest range is no reading.
inline constexpr double kMaxBearingNoise = kPi;  // Radians.
inline constexpr double kMaxRangeNoise = kMaxRange;            // Metres.
// Odometry noise: the paper's Q is 0.1 m (0.02 rad) per square-root metre at scale 1; a
// scale of 1e300 drove positions to infinity.
inline constexpr double kMaxOdometrySigma = 100.0;  // m or rad per square-root metre.
inline constexpr double kMaxOdometryScale = 1000.0;
inline constexpr double kMinLidarRate = 0.1;        // Hz.
inline constexpr double kMaxLidarRate = 100.0;      // Hz.
inline constexpr double kMaxPhysicsRate = 10000.0;  // Hz.
inline constexpr double kMaxStepTranslation = 2.0;  // b2_maxTranslation, metres a step.
inline constexpr double kMaxStepRotation = 1.5707963267948966;  // b2_maxRotation, rad a step.
inline constexpr double kMaxBlockedTimeout = 3600.0;           // Seconds.
inline constexpr double kMaxLookahead = kMaxCoordinate;        // trajectory.lookahead, metres.
inline constexpr double kMaxTurnInPlace = kPi;                 // trajectory.turn_in_place, radians.
inline constexpr double kMaxCornerCut = 1.0;                   // trajectory.corner_cut, metres.
// trajectory.speed_gain and turn_gain, 1/s: a gain past the physics rate (10,000 Hz at most)
// only clips at the robot's limits, so more is no different.
inline constexpr double kMaxFollowerGain = kMaxPhysicsRate;
[[nodiscard]] constexpr bool isFollowerGain(double gain) { return gain > 0.0 && gain <= kMaxFollowerGain; }
inline constexpr std::size_t kMaxObstacles = 10000;             // Entries of 'obstacles'.
inline constexpr std::size_t kMaxOverlappingPairs = 1000000;    // Broad-phase pairs (8 MB).

}  // namespace agm::sim::limits
