#include "agm/sim/lidar.hpp"

#include <algorithm>
#include <cmath>

namespace agm::sim {
namespace {

// Keeps the closest fixture the ray meets, skipping one body (the robot's own).
class ClosestHit final : public b2RayCastCallback {
 public:
  explicit ClosestHit(const b2Body* ignore) : ignore_(ignore) {}

  float ReportFixture(b2Fixture* fixture, const b2Vec2& /*point*/, const b2Vec2& /*normal*/,
                      float fraction) override {
    // -1 tells Box2D to ignore this fixture and go on with the ray unclipped.
    if (fixture->GetBody() == ignore_) return -1.0f;
    fraction_ = std::min(fraction_, fraction);
    hit_ = true;
    // Returning the fraction clips the ray there, so only closer fixtures are reported next.
    return fraction;
  }

  [[nodiscard]] bool hit() const { return hit_; }
  [[nodiscard]] float fraction() const { return fraction_; }

 private:
  const b2Body* ignore_;
  bool hit_ = false;
  float fraction_ = 1.0f;
};

}  // namespace

std::optional<double> Lidar::castRay(const b2World& world, const Eigen::Vector2d& origin,
                                     double direction, const b2Body* ignore) const {
  const double length = config_.range_max;
  const b2Vec2 from(static_cast<float>(origin.x()), static_cast<float>(origin.y()));
  const b2Vec2 to(static_cast<float>(origin.x() + length * std::cos(direction)),
                  static_cast<float>(origin.y() + length * std::sin(direction)));
  ClosestHit callback(ignore);
  world.RayCast(&callback, from, to);
  if (!callback.hit()) return std::nullopt;
  // The ray's true length in float coordinates, so the fraction converts back exactly.
  return static_cast<double>(callback.fraction()) * static_cast<double>((to - from).Length());
}

LaserScan Lidar::scan(const b2World& world, const Pose2D& robot_pose, const b2Body* body,
                      Rng* rng) const {
  LaserScan scan;
  scan.angle_min = config_.angle_min;
  scan.angle_increment = config_.angleIncrement();
  scan.range_min = config_.range_min;
  scan.range_max = config_.range_max;
  scan.mounting = config_.mounting;
  scan.ranges.resize(static_cast<std::size_t>(config_.beams));

  const Pose2D sensor = robot_pose.compose(config_.mounting);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    double bearing = sensor.theta + scan.angle(i);
    // Both draws happen for every beam, hit or not, so the stream does not depend on the scene.
    const double bearing_noise = rng ? rng->normal(config_.bearing_noise) : 0.0;
    const double range_noise = rng ? rng->normal(config_.range_noise) : 0.0;
    bearing += bearing_noise;
    const std::optional<double> hit = castRay(world, sensor.position(), bearing, body);
    double range = hit ? std::max(*hit + range_noise, 0.0) : config_.range_max;
    if (range >= config_.range_max) range = config_.range_max;
    scan.ranges[i] = static_cast<float>(range);
  }
  return scan;
}

}  // namespace agm::sim
