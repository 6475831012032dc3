// Tests for agm/io/ros_map.hpp. The reference for the shared maps is the table in
// datasets/SOURCES.md (sizes and occupied/free/unknown counts worked out independently
// of agm by check_datasets.py); error cases write small bad files into a scratch folder.

#include "agm/io/ros_map.hpp"

#include "crc32.hpp"
#include "io_test_util.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace agm::io {
namespace {

using test::errorOf;
using test::expectContains;
using test::readText;
using test::sharedPath;
using test::TempDir;
namespace fs = std::filesystem;

struct Counts {
  long occupied = 0;
  long free = 0;
  long unknown = 0;
};

Counts countCells(const RosMap& map) {
  Counts counts;
  for (int row = 0; row < map.height(); ++row) {
    for (int col = 0; col < map.width(); ++col) {
      switch (map.classify(col, row)) {
        case Occupancy::Occupied: ++counts.occupied; break;
        case Occupancy::Free: ++counts.free; break;
        default: ++counts.unknown; break;
      }
    }
  }
  return counts;
}

struct SharedMap {
  const char* yaml;  // Relative to the datasets folder.
  int width;
  int height;
  double resolution;
  double origin_x;
  double origin_y;
  double occupied_thresh;
  double free_thresh;
  Counts counts;
};

// The ROS map table of SOURCES.md.
const std::array<SharedMap, 7> kSharedMaps = {{
    {"turtlebot3_world/map.yaml", 384, 384, 0.05, -10, -10, 0.65, 0.196, {795, 7939, 138722}},
    {"turtlebot3_house/turtlebot3_house.yaml", 384, 384, 0.05, -10, -10, 0.65, 0.196,
     {3192, 37692, 106572}},
    {"aws_small_house/map.yaml", 500, 500, 0.05, -12.5, -12.5, 0.65, 0.196,
     {3442, 63021, 183537}},
    {"aws_bookstore/map.yaml", 384, 384, 0.05, -10, -10, 0.65, 0.196, {4954, 61884, 80618}},
    {"willow_garage/willow-full-0.05.yaml", 1165, 945, 0.05, -15.025, -28.625, 0.5, 0.5,
     {23140, 1077785, 0}},
    {"robotis_office_real/map_office_raw.yaml", 384, 384, 0.05, -10, -10, 0.65, 0.196,
     {4596, 57377, 85483}},
    {"linorobot_house/house.yaml", 1984, 1984, 0.05, -50, -50, 0.65, 0.196,
     {1447, 12308, 3922501}},
}};

TEST(RosMapShared, EveryMapMatchesTheSourcesTable) {
  for (const SharedMap& expected : kSharedMaps) {
    SCOPED_TRACE(expected.yaml);
    const RosMap map = readRosMap(sharedPath(expected.yaml));
    EXPECT_EQ(map.width(), expected.width);
    EXPECT_EQ(map.height(), expected.height);
    EXPECT_EQ(map.image.type(), CV_8UC1);
    EXPECT_DOUBLE_EQ(map.resolution, expected.resolution);
    EXPECT_DOUBLE_EQ(map.origin_x, expected.origin_x);
    EXPECT_DOUBLE_EQ(map.origin_y, expected.origin_y);
    EXPECT_DOUBLE_EQ(map.origin_yaw, 0.0);
    EXPECT_FALSE(map.negate);
    EXPECT_DOUBLE_EQ(map.occupied_thresh, expected.occupied_thresh);
    EXPECT_DOUBLE_EQ(map.free_thresh, expected.free_thresh);
    const Counts counts = countCells(map);
    EXPECT_EQ(counts.occupied, expected.counts.occupied);
    EXPECT_EQ(counts.free, expected.counts.free);
    EXPECT_EQ(counts.unknown, expected.counts.unknown);
  }
}

TEST(RosMapShared, AbsoluteImagePathFallsBackToTheFileBesideTheYaml) {
  // map_office_raw.yaml names /home/logbot/catkin_ws/src/maps/map_office_raw.pgm.
  const std::string yaml = sharedPath("robotis_office_real/map_office_raw.yaml");
  const RosMap map = readRosMap(yaml);
  EXPECT_EQ(fs::path(map.image_path), fs::path(yaml).parent_path() / "map_office_raw.pgm");
  EXPECT_EQ(map.yaml_path, yaml);
}

TEST(RosMapShared, RelativeImageIsResolvedAgainstTheYamlFolder) {
  const std::string yaml = sharedPath("turtlebot3_world/map.yaml");
  EXPECT_EQ(fs::path(readRosMap(yaml).image_path), fs::path(yaml).parent_path() / "map.pgm");
}

// A 2 x 3 map whose pixels are, top row first: [0 254], [205 100], [255 10].
RosMap smallMap() {
  RosMap map;
  map.image = (cv::Mat_<std::uint8_t>(3, 2) << 0, 254, 205, 100, 255, 10);
  return map;
}

TEST(RosMapClassify, RowZeroIsTheBottomOfThePicture) {
  const RosMap map = smallMap();
  // Bottom row of the picture (row 2 of the image): 255 free, 10 occupied.
  EXPECT_EQ(map.classify(0, 0), Occupancy::Free);
  EXPECT_EQ(map.classify(1, 0), Occupancy::Occupied);
  // Top row: 0 occupied, 254 free.
  EXPECT_EQ(map.classify(0, 2), Occupancy::Occupied);
  EXPECT_EQ(map.classify(1, 2), Occupancy::Free);
  // 205: p = 50/255 = 0.19608 lies between free 0.196 and occupied 0.65, so unknown.
  EXPECT_EQ(map.classify(0, 1), Occupancy::Unknown);
  // 100: p = 155/255 = 0.6078, also unknown.
  EXPECT_EQ(map.classify(1, 1), Occupancy::Unknown);
}

TEST(RosMapClassify, NegateReadsDarkAsFree) {
  RosMap map = smallMap();
  map.negate = true;  // p = v / 255.
  EXPECT_EQ(map.classify(0, 2), Occupancy::Free);      // 0 -> p = 0.
  EXPECT_EQ(map.classify(1, 2), Occupancy::Occupied);  // 254 -> p = 0.996.
  EXPECT_EQ(map.classify(0, 0), Occupancy::Occupied);  // 255 -> p = 1.
  EXPECT_EQ(map.classify(1, 0), Occupancy::Free);      // 10 -> p = 0.039.
}

TEST(RosMapClassify, ThresholdsAreStrict) {
  RosMap map;
  map.image = (cv::Mat_<std::uint8_t>(1, 1) << 51);  // p = 204/255 = 0.8 exactly.
  map.occupied_thresh = 0.8;
  map.free_thresh = 0.1;
  EXPECT_EQ(map.classify(0, 0), Occupancy::Unknown);  // Not > 0.8.
  map.occupied_thresh = 0.79;
  EXPECT_EQ(map.classify(0, 0), Occupancy::Occupied);
}

// Issue 14, item 6: a PGM's samples are brightness value / maxval (Netpbm), in P5 and P2 alike.
TEST(RosMapPgm, SamplesAreComparedAsValueOverMaxval) {
  const TempDir dir;
  const std::string yaml_text =
      "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  dir.write("m.yaml", yaml_text);
  // maxval 1, every pixel white (1): all free. Compared with 255 they were all occupied.
  for (const std::string& pgm : {std::string("P5\n3 2\n1\n\x01\x01\x01\x01\x01\x01", 15),
                                 std::string("P2\n3 2\n1\n1 1 1\n1 1 1\n")}) {
    dir.write("m.pgm", pgm);
    const RosMap map = readRosMap(dir / "m.yaml");
    EXPECT_EQ(map.maxval, 1);
    for (int row = 0; row < 2; ++row) {
      for (int col = 0; col < 3; ++col) EXPECT_EQ(map.classify(col, row), Occupancy::Free) << pgm[1];
    }
  }
  // maxval 100: 100 white -> p = 0 free; 0 -> p = 1 occupied; 35 -> p = 0.65 exactly, not above
  // occupied_thresh, unknown; 34 -> p = 0.66 occupied; 81 -> p = 0.19 free; 80 -> 0.2 unknown.
  for (const std::string& pgm : {std::string("P5\n3 2\n100\nd\x00#\"QP", 17),
                                 std::string("P2\n3 2\n100\n100 0 35\n34 81 80\n")}) {
    dir.write("m.pgm", pgm);
    const RosMap map = readRosMap(dir / "m.yaml");
    EXPECT_EQ(map.maxval, 100);
    // Top row of the picture is row_from_bottom 1.
    EXPECT_EQ(map.classify(0, 1), Occupancy::Free);
    EXPECT_EQ(map.classify(1, 1), Occupancy::Occupied);
    EXPECT_EQ(map.classify(2, 1), Occupancy::Unknown);
    EXPECT_EQ(map.classify(0, 0), Occupancy::Occupied);
    EXPECT_EQ(map.classify(1, 0), Occupancy::Free);
    EXPECT_EQ(map.classify(2, 0), Occupancy::Unknown);
  }
  // A sample above maxval is an error naming the pixel, in both encodings.
  for (const std::string& pgm : {std::string("P5\n3 2\n100\ndddddx", 17),
                                 std::string("P2\n3 2\n100\n100 100 100\n100 100 120\n")}) {
    dir.write("m.pgm", pgm);
    expectContains(errorOf([&] { (void)readRosMap(dir / "m.yaml"); }),
                   {"has a sample of 120 at column 2, row 1 (from the top), above its maxval 100"});
  }
}

// Issue 14, item 6: a file name YAML would read as something else (a comment, a mapping, an
// alias, an anchor, a flow sequence, a quote) is written quoted and reads back as the same name.
TEST(WriteRosMap, OddFileNamesReadBack) {
  const TempDir dir;
  for (const std::string name : {"a#b", "a: b", "*star", "&anchor", "[x", " lead", "q\"uote", "back\\slash",
                                 "- dash", "%percent", "@at", "'single"}) {
    SCOPED_TRACE(name);
    writeRosMap(smallMap(), dir / name);
    const RosMap back = readRosMap(dir / (name + ".yaml"));
    EXPECT_EQ(fs::path(back.image_path).filename().string(), name + ".pgm");
    EXPECT_EQ(back.width(), smallMap().width());
    EXPECT_EQ(back.height(), smallMap().height());
  }
}

TEST(MapSaverValue, ValuesAreMapSaversAndReadBackAsTheirState) {
  static_assert(mapSaverValue(Occupancy::Occupied) == 0);
  static_assert(mapSaverValue(Occupancy::Free) == 254);
  static_assert(mapSaverValue(Occupancy::Unknown) == 205);
  RosMap map;  // Default thresholds are map_saver's.
  map.image = (cv::Mat_<std::uint8_t>(1, 3) << 0, 254, 205);
  EXPECT_EQ(map.classify(0, 0), Occupancy::Occupied);
  EXPECT_EQ(map.classify(1, 0), Occupancy::Free);
  EXPECT_EQ(map.classify(2, 0), Occupancy::Unknown);
}

// Writes 'map', reads it back and checks that every pixel keeps its state.
void expectRoundTrip(const RosMap& map, const TempDir& dir, const std::string& base) {
  writeRosMap(map, dir / base);
  const RosMap back = readRosMap(dir / (base + ".yaml"));
  ASSERT_EQ(back.width(), map.width());
  ASSERT_EQ(back.height(), map.height());
  EXPECT_DOUBLE_EQ(back.resolution, map.resolution);
  EXPECT_DOUBLE_EQ(back.origin_x, map.origin_x);
  EXPECT_DOUBLE_EQ(back.origin_y, map.origin_y);
  long differences = 0;
  for (int row = 0; row < map.height(); ++row) {
    for (int col = 0; col < map.width(); ++col) {
      differences += map.classify(col, row) != back.classify(col, row) ? 1 : 0;
    }
  }
  EXPECT_EQ(differences, 0);
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
  }
}

