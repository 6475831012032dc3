#pragma once
// The Box2D world of a simulation: one static body that carries every obstacle of a World
// as fixtures. The robot is added to it separately (robot.hpp).

#include "agm/sim/world.hpp"

#include <box2d/box2d.h>

#include <cstddef>
#include <memory>

namespace agm::sim {

// How many pairs of the static shapes of 'world' (the fixtures PhysicsWorld would make) have
// overlapping fattened bounding boxes: the pairs Box2D's broad phase would store on the first
// step. Stops counting past 'limit' and then returns limit + 1, so the work is bounded by
// O(n log n + limit) however the shapes pile up.
[[nodiscard]] std::size_t countOverlappingPairs(const World& world, std::size_t limit);

class PhysicsWorld {
 public:
  // Builds the static geometry of 'world': walls as one rectangle a segment, boxes as
  // rectangles, circles as circles, and polygons and image outlines as chains of two-sided
  // edges (hollow, which nothing outside can tell from solid, and any simple polygon works
  // without convex decomposition). Gravity is zero: the plane is the floor.
  // Throws agm::Error when the shapes overlap in more than limits::kMaxOverlappingPairs pairs.
  explicit PhysicsWorld(const World& world);

  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  [[nodiscard]] b2World& world() { return *world_; }
  [[nodiscard]] const b2World& world() const { return *world_; }
  [[nodiscard]] const b2Body& staticBody() const { return *static_body_; }
  // How many fixtures the geometry became (edges count one each).
  [[nodiscard]] std::size_t fixtureCount() const { return fixture_count_; }

 private:
  std::unique_ptr<b2World> world_;
  b2Body* static_body_ = nullptr;  // Owned by 'world_'.
  std::size_t fixture_count_ = 0;
};

}  // namespace agm::sim
