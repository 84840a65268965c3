#include "cmcl/localization/exchange/fox.hpp"

#include "cmcl/localization/vector_clones.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <limits>

namespace cmcl::localization {
namespace {

struct Node {
  Eigen::Vector2d lo, hi;
  std::array<std::vector<std::size_t>, 2> members;  ///< the node's points, sorted by x and by y
  // Best split found for this node.
  double gain = 0.0;
  int axis = -1;
  double at = 0.0;
  std::size_t left_count = 0;  ///< sorted values before the split (a capacity hint for the left child)
};

/// Buffers of find_split, kept across the nodes of one tree.
struct SplitScratch {
  std::vector<double> values, gains, counts;
};

double volume(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) { return (hi.x() - lo.x()) * (hi.y() - lo.y()); }

/// gains[left] for left in [first, last], the split between the left-th and the next sorted
/// value (see find_split), or -infinity between equal values. `counts[i]` = i as a double.
CMCL_VECTOR_CLONES void split_gains(const double* values, const double* counts, std::size_t first, std::size_t last, double n, double v,
                                    double lo, double hi, double base, double* gains) {
  for (std::size_t left = first; left <= last; ++left) {
    const double at = 0.5 * (values[left - 1] + values[left]);
    const double vl = v * (at - lo) / (hi - lo), vr = v * (hi - at) / (hi - lo);
    const double nl = counts[left], nr = n - counts[left];
    const double gain = nl * nl / vl + nr * nr / vr - base;
    gains[left] = values[left - 1] == values[left] ? -std::numeric_limits<double>::infinity() : gain;
  }
}

/// Ram and Gray's L2 criterion: the risk of a leaf with n of N points in volume V is
/// -n^2 / (N^2 V); a split gains n_L^2 / V_L + n_R^2 / V_R - n^2 / V (times 1 / N^2). Splits lie
/// between distinct values only; the first of equal best gains wins.
void find_split(Node& node, std::span<const Eigen::Vector2d> points, int min_leaf, SplitScratch& scratch) {
  node.gain = 0.0;
  node.axis = -1;
  const std::size_t n = node.members[0].size();
  if (n < static_cast<std::size_t>(2 * min_leaf)) return;
  const double v = volume(node.lo, node.hi);
  const double base = static_cast<double>(n) * static_cast<double>(n) / v;
  const auto first = static_cast<std::size_t>(min_leaf), last = n - static_cast<std::size_t>(min_leaf);
  scratch.values.resize(n);
  scratch.gains.resize(n);
  while (scratch.counts.size() < n) scratch.counts.push_back(static_cast<double>(scratch.counts.size()));
  for (int axis = 0; axis < 2; ++axis) {
    for (std::size_t i = 0; i < n; ++i) scratch.values[i] = points[node.members[static_cast<std::size_t>(axis)][i]][axis];
    split_gains(scratch.values.data(), scratch.counts.data(), first, last, static_cast<double>(n), v, node.lo[axis], node.hi[axis], base,
                scratch.gains.data());
    for (std::size_t left = first; left <= last; ++left) {
      if (scratch.gains[left] > node.gain) {
        node.gain = scratch.gains[left];
        node.axis = axis;
        node.at = 0.5 * (scratch.values[left - 1] + scratch.values[left]);
        node.left_count = left;
      }
    }
  }
}

/// The indices of `points` ordered by their `axis` coordinate, equal values by index (what a
/// stable sort of 0 .. n-1 gives): a stable radix sort of the doubles' bits, mapped so that
/// unsigned order is numeric order (-0 taken as +0; digits all points share are skipped).
std::vector<std::size_t> order_along(std::span<const Eigen::Vector2d> points, int axis) {
  const std::size_t n = points.size();
  std::vector<std::uint64_t> keys(n), keys_next(n);
  std::vector<std::size_t> order(n), order_next(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto bits = std::bit_cast<std::uint64_t>(points[i][axis] + 0.0);
    keys[i] = bits >> 63 ? ~bits : bits | (std::uint64_t{1} << 63);
    order[i] = i;
  }
  for (int shift = 0; shift < 64; shift += 8) {
    std::array<std::size_t, 257> start{};
    for (const std::uint64_t k : keys) ++start[((k >> shift) & 0xFF) + 1];
    if (std::find(start.begin(), start.end(), n) != start.end()) continue;  // one digit for all
    for (std::size_t d = 1; d < start.size(); ++d) start[d] += start[d - 1];
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t to = start[(keys[i] >> shift) & 0xFF]++;
      keys_next[to] = keys[i];
      order_next[to] = order[i];
    }
    keys.swap(keys_next);
    order.swap(order_next);
  }
  return order;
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
  for (int axis = 0; axis < 2; ++axis) root.members[static_cast<std::size_t>(axis)] = order_along(points, axis);
  SplitScratch scratch;
  find_split(root, points, std::max(min_leaf, 1), scratch);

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
      left.members[axis].reserve(parent.left_count);
      right.members[axis].reserve(parent.members[axis].size() - parent.left_count);
      for (std::size_t m : parent.members[axis]) (points[m][parent.axis] < parent.at ? left : right).members[axis].push_back(m);
    }
    find_split(left, points, std::max(min_leaf, 1), scratch);
    find_split(right, points, std::max(min_leaf, 1), scratch);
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

namespace {
double leaf_mass(const DetLeaf& l) {
  const Eigen::Vector2f e = l.max_m - l.min_m;
  return static_cast<double>(l.density) * e.x() * e.y();
}
}  // namespace

DetPayload Fox::compress(const CompressInput& input, const Config& config, Rng&) {
  return build_density_tree(input.hypotheses, config.max_leaves, config.min_leaf);
}

std::vector<double> Fox::likelihood(const Payload& payload, const ParticleSet& receiver, double) {
  std::vector<double> factor(receiver.size());
  for (std::size_t i = 0; i < receiver.size(); ++i) factor[i] = tree_density(payload, {receiver.x[i], receiver.y[i]});
  return factor;
}

std::optional<Eigen::Vector2d> Fox::sample_proposal(const Payload& payload, double, Rng& rng) {
  const auto& leaves = payload.leaves;
  if (leaves.empty()) return std::nullopt;
  const std::size_t k = pick_by_weight(
      leaves.size(), [&](std::size_t i) { return leaf_mass(leaves[i]); }, rng);
  const double u = rng.uniform01(), v = rng.uniform01();
  return leaves[k].min_m.cast<double>() + Eigen::Vector2d(u, v).cwiseProduct((leaves[k].max_m - leaves[k].min_m).cast<double>());
}

MessageGeometry Fox::geometry(const Payload& payload) {
  MessageGeometry g;
  double total = 0.0;
  for (const auto& l : payload.leaves) {
    const Eigen::Vector2d e = (l.max_m - l.min_m).cast<double>();
    g.points.push_back(0.5 * (l.min_m + l.max_m).cast<double>());
    g.weights.push_back(l.density * e.x() * e.y());  // the leaf's probability mass
    total += g.weights.back();
    g.boxes.push_back({l.min_m.cast<double>(), l.max_m.cast<double>(), l.density});
  }
  for (double& w : g.weights) w /= total;
  return g;
}

void Fox::encode(const Payload& payload, ByteWriter& w) {
  for (const auto& l : payload.leaves) w.f32(l.min_m.x()), w.f32(l.min_m.y()), w.f32(l.max_m.x()), w.f32(l.max_m.y()), w.f32(l.density);
}

DetPayload Fox::decode(ByteReader& r, std::size_t count) {
  DetPayload p;
  p.leaves.resize(count);
  for (auto& l : p.leaves) {
    l.min_m.x() = r.f32(), l.min_m.y() = r.f32(), l.max_m.x() = r.f32(), l.max_m.y() = r.f32(), l.density = r.f32();
    require_valid(l.min_m.x() <= l.max_m.x() && l.min_m.y() <= l.max_m.y() && l.density >= 0.0f, "invalid DET leaf");
  }
  return p;
}

}  // namespace cmcl::localization