TEST(WriteRosMap, RoundTripKeepsEveryCell) {
  const TempDir dir;
  expectRoundTrip(readRosMap(sharedPath("turtlebot3_world/map.yaml")), dir, "world");
  // Willow Garage uses 0.5 / 0.5 thresholds and GIMP grey levels: the writer must still
  // produce a file that reads back the same under map_saver's thresholds.
  expectRoundTrip(readRosMap(sharedPath("willow_garage/willow-full-0.05.yaml")), dir, "willow");
  RosMap negated = smallMap();
  negated.negate = true;
  negated.resolution = 0.1;
  negated.origin_x = 1.25;
  negated.origin_y = -3.0625;
  expectRoundTrip(negated, dir, "negated");
}

TEST(WriteRosMap, FilesAreMapSaverStyle) {
  const TempDir dir;
  RosMap map = smallMap();
  map.resolution = 0.025;
  map.origin_x = -1.5;
  map.origin_y = 2.0;
  writeRosMap(map, dir / "small");
  const std::string pgm = readText(dir / "small.pgm");
  const std::string header = "P5\n2 3\n255\n";
  ASSERT_EQ(pgm.size(), header.size() + 6);
  EXPECT_EQ(pgm.substr(0, header.size()), header);
  // Top row first: 0 occupied, 254 free; 205 and 100 unknown; 255 free, 10 occupied.
  const std::vector<std::uint8_t> pixels(pgm.begin() + static_cast<long>(header.size()), pgm.end());
  EXPECT_EQ(pixels, (std::vector<std::uint8_t>{0, 254, 205, 205, 254, 0}));
  EXPECT_EQ(readText(dir / "small.yaml"),
            "image: \"small.pgm\"\nresolution: 0.025\norigin: [-1.5, 2, 0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n");
}

