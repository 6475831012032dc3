// The C++ side of the Python tests: the same work as the bindings do, through the C++ API only,
// printed or saved, so that tests/python can compare the module against C++ on the same input.
//
//   agm_py_reference map-log LOG COUNT TREE OX OY A B RES OUT [paper]
//                                                               first COUNT scans of a CARMEN log
//                                                               at their true poses; TREE 9, 4
//                                                               or uniform; the beam model or
//                                                               PaperModel; saves OUT
//   agm_py_reference map-world WORLD COUNT RES OUT.agm          first COUNT simulated scans into
//                                                               an AdaptiveGrid<9> of the world's
//                                                               extent
//   agm_py_reference query MAP.agm POINTS                       per "x y" line: class, log-odds
//   agm_py_reference cast MAP.agm RAYS                          per "ox oy dx dy max" line:
//                                                               distance x y, or "none"
//   agm_py_reference plan MAP.agm SX SY GX GY RADIUS            status, length, waypoints
//   agm_py_reference match MAP.agm LOG INDEX DX DY DTHETA       record INDEX's scan matched from
//                                                               its true pose moved by DX DY
//                                                               DTHETA: x y theta found score
//   agm_py_reference track LOG COUNT OX OY A B RES              PoseTracker over the first COUNT
//                                                               scans (odometry poses), each
//                                                               inserted at its tracked pose:
//                                                               x y theta per scan
// Numbers are printed with 17 significant digits, so they read back as exactly the same doubles.

#include "agm/agm.hpp"
#include "agm/io/agm_file.hpp"
#include "agm/io/carmen_log.hpp"
#include "agm/matching/pose_tracker.hpp"
#include "agm/matching/scan_matcher.hpp"
#include "agm/planning.hpp"
#include "agm/sim/simulator.hpp"
#include "agm/sim/world_file.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

double number(const char* text) { return std::strtod(text, nullptr); }

template <class Map>
void mapLog(Map& map, const agm::io::CarmenLog& log, std::size_t count, bool paper) {
  agm::ScanInserter<agm::BeamModel> beam;
  agm::ScanInserter<agm::PaperModel> paper_model;
  for (std::size_t i = 0; i < count && i < log.records.size(); ++i) {
    if (paper) {
      paper_model.insertScan(map, log.records[i].true_pose, log.records[i].scan);
    } else {
      beam.insertScan(map, log.records[i].true_pose, log.records[i].scan);
    }
  }
}

void printNumber(double value) { std::printf("%.17g", value); }

