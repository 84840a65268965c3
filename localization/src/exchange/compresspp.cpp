#include "cmcl/localization/exchange/compresspp.hpp"

namespace cmcl::localization {

PointPayload CompressPP::compress(const CompressInput& input, const Config& config, Rng& rng) {
  PointSet2 points(static_cast<Eigen::Index>(input.hypotheses.size()), 2);
  for (std::size_t i = 0; i < input.hypotheses.size(); ++i) points.row(static_cast<Eigen::Index>(i)) = input.hypotheses[i].transpose();
  // The kernel buffers (8 MB for 10000 points) are kept for the next message of this thread:
  // fresh ones cost more in page faults than Compress++ itself. They never change a result.
  // Looked up once: in a shared library every use of a thread_local is a call.
  thread_local CompressPPWorkspace workspace_kept;
  CompressPPWorkspace& workspace = workspace_kept;
  return select(input.hypotheses, compresspp_kt(points, config, rng(), workspace));
}

}  // namespace cmcl::localization
