#include "cmcl/render/scene.hpp"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cmcl::render {

MapImage map_from_bottom_up(int width, int height, std::span<const std::uint8_t> grey, Rect world_m) {
  if (width <= 0 || height <= 0 || grey.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw std::invalid_argument("map_from_bottom_up: " + std::to_string(grey.size()) + " bytes for " + std::to_string(width) + " x " +
                                std::to_string(height) + " cells");
  }
  // Wrap the caller's bytes without copying, then clone so the image owns them.
  const cv::Mat view(height, width, CV_8UC1, const_cast<std::uint8_t*>(grey.data()));
  return {view.clone(), world_m};
}

MapImage map_from_top_down(const cv::Mat& image, Rect world_m) {
  if (image.empty() || (image.type() != CV_8UC1 && image.type() != CV_8UC3)) {
    throw std::invalid_argument("map_from_top_down: expected a non-empty CV_8UC1 or CV_8UC3 image, got type " +
                                std::to_string(image.type()));
  }
  MapImage map{cv::Mat(), world_m};
  cv::flip(image, map.pixels, 0);
  return map;
}

int height_for_width(const Rect& view_m, int width_px) {
  assert(view_m.width() > 0 && view_m.height() > 0);
  return std::max(1, static_cast<int>(std::lround(width_px * view_m.height() / view_m.width())));
}

PixelMapping::PixelMapping(const Scene& scene) : shown_m(scene.view_m), width_px(scene.width_px), height_px(scene.height_px) {
  assert(width_px > 0 && height_px > 0 && scene.view_m.width() > 0 && scene.view_m.height() > 0);
  // Square pixels: the larger of the two scales wins, the other axis is widened about the centre.
  const double scale = std::max(scene.view_m.width() / width_px, scene.view_m.height() / height_px);
  const double cx = 0.5 * (scene.view_m.xmin + scene.view_m.xmax);
  const double cy = 0.5 * (scene.view_m.ymin + scene.view_m.ymax);
  const double half_w = 0.5 * scale * width_px;
  const double half_h = 0.5 * scale * height_px;
  shown_m = {cx - half_w, cy - half_h, cx + half_w, cy + half_h};
}

namespace {

/// Pixel coordinates further than this from the image's corner are clamped to it, so that huge,
/// infinite or NaN world coordinates give a pixel far outside the image, with room for a caller's
/// offset (a label beside a robot) before the int range ends.
constexpr double kFarOutsidePx = 1 << 20;

/// floor(v) as an int within +-kFarOutsidePx; NaN gives the lower end (far left, far below).
int clamped_floor(double v) {
  if (!(v > -kFarOutsidePx)) return -static_cast<int>(kFarOutsidePx);
  if (!(v < kFarOutsidePx)) return static_cast<int>(kFarOutsidePx);
  return static_cast<int>(std::floor(v));
}

}  // namespace

cv::Point PixelMapping::pixel_of(Vec2 p_m) const {
  const double s = m_per_px();
  const int col = clamped_floor((p_m.x - shown_m.xmin) / s);
  const int row_from_bottom = clamped_floor((p_m.y - shown_m.ymin) / s);
  return {col, height_px - 1 - row_from_bottom};
}

Vec2 PixelMapping::center_of(cv::Point pixel) const {
  const double s = m_per_px();
  // In double: any int pixel, even at the ends of the range, maps without overflow.
  const double row_from_bottom = static_cast<double>(height_px) - 1.0 - static_cast<double>(pixel.y);
  return {shown_m.xmin + (static_cast<double>(pixel.x) + 0.5) * s, shown_m.ymin + (row_from_bottom + 0.5) * s};
}

}  // namespace cmcl::render
