#include "cmcl/world/planner.hpp"

#include <cmath>
#include <limits>
#include <queue>
#include <tuple>

namespace cmcl::world {
namespace {

constexpr int kDc[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDr[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr double kSqrt2 = 1.4142135623730951;

/// May the planner step from `c` by neighbour `k`? Diagonals need both side cells passable.
template <class Passable>
bool can_step(CellIndex c, int k, Passable&& passable) {
  const CellIndex n{c.col + kDc[k], c.row + kDr[k]};
  if (!passable(n)) return false;
  if (k < 4) return true;
  return passable(CellIndex{c.col + kDc[k], c.row}) && passable(CellIndex{c.col, c.row + kDr[k]});
}

}  // namespace

Traversability::Traversability(const OccupancyGrid& grid, double clearance_m) : grid_(&grid), clearance_m_(clearance_m) {
  // Distances are centre to centre: a blocking cell's nearest point is half a cell closer.
  const DistanceField field = compute_distance_field(grid, Obstacles::kNotFree);
  const double needed = clearance_m + 0.5 * grid.resolution_m;
  passable_.assign(grid.size(), 0);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (grid.cells[i] == Cell::kFree && (clearance_m <= 0.0 || field.distance_m[i] >= needed - 1e-9)) {
      passable_[i] = 1;
      cells_.push_back(i);
    }
  }
  // Connected regions by flood fill in index order, so labels are deterministic.
  region_.assign(grid.size(), -1);
  int label = 0;
  std::vector<std::size_t> stack;
  for (std::size_t seed : cells_) {
    if (region_[seed] >= 0) continue;
    region_[seed] = label;
    stack.push_back(seed);
    while (!stack.empty()) {
      const CellIndex c = grid.cell_of_index(stack.back());
      stack.pop_back();
      for (int k = 0; k < 8; ++k) {
        if (!can_step(c, k, [&](CellIndex n) { return passable(n); })) continue;
        const std::size_t j = grid.index({c.col + kDc[k], c.row + kDr[k]});
        if (region_[j] < 0) {
          region_[j] = label;
          stack.push_back(j);
        }
      }
    }
    ++label;
  }
}

std::optional<Path> plan_path(const Traversability& space, const Eigen::Vector2d& from_m, const Eigen::Vector2d& to_m) {
  const OccupancyGrid& grid = space.grid();
  const CellIndex start = grid.cell_at(from_m);
  const CellIndex goal = grid.cell_at(to_m);
  if (!space.passable(start) || !space.passable(goal)) return std::nullopt;
  if (space.region(start) != space.region(goal)) return std::nullopt;

  const auto octile = [&](CellIndex c) {
    const double dx = std::abs(c.col - goal.col);
    const double dy = std::abs(c.row - goal.row);
    return (dx + dy) + (kSqrt2 - 2.0) * std::min(dx, dy);
  };
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> g(grid.size(), kInf);
  std::vector<std::int32_t> parent(grid.size(), -1);
  std::vector<std::uint8_t> closed(grid.size(), 0);
  using Entry = std::tuple<double, double, std::size_t>;  // f, h, index: lexicographic ties
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const std::size_t s = grid.index(start);
  const std::size_t t = grid.index(goal);
  g[s] = 0.0;
  open.emplace(octile(start), octile(start), s);
  while (!open.empty()) {
    const auto [f, h, i] = open.top();
    open.pop();
    if (closed[i]) continue;
    closed[i] = 1;
    if (i == t) break;
    const CellIndex c = grid.cell_of_index(i);
    for (int k = 0; k < 8; ++k) {
      if (!can_step(c, k, [&](CellIndex n) { return space.passable(n); })) continue;
      const CellIndex n{c.col + kDc[k], c.row + kDr[k]};
      const std::size_t j = grid.index(n);
      const double cost = g[i] + (k < 4 ? 1.0 : kSqrt2);
      if (cost < g[j]) {
        g[j] = cost;
        parent[j] = static_cast<std::int32_t>(i);
        const double hj = octile(n);
        open.emplace(cost + hj, hj, j);
      }
    }
  }
  if (!closed[t]) return std::nullopt;

  std::vector<CellIndex> cells;
  for (std::int64_t i = static_cast<std::int64_t>(t); i >= 0; i = parent[static_cast<std::size_t>(i)]) {
    cells.push_back(grid.cell_of_index(static_cast<std::size_t>(i)));
  }
  std::reverse(cells.begin(), cells.end());

  Path path;
  path.cells = cells.size();
  path.waypoints_m.push_back(from_m);
  for (std::size_t k = 1; k + 1 < cells.size(); ++k) {
    const int dc0 = cells[k].col - cells[k - 1].col, dr0 = cells[k].row - cells[k - 1].row;
    const int dc1 = cells[k + 1].col - cells[k].col, dr1 = cells[k + 1].row - cells[k].row;
    if (dc0 != dc1 || dr0 != dr1) path.waypoints_m.push_back(grid.center_of(cells[k]));
  }
  path.waypoints_m.push_back(to_m);
  for (std::size_t k = 1; k < path.waypoints_m.size(); ++k) {
    path.length_m += (path.waypoints_m[k] - path.waypoints_m[k - 1]).norm();
  }
  return path;
}

}  // namespace cmcl::world
