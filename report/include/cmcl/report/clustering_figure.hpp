#pragma once
/// The paper's Fig. 6 experiment: a symmetric multimodal point set (four blobs on a diamond 3 m
/// from the centre, with or without a centre blob; 20 points per 1 x 1 m blob) summarised by
/// 8 representatives per method. Mean-based summaries merge or miss blobs; Compress++ keeps one
/// on every blob.

#include "cmcl/localization/exchange.hpp"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace cmcl::report {

struct ClusteringCase {
  bool with_centre = true;
  std::vector<Eigen::Vector2d> blob_centres;
  std::vector<Eigen::Vector2d> points;
};

/// The input set for `seed` (uniform points in each blob's square).
ClusteringCase make_clustering_case(bool with_centre, std::uint64_t seed);

/// Methods compared in the figure, in drawing order.
/// Every method that compresses (all but naive), in registry order.
std::vector<localization::MethodId> figure_methods();

/// The 8 representatives of `method` (Compress++ gives 8 from 64 pre-thinned points).
std::vector<Eigen::Vector2d> clustering_representatives(localization::MethodId method, const ClusteringCase& input, std::uint64_t seed);

/// Blobs with at least one representative within 0.25 m of their square.
int covered_blobs(const ClusteringCase& input, const std::vector<Eigen::Vector2d>& representatives);

/// The figure of one case: the input points and every method's representatives.
cv::Mat draw_clustering_case(const ClusteringCase& input, std::uint64_t seed);

}  // namespace cmcl::report
