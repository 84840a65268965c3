#include "cmcl/world/distance_field.hpp"

#include <cmath>
#include <limits>

namespace cmcl::world {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// 1-D squared distance transform of f (length n, stride `stride` in `data`), in place.
/// Scratch buffers v (n ints), z (n + 1), g (n) are supplied by the caller.
void transform_1d(double* data, int n, std::size_t stride, std::vector<int>& v, std::vector<double>& z, std::vector<double>& g) {
  for (int q = 0; q < n; ++q) g[q] = data[q * stride];
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (g[q] == kInf) continue;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -kInf;
      z[1] = kInf;
      continue;
    }
    // Pop parabolas hidden by the new one; z[0] = -inf stops the loop at k = 0.
    double s = 0.0;
    while (true) {
      const int p = v[k];
      s = ((g[q] + static_cast<double>(q) * q) - (g[p] + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  if (k < 0) return;  // no finite input: stays infinite
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double d = q - v[j];
    data[q * stride] = d * d + g[v[j]];
  }
}

}  // namespace

DistanceField compute_distance_field(const OccupancyGrid& grid, Obstacles obstacles) {
  const int w = grid.width;
  const int h = grid.height;
  std::vector<double> sq(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const Cell c = grid.cells[i];
    const bool obstacle = obstacles == Obstacles::kOccupied ? c == Cell::kOccupied : c != Cell::kFree;
    sq[i] = obstacle ? 0.0 : kInf;
  }
  const int n = std::max(w, h);
  std::vector<int> v(n);
  std::vector<double> z(n + 1);
  std::vector<double> g(n);
  for (int col = 0; col < w; ++col) transform_1d(sq.data() + col, h, static_cast<std::size_t>(w), v, z, g);
  for (int row = 0; row < h; ++row) transform_1d(sq.data() + static_cast<std::size_t>(row) * w, w, 1, v, z, g);

  DistanceField field{.width = w, .height = h, .resolution_m = grid.resolution_m, .origin_m = grid.origin_m, .distance_m = {}};
  field.distance_m.resize(grid.size());
  for (std::size_t i = 0; i < sq.size(); ++i) {
    field.distance_m[i] = sq[i] == kInf ? DistanceField::kNoObstacle_m : static_cast<float>(std::sqrt(sq[i]) * grid.resolution_m);
  }
  return field;
}

}  // namespace cmcl::world
