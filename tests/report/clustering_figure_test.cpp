#include "cmcl/report/clustering_figure.hpp"

#include <gtest/gtest.h>

namespace cmcl::report {
namespace {

TEST(ClusteringFigure, CasesHaveTwentyPointsPerBlob) {
  const auto with = make_clustering_case(true, 1), without = make_clustering_case(false, 1);
  EXPECT_EQ(with.points.size(), 100u);
  EXPECT_EQ(without.points.size(), 80u);
  for (const auto& p : without.points) EXPECT_GT(p.norm(), 2.0);
}

TEST(ClusteringFigure, EveryMethodGivesEightRepresentatives) {
  const auto c = make_clustering_case(true, 2);
  for (const auto method : figure_methods()) {
    // DET leaves need 50 hypotheses each: 100 points make at most 2.
    const std::size_t expected = method == localization::MethodId::of<localization::Fox>() ? 2u : 8u;
    EXPECT_EQ(clustering_representatives(method, c, 2).size(), expected) << method.name();
  }
}

// Paper Fig. 6: Compress++ keeps a representative on every blob.
TEST(ClusteringFigure, CompressPlusPlusCoversEveryBlobInAtLeast18Of20Seeds) {
  for (const bool with_centre : {true, false}) {
    int full = 0;
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      const auto c = make_clustering_case(with_centre, seed);
      full += covered_blobs(c, clustering_representatives(localization::MethodId::of<localization::CompressPP>(), c, seed)) ==
              static_cast<int>(c.blob_centres.size());
    }
    EXPECT_GE(full, 18) << (with_centre ? "with centre" : "without centre");
  }
}

}  // namespace
}  // namespace cmcl::report
