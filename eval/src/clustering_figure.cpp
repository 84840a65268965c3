#include "cmcl/eval/clustering_figure.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace cmcl::eval {

ClusteringCase make_clustering_case(bool with_centre, std::uint64_t seed) {
  ClusteringCase c;
  c.with_centre = with_centre;
  c.blob_centres = {{0.0, 3.0}, {3.0, 0.0}, {0.0, -3.0}, {-3.0, 0.0}};
  if (with_centre) c.blob_centres.push_back({0.0, 0.0});
  localization::Rng rng = localization::Rng::stream(seed, "clustering figure");
  for (const auto& centre : c.blob_centres) {
    for (int i = 0; i < 20; ++i) c.points.push_back(centre + Eigen::Vector2d(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)));
  }
  return c;
}

std::vector<Eigen::Vector2d> clustering_representatives(localization::ExchangeMethod method, const ClusteringCase& input,
                                                        std::uint64_t seed) {
  localization::ParticleSet set(input.points.size());
  for (std::size_t i = 0; i < input.points.size(); ++i) set.set(i, {input.points[i].x(), input.points[i].y(), 0.0});
  localization::ExchangeConfig config;
  config.thinning_k = config.prorok_k = config.kmeans_k = 8;
  localization::Rng rng = localization::Rng::stream(seed, localization::method_name(method));
  // The points are the hypotheses: a detection at range 0 maps each onto itself.
  const auto message = localization::compress_belief(method, set, 0.0, 0.0, 0, 1, 0.0, config, rng);
  std::vector<Eigen::Vector2d> points;
  std::vector<double> weights;
  localization::message_representatives(message, points, weights);
  return points;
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
    cv::rectangle(image, pixel(c + Eigen::Vector2d(-0.5, 0.5)), pixel(c + Eigen::Vector2d(0.5, -0.5)), cv::Scalar(225, 225, 225), cv::FILLED);
  }
  for (const auto& p : input.points) cv::circle(image, pixel(p), 3, cv::Scalar(150, 150, 150), cv::FILLED, cv::LINE_AA);
  const cv::Scalar colours[] = {{40, 40, 220}, {0, 150, 0}, {200, 120, 0}, {160, 0, 160}};  // BGR
  const char* labels[] = {"Compress++", "Std. thinning", "Prorok", "K-means"};
  int k = 0;
  for (const auto method : kFigureMethods) {
    const auto reps = clustering_representatives(method, input, seed);
    for (const auto& r : reps) {
      const cv::Point p = pixel(r);
      switch (k) {
        case 0: cv::circle(image, p, 8, colours[k], 2, cv::LINE_AA); break;
        case 1: cv::drawMarker(image, p, colours[k], cv::MARKER_CROSS, 16, 2, cv::LINE_AA); break;
        case 2: cv::drawMarker(image, p, colours[k], cv::MARKER_SQUARE, 14, 2, cv::LINE_AA); break;
        default: cv::drawMarker(image, p, colours[k], cv::MARKER_TRIANGLE_UP, 16, 2, cv::LINE_AA); break;
      }
    }
    const std::string label = std::string(labels[k]) + ": " + std::to_string(covered_blobs(input, reps)) + "/" +
                              std::to_string(input.blob_centres.size()) + " blobs";
    cv::putText(image, label, {12, 26 + 24 * k}, cv::FONT_HERSHEY_SIMPLEX, 0.6, colours[k], 2, cv::LINE_AA);
    ++k;
  }
  cv::putText(image, input.with_centre ? "4 blobs + centre, 8 representatives" : "4 blobs, 8 representatives",
              {12, kSize - 16}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  return image;
}

}  // namespace cmcl::eval
