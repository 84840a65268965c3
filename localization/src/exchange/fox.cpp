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
  std::size_t begin = 0, end = 0;  ///< the node's points: [begin, end) of both axes' sorted lists
  // Best split found for this node.
  double gain = 0.0;
  int axis = -1;
  double at = 0.0;
  std::size_t size() const { return end - begin; }
};

/// The points sorted by x and by y: per axis their indices and coordinates in that order. Every
/// node's points are one range of each list (a split partitions both stably); with the split
/// scan's buffers, all kept by the thread (fresh ones cost more in page faults than the work).
struct SortedLists {
  std::array<std::vector<std::uint32_t>, 2> index;
  std::array<std::vector<double>, 2> value;
  std::vector<std::uint8_t> goes_left;  ///< per point, during a split
  std::vector<std::uint32_t> index_right;
  std::vector<double> value_right, gains, counts;
  std::vector<std::uint64_t> keys, keys_next;
  std::vector<std::uint32_t> order_next;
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
void find_split(Node& node, int min_leaf, SortedLists& lists) {
  node.gain = 0.0;
  node.axis = -1;
  const std::size_t n = node.size();
  if (n < static_cast<std::size_t>(2 * min_leaf)) return;
  const double v = volume(node.lo, node.hi);
  const double base = static_cast<double>(n) * static_cast<double>(n) / v;
  const auto first = static_cast<std::size_t>(min_leaf), last = n - static_cast<std::size_t>(min_leaf);
  lists.gains.resize(n);
  while (lists.counts.size() < n) lists.counts.push_back(static_cast<double>(lists.counts.size()));
  for (int axis = 0; axis < 2; ++axis) {
    const double* values = lists.value[static_cast<std::size_t>(axis)].data() + node.begin;
    split_gains(values, lists.counts.data(), first, last, static_cast<double>(n), v, node.lo[axis], node.hi[axis], base,
                lists.gains.data());
    for (std::size_t left = first; left <= last; ++left) {
      if (lists.gains[left] > node.gain) {
        node.gain = lists.gains[left];
        node.axis = axis;
        node.at = 0.5 * (values[left - 1] + values[left]);
      }
    }
  }
}

/// lists.index[axis] = the indices of `points` ordered by their `axis` coordinate, equal values by
/// index (what a stable sort of 0 .. n-1 gives): a stable radix sort of the doubles' bits, mapped
/// so that unsigned order is numeric order (-0 taken as +0; digits all points share are skipped).
/// lists.value[axis] = those coordinates in that order.
void sort_along(std::span<const Eigen::Vector2d> points, int axis, SortedLists& lists) {
  const std::size_t n = points.size();
  auto& order = lists.index[static_cast<std::size_t>(axis)];
  auto &keys = lists.keys, &keys_next = lists.keys_next;
  auto& order_next = lists.order_next;
  keys.resize(n), keys_next.resize(n), order.resize(n), order_next.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto bits = std::bit_cast<std::uint64_t>(points[i][axis] + 0.0);
    keys[i] = bits >> 63 ? ~bits : bits | (std::uint64_t{1} << 63);
    order[i] = static_cast<std::uint32_t>(i);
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
  auto& value = lists.value[static_cast<std::size_t>(axis)];
  value.resize(n);
  for (std::size_t j = 0; j < n; ++j) value[j] = points[order[j]][axis];
}

/// Moves the node's points below `at` on `axis` to the front of its range in both lists, each
/// side in its sorted order; returns where the right side begins.
std::size_t partition_node(const Node& node, int axis, double at, SortedLists& lists) {
  const auto a = static_cast<std::size_t>(axis);
  lists.goes_left.resize(lists.index[0].size());
  for (std::size_t j = node.begin; j < node.end; ++j) lists.goes_left[lists.index[a][j]] = lists.value[a][j] < at;
  std::size_t middle = node.begin;
  for (std::size_t list = 0; list < 2; ++list) {
    auto& index = lists.index[list];
    auto& value = lists.value[list];
    lists.index_right.clear(), lists.value_right.clear();
    std::size_t to = node.begin;
    for (std::size_t j = node.begin; j < node.end; ++j) {
      if (lists.goes_left[index[j]]) {
        index[to] = index[j], value[to] = value[j], ++to;
      } else {
        lists.index_right.push_back(index[j]), lists.value_right.push_back(value[j]);
      }
    }
    std::copy(lists.index_right.begin(), lists.index_right.end(), index.begin() + static_cast<std::ptrdiff_t>(to));
    std::copy(lists.value_right.begin(), lists.value_right.end(), value.begin() + static_cast<std::ptrdiff_t>(to));
    middle = to;
  }
  return middle;
}

}  // namespace

DetPayload build_density_tree(std::span<const Eigen::Vector2d> points, int max_leaves, int min_leaf, std::size_t max_leaf_points) {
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
  // Looked up once: in a shared library every use of a thread_local is a call.
  thread_local SortedLists lists_kept;
  SortedLists& lists = lists_kept;
  for (int axis = 0; axis < 2; ++axis) sort_along(points, axis, lists);
  root.begin = 0, root.end = points.size();
  const int leaf_min = std::max(min_leaf, 1);
  find_split(root, leaf_min, lists);

  // Best-first growth: always split the leaf whose split gains most (ties: the older leaf).
  std::vector<Node> leaves{root};
  while (static_cast<int>(leaves.size()) < max_leaves) {
    std::size_t best = leaves.size();
    for (std::size_t i = 0; i < leaves.size(); ++i) {
      if (leaves[i].axis < 0 || (max_leaf_points > 0 && leaves[i].size() <= max_leaf_points)) continue;
      if (best == leaves.size() || leaves[i].gain > leaves[best].gain) best = i;
    }
    if (best == leaves.size()) break;
    const Node parent = leaves[best];
    Node left = parent, right = parent;
    left.hi[parent.axis] = parent.at;
    right.lo[parent.axis] = parent.at;
    left.end = right.begin = partition_node(parent, parent.axis, parent.at, lists);
    find_split(left, leaf_min, lists);
    find_split(right, leaf_min, lists);
    leaves[best] = left;
    leaves.insert(leaves.begin() + static_cast<std::ptrdiff_t>(best) + 1, right);
  }
  const double total = static_cast<double>(points.size());
  for (const Node& leaf : leaves) {
    out.leaves.push_back({leaf.lo.cast<float>(), leaf.hi.cast<float>(),
                          static_cast<float>(static_cast<double>(leaf.size()) / (total * volume(leaf.lo, leaf.hi)))});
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
  // The original's mlpack tree: split a node of more than 1000 points, leaving 500 each side, no pruning.
  if (config.original) return build_density_tree(input.hypotheses, std::numeric_limits<int>::max(), 500, 1000);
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
