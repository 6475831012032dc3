#include "agm/sim/world_file.hpp"

#include "agm/core/error.hpp"
#include "agm/sim/box2d_world.hpp"
#include "agm/sim/geometry.hpp"
#include "agm/sim/image_obstacles.hpp"
#include "agm/sim/limits.hpp"
#include "../io/read_file.hpp"
#include "../interop/yaml_reader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace agm::sim {
namespace {

using agm::detail::YamlMap;
using agm::detail::YamlValue;

// Consecutive points of walls closer than this make a segment with no direction.
constexpr double kMinSegment = 0.01;
// Shapes may touch the map's edge; rounding in their corners must not make them "outside".
constexpr double kEdgeSlack = 1e-9;
// Every bound on a value that reaches Box2D or sizes the run: limits.hpp says why each is what
// it is.
using limits::kMaxCoordinate;
using limits::kMinFeature;

std::string formatPoint(const Eigen::Vector2d& p) {
  return "(" + shortestNumber(p.x()) + ", " + shortestNumber(p.y()) + ")";
}

std::string formatRect(const Eigen::Vector2d& min, const Eigen::Vector2d& max) {
  return "[" + shortestNumber(min.x()) + ", " + shortestNumber(max.x()) + "] x [" +
         shortestNumber(min.y()) + ", " + shortestNumber(max.y()) + "]";
}

std::string withArticle(const char* kind) {
  return std::string(kind[0] == 'a' || kind[0] == 'o' ? "an " : "a ") + kind;
}

// Fails at 'v' unless lo <= x <= hi (lo < x when 'open_low'), saying what was expected as
// 'what' ("a range").
double within(const YamlValue& v, double x, double lo, double hi, const std::string& what,
              const std::string& unit, bool open_low = false) {
  if (!(open_low ? x > lo : x >= lo) || !(x <= hi)) {
    v.expected(what + " in " + (open_low ? "(" : "[") + shortestNumber(lo) + ", " +
               shortestNumber(hi) + "] " + unit);
  }
  return x;
}

double atLeastFeature(const YamlValue& v, const std::string& what) {
  const double x = v.positive();
  if (x < kMinFeature) {
    v.expected(what + " of at least " + shortestNumber(kMinFeature) +
               " m (twice Box2D's linear slop)");
  }
  return x;
}

// Fails at 'at' unless 'map' lies within kMaxCoordinate of the origin.
void checkExtent(const YamlValue& at, const MapExtent& map, const std::string& what) {
  const Eigen::Vector2d max = map.max();
  if (std::abs(map.origin.x()) > kMaxCoordinate || std::abs(map.origin.y()) > kMaxCoordinate ||
      std::abs(max.x()) > kMaxCoordinate || std::abs(max.y()) > kMaxCoordinate) {
    at.fail(what + " spans " + formatRect(map.origin, max) + "; expected it within " +
            shortestNumber(kMaxCoordinate) + " m of (0, 0), where the simulator's single-precision "
            "physics is exact");
  }
}

MapExtent parseMap(const YamlValue& value) {
  YamlMap fields = value.map();
  MapExtent map;
  map.size = fields.required("size").positiveSize();
  if (auto origin = fields.optional("origin")) map.origin = origin->point();
  fields.finish();
  checkExtent(value, map, "the map");
  return map;
}

void checkSegments(const YamlValue& at, const std::vector<Eigen::Vector2d>& points) {
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    if ((points[i + 1] - points[i]).norm() < kMinSegment) {
      at.fail("points " + std::to_string(i) + " and " + std::to_string(i + 1) +
              " are closer than " + shortestNumber(kMinSegment) +
              " m, expected a polyline with distinct consecutive points");
    }
  }
}

