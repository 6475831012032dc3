#pragma once
// Exact planar geometry of world obstacles, independent of Box2D: the world file checks
// (degenerate shapes, obstacles outside the map, a robot placed inside an obstacle) and the
// Box2D builder share it, so both agree on what a wall or a box covers.

#include "agm/sim/world.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace agm::sim {

// A rectangle centred on 'centre' with half-sizes 'half_extents', turned by 'angle'.
struct OrientedBox {
  Eigen::Vector2d centre{0.0, 0.0};
  Eigen::Vector2d half_extents{0.0, 0.0};
  double angle = 0.0;
};

// An axis-aligned bounding rectangle.
struct Bounds {
  Eigen::Vector2d min{0.0, 0.0};
  Eigen::Vector2d max{0.0, 0.0};
};

// The rectangles a wall is made of, one a segment; each extends thickness / 2 past both ends.
// Precondition: 'wall' has at least two points.
[[nodiscard]] std::vector<OrientedBox> wallSegments(const Wall& wall);

[[nodiscard]] Bounds bounds(const Obstacle& obstacle);

// Euclidean distance from 'p' to the closest point of 'obstacle', 0 when 'p' is inside it.
[[nodiscard]] double distanceTo(const Obstacle& obstacle, const Eigen::Vector2d& p);

// Distance from 'p' to the closest occupied pixel (each pixel a full square), searching no
// farther than 'search_radius'; returns 'search_radius' when nothing is nearer.
[[nodiscard]] double distanceTo(const ImageObstacles& image, const Eigen::Vector2d& p,
                                double search_radius);

// Why 'points' is not a usable polygon ("fewer than 3 points", "points 2 and 3 coincide",
// "zero area", "edges 1 and 4 cross"), or nothing when it is a simple polygon whose corners
// are at least 'min_edge' apart.
[[nodiscard]] std::optional<std::string> polygonDefect(const std::vector<Eigen::Vector2d>& points,
                                                       double min_edge = 0.01);

// Twice the signed area of 'points' (positive when counter-clockwise).
[[nodiscard]] double signedDoubleArea(const std::vector<Eigen::Vector2d>& points);

}  // namespace agm::sim
