#include "cmcl/localization/exchange/compresspp.hpp"

namespace cmcl::localization {

PointPayload CompressPP::compress(const CompressInput& input, const Config& config, Rng& rng) {
  PointSet2 points(static_cast<Eigen::Index>(input.hypotheses.size()), 2);
  for (std::size_t i = 0; i < input.hypotheses.size(); ++i) points.row(static_cast<Eigen::Index>(i)) = input.hypotheses[i].transpose();
  return select(input.hypotheses, compresspp_kt(points, config, rng()));
}

}  // namespace cmcl::localization
