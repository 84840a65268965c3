#pragma once
/// Density estimation tree (Ram and Gray 2011) as used by Fox et al.'s exchange: axis-aligned
/// splits chosen by the L2 criterion, grown best-first to at most `max_leaves` leaves.

#include "cmcl/localization/exchange_message.hpp"

#include <span>

namespace cmcl::localization {

/// Leaves of a DET over equal-weight `points`: each leaf is a box of the root bounding box's
/// partition and its density n_leaf / (N V_leaf). A split must leave `min_leaf` points each side.
DetPayload build_density_tree(std::span<const Eigen::Vector2d> points, int max_leaves, int min_leaf);

/// Density of the tree at `p` (the first leaf containing it; 0 outside the root box), 1/m^2.
double tree_density(const DetPayload& tree, const Eigen::Vector2d& p);

}  // namespace cmcl::localization
