#include "agm/sim/box2d_world.hpp"

#include "agm/sim/geometry.hpp"

namespace agm::sim {
namespace {

b2Vec2 toB2(const Eigen::Vector2d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y())};
}

// Box2D asserts on edges shorter than its tolerance; points closer than this are merged.
constexpr double kMinEdge = 0.5 * b2_linearSlop;

}  // namespace

PhysicsWorld::PhysicsWorld(const World& world)
    : world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))) {
  b2BodyDef def;
  def.type = b2_staticBody;
  static_body_ = world_->CreateBody(&def);

  const auto addBox = [this](const OrientedBox& box) {
    b2PolygonShape shape;
    shape.SetAsBox(static_cast<float>(box.half_extents.x()), static_cast<float>(box.half_extents.y()),
                   toB2(box.centre), static_cast<float>(box.angle));
    static_body_->CreateFixture(&shape, 0.0f);
    ++fixture_count_;
  };
  for (const Obstacle& obstacle : world.obstacles) {
    if (const auto* wall = std::get_if<Wall>(&obstacle)) {
      for (const OrientedBox& box : wallSegments(*wall)) addBox(box);
    } else if (const auto* box = std::get_if<Box>(&obstacle)) {
      addBox({box->centre, 0.5 * box->size, box->angle});
    } else if (const auto* circle = std::get_if<Circle>(&obstacle)) {
      b2CircleShape shape;
      shape.m_p = toB2(circle->centre);
      shape.m_radius = static_cast<float>(circle->radius);
      static_body_->CreateFixture(&shape, 0.0f);
      ++fixture_count_;
    } else {
      addEdgeLoop(std::get<Polygon>(obstacle).points);
    }
  }
  if (world.image) {
    for (const std::vector<Eigen::Vector2d>& outline : world.image->outlines) addEdgeLoop(outline);
  }
}

void PhysicsWorld::addEdgeLoop(const std::vector<Eigen::Vector2d>& points) {
  std::vector<Eigen::Vector2d> kept;
  for (const Eigen::Vector2d& p : points) {
    if (kept.empty() || (p - kept.back()).norm() >= kMinEdge) kept.push_back(p);
  }
  while (kept.size() > 1 && (kept.back() - kept.front()).norm() < kMinEdge) kept.pop_back();
  // Two points make one edge, not a closed pair of coincident ones.
  const std::size_t edges = kept.size() < 2 ? 0 : kept.size() == 2 ? 1 : kept.size();
  for (std::size_t i = 0; i < edges; ++i) {
    b2EdgeShape shape;
    shape.SetTwoSided(toB2(kept[i]), toB2(kept[(i + 1) % kept.size()]));
    static_body_->CreateFixture(&shape, 0.0f);
    ++fixture_count_;
  }
}

}  // namespace agm::sim
