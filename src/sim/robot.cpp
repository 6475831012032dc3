#include "agm/sim/robot.hpp"

#include <algorithm>
#include <cmath>

namespace agm::sim {
namespace {

// A Kobuki base with its usual load weighs about 6.3 kg.
constexpr double kMass = 6.3;

double approach(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}

}  // namespace

DiffDriveRobot::DiffDriveRobot(b2World& world, const RobotConfig& config) : config_(config) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position.Set(static_cast<float>(config.start.x), static_cast<float>(config.start.y));
  def.angle = static_cast<float>(config.start.theta);
  def.allowSleep = false;
  body_ = world.CreateBody(&def);

  b2CircleShape shape;
  shape.m_radius = static_cast<float>(0.5 * config.diameter);
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.density = static_cast<float>(kMass / (kPi * shape.m_radius * shape.m_radius));
  // No friction: a robot that brushes a wall slides along it instead of being spun round.
  fixture.friction = 0.0f;
  fixture.restitution = 0.0f;
  body_->CreateFixture(&fixture);
}

void DiffDriveRobot::drive(const VelocityCommand& command, double dt) {
  const double linear = std::clamp(command.linear, -config_.max_speed, config_.max_speed);
  const double angular = std::clamp(command.angular, -config_.max_turn_rate, config_.max_turn_rate);
  velocity_.linear = approach(velocity_.linear, linear, config_.max_accel * dt);
  velocity_.angular = approach(velocity_.angular, angular, config_.max_turn_accel * dt);
  const double heading = body_->GetAngle();
  body_->SetLinearVelocity({static_cast<float>(velocity_.linear * std::cos(heading)),
                            static_cast<float>(velocity_.linear * std::sin(heading))});
  body_->SetAngularVelocity(static_cast<float>(velocity_.angular));
}

Pose2D DiffDriveRobot::pose() const {
  const b2Vec2 p = body_->GetPosition();
  return {p.x, p.y, Pose2D::normalizeAngle(body_->GetAngle())};
}

}  // namespace agm::sim