Obstacle parseObstacle(const YamlValue& value) {
  YamlMap fields = value.map();
  const YamlValue type_value = fields.required("type");
  const std::string type = type_value.isScalar() ? type_value.string() : std::string();
  Obstacle obstacle;
  if (type == "wall") {
    Wall wall;
    const YamlValue points = fields.required("points");
    wall.points = points.points(2);
    checkSegments(points, wall.points);
    if (auto thickness = fields.optional("thickness")) {
      wall.thickness = atLeastFeature(*thickness, "a thickness");
    }
    obstacle = wall;
  } else if (type == "box") {
    Box box;
    box.centre = fields.required("centre").point();
    const YamlValue size = fields.required("size");
    box.size = size.positiveSize();
    if (box.size.minCoeff() < kMinFeature) {
      size.fail("a side of " + shortestNumber(box.size.minCoeff()) + " m is too thin; expected "
                "two sides of at least " + shortestNumber(kMinFeature) + " m (twice Box2D's linear slop)");
    }
    if (auto angle = fields.optional("angle")) box.angle = Pose2D::normalizeAngle(angle->number());
    obstacle = box;
  } else if (type == "circle") {
    Circle circle;
    circle.centre = fields.required("centre").point();
    circle.radius = atLeastFeature(fields.required("radius"), "a radius");
    obstacle = circle;
  } else if (type == "polygon") {
    Polygon polygon;
    const YamlValue points = fields.required("points");
    polygon.points = points.points(3);
    if (const auto defect = polygonDefect(polygon.points, kMinSegment)) {
      points.fail("expected a simple polygon, but " + *defect);
    }
    obstacle = polygon;
  } else {
    type_value.expected("one of wall, box, circle, polygon");
  }
  fields.finish();
  return obstacle;
}

void checkInside(const YamlValue& at, const MapExtent& map, const Bounds& b, const std::string& what) {
  const Eigen::Vector2d map_max = map.max();
  if (b.min.x() < map.origin.x() - kEdgeSlack || b.min.y() < map.origin.y() - kEdgeSlack ||
      b.max.x() > map_max.x() + kEdgeSlack || b.max.y() > map_max.y() + kEdgeSlack) {
    at.fail(what + " spans " + formatRect(b.min, b.max) + ", outside the map " +
            formatRect(map.origin, map_max) + "; expected it inside the map");
  }
}

// Where the robot's fields that are checked against the physics rate were given.
struct RobotFieldsAt {
  std::optional<YamlValue> start, max_speed, max_turn_rate;
};

RobotConfig parseRobot(const YamlValue& value, RobotFieldsAt& at) {
  YamlMap fields = value.map();
  RobotConfig robot;
  if (auto v = fields.optional("diameter")) robot.diameter = atLeastFeature(*v, "a diameter");
  if ((at.max_speed = fields.optional("max_speed"))) robot.max_speed = at.max_speed->positive();
  if ((at.max_turn_rate = fields.optional("max_turn_rate"))) {
    robot.max_turn_rate = at.max_turn_rate->positive();
  }
  if (auto v = fields.optional("max_accel")) robot.max_accel = v->positive();
  if (auto v = fields.optional("max_turn_accel")) robot.max_turn_accel = v->positive();
  if (auto v = fields.optional("wheel_base")) robot.wheel_base = v->positive();
  at.start = fields.required("start");
  robot.start = at.start->pose();
  fields.finish();
  return robot;
}

