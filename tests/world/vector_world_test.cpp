#include "cmcl/world/map.hpp"
#include "cmcl/world/vector_world.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

namespace cmcl::world {
namespace {

constexpr const char* kWorld = R"(format: cmcl-world
version: 1
name: test
extent: [0, 0, 4, 3]
resolution: 0.1
free:
  - {type: polygon, points: [[0, 0], [4, 0], [4, 3], [0, 3]]}
shapes:
  - {type: wall, points: [[0.2, 0.2], [3.8, 0.2], [3.8, 2.8], [0.2, 2.8]], closed: true, thickness: 0.1}
  - {type: rectangle, center: [1.52, 1.52], size: [1.0, 0.6], angle_deg: 90, outline: 0.1, interior: unknown}
  - {type: polygon, points: [[3.0, 1.0], [3.4, 1.0], [3.2, 1.4]]}
  - {type: circle, center: [0.7, 2.3], radius: 0.12}
)";

TEST(VectorWorld, ParsesShapes) {
  testing::TempDir dir;
  const VectorWorld w = load_vector_world(dir.write("w.yaml", kWorld));
  EXPECT_EQ(w.name, "test");
  ASSERT_EQ(w.shapes.size(), 4u);
  EXPECT_EQ(w.shapes[0].type, Shape::Type::kWall);
  EXPECT_TRUE(w.shapes[0].closed);
  EXPECT_EQ(w.shapes[1].type, Shape::Type::kPolygon);
  EXPECT_EQ(w.shapes[1].interior, Interior::kUnknown);
  // A 1.0 x 0.6 rectangle turned by 90 degrees spans 0.6 in x and 1.0 in y.
  double xmin = 9, xmax = -9, ymin = 9, ymax = -9;
  for (const auto& p : w.shapes[1].points) {
    xmin = std::min(xmin, p.x()), xmax = std::max(xmax, p.x()), ymin = std::min(ymin, p.y()), ymax = std::max(ymax, p.y());
  }
  EXPECT_NEAR(xmax - xmin, 0.6, 1e-12);
  EXPECT_NEAR(ymax - ymin, 1.0, 1e-12);
}

TEST(VectorWorld, ClockwisePolygonsAreStoredCounterClockwise) {
  testing::TempDir dir;
  std::string text = kWorld;
  text += "  - {type: polygon, points: [[1, 1], [1, 2], [2, 2], [2, 1]]}\n";
  const VectorWorld w = load_vector_world(dir.write("w.yaml", text));
  const auto& p = w.shapes.back().points;
  double twice = 0;
  for (std::size_t i = 0; i < p.size(); ++i) twice += p[i].x() * p[(i + 1) % p.size()].y() - p[(i + 1) % p.size()].x() * p[i].y();
  EXPECT_GT(twice, 0.0);
}

TEST(VectorWorld, RasterizesByCellCentres) {
  testing::TempDir dir;
  const Map map = load_map(dir.write("w.yaml", kWorld));
  const OccupancyGrid& g = map.grid;
  ASSERT_EQ(g.width, 40);
  ASSERT_EQ(g.height, 30);
  // Wall band 0.15..0.25 at y: cell row 1 has centre 0.15 (on the band edge: inside), row 2 centre 0.25 too.
  EXPECT_EQ(g.at(g.cell_at({2.0, 0.2})), Cell::kOccupied);
  EXPECT_EQ(g.at(g.cell_at({2.0, 0.05})), Cell::kFree);  // outside the wall, still inside the free area
  EXPECT_EQ(g.at(g.cell_at({2.0, 1.0})), Cell::kFree);
  // Rectangle: outline occupied, interior unknown.
  EXPECT_EQ(g.at(g.cell_at({1.52, 1.52})), Cell::kUnknown);
  EXPECT_EQ(g.at(g.cell_at({1.22, 1.52})), Cell::kOccupied);
  EXPECT_EQ(g.at(g.cell_at({1.52, 1.02})), Cell::kOccupied);
  // Solid triangle and disc.
  EXPECT_EQ(g.at(g.cell_at({3.2, 1.15})), Cell::kOccupied);
  EXPECT_EQ(g.at(g.cell_at({0.7, 2.3})), Cell::kOccupied);
  EXPECT_EQ(g.at(g.cell_at({0.7, 2.55})), Cell::kFree);
}

TEST(VectorWorld, OutsideFreeAreasIsUnknown) {
  testing::TempDir dir;
  const std::string text = R"(format: cmcl-world
version: 1
extent: [-2, -2, 2, 2]
resolution: 0.05
free:
  - {type: polygon, points: [[-1, -1], [1, -1], [1, 1], [-1, 1]]}
)";
  const Map map = load_map(dir.write("w.yaml", text));
  EXPECT_EQ(map.grid.width, 80);
  EXPECT_NEAR(map.grid.free_area_m2(), 4.0, 1e-9);
  EXPECT_EQ(map.grid.count(Cell::kUnknown), 80u * 80u - 40u * 40u);
  // Rasterizing finer keeps the area.
  const Map fine = load_map(dir.file("w.yaml"), 0.02);
  EXPECT_EQ(fine.grid.width, 200);
  EXPECT_NEAR(fine.grid.free_area_m2(), 4.0, 1e-9);
}

TEST(VectorWorld, BundledEnvironmentsLoad) {
  for (const char* env : {"env1", "env2", "env3"}) {
    SCOPED_TRACE(env);
    const Map map = load_map(resolve_map_path(env));
    ASSERT_TRUE(map.vector.has_value());
    EXPECT_GT(map.grid.count(Cell::kOccupied), 1000u);
  }
}

}  // namespace
}  // namespace cmcl::world
