#pragma once
/// Fox et al.'s exchange (docs/exchange-methods.md#fox): a density estimation tree (Ram and Gray
/// 2011) over the hypotheses, axis-aligned splits by the L2 criterion grown best-first; sent as
/// its leaves. The paper's Fox has no reciprocal sampling (Sec. V-E).

#include "cmcl/localization/exchange/method.hpp"

namespace cmcl::localization {

/// A leaf of the tree: an axis-aligned box and its density, 1/m^2.
struct DetLeaf {
  Eigen::Vector2f min_m;
  Eigen::Vector2f max_m;
  float density = 0.0f;
};
struct DetPayload {
  std::vector<DetLeaf> leaves;
};

/// Leaves of a DET over equal-weight `points`: each leaf is a box of the root bounding box's
/// partition and its density n_leaf / (N V_leaf). A split must leave `min_leaf` points each side;
/// a leaf of at most `max_leaf_points` points (when not 0) is not split.
DetPayload build_density_tree(std::span<const Eigen::Vector2d> points, int max_leaves, int min_leaf, std::size_t max_leaf_points = 0);

/// Density of the tree at `p` (the first leaf containing it; 0 outside the root box), 1/m^2.
double tree_density(const DetPayload& tree, const Eigen::Vector2d& p);

struct Fox {
  static constexpr MethodInfo kInfo{.name = "fox",
                                    .summary = "density estimation tree leaves (Fox et al.; no reciprocal sampling)",
                                    .codec_tag = 3,
                                    .element_floats = 5,
                                    .element = "DET leaves",
                                    .size_meaning = "leaves at most (default 20)"};
  using Payload = DetPayload;
  struct Config {
    int max_leaves = 20;      ///< paper Sec. V-E
    int min_leaf = 50;        ///< hypotheses per leaf at least
    bool reciprocal = false;  ///< Fox et al. has no reciprocal step (paper parity)
    /// The original's tree: leaves of 500 to 1000 points, as many as that makes
    /// (OriginalBehaviours::det); its receiver resamples only when N_eff is low.
    bool original = false;
  };
  static Payload compress(const CompressInput& input, const Config& config, Rng& rng);
  static std::vector<double> likelihood(const Payload& payload, const ParticleSet& receiver, double noise_variance_m2);
  static bool proposes(const Config& config) { return config.reciprocal; }
  /// A leaf chosen by its mass, then a uniform position in it.
  static std::optional<Eigen::Vector2d> sample_proposal(const Payload& payload, double noise_variance_m2, Rng& rng);
  static MessageGeometry geometry(const Payload& payload);
  static std::size_t size(const Payload& payload) { return payload.leaves.size(); }
  static void encode(const Payload& payload, ByteWriter& writer);
  static Payload decode(ByteReader& reader, std::size_t count);
  static void set_size(Config& config, int k) { config.max_leaves = k; }
};

}  // namespace cmcl::localization
