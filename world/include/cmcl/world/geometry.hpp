#pragma once
/// Small exact 2-D geometry used by the rasterizer and the validators.

#include <Eigen/Core>

#include <optional>
#include <span>
#include <utility>

namespace cmcl::world {

/// Distance from point `p` to the segment [a, b], m.
double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

/// Distance from `p` to a polyline (closed: the last vertex joins the first).
double distance_to_polyline(const Eigen::Vector2d& p, std::span<const Eigen::Vector2d> points, bool closed);

/// Even-odd point-in-polygon test; points exactly on an edge may go either way.
bool inside_polygon(const Eigen::Vector2d& p, std::span<const Eigen::Vector2d> polygon);

/// Signed area, positive for counter-clockwise vertices, m^2.
double signed_area(std::span<const Eigen::Vector2d> polygon);

/// True when no two non-adjacent edges of the closed polygon touch or cross.
bool is_simple_polygon(std::span<const Eigen::Vector2d> polygon);

/// True when the counter-clockwise polygon is convex.
bool is_convex(std::span<const Eigen::Vector2d> ccw_polygon);

/// The parameters [t_in, t_out] within [0, 1] of the part of segment a + t (b - a) inside a
/// convex counter-clockwise polygon (Cyrus-Beck clipping); nothing when no part is inside.
std::optional<std::pair<double, double>> clip_to_convex(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                                        std::span<const Eigen::Vector2d> ccw_polygon);

}  // namespace cmcl::world
