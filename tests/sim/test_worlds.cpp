// Every world in worlds/ (and Willow Garage with its extended tour) loads and simulates its whole
// tour, reaching every waypoint.
#include "agm/sim/simulator.hpp"
#include "agm/sim/world_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace agm::sim {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> worldFiles() {
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(AGM_SOURCE_DIR "/worlds")) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Worlds, TheIssueListIsShipped) {
  const std::vector<std::string> names = worldFiles();
  for (const char* required : {"office50", "small_room", "maze", "warehouse", "turtlebot3_house",
                               "willow_garage"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
  }
}

class EveryWorld : public ::testing::TestWithParam<std::string> {};

// Simulates 'path''s whole tour with 60 beams (fewer beams keep the test short; the physics and
// the tour are the same), expecting every waypoint reached and the robot at the last.
void expectWholeTour(const std::string& path, const std::string& name) {
  World world = loadWorld(path);
  EXPECT_EQ(world.name, name);
  world.lidar.beams = 60;
  const auto start = std::chrono::steady_clock::now();
  Simulator simulator(world);
  std::size_t records = 0;
  ScanRecord last;
  const RunSummary summary = simulator.run([&](const ScanRecord& r) {
    ++records;
    last = r;
  });
  const double cpu = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const WaypointEvent& event : summary.events) {
    EXPECT_EQ(event.kind, WaypointEvent::Kind::Reached) << "waypoint " << event.index;
  }
  EXPECT_TRUE(summary.completed());
  EXPECT_EQ(records, summary.scans);
  EXPECT_LT((last.true_pose.position() - world.trajectory.waypoints.back()).norm(), 0.1);
  ::testing::Test::RecordProperty("simulated_seconds", std::to_string(summary.duration));
  ::testing::Test::RecordProperty("path_metres", std::to_string(summary.distance));
  ::testing::Test::RecordProperty("cpu_seconds", std::to_string(cpu));
  std::printf("%s: %zu scans, %.0f s simulated, %.0f m, %.2f s CPU with %d beams\n", path.c_str(), records,
              summary.duration, summary.distance, cpu, world.lidar.beams);
}

TEST_P(EveryWorld, SimulatesItsWholeTour) {
#ifndef AGM_TEST_HAVE_IO
  if (GetParam() == "turtlebot3_house" || GetParam() == "willow_garage") {
    GTEST_SKIP() << "image worlds need agm::io, which is not built";
  }
#endif
  expectWholeTour(AGM_SOURCE_DIR "/worlds/" + GetParam() + ".yaml", GetParam());
}

// Willow Garage with its tour extended to map 99 % (tools/python/extend_tour.py), which
// bench/README.md measures agm explore against.
TEST(Worlds, WillowGaragesExtendedTourIsSimulatedWhole) {
#ifndef AGM_TEST_HAVE_IO
  GTEST_SKIP() << "image worlds need agm::io, which is not built";
#endif
  expectWholeTour(AGM_SOURCE_DIR "/docs/explore/tours/willow_garage_99.yaml", "willow_garage");
}

INSTANTIATE_TEST_SUITE_P(Worlds, EveryWorld, ::testing::ValuesIn(worldFiles()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace agm::sim