int run(int argc, char** argv) {
  const std::string command = argc > 1 ? argv[1] : "";
  if (command == "map-log" && (argc == 11 || (argc == 12 && std::string(argv[11]) == "paper"))) {
    const bool paper = argc == 12;
    const agm::io::CarmenLog log = agm::io::readCarmenLog(argv[2]);
    const auto count = static_cast<std::size_t>(std::strtoull(argv[3], nullptr, 10));
    const std::string tree = argv[4];
    agm::GridConfig config;
    config.origin = {number(argv[5]), number(argv[6])};
    config.size = {number(argv[7]), number(argv[8])};
    config.resolution = number(argv[9]);
    const std::string out = argv[10];
    if (tree == "9") {
      agm::AdaptiveGrid<9> map(config);
      mapLog(map, log, count, paper);
      agm::io::saveMap(map, out);
    } else if (tree == "4") {
      agm::AdaptiveGrid<4> map(config);
      mapLog(map, log, count, paper);
      agm::io::saveMap(map, out);
    } else {
      agm::UniformGrid map(config);
      mapLog(map, log, count, paper);
      agm::io::saveUniformGrid(map, out);
    }
    return 0;
  }
  if (command == "map-world" && argc == 6) {
    const agm::sim::World world = agm::sim::loadWorld(argv[2]);
    const auto count = static_cast<std::size_t>(std::strtoull(argv[3], nullptr, 10));
    agm::GridConfig config;
    config.origin = world.map.origin;
    config.size = world.map.size;
    config.resolution = number(argv[4]);
    agm::AdaptiveGrid<9> map(config);
    agm::ScanInserter<agm::BeamModel> inserter;
    agm::sim::Simulator simulator(world);
    for (std::size_t i = 0; i < count; ++i) {
      const auto record = simulator.next();
      if (!record) break;
      inserter.insertScan(map, record->true_pose, record->scan);
    }
    agm::io::saveMap(map, argv[5]);
    return 0;
  }
  if (command == "query" && argc == 4) {
    const agm::AdaptiveGrid<9> map = agm::io::loadMapAs<9>(argv[2]);
    std::ifstream in(argv[3]);
    double x = 0.0, y = 0.0;
    while (in >> x >> y) {
      const agm::LogOdds value = map.logOdds(Eigen::Vector2d(x, y));
      std::printf("%d ", static_cast<int>(map.occupancy(Eigen::Vector2d(x, y))));
      if (value.isUnknown()) {
        std::printf("nan");
      } else {
        printNumber(value.value());
      }
      std::printf("\n");
    }
    return 0;
  }
  if (command == "cast" && argc == 4) {
    const agm::AdaptiveGrid<9> map = agm::io::loadMapAs<9>(argv[2]);
    std::ifstream in(argv[3]);
    double ox = 0, oy = 0, dx = 0, dy = 0, range = 0;
    while (in >> ox >> oy >> dx >> dy >> range) {
      const auto hit = agm::castRay(map, Eigen::Vector2d(ox, oy), Eigen::Vector2d(dx, dy), range);
      if (!hit) {
        std::printf("none\n");
        continue;
      }
      printNumber(hit->distance);
      std::printf(" ");
      printNumber(hit->point.x());
      std::printf(" ");
      printNumber(hit->point.y());
      std::printf("\n");
    }
    return 0;
  }
  if (command == "plan" && argc == 8) {
    const agm::AdaptiveGrid<9> map = agm::io::loadMapAs<9>(argv[2]);
    agm::planning::PlanOptions options;
    options.radius = number(argv[7]);
    const auto plan = agm::planning::planPath(map, {number(argv[3]), number(argv[4])},
                                              {number(argv[5]), number(argv[6])}, options);
    std::printf("%s\n", agm::planning::toString(plan.status));
    printNumber(plan.length);
    std::printf("\n%zu\n", plan.expanded);
    for (const Eigen::Vector2d& p : plan.waypoints) {
      printNumber(p.x());
      std::printf(" ");
      printNumber(p.y());
      std::printf("\n");
    }
    return 0;
  }
  if (command == "match" && argc == 8) {
    const agm::AdaptiveGrid<9> map = agm::io::loadMapAs<9>(argv[2]);
    const agm::io::CarmenLog log = agm::io::readCarmenLog(argv[3]);
    const agm::ScanRecord& record = log.records.at(std::strtoull(argv[4], nullptr, 10));
    const agm::Pose2D guess{record.true_pose.x + number(argv[5]), record.true_pose.y + number(argv[6]),
                            record.true_pose.theta + number(argv[7])};
    const agm::MatchResult match = agm::matchScan(map, record.scan, guess);
    printNumber(match.pose.x);
    std::printf(" ");
    printNumber(match.pose.y);
    std::printf(" ");
    printNumber(match.pose.theta);
    std::printf(" %d ", match.found ? 1 : 0);
    printNumber(match.score);
    std::printf("\n");
    return 0;
  }
  if (command == "track" && argc == 9) {
    const agm::io::CarmenLog log = agm::io::readCarmenLog(argv[2]);
    const auto count = static_cast<std::size_t>(std::strtoull(argv[3], nullptr, 10));
    agm::GridConfig config;
    config.origin = {number(argv[4]), number(argv[5])};
    config.size = {number(argv[6]), number(argv[7])};
    config.resolution = number(argv[8]);
    agm::AdaptiveGrid<9> map(config);
    agm::ScanInserter<agm::BeamModel> inserter;
    agm::PoseTracker tracker;
    for (std::size_t i = 0; i < count && i < log.records.size(); ++i) {
      const agm::Pose2D pose = tracker.track(map, log.records[i].scan, log.records[i].odometry_pose);
      inserter.insertScan(map, pose, log.records[i].scan);
      printNumber(pose.x);
      std::printf(" ");
      printNumber(pose.y);
      std::printf(" ");
      printNumber(pose.theta);
      std::printf("\n");
    }
    return 0;
  }
  std::cerr << "usage: see the comment at the top of tests/python/reference.cpp\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "agm_py_reference: " << e.what() << "\n";
    return 1;
  }
}