LidarConfig parseLidar(const YamlValue& value, std::optional<YamlValue>& rate_at) {
  YamlMap fields = value.map();
  LidarConfig lidar;
  if (auto v = fields.optional("beams")) {
    lidar.beams = v->positiveInteger();
    if (lidar.beams > limits::kMaxBeams) {
      v->expected("a positive integer up to " + std::to_string(limits::kMaxBeams));
    }
  }
  if (auto v = fields.optional("angle_min")) {
    lidar.angle_min = v->number();
    if (std::abs(lidar.angle_min) > 2.0 * kPi + 1e-9) v->expected("an angle in [-2 pi, 2 pi] radians");
  }
  if (auto v = fields.optional("fov")) {
    lidar.fov = v->positive();
    if (lidar.fov > 2.0 * kPi + 1e-9) v->expected("a field of view in (0, 2 pi] radians");
  }
  if (auto v = fields.optional("range_min")) lidar.range_min = v->nonNegative();
  if (auto v = fields.optional("range_max")) {
    lidar.range_max = v->positive();
    if (lidar.range_max <= lidar.range_min) {
      v->expected("a number above range_min (" + shortestNumber(lidar.range_min) + ")");
    }
    (void)within(*v, lidar.range_max, kMinFeature, limits::kMaxRange, "a range", "m");
  } else if (lidar.range_max <= lidar.range_min) {
    fields.self().fail("range_min " + shortestNumber(lidar.range_min) +
                       " is not below range_max " + shortestNumber(lidar.range_max));
  }
  if (auto v = fields.optional("rate")) {
    lidar.rate = within(*v, v->positive(), limits::kMinLidarRate, limits::kMaxLidarRate,
                        "a scan rate", "Hz");
    rate_at = v;
  }
  if (auto v = fields.optional("range_noise")) {
    lidar.range_noise = within(*v, v->nonNegative(), 0.0, limits::kMaxRangeNoise, "a sigma", "m");
  }
  if (auto v = fields.optional("bearing_noise")) {
    lidar.bearing_noise = v->nonNegative();
    if (lidar.bearing_noise > limits::kMaxBearingNoise) v->expected("a sigma in [0, pi] radians");
  }
  if (auto v = fields.optional("mounting")) {
    lidar.mounting = v->pose();
    if (!(lidar.mounting.position().norm() <= limits::kMaxMountingOffset)) {
      v->fail("the sensor sits " + shortestNumber(lidar.mounting.position().norm()) +
              " m from the robot's centre; expected a pose [x, y, theta] within " +
              shortestNumber(limits::kMaxMountingOffset) + " m of it");
    }
  }
  fields.finish();
  return lidar;
}

OdometryNoise parseOdometry(const YamlValue& value) {
  if (value.isScalar()) {
    if (const std::optional<OdometryNoise> preset = OdometryNoise::preset(value.string())) return *preset;
    value.expected("one of paper, default, none, or a mapping with sigma and scale");
  }
  YamlMap fields = value.map();
  OdometryNoise noise;
  if (auto v = fields.optional("sigma")) {
    const std::vector<double> sigma = v->numbers(3);
    for (std::size_t i = 0; i < 3; ++i) {
      if (!(sigma[i] >= 0.0 && sigma[i] <= limits::kMaxOdometrySigma)) {
        v->list()[i].expected("a sigma in [0, " + shortestNumber(limits::kMaxOdometrySigma) + "] per square-root metre");
      }
    }
    noise.sigma_along = sigma[0];
    noise.sigma_across = sigma[1];
    noise.sigma_theta = sigma[2];
  }
  if (auto v = fields.optional("scale")) {
    noise.scale = within(*v, v->nonNegative(), 0.0, limits::kMaxOdometryScale, "a scale", "(1: the paper's Q)");
  }
  fields.finish();
  return noise;
}

Trajectory parseTrajectory(const YamlValue& value, std::vector<YamlValue>& waypoint_at) {
  YamlMap fields = value.map();
  Trajectory trajectory;
  const YamlValue waypoints = fields.required("waypoints");
  (void)waypoints.points(1);  // Checks the shape before the items are read one by one.
  waypoint_at = waypoints.list();
  for (const YamlValue& item : waypoint_at) trajectory.waypoints.push_back(item.point());
  if (auto v = fields.optional("tolerance")) trajectory.tolerance = v->positive();
  if (auto v = fields.optional("blocked_timeout")) {
    trajectory.blocked_timeout = within(*v, v->positive(), 0.0, limits::kMaxBlockedTimeout,
                                        "a time", "s", /*open_low=*/true);
  }
  if (auto v = fields.optional("lookahead")) {
    trajectory.lookahead = within(*v, v->nonNegative(), 0.0, limits::kMaxLookahead, "a distance", "m");
  }
  if (auto v = fields.optional("turn_in_place")) {
    trajectory.turn_in_place = within(*v, v->positive(), 0.0, limits::kMaxTurnInPlace, "an angle", "rad",
                                      /*open_low=*/true);
  }
  if (auto v = fields.optional("speed_gain")) {
    trajectory.speed_gain = within(*v, v->positive(), 0.0, limits::kMaxFollowerGain, "a gain", "1/s", /*open_low=*/true);
  }
  if (auto v = fields.optional("turn_gain")) {
    trajectory.turn_gain = within(*v, v->positive(), 0.0, limits::kMaxFollowerGain, "a gain", "1/s", /*open_low=*/true);
  }
  if (auto v = fields.optional("corner_cut")) {
    trajectory.corner_cut = within(*v, v->nonNegative(), 0.0, limits::kMaxCornerCut, "a distance", "m");
  }
  if (auto v = fields.optional("on_blocked")) {
    const std::string mode = v->isScalar() ? v->string() : std::string();
    if (mode == "skip") {
      trajectory.on_blocked = OnBlocked::Skip;
    } else if (mode == "stop") {
      trajectory.on_blocked = OnBlocked::Stop;
    } else {
      v->expected("skip or stop");
    }
  }
  fields.finish();
  return trajectory;
}

