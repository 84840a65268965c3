#include "cmcl/world/box2d_geometry.hpp"

#include "cmcl/world/geometry.hpp"

#include <cmath>

namespace cmcl::world {
namespace {

b2Vec2 to_b2(const Eigen::Vector2d& p) { return {static_cast<float>(p.x()), static_cast<float>(p.y())}; }

void add_fixture(b2Body* body, const b2Shape& shape) {
  b2FixtureDef def;
  def.shape = &shape;
  def.friction = 0.6f;
  body->CreateFixture(&def);
}

/// A band of width `thickness` around the segment [a, b]: a box plus a disc at each end.
void add_band_segment(b2Body* body, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double thickness) {
  const Eigen::Vector2d d = b - a;
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(0.5 * d.norm()), static_cast<float>(0.5 * thickness), to_b2(0.5 * (a + b)),
               static_cast<float>(std::atan2(d.y(), d.x())));
  add_fixture(body, box);
}

void add_disc(b2Body* body, const Eigen::Vector2d& c, double radius) {
  b2CircleShape disc;
  disc.m_p = to_b2(c);
  disc.m_radius = static_cast<float>(radius);
  add_fixture(body, disc);
}

void add_band(b2Body* body, const std::vector<Eigen::Vector2d>& points, bool closed, double thickness) {
  const std::size_t n = points.size();
  for (std::size_t i = 0; i + 1 < n; ++i) add_band_segment(body, points[i], points[i + 1], thickness);
  if (closed) add_band_segment(body, points.back(), points.front(), thickness);
  for (const auto& p : points) add_disc(body, p, 0.5 * thickness);
}

void add_solid_polygon(b2Body* body, const std::vector<Eigen::Vector2d>& ccw) {
  std::vector<b2Vec2> vertices;
  for (const auto& p : ccw) vertices.push_back(to_b2(p));
  if (ccw.size() <= b2_maxPolygonVertices && is_convex(ccw)) {
    b2PolygonShape polygon;
    polygon.Set(vertices.data(), static_cast<int32>(vertices.size()));
    add_fixture(body, polygon);
  } else {
    // Box2D 2.4 chains are one-sided; a counter-clockwise loop faces outwards.
    b2ChainShape chain;
    chain.CreateLoop(vertices.data(), static_cast<int32>(vertices.size()));
    add_fixture(body, chain);
  }
}

b2Body* create_static_body(b2World& world) {
  b2BodyDef def;
  def.type = b2_staticBody;
  return world.CreateBody(&def);
}

}  // namespace

b2Body* add_static_geometry(b2World& world, const VectorWorld& vector_world) {
  b2Body* body = create_static_body(world);
  for (const Shape& s : vector_world.shapes) {
    switch (s.type) {
      case Shape::Type::kWall: add_band(body, s.points, s.closed, s.band_m); break;
      case Shape::Type::kPolygon:
        if (s.interior == Interior::kOccupied) add_solid_polygon(body, s.points);
        if (s.band_m > 0.0) add_band(body, s.points, true, s.band_m);
        break;
      case Shape::Type::kCircle: add_disc(body, s.center_m, s.radius_m); break;
    }
  }
  return body;
}

b2Body* add_solid_polygons(b2World& world, const std::vector<std::vector<Eigen::Vector2d>>& ccw_polygons) {
  b2Body* body = create_static_body(world);
  for (const auto& polygon : ccw_polygons) add_solid_polygon(body, polygon);
  return body;
}

std::vector<Segment> occupied_boundary(const OccupancyGrid& grid) {
  const auto occupied = [&](int col, int row) {
    return col >= 0 && row >= 0 && col < grid.width && row < grid.height && grid.at({col, row}) == Cell::kOccupied;
  };
  const auto corner = [&](int col, int row) -> Eigen::Vector2d { return grid.origin_m + grid.resolution_m * Eigen::Vector2d(col, row); };
  std::vector<Segment> segments;
  // Horizontal edges: the line between row - 1 and row, for row = 0 .. height.
  for (int row = 0; row <= grid.height; ++row) {
    int start = -1;
    for (int col = 0; col <= grid.width; ++col) {
      const bool edge = col < grid.width && occupied(col, row - 1) != occupied(col, row);
      if (edge && start < 0) start = col;
      if (!edge && start >= 0) {
        segments.push_back({corner(start, row), corner(col, row)});
        start = -1;
      }
    }
  }
  // Vertical edges: the line between col - 1 and col.
  for (int col = 0; col <= grid.width; ++col) {
    int start = -1;
    for (int row = 0; row <= grid.height; ++row) {
      const bool edge = row < grid.height && occupied(col - 1, row) != occupied(col, row);
      if (edge && start < 0) start = row;
      if (!edge && start >= 0) {
        segments.push_back({corner(col, start), corner(col, row)});
        start = -1;
      }
    }
  }
  return segments;
}

b2Body* add_static_geometry(b2World& world, const OccupancyGrid& grid) {
  b2Body* body = create_static_body(world);
  for (const Segment& s : occupied_boundary(grid)) {
    b2EdgeShape edge;
    edge.SetTwoSided(to_b2(s.a), to_b2(s.b));
    add_fixture(body, edge);
  }
  return body;
}

b2Body* add_static_geometry(b2World& world, const Map& map) {
  return map.vector ? add_static_geometry(world, *map.vector) : add_static_geometry(world, map.grid);
}

namespace {

class ClosestHit final : public b2RayCastCallback {
 public:
  explicit ClosestHit(const b2Body* ignore) : ignore_(ignore) {}
  float ReportFixture(b2Fixture* fixture, const b2Vec2& point, const b2Vec2&, float fraction) override {
    if (fixture->GetBody() == ignore_ || fixture->IsSensor()) return -1.0f;
    fixture_ = fixture;
    point_ = point;
    fraction_ = fraction;
    return fraction;  // clip the ray: only closer hits are reported from now on
  }
  const b2Body* ignore_;
  b2Fixture* fixture_ = nullptr;
  b2Vec2 point_{0.0f, 0.0f};
  float fraction_ = 1.0f;
};

}  // namespace

std::optional<RayHit> cast_ray_closest(const b2World& world, const Eigen::Vector2d& from_m, const Eigen::Vector2d& to_m,
                                       const b2Body* ignore) {
  ClosestHit callback(ignore);
  world.RayCast(&callback, to_b2(from_m), to_b2(to_m));
  if (!callback.fixture_) return std::nullopt;
  const double fraction = callback.fraction_;
  return RayHit{from_m + fraction * (to_m - from_m), fraction * (to_m - from_m).norm(), callback.fixture_};
}

}  // namespace cmcl::world
