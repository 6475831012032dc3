#include "agm/sim/geometry.hpp"

#include "agm/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace agm::sim {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double distanceToBox(const OrientedBox& box, const Eigen::Vector2d& p) {
  // Rotate 'p' into the box frame, where the box is [-h, h]; the outside distance is the norm
  // of how far each coordinate exceeds its half-size.
  const Eigen::Vector2d d = p - box.centre;
  const double c = std::cos(box.angle), s = std::sin(box.angle);
  const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  const Eigen::Vector2d excess(std::max(std::abs(local.x()) - box.half_extents.x(), 0.0),
                               std::max(std::abs(local.y()) - box.half_extents.y(), 0.0));
  return excess.norm();
}

Bounds boxBounds(const OrientedBox& box) {
  const double c = std::abs(std::cos(box.angle)), s = std::abs(std::sin(box.angle));
  const Eigen::Vector2d reach(c * box.half_extents.x() + s * box.half_extents.y(),
                              s * box.half_extents.x() + c * box.half_extents.y());
  return {box.centre - reach, box.centre + reach};
}

Bounds pointBounds(const std::vector<Eigen::Vector2d>& points) {
  Bounds b{points.front(), points.front()};
  for (const Eigen::Vector2d& p : points) {
    b.min = b.min.cwiseMin(p);
    b.max = b.max.cwiseMax(p);
  }
  return b;
}

void merge(Bounds& into, const Bounds& other) {
  into.min = into.min.cwiseMin(other.min);
  into.max = into.max.cwiseMax(other.max);
}

bool insidePolygon(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& p) {
  // Even-odd rule by a horizontal ray.
  bool inside = false;
  for (std::size_t i = 0, j = points.size() - 1; i < points.size(); j = i++) {
    const Eigen::Vector2d& a = points[i];
    const Eigen::Vector2d& b = points[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

// Whether segments [a, b] and [c, d] share a point, touching included.
bool segmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  const auto onSegment = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                            const Eigen::Vector2d& r, double orientation) {
    return orientation == 0.0 && r.x() >= std::min(p.x(), q.x()) &&
           r.x() <= std::max(p.x(), q.x()) && r.y() >= std::min(p.y(), q.y()) &&
           r.y() <= std::max(p.y(), q.y());
  };
  return onSegment(a, b, c, d1) || onSegment(a, b, d, d2) || onSegment(c, d, a, d3) ||
         onSegment(c, d, b, d4);
}

}  // namespace

std::vector<OrientedBox> wallSegments(const Wall& wall) {
  std::vector<OrientedBox> boxes;
  const double half = 0.5 * wall.thickness;
  for (std::size_t i = 0; i + 1 < wall.points.size(); ++i) {
    const Eigen::Vector2d a = wall.points[i], b = wall.points[i + 1];
    const Eigen::Vector2d ab = b - a;
    boxes.push_back({0.5 * (a + b), {0.5 * ab.norm() + half, half}, std::atan2(ab.y(), ab.x())});
  }
  return boxes;
}

Bounds bounds(const Obstacle& obstacle) {
  if (const auto* wall = std::get_if<Wall>(&obstacle)) {
    const std::vector<OrientedBox> boxes = wallSegments(*wall);
    Bounds b = boxBounds(boxes.front());
    for (const OrientedBox& box : boxes) merge(b, boxBounds(box));
    return b;
  }
  if (const auto* box = std::get_if<Box>(&obstacle)) {
    return boxBounds({box->centre, 0.5 * box->size, box->angle});
  }
  if (const auto* circle = std::get_if<Circle>(&obstacle)) {
    const Eigen::Vector2d r(circle->radius, circle->radius);
    return {circle->centre - r, circle->centre + r};
  }
  return pointBounds(std::get<Polygon>(obstacle).points);
}

double distanceTo(const Obstacle& obstacle, const Eigen::Vector2d& p) {
  if (const auto* wall = std::get_if<Wall>(&obstacle)) {
    double best = std::numeric_limits<double>::infinity();
    for (const OrientedBox& box : wallSegments(*wall)) best = std::min(best, distanceToBox(box, p));
    return best;
  }
  if (const auto* box = std::get_if<Box>(&obstacle)) {
    return distanceToBox({box->centre, 0.5 * box->size, box->angle}, p);
  }
  if (const auto* circle = std::get_if<Circle>(&obstacle)) {
    return std::max((p - circle->centre).norm() - circle->radius, 0.0);
  }
  const std::vector<Eigen::Vector2d>& points = std::get<Polygon>(obstacle).points;
  if (insidePolygon(points, p)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = points.size() - 1; i < points.size(); j = i++) {
    best = std::min(best, distanceToSegment(p, points[j], points[i]));
  }
  return best;
}

double distanceTo(const ImageObstacles& image, const Eigen::Vector2d& p, double search_radius) {
  const double res = image.resolution;
  const Eigen::Vector2d q = (p - image.origin) / res;  // In pixels.
  const int reach = static_cast<int>(std::ceil(search_radius / res)) + 1;
  const int col0 = static_cast<int>(std::floor(q.x())), row0 = static_cast<int>(std::floor(q.y()));
  double best = search_radius;
  for (int row = std::max(row0 - reach, 0); row <= std::min(row0 + reach, image.height - 1); ++row) {
    for (int col = std::max(col0 - reach, 0); col <= std::min(col0 + reach, image.width - 1); ++col) {
      if (!image.occupiedPixel(col, row)) continue;
      const double dx = std::max({col - q.x(), q.x() - (col + 1), 0.0});
      const double dy = std::max({row - q.y(), q.y() - (row + 1), 0.0});
      best = std::min(best, std::hypot(dx, dy) * res);
    }
  }
  return best;
}

double signedDoubleArea(const std::vector<Eigen::Vector2d>& points) {
  double area = 0.0;
  for (std::size_t i = 0, j = points.size() - 1; i < points.size(); j = i++) {
    area += cross(points[j], points[i]);
  }
  return area;
}

std::optional<std::string> polygonDefect(const std::vector<Eigen::Vector2d>& points,
                                         double min_edge) {
  const std::size_t n = points.size();
  if (n < 3) return "fewer than 3 points";
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if ((points[j] - points[i]).norm() < min_edge) {
      return "points " + std::to_string(i) + " and " + std::to_string(j) + " are closer than " +
             shortestNumber(min_edge) + " m";
    }
  }
  // One square millimetre: below that, rounding decides whether the corners are collinear.
  if (0.5 * std::abs(signedDoubleArea(points)) < 1e-6) {
    return "its area is zero (the points are collinear)";
  }
  // Edges i and k may only meet when they are neighbours, and then only at their shared corner.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = i + 1; k < n; ++k) {
      const bool neighbours = k == i + 1 || (i == 0 && k == n - 1);
      if (neighbours) {
        // Neighbours fold back onto each other when the corner between them is a full turn.
        const std::size_t shared = k == i + 1 ? k : i;
        const Eigen::Vector2d prev = points[(shared + n - 1) % n];
        const Eigen::Vector2d next = points[(shared + 1) % n];
        const Eigen::Vector2d corner = points[shared];
        if (std::abs(cross(prev - corner, next - corner)) < 1e-12 &&
            (prev - corner).dot(next - corner) > 0.0) {
          return "edges " + std::to_string(i) + " and " + std::to_string(k) + " overlap";
        }
        continue;
      }
      if (segmentsIntersect(points[i], points[(i + 1) % n], points[k], points[(k + 1) % n])) {
        return "edges " + std::to_string(i) + " and " + std::to_string(k) + " cross";
      }
    }
  }
  return std::nullopt;
}

}  // namespace agm::sim