TEST(WriteRosMap, OverwritesAnOldMap) {
  const TempDir dir;
  dir.write("m.pgm", "old");
  dir.write("m.yaml", "old");
  writeRosMap(smallMap(), dir / "m");
  EXPECT_EQ(readRosMap(dir / "m.yaml").width(), 2);
}

TEST(WriteRosMap, FailureLeavesNothingBehind) {
  const TempDir dir;
  const std::string missing_folder = dir / "no/such/folder/map";
  expectContains(errorOf([&] { writeRosMap(smallMap(), missing_folder); }),
                 {"cannot create a temporary for '" + missing_folder + ".pgm'", "writable folder"});
  EXPECT_TRUE(fs::is_empty(dir.path()));
  RosMap colour;
  colour.image = cv::Mat(2, 2, CV_8UC3, cv::Scalar(0, 0, 0));
  expectContains(errorOf([&] { writeRosMap(colour, dir / "c"); }),
                 {"8-bit single-channel"});
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

// Error cases. Each writes a YAML (and perhaps an image) into a scratch folder.
class RosMapErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    RosMap map = smallMap();
    writeRosMap(map, dir / "good");  // good.pgm, a valid image for the YAMLs below.
  }
  std::string yaml(const std::string& text) { return dir.write("bad.yaml", text); }
  std::string errorFor(const std::string& text) {
    const std::string path = yaml(text);
    return errorOf([&] { (void)readRosMap(path); });
  }
  TempDir dir;
};