ImageObstacles parseImage(const YamlValue& value, const std::string& base_dir, bool unknown_is_occupied) {
  const std::string given = value.string();
  std::filesystem::path path(given);
  if (path.is_relative()) path = std::filesystem::path(base_dir) / path;
  const std::string ext = path.extension().string();
  if (ext != ".yaml" && ext != ".yml") {
    value.expected("the YAML file of a ROS map_server map (.yaml)");
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    value.fail("cannot open the map '" + shownValue(path.string(), kShownPath) + "', expected an existing ROS map YAML");
  }
  try {
    return loadImageObstacles(path.string(), unknown_is_occupied);
  } catch (const Error& e) {
    value.fail(std::string("cannot load the map: ") + e.what());
  }
}

// Fails at 'at' unless the robot, centred on 'p', fits in the map clear of every obstacle.
void checkPlacement(const World& world, const YamlValue& at, const Eigen::Vector2d& p,
                    const std::string& what) {
  const double radius = 0.5 * world.robot.diameter;
  const std::string robot = "the robot (diameter " + shortestNumber(world.robot.diameter) +
                            " m) at " + formatPoint(p) + " (" + what + ")";
  const std::string expected = "; expected a position at least " + shortestNumber(radius) +
                               " m from every obstacle and the map's edge";
  if (!world.map.contains(p, radius)) {
    at.fail(robot + " does not fit inside the map " + formatRect(world.map.origin, world.map.max()) +
            expected);
  }
  for (std::size_t i = 0; i < world.obstacles.size(); ++i) {
    const double d = distanceTo(world.obstacles[i], p);
    if (d < radius) {
      at.fail(robot + " would overlap obstacles[" + std::to_string(i) + "] (" +
              withArticle(kindName(world.obstacles[i])) + (d == 0.0 ? ", it is inside it)" : ")") +
              expected);
    }
  }
  if (world.image && distanceTo(*world.image, p, radius) < radius) {
    at.fail(robot + " would overlap occupied pixels of the map image" + expected);
  }
}

}  // namespace

