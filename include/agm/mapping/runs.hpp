#pragma once
// Where runs come from: a simulated world (scans produced while the simulator runs, so memory
// does not grow with the tour) and a CARMEN log (held, or streamed from its file).

#include "agm/io/carmen_log.hpp"
#include "agm/mapping/mapping_run.hpp"
#include "agm/sim/world.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace agm::mapping {

// The simulation of 'world' as a run named 'source': the world's extent and robot, true poses
// known, no-return readings cleared as free space to the lidar's range_max (the simulated lidar
// has no false no-returns). Every forEachRecord() simulates the tour again from the start (the
// same scans: the simulator is deterministic); its RunEnd has the simulated seconds and a
// warning for each waypoint that was not reached. Throws agm::Error as sim::Simulator does.
[[nodiscard]] MappingRun simulatedRun(const sim::World& world, const std::string& source);

// 'log' as a run named 'source': its records held, no-returns skipped (clearing along a
// sensor's false no-returns erases walls other scans see), the extent the 'box' of its records
// plus 'margin' metres, and the seconds of its sane timestamps (NaN when they stand still).
[[nodiscard]] MappingRun logRun(io::CarmenLog log, const std::string& source, BoxOf box, double margin);

// The log read by 'log' as a run named 'source', as logRun makes it with BoxOf::Poses, but
// with its records streamed from the file on every pass (MappingRun::replayable), never held.
[[nodiscard]] MappingRun logRun(std::shared_ptr<const io::CarmenLogFile> log, const std::string& source,
                                double margin);

// 'run' (a corrected log's: its poses taken as the truth) with the odometry a robot of
// 'wheel_base' metres would have measured along them: each record's odometry_pose dead-reckoned
// from its true_pose's increments with 'noise' (sim::Odometry), from the generator 'seed', the
// same on every pass. truth_known is set, so the mapping poses are scored against the log's
// own: scan matching judged on real scans. Throws agm::Error for noise that is not finite
// and >= 0 or a wheel base that is not finite and > 0.
[[nodiscard]] MappingRun withSimulatedOdometry(MappingRun run, const sim::OdometryNoise& noise, double wheel_base,
                                               std::uint64_t seed);

// Pairs each record of 'reference' (a corrected log of the same run) with the first unpaired
// record of 'run' whose readings are identical, and keeps its pose as the reference for that
// record (MappingRun::reference, in the reference's order). Returns how many were paired.
// Readings are compared bit for bit (-0.0 is not 0.0), by a 128-bit fingerprint of their bytes,
// so that only the fingerprints and poses of the reference are held (about 50 bytes a scan), not
// its scans.
std::size_t pairReference(MappingRun& run, const io::CarmenLog& reference, const std::string& source);
// The same with the reference streamed from its file (one read, after the three its
// CarmenLogFile makes to survey it).
std::size_t pairReference(MappingRun& run, const io::CarmenLogFile& reference, const std::string& source);

}  // namespace agm::mapping
