#include "agm/sim/box2d_world.hpp"

#include "agm/core/error.hpp"
#include "agm/sim/geometry.hpp"
#include "agm/sim/limits.hpp"

#include <string>

namespace agm::sim {
namespace {

b2Vec2 toB2(const Eigen::Vector2d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y())};
}

// Box2D asserts on edges shorter than its tolerance; points closer than this are merged.
constexpr double kMinEdge = 0.5 * b2_linearSlop;

// Calls 'add' with every static shape of 'world', in the order PhysicsWorld creates them.
template <typename AddShape>
void forEachShape(const World& world, AddShape&& add) {
  const auto addBox = [&add](const OrientedBox& box) {
    b2PolygonShape shape;
    // Reduced to (-pi, pi] first: 1e300 rad would become an infinite float, and NaN corners
    // (found by fuzz_simulation).
    shape.SetAsBox(static_cast<float>(box.half_extents.x()), static_cast<float>(box.half_extents.y()),
                   toB2(box.centre), static_cast<float>(Pose2D::normalizeAngle(box.angle)));
    add(shape);
  };
  const auto addEdgeLoop = [&add](const std::vector<Eigen::Vector2d>& points) {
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
      add(shape);
    }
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
      add(shape);
    } else {
      addEdgeLoop(std::get<Polygon>(obstacle).points);
    }
  }
  if (world.image) {
    for (const std::vector<Eigen::Vector2d>& outline : world.image->outlines) addEdgeLoop(outline);
  }
}

// Counts the pairs a query meets, stopping the query once the total passes the limit.
class PairCounter {
 public:
  PairCounter(const b2DynamicTree& tree, std::size_t limit) : tree_(tree), limit_(limit) {}

  void queryFrom(std::int32_t proxy) {
    proxy_ = proxy;
    tree_.Query(this, tree_.GetFatAABB(proxy));
  }
  // b2DynamicTree's callback: counts each pair once (from its lower proxy id).
  bool QueryCallback(std::int32_t other) {
    if (other > proxy_) ++pairs_;
    return pairs_ <= limit_;
  }
  [[nodiscard]] std::size_t pairs() const { return pairs_; }

 private:
  const b2DynamicTree& tree_;
  std::size_t limit_;
  std::int32_t proxy_ = 0;
  std::size_t pairs_ = 0;
};

}  // namespace

std::size_t countOverlappingPairs(const World& world, std::size_t limit) {
  // The same tree and the same fattened boxes (b2_aabbExtension) as Box2D's broad phase.
  b2DynamicTree tree;
  std::vector<std::int32_t> proxies;
  const b2Transform identity(b2Vec2(0.0f, 0.0f), b2Rot(0.0f));
  forEachShape(world, [&](const b2Shape& shape) {
    for (std::int32_t child = 0; child < shape.GetChildCount(); ++child) {
      b2AABB box;
      shape.ComputeAABB(&box, identity, child);
      proxies.push_back(tree.CreateProxy(box, nullptr));
    }
  });
  PairCounter counter(tree, limit);
  for (const std::int32_t proxy : proxies) {
    counter.queryFrom(proxy);
    if (counter.pairs() > limit) return limit + 1;
  }
  return counter.pairs();
}

PhysicsWorld::PhysicsWorld(const World& world)
    : world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))) {
  if (countOverlappingPairs(world, limits::kMaxOverlappingPairs) > limits::kMaxOverlappingPairs) {
    throw Error((world.source.empty() ? std::string("world") : world.source) +
                ": more than " + std::to_string(limits::kMaxOverlappingPairs) +
                " pairs of obstacle shapes overlap, which Box2D's broad phase would keep in "
                "memory; expected obstacles that overlap less");
  }
  b2BodyDef def;
  def.type = b2_staticBody;
  static_body_ = world_->CreateBody(&def);
  forEachShape(world, [this](const b2Shape& shape) {
    static_body_->CreateFixture(&shape, 0.0f);
    ++fixture_count_;
  });
}

}  // namespace agm::sim
