#include "cmcl/world/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cmcl::world {

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double distance_to_polyline(const Eigen::Vector2d& p, std::span<const Eigen::Vector2d> points, bool closed) {
  double best = std::numeric_limits<double>::infinity();
  if (points.size() == 1) return (p - points[0]).norm();
  for (std::size_t i = 0; i + 1 < points.size(); ++i) best = std::min(best, distance_to_segment(p, points[i], points[i + 1]));
  if (closed && points.size() > 2) best = std::min(best, distance_to_segment(p, points.back(), points.front()));
  return best;
}

bool inside_polygon(const Eigen::Vector2d& p, std::span<const Eigen::Vector2d> polygon) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

double signed_area(std::span<const Eigen::Vector2d> polygon) {
  double twice = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    twice += polygon[j].x() * polygon[i].y() - polygon[i].x() * polygon[j].y();
  }
  return 0.5 * twice;
}

namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

bool on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}

bool segments_touch(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && on_segment(a, c, d)) || (d2 == 0 && on_segment(b, c, d)) || (d3 == 0 && on_segment(c, a, b)) ||
         (d4 == 0 && on_segment(d, a, b));
}

}  // namespace

bool is_simple_polygon(std::span<const Eigen::Vector2d> polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = polygon[i];
    const auto& b = polygon[(i + 1) % n];
    if (a == b) return false;
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (adjacent) continue;
      if (segments_touch(a, b, polygon[j], polygon[(j + 1) % n])) return false;
    }
  }
  return true;
}

bool is_convex(std::span<const Eigen::Vector2d> ccw_polygon) {
  const std::size_t n = ccw_polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (cross(ccw_polygon[i], ccw_polygon[(i + 1) % n], ccw_polygon[(i + 2) % n]) < 0.0) return false;
  }
  return true;
}

std::optional<std::pair<double, double>> clip_to_convex(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                                        std::span<const Eigen::Vector2d> ccw_polygon) {
  const Eigen::Vector2d d = b - a;
  double t_in = 0.0, t_out = 1.0;
  const std::size_t n = ccw_polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    // Inside edge p -> q of a counter-clockwise polygon: cross(q - p, x - p) >= 0, linear in t.
    const Eigen::Vector2d p = ccw_polygon[i], e = ccw_polygon[(i + 1) % n] - p;
    const double at_a = e.x() * (a - p).y() - e.y() * (a - p).x();
    const double slope = e.x() * d.y() - e.y() * d.x();
    if (slope == 0.0) {
      if (at_a < 0.0) return std::nullopt;  // parallel, outside
      continue;
    }
    const double t = -at_a / slope;
    if (slope > 0.0) {
      t_in = std::max(t_in, t);
    } else {
      t_out = std::min(t_out, t);
    }
    if (t_in > t_out) return std::nullopt;
  }
  return std::pair{t_in, t_out};
}

}  // namespace cmcl::world