TEST_F(RosMapErrors, GoodYamlReads) {
  const RosMap map = readRosMap(yaml(
      "image: good.pgm\nresolution: 0.1\norigin: [1, 2, 0]\nnegate: true\nmode: scale\n"));
  EXPECT_EQ(map.width(), 2);
  EXPECT_EQ(map.height(), 3);
  EXPECT_TRUE(map.negate);
  EXPECT_EQ(map.mode, "scale");
  EXPECT_DOUBLE_EQ(map.occupied_thresh, 0.65);  // map_server's defaults when absent.
  EXPECT_DOUBLE_EQ(map.free_thresh, 0.196);
}

TEST_F(RosMapErrors, MissingYaml) {
  const std::string path = dir / "absent.yaml";
  expectContains(errorOf([&] { (void)readRosMap(path); }), {path, "does not exist"});
}

TEST_F(RosMapErrors, SyntaxErrorNamesLineAndColumn) {
  const std::string message =
      errorFor("image: good.pgm\nresolution: 0.05\norigin: [0, 0, 0\nnegate: 0\n");
  expectContains(message, {dir / "bad.yaml" + ":4:7: YAML syntax error"});
  const std::string not_a_map = errorFor("- just\n- a list\n");
  expectContains(not_a_map, {"expected a YAML mapping"});
}

TEST_F(RosMapErrors, MissingFields) {
  expectContains(errorFor("resolution: 0.05\norigin: [0, 0, 0]\n"),
                 {dir / "bad.yaml", "field 'image': missing"});
  expectContains(errorFor("image: good.pgm\norigin: [0, 0, 0]\n"),
                 {"field 'resolution': missing", "metres per pixel"});
  expectContains(errorFor("image: good.pgm\nresolution: 0.05\n"),
                 {"field 'origin': missing", "[x, y, yaw]"});
}

