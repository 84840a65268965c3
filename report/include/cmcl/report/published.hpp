#pragma once
/// Figures published elsewhere that the reports print beside the measured ones: the paper's Table
/// III, message sizes and Table IV, and the project's micro-benchmarks, as report/data/published.yaml
/// holds them (compiled in).

#include "cmcl/localization/exchange/registry.hpp"

#include <optional>
#include <string>

namespace cmcl::report {

/// A cell of the paper's Table III.
struct PaperSuccess {
  double success_pct = 0.0;
  std::optional<double> convergence_s;
};
/// A message size as the paper gives it (Sec. VI-B, 10000 particles).
struct PaperBytes {
  double bytes = 0.0;
  std::string text;  ///< "about 1 kB"
};
/// Compression and fusion time, ms, 10000 particles.
struct Runtime {
  double compress_ms = 0.0, fuse_ms = 0.0;
};

/// The paper's Table III for `method` in `environment` (env1, env2, env3 or env3_real).
std::optional<PaperSuccess> paper_success(localization::MethodId method, const std::string& environment);
std::optional<PaperBytes> paper_bytes(localization::MethodId method);
/// The paper's Table IV (laptop, i9).
std::optional<Runtime> paper_runtime(localization::MethodId method);
/// bench/exchange_bench at the method's defaults (docs/benchmarks.md).
std::optional<Runtime> micro_benchmark(localization::MethodId method);

}  // namespace cmcl::report
