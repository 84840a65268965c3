#include "cmcl/localization/det_tree.hpp"

#include <algorithm>
#include <array>
#include <numeric>

namespace cmcl::localization {
namespace {

struct Node {
  Eigen::Vector2d lo, hi;
  std::array<std::vector<std::size_t>, 2> members;  ///< the node's points, sorted by x and by y
  // Best split found for this node.
  double gain = 0.0;
  int axis = -1;
  double at = 0.0;
};

double volume(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) { return (hi.x() - lo.x()) * (hi.y() - lo.y()); }

/// Ram and Gray's L2 criterion: the risk of a leaf with n of N points in volume V is
/// -n^2 / (N^2 V); a split gains n_L^2 / V_L + n_R^2 / V_R - n^2 / V (times 1 / N^2).
void find_split(Node& node, std::span<const Eigen::Vector2d> points, int min_leaf) {
  node.gain = 0.0;
  node.axis = -1;
  const std::size_t n = node.members[0].size();
  if (n < static_cast<std::size_t>(2 * min_leaf)) return;
  const double v = volume(node.lo, node.hi);
  const double base = static_cast<double>(n) * static_cast<double>(n) / v;
  std::vector<double> values(n);
  for (int axis = 0; axis < 2; ++axis) {
    for (std::size_t i = 0; i < n; ++i) values[i] = points[node.members[static_cast<std::size_t>(axis)][i]][axis];
    const double lo = node.lo[axis], hi = node.hi[axis];
    for (std::size_t left = static_cast<std::size_t>(min_leaf); left + static_cast<std::size_t>(min_leaf) <= n; ++left) {
      if (values[left - 1] == values[left]) continue;  // split between distinct values only
      const double at = 0.5 * (values[left - 1] + values[left]);
      const double vl = v * (at - lo) / (hi - lo), vr = v * (hi - at) / (hi - lo);
      const double nl = static_cast<double>(left), nr = static_cast<double>(n - left);
      const double gain = nl * nl / vl + nr * nr / vr - base;
      if (gain > node.gain) {
        node.gain = gain;
        node.axis = axis;
        node.at = at;
      }
    }
  }
}

}  // namespace

DetPayload build_density_tree(std::span<const Eigen::Vector2d> points, int max_leaves, int min_leaf) {
  DetPayload out;
  if (points.empty()) return out;
  Node root;
  root.lo = root.hi = points[0];
  for (const auto& p : points) {
    root.lo = root.lo.cwiseMin(p);
    root.hi = root.hi.cwiseMax(p);
  }
  // A degenerate extent (all points on a line or one spot) gets a small positive width.
  constexpr double kMinExtent_m = 1e-3;
  for (int axis = 0; axis < 2; ++axis) {
    if (root.hi[axis] - root.lo[axis] < kMinExtent_m) {
      const double c = 0.5 * (root.hi[axis] + root.lo[axis]);
      root.lo[axis] = c - 0.5 * kMinExtent_m;
      root.hi[axis] = c + 0.5 * kMinExtent_m;
    }
  }
  for (int axis = 0; axis < 2; ++axis) {
    auto& order = root.members[static_cast<std::size_t>(axis)];
    order.resize(points.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return points[a][axis] < points[b][axis]; });
  }
  find_split(root, points, std::max(min_leaf, 1));

  // Best-first growth: always split the leaf whose split gains most (ties: the older leaf).
  std::vector<Node> leaves{std::move(root)};
  while (static_cast<int>(leaves.size()) < max_leaves) {
    std::size_t best = leaves.size();
    for (std::size_t i = 0; i < leaves.size(); ++i) {
      if (leaves[i].axis >= 0 && (best == leaves.size() || leaves[i].gain > leaves[best].gain)) best = i;
    }
    if (best == leaves.size()) break;
    Node parent = std::move(leaves[best]);
    Node left, right;
    left.lo = right.lo = parent.lo;
    left.hi = right.hi = parent.hi;
    left.hi[parent.axis] = parent.at;
    right.lo[parent.axis] = parent.at;
    // Partitioning each sorted list keeps both children's lists sorted.
    for (std::size_t axis = 0; axis < 2; ++axis) {
      for (std::size_t m : parent.members[axis]) (points[m][parent.axis] < parent.at ? left : right).members[axis].push_back(m);
    }
    find_split(left, points, std::max(min_leaf, 1));
    find_split(right, points, std::max(min_leaf, 1));
    leaves[best] = std::move(left);
    leaves.insert(leaves.begin() + static_cast<std::ptrdiff_t>(best) + 1, std::move(right));
  }
  const double total = static_cast<double>(points.size());
  for (const Node& leaf : leaves) {
    out.leaves.push_back({leaf.lo.cast<float>(), leaf.hi.cast<float>(),
                          static_cast<float>(static_cast<double>(leaf.members[0].size()) / (total * volume(leaf.lo, leaf.hi)))});
  }
  return out;
}

double tree_density(const DetPayload& tree, const Eigen::Vector2d& p) {
  for (const DetLeaf& leaf : tree.leaves) {
    if (p.x() >= leaf.min_m.x() && p.x() <= leaf.max_m.x() && p.y() >= leaf.min_m.y() && p.y() <= leaf.max_m.y()) {
      return leaf.density;
    }
  }
  return 0.0;
}

}  // namespace cmcl::localization