TEST_F(RosMapErrors, WrongTypesNameFieldLineAndExpectation) {
  expectContains(errorFor("image: good.pgm\nresolution: fine\norigin: [0, 0, 0]\n"),
                 {":2:13: field 'resolution'", "expected a finite number", "'fine'"});
  expectContains(errorFor("image: good.pgm\nresolution: 0.05\norigin: [0, 0]\n"),
                 {":3:9: field 'origin'", "3 numbers", "got a list of 2"});
  expectContains(errorFor("image: good.pgm\nresolution: 0.05\norigin: 7\n"),
                 {"field 'origin'", "expected a list of 3 numbers", "'7'"});
  expectContains(errorFor("image: good.pgm\nresolution: 0.05\norigin: [0, y, 0]\n"),
                 {":3:13: field 'origin[1]'", "expected a finite number", "'y'"});
  expectContains(errorFor("image: good.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 2\n"),
                 {":4:9: field 'negate'", "expected 0, 1, true or false", "'2'"});
  expectContains(errorFor("image: [a, b]\nresolution: 0.05\norigin: [0, 0, 0]\n"),
                 {":1:8: field 'image'", "expected a string", "a list of 2"});
  expectContains(errorFor("image: good.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nmode: fancy\n"),
                 {":4:7: field 'mode'", "trinary, scale or raw", "'fancy'"});
  expectContains(errorFor("image: good.pgm\nresolution: .nan\norigin: [0, 0, 0]\n"),
                 {"field 'resolution'", "finite"});
}

TEST_F(RosMapErrors, ResolutionMustBePositive) {
  expectContains(errorFor("image: good.pgm\nresolution: 0\norigin: [0, 0, 0]\n"),
                 {":2:13: field 'resolution'", "positive", "got '0'"});
  expectContains(errorFor("image: good.pgm\nresolution: -0.05\norigin: [0, 0, 0]\n"),
                 {"field 'resolution'", "positive", "got '-0.05'"});
}

// A millimetre to 1000 km a pixel: 1e300 made a map whose figures ran to hundreds of digits.
TEST_F(RosMapErrors, ResolutionIsAMillimetreTo1000KilometresAPixel) {
  expectContains(errorFor("image: good.pgm\nresolution: 1e300\norigin: [0, 0, 0]\n"),
                 {":2:13: field 'resolution'", "expected 0.001 to 1e6 metres per pixel", "got '1e300'"});
  expectContains(errorFor("image: good.pgm\nresolution: 1e-300\norigin: [0, 0, 0]\n"),
                 {":2:13: field 'resolution'", "expected 0.001 to 1e6 metres per pixel", "got '1e-300'"});
  EXPECT_NO_THROW((void)readRosMap(yaml("image: good.pgm\nresolution: 0.001\norigin: [0, 0, 0]\n")));
}

// A YAML of more nodes than the reader's 200,000 (kMaxYamlNodes, src/interop/yaml_reader.hpp) is
// refused before yaml-cpp builds its tree (a 30 MB list of 15 M numbers took 7 GB and 50 s),
// naming where the limit was passed. This list and the map's other 12 nodes are 200,012.
TEST_F(RosMapErrors, AYamlOfTooManyNodesIsRefusedBeforeItIsBuilt) {
  std::string list = "x: [0";
  for (int i = 1; i < 200000; ++i) list += ",0";
  expectContains(errorFor("image: good.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n" + list + "]\n"),
                 {dir / "bad.yaml" + ":4:", "more than 200000 YAML nodes", "expected a file of at most that many"});
  // A list 20 shorter is read (and its key ignored, as map_server ignores keys it does not know).
  EXPECT_NO_THROW((void)readRosMap(yaml("image: good.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n" +
                                        list.substr(0, list.size() - 40) + "]\n")));
}

// An alias counts as the nodes it names: 300 aliases of a list of 1,000 are 301,000 nodes to read.
TEST_F(RosMapErrors, AliasesCountAsTheNodesTheyName) {
  std::string anchor = "x: &a [0";
  for (int i = 1; i < 1000; ++i) anchor += ",0";
  std::string aliases = "y: [*a";
  for (int i = 1; i < 300; ++i) aliases += ", *a";
  expectContains(errorFor("image: good.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n" + anchor + "]\n" + aliases + "]\n"),
                 {dir / "bad.yaml" + ":5:", "more than 200000 YAML nodes", "aliases counted as what they name"});
  // 100 of them are 101,000.
  std::string fewer = "y: [*a";
  for (int i = 1; i < 100; ++i) fewer += ", *a";
  EXPECT_NO_THROW((void)readRosMap(yaml("image: good.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n" + anchor + "]\n" + fewer + "]\n")));
}

