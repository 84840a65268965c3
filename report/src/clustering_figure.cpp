#include "cmcl/report/clustering_figure.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace cmcl::report {

ClusteringCase make_clustering_case(bool with_centre, std::uint64_t seed) {
  ClusteringCase c;
  c.with_centre = with_centre;
  c.blob_centres = {{0.0, 3.0}, {3.0, 0.0}, {0.0, -3.0}, {-3.0, 0.0}};
  if (with_centre) c.blob_centres.push_back({0.0, 0.0});
  Rng rng = Rng::stream(seed, "clustering figure");
  for (const auto& centre : c.blob_centres) {
    for (int i = 0; i < 20; ++i) c.points.push_back(centre + Eigen::Vector2d(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)));
  }
  return c;
}

std::vector<Eigen::Vector2d> clustering_representatives(localization::MethodId method, const ClusteringCase& input, std::uint64_t seed) {
  localization::ParticleSet set(input.points.size());
  for (std::size_t i = 0; i < input.points.size(); ++i) set.set(i, {input.points[i].x(), input.points[i].y(), 0.0});
  localization::ExchangeConfig config;
  config.set_size(8);
  Rng rng = Rng::stream(seed, method.name());
  // The points are the hypotheses: a detection at range 0 maps each onto itself.
  const auto message = localization::compress_belief(method, set, 0.0, 0.0, 0, 1, 0.0, config, rng);
  return localization::message_geometry(message).points;
}

std::vector<localization::MethodId> figure_methods() {
  std::vector<localization::MethodId> out;
  for (const auto id : localization::MethodId::all()) {
    if (!id.is_mcl() && id.info()->compresses) out.push_back(id);
  }
  return out;
}

int covered_blobs(const ClusteringCase& input, const std::vector<Eigen::Vector2d>& representatives) {
  int covered = 0;
  for (const auto& centre : input.blob_centres) {
    bool hit = false;
    for (const auto& r : representatives) hit = hit || (r - centre).cwiseAbs().maxCoeff() <= 0.5 + 0.25;
    covered += hit;
  }
  return covered;
}

cv::Mat draw_clustering_case(const ClusteringCase& input, std::uint64_t seed) {
  constexpr int kSize = 640;
  constexpr double kHalfExtent_m = 4.5;
  cv::Mat image(kSize, kSize, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto pixel = [&](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>(std::lround((p.x() + kHalfExtent_m) / (2 * kHalfExtent_m) * kSize)),
                     static_cast<int>(std::lround((kHalfExtent_m - p.y()) / (2 * kHalfExtent_m) * kSize)));
  };
  for (const auto& c : input.blob_centres) {
    cv::rectangle(image, pixel(c + Eigen::Vector2d(-0.5, 0.5)), pixel(c + Eigen::Vector2d(0.5, -0.5)), cv::Scalar(225, 225, 225),
                  cv::FILLED);
  }
  for (const auto& p : input.points) cv::circle(image, pixel(p), 3, cv::Scalar(150, 150, 150), cv::FILLED, cv::LINE_AA);
  // One colour and marker per method, in registry order.
  const cv::Scalar colours[] = {{0, 150, 0}, {0, 140, 220}, {200, 120, 0}, {160, 0, 160}, {40, 40, 220}, {120, 90, 20}};  // BGR
  const cv::MarkerTypes markers[] = {cv::MARKER_CROSS,       cv::MARKER_DIAMOND, cv::MARKER_SQUARE,
                                     cv::MARKER_TRIANGLE_UP, cv::MARKER_STAR,    cv::MARKER_TILTED_CROSS};
  const auto methods = figure_methods();
  for (std::size_t k = 0; k < methods.size(); ++k) {
    const cv::Scalar colour = colours[k % std::size(colours)];
    const auto reps = clustering_representatives(methods[k], input, seed);
    for (const auto& r : reps) cv::drawMarker(image, pixel(r), colour, markers[k % std::size(markers)], 16, 2, cv::LINE_AA);
    const std::string label = std::string(methods[k].name()) + ": " + std::to_string(covered_blobs(input, reps)) + "/" +
                              std::to_string(input.blob_centres.size()) + " blobs";
    cv::putText(image, label, {12, 26 + 24 * static_cast<int>(k)}, cv::FONT_HERSHEY_SIMPLEX, 0.6, colour, 2, cv::LINE_AA);
  }
  cv::putText(image, input.with_centre ? "4 blobs + centre, 8 representatives" : "4 blobs, 8 representatives", {12, kSize - 16},
              cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  return image;
}

}  // namespace cmcl::report