World parseWorld(const std::string& text, const std::string& file_name, const std::string& base_dir) {
  const YamlValue root_value = agm::detail::parseYaml(text, file_name);
  YamlMap root = root_value.map();

  World world;
  world.source = file_name;
  world.name = root.required("name").string();

  const std::optional<YamlValue> image_at = root.optional("image");
  bool unknown_is_occupied = false;
  if (const std::optional<YamlValue> unknown_at = root.optional("image_unknown")) {
    if (!image_at) unknown_at->fail("is set, but the world has no 'image'; expected it only with an image");
    const std::string kind = unknown_at->string();
    if (kind != "free" && kind != "occupied") unknown_at->expected("free or occupied");
    unknown_is_occupied = kind == "occupied";
  }
  if (image_at) world.image = parseImage(*image_at, base_dir, unknown_is_occupied);
  if (const std::optional<YamlValue> map_at = root.optional("map")) {
    world.map = parseMap(*map_at);
    if (world.image) {
      const MapExtent extent = world.image->extent();
      checkInside(*image_at, world.map, {extent.origin, extent.max()}, "the map image");
    }
  } else if (world.image) {
    world.map = world.image->extent();
    checkExtent(*image_at, world.map, "the map image");
  } else {
    (void)root.required("map").map();  // Reports the missing field.
  }

  const std::optional<YamlValue> obstacles = root.optional("obstacles");
  if (obstacles) {
    const std::vector<YamlValue> items = obstacles->list();
    if (items.size() > limits::kMaxObstacles) {
      obstacles->fail("has " + std::to_string(items.size()) + " obstacles; expected at most " +
                      std::to_string(limits::kMaxObstacles));
    }
    for (const YamlValue& item : items) {
      world.obstacles.push_back(parseObstacle(item));
      checkInside(item, world.map, bounds(world.obstacles.back()),
                  "the " + std::string(kindName(world.obstacles.back())));
    }
  }

  // Box2D's broad phase keeps every overlapping pair of shapes: piled-up obstacles would make
  // it quadratic in memory (limits.hpp).
  if (countOverlappingPairs(world, limits::kMaxOverlappingPairs) > limits::kMaxOverlappingPairs) {
    const YamlValue& at = obstacles ? *obstacles : image_at ? *image_at : root.self();
    at.fail("more than " + std::to_string(limits::kMaxOverlappingPairs) +
            " pairs of obstacle shapes overlap, which Box2D's broad phase would keep in memory; "
            "expected obstacles that overlap less");
  }

  RobotFieldsAt robot_at;
  world.robot = parseRobot(root.required("robot"), robot_at);

  std::optional<YamlValue> rate_at;
  if (auto lidar = root.optional("lidar")) world.lidar = parseLidar(*lidar, rate_at);
  if (auto odometry = root.optional("odometry")) world.odometry = parseOdometry(*odometry);

  std::vector<YamlValue> waypoint_at;
  // Optional: a world without a tour is one for the explorer (agm explore) to map by itself.
  if (auto trajectory = root.optional("trajectory")) world.trajectory = parseTrajectory(*trajectory, waypoint_at);

  if (auto seed = root.optional("seed")) world.seed = seed->unsignedInteger();
  const std::optional<YamlValue> physics_at = root.optional("physics_rate");
  if (physics_at) {
    world.physics_rate = within(*physics_at, physics_at->positive(), 0.0, limits::kMaxPhysicsRate,
                                "a rate", "Hz", /*open_low=*/true);
  }
  const double ratio = world.physics_rate / world.lidar.rate;
  if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
    const YamlValue& at = physics_at ? *physics_at : rate_at ? *rate_at : root.self();
    at.fail("physics_rate " + shortestNumber(world.physics_rate) + " Hz is not a multiple of lidar.rate " +
            shortestNumber(world.lidar.rate) + " Hz; expected physics steps to divide into scans");
  }
  root.finish();

  // Box2D clips a body's step to 2 m and pi / 2 rad; a robot faster than that would not go
  // where the follower sends it.
  const double step = 1.0 / world.physics_rate;
  if (world.robot.max_speed * step > limits::kMaxStepTranslation) {
    const YamlValue& at = robot_at.max_speed ? *robot_at.max_speed : physics_at ? *physics_at : root.self();
    at.fail("max_speed " + shortestNumber(world.robot.max_speed) + " m/s at physics_rate " +
            shortestNumber(world.physics_rate) + " Hz moves the robot " +
            shortestNumber(world.robot.max_speed * step) + " m a step; expected at most " +
            shortestNumber(limits::kMaxStepTranslation) + " m, Box2D's limit");
  }
  if (world.robot.max_turn_rate * step > limits::kMaxStepRotation) {
    const YamlValue& at =
        robot_at.max_turn_rate ? *robot_at.max_turn_rate : physics_at ? *physics_at : root.self();
    at.fail("max_turn_rate " + shortestNumber(world.robot.max_turn_rate) + " rad/s at physics_rate " +
            shortestNumber(world.physics_rate) + " Hz turns the robot " +
            shortestNumber(world.robot.max_turn_rate * step) + " rad a step; expected at most pi / 2, "
            "Box2D's limit");
  }
  checkPlacement(world, *robot_at.start, world.robot.start.position(), "its start");
  for (std::size_t i = 0; i < waypoint_at.size(); ++i) {
    checkPlacement(world, waypoint_at[i], world.trajectory.waypoints[i],
                   "waypoint " + std::to_string(i));
  }
  return world;
}

World loadWorld(const std::string& path) {
  // Refuses FIFOs, devices and files over 64 MiB before reading (read_file.hpp).
  const std::string text = io::detail::readRegularFile(path, "world file", io::detail::kMaxTextInputBytes);
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parseWorld(text, path, parent.empty() ? "." : parent.string());
}

}  // namespace agm::sim