// The image: a device or a folder is refused by the YAML and field that name it; a PNG of no
// pixels is refused from its header, before libpng prints its warnings.
TEST_F(RosMapErrors, AnImageThatIsADeviceOrHasNoPixelsNamesTheYamlAndTheField) {
  expectContains(errorFor("image: /dev/zero\nresolution: 0.05\norigin: [0, 0, 0]\n"),
                 {dir / "bad.yaml" + ": field 'image' ('/dev/zero'): ", "character device"});
  const auto be32 = [](std::uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
  };
  const auto chunk = [&](const std::string& type, const std::string& data) {
    return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
  };
  const std::string ihdr = be32(0) + be32(0) + std::string{8, 0, 0, 0, 0};
  dir.write("empty.png", std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IEND", ""));
  expectContains(errorFor("image: empty.png\nresolution: 0.05\norigin: [0, 0, 0]\n"),
                 {"field 'image' ('empty.png')", "is a PNG of 0 x 0 pixels; expected a map image with pixels"});
}

TEST_F(RosMapErrors, NonZeroYawIsRejected) {
  expectContains(errorFor("image: good.pgm\nresolution: 0.05\norigin: [0, 0, 0.5]\n"),
                 {":3:16: field 'origin[2]'", "yaw of 0", "got 0.5"});
}

TEST_F(RosMapErrors, Thresholds) {
  const std::string base = "image: good.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  expectContains(errorFor(base + "occupied_thresh: 1.5\n"),
                 {":4:18: field 'occupied_thresh'", "[0, 1]", "got '1.5'"});
  expectContains(errorFor(base + "free_thresh: -0.1\n"),
                 {":4:14: field 'free_thresh'", "[0, 1]", "got '-0.1'"});
  expectContains(errorFor(base + "occupied_thresh: 0.3\nfree_thresh: 0.4\n"),
                 {":5:14: field 'free_thresh'", "free_thresh <= occupied_thresh (0.3)", "got '0.4'"});
  // Equal thresholds are legal (the Willow Garage map uses 0.5 and 0.5).
  EXPECT_NO_THROW((void)readRosMap(yaml(base + "occupied_thresh: 0.5\nfree_thresh: 0.5\n")));
}

TEST_F(RosMapErrors, ImageProblems) {
  const std::string tail = "\nresolution: 0.05\norigin: [0, 0, 0]\n";
  expectContains(errorFor("image: absent.pgm" + tail),
                 {"field 'image' ('absent.pgm')", dir / "absent.pgm", "does not exist"});
  expectContains(errorFor("image: /no/such/folder/absent.pgm" + tail),
                 {"'/no/such/folder/absent.pgm' does not exist",
                  "nor does '" + (dir / "absent.pgm") + "' beside the YAML"});
  dir.write("garbage.pgm", "this is not an image at all");
  expectContains(errorFor("image: garbage.pgm" + tail),
                 {"cannot decode", dir / "garbage.pgm", "8-bit grey PGM or PNG"});
  const std::string colour = dir / "colour.png";
  ASSERT_TRUE(cv::imwrite(colour, cv::Mat(4, 4, CV_8UC3, cv::Scalar(10, 20, 30))));
  expectContains(errorFor("image: colour.png" + tail),
                 {"has 3 channel(s) of 8 bit(s)", "8-bit grey (single-channel)"});
  const std::string deep = dir / "deep.png";
  ASSERT_TRUE(cv::imwrite(deep, cv::Mat(4, 4, CV_16UC1, cv::Scalar(1000))));
  expectContains(errorFor("image: deep.png" + tail), {"has 1 channel(s) of 16 bit(s)"});
}

TEST_F(RosMapErrors, AbsoluteImagePathsWork) {
  const RosMap map = readRosMap(yaml("image: " + (dir / "good.pgm") +
                                     "\nresolution: 0.05\norigin: [0, 0, 0]\n"));
  EXPECT_EQ(map.image_path, dir / "good.pgm");
  // A grey PNG is accepted as well as a PGM.
  ASSERT_TRUE(cv::imwrite(dir / "grey.png", map.image));
  EXPECT_EQ(readRosMap(yaml("image: grey.png\nresolution: 0.05\norigin: [0, 0, 0]\n")).height(),
            3);
}

}  // namespace
}  // namespace agm::io
