#include "cmcl/world/box2d_geometry.hpp"

#include "cmcl/world/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

RayCaster::RayCaster(b2World& world) : world_(&world) {
  for (b2Body* body = world.GetBodyList(); body != nullptr; body = body->GetNext()) {
    if (body->GetType() != b2_staticBody) continue;
    for (b2Fixture* f = body->GetFixtureList(); f != nullptr; f = f->GetNext()) {
      if (f->IsSensor()) continue;
      for (int child = 0; child < f->GetShape()->GetChildCount(); ++child) proxies_.push_back({f, child});
    }
  }
  for (Proxy& p : proxies_) {
    b2AABB box;
    p.fixture->GetShape()->ComputeAABB(&box, p.fixture->GetBody()->GetTransform(), p.child);
    statics_.CreateProxy(box, &p);
  }
  // A world without walls (every wall removed, a map with no occupied cell) has an empty tree,
  // which Box2D cannot rebuild; its rays hit only the moving bodies.
  if (!proxies_.empty()) statics_.RebuildBottomUp();
}

namespace {

/// Hit fractions closer than this to the least one make a ray ambiguous (fractions of a 12 m
/// ray; a float ULP of 1 is 6e-8): relative and absolute parts.
constexpr float kTieRelative = 1e-5f, kTieAbsolute = 1e-6f;

float tie_bound(float fraction) { return fraction + kTieRelative * fraction + kTieAbsolute; }

/// Every shape one ray hits, each tried over the whole ray, and the two least fractions.
struct RayCandidates {
  b2RayCastInput input;
  b2Fixture* closest = nullptr;
  float first = std::numeric_limits<float>::infinity();
  float second = std::numeric_limits<float>::infinity();

  void test(b2Fixture* fixture, int child) {
    b2RayCastOutput out;
    if (!fixture->RayCast(&out, input, child)) return;
    if (out.fraction < first) {
      second = first;
      first = out.fraction;
      closest = fixture;
    } else if (out.fraction < second) {
      second = out.fraction;
    }
  }
  /// Where the tree walk may stop: shapes beyond it can be neither the closest nor a tie.
  float clip() const { return closest ? std::min(input.maxFraction, tie_bound(first)) : input.maxFraction; }
  bool tied() const { return closest && second <= tie_bound(first); }
};

/// The tree walk's callback over the static proxies.
struct StaticVisitor {
  const b2DynamicTree& tree;
  const b2Body* ignore;
  RayCandidates& ray;

  float RayCastCallback(const b2RayCastInput&, int32 id) const {
    const auto* p = static_cast<const RayCaster::Proxy*>(tree.GetUserData(id));
    if (p->fixture->GetBody() != ignore) ray.test(p->fixture, p->child);
    return ray.clip();  // positive: the walk skips boxes beyond it
  }
};

}  // namespace

std::optional<RayHit> RayCaster::closest(const Eigen::Vector2d& from_m, const Eigen::Vector2d& to_m, const b2Body* ignore) const {
  RayCandidates ray{{to_b2(from_m), to_b2(to_m), 1.0f}};
  const StaticVisitor visitor{statics_, ignore, ray};
  statics_.RayCast(&visitor, ray.input);
  for (b2Body* body = world_->GetBodyList(); body != nullptr; body = body->GetNext()) {
    if (body->GetType() == b2_staticBody || body == ignore) continue;
    for (b2Fixture* f = body->GetFixtureList(); f != nullptr; f = f->GetNext()) {
      if (f->IsSensor()) continue;
      for (int child = 0; child < f->GetShape()->GetChildCount(); ++child) ray.test(f, child);
    }
  }
  // Two shapes hit within a few ULPs of each other: which one b2World::RayCast reports depends
  // on the order its tree tries them in (each hit clips the ray), so ask it.
  if (ray.tied()) return cast_ray_closest(*world_, from_m, to_m, ignore);
  if (ray.closest == nullptr) return std::nullopt;
  const double fraction = ray.first;
  return RayHit{from_m + fraction * (to_m - from_m), fraction * (to_m - from_m).norm(), ray.closest};
}

}  // namespace cmcl::world
