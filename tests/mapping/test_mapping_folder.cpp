// Tests for agm/mapping/mapping_folder.hpp: the folder holds exactly the named set, each file is
// the built map's, and a run that fails (while producing scans, or because the folder cannot be
// written) leaves the old set, or no folder, and no temporary.
#include "agm/mapping/mapping_folder.hpp"

#include "agm/core/error.hpp"
#include "agm/io/agm_file.hpp"
#include "sensor/synthetic_room.hpp"
#include "test_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>

namespace agm::mapping {
namespace {

namespace fs = std::filesystem;

// A fresh folder for one test, removed afterwards.
class Scratch {
 public:
  Scratch() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("agm_mapping_" + std::string(info->name()) + "_" +
                                         std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::set<std::string> namesIn(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.insert(entry.path().filename().string());
  return names;
}

// 20 scans of the tests' office, produced one at a time; 'calls' counts the records produced,
// and 'fail_after' (when >= 0) throws after that many.
MappingRun producedOffice(int* calls, int fail_after = -1) {
  MappingRun run;
  run.source = "office";
  run.size = Eigen::Vector2d(12.0, 8.7);
  run.insert.no_return_free_length = 8.0;
  run.truth_known = true;
  run.expected_records = 20;
  run.produce = [calls, fail_after](const RecordSink& sink) {
    const test::Room room = test::officeRoom();
    for (int i = 0; i < 20; ++i) {
      if (i == fail_after) throw Error("office: the simulated robot fell over");
      ScanRecord record;
      record.time = i / 10.0;  // Divided, not multiplied, so that shortest forms are short.
      record.true_pose = Pose2D{(20.0 + 3.0 * i) / 10.0, 5.0, i / 10.0};
      record.odometry_pose = record.true_pose;
      record.scan = room.scan(record.true_pose, 120, 8.0);
      ++*calls;
      sink(record);
    }
    RunEnd end;
    end.seconds = 1.9;
    return end;
  };
  return run;
}

TEST(MapToFolder, WritesTheNamedSetOfTheBuiltMaps) {
  const Scratch scratch;
  int calls = 0;
  const MappingRun run = producedOffice(&calls);
  MapRequest request;
  request.compare = true;
  const fs::path out = scratch.path() / "out";
  const MappedFolder folder = mapToFolder(run, request, out.string(), false);
  EXPECT_EQ(calls, 20);
  EXPECT_EQ(namesIn(out), (std::set<std::string>{"map.agm", "map.png", "map_cells.png", "side_by_side.png",
                                                  "summary.json", "poses.csv", "table1.txt"}));
  EXPECT_EQ(folder.written, (std::vector<std::string>{"map.agm", "map.png", "map_cells.png", "side_by_side.png",
                                                       "summary.json", "poses.csv", "table1.txt"}));
  // map.agm is the built tree; poses.csv has a header and a row a scan, with the truth.
  EXPECT_TRUE(test::readText(out / "map.agm") == io::encodeMap(*folder.maps.tree9));
  EXPECT_EQ(folder.file_bytes, fs::file_size(out / "map.agm"));
  const std::string poses = test::readText(out / "poses.csv");
  EXPECT_EQ(std::count(poses.begin(), poses.end(), '\n'), 21);
  EXPECT_EQ(poses.rfind("index,time,x,y,theta,true_x,true_y,true_theta\n", 0), 0u);
  EXPECT_NE(poses.find("\n19,1.9,7.7,5,1.9,7.7,5,1.9\n"), std::string::npos) << poses;
  EXPECT_EQ(test::readText(out / "table1.txt"), folder.table1);
  EXPECT_EQ(folder.table1, formatTable1(kCliTable1Title, folder.maps.rows));
  const std::string summary = test::readText(out / "summary.json");
  EXPECT_NE(summary.find("\"scans\": 20"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"seconds\": 1.9"), std::string::npos) << summary;
}

TEST(MapToFolder, AFailedRunLeavesTheOldSetAndNoTemporary) {
  const Scratch scratch;
  const fs::path out = scratch.path() / "out";
  int calls = 0;
  (void)mapToFolder(producedOffice(&calls), MapRequest(), out.string(), false);
  const std::set<std::string> names = namesIn(out);
  const std::string old_map = test::readText(out / "map.agm"), old_poses = test::readText(out / "poses.csv");

  // Failing halfway through the scans: poses.csv's temporary held ten rows by then.
  MapRequest other;
  other.kind = MapKind::Tree4;
  EXPECT_THROW((void)mapToFolder(producedOffice(&calls, 10), other, out.string(), false), Error);
  EXPECT_EQ(namesIn(out), names);
  EXPECT_EQ(test::readText(out / "map.agm"), old_map);
  EXPECT_EQ(test::readText(out / "poses.csv"), old_poses);

  // A new folder (and its new parent) is removed again.
  const fs::path fresh = scratch.path() / "new" / "out";
  EXPECT_THROW((void)mapToFolder(producedOffice(&calls, 3), other, fresh.string(), false), Error);
  EXPECT_FALSE(fs::exists(scratch.path() / "new"));
}

TEST(MapToFolder, AnUnwritableOrForbiddenOutputFailsBeforeAnyScan) {
  const Scratch scratch;
  test::writeText(scratch.path() / "file", "not a folder");
  int calls = 0;
  // Below a file: the folder cannot be made.
  EXPECT_THROW((void)mapToFolder(producedOffice(&calls), MapRequest(), (scratch.path() / "file" / "out").string(), false),
               Error);
  // An output that is a folder, or the run's own source.
  fs::create_directories(scratch.path() / "a" / "map.png");
  EXPECT_THROW((void)mapToFolder(producedOffice(&calls), MapRequest(), (scratch.path() / "a").string(), false), Error);
  MappingRun overwrite = producedOffice(&calls);
  overwrite.source = (scratch.path() / "b" / "summary.json").string();
  fs::create_directories(scratch.path() / "b");
  test::writeText(overwrite.source, "the input");
  try {
    (void)mapToFolder(overwrite, MapRequest(), (scratch.path() / "b").string(), false);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is the input"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::readText(overwrite.source), "the input");
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(namesIn(scratch.path() / "b"), std::set<std::string>{"summary.json"});
}

}  // namespace
}  // namespace agm::mapping
