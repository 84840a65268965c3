#pragma once
/// A plain draw list in world coordinates (metres, map frame, x right, y up), built by the caller
/// and drawn by `OffscreenRenderer`. It knows nothing of the simulator.
///
/// Layers are drawn in the order they were added, each over the previous ones; the HUD text is
/// drawn last, over everything. Sizes named `_px` are output pixels, whatever the zoom.

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace cmcl::render {

/// Colour as straight (not premultiplied) RGBA floats in [0, 1]; `a = 1` is opaque.
struct Color {
  float r = 0;
  float g = 0;
  float b = 0;
  float a = 1;
  friend bool operator==(const Color&, const Color&) = default;
};

/// Colour from RGBA bytes in [0, 255].
constexpr Color rgba8(std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a = 255) {
  return {r / 255.0f, g / 255.0f, b / 255.0f, a / 255.0f};
}
/// The same colour with alpha `a` in [0, 1].
constexpr Color with_alpha(Color c, float a) { return {c.r, c.g, c.b, a}; }

/// A point in the map frame, m.
struct Vec2 {
  double x = 0;
  double y = 0;
  friend bool operator==(const Vec2&, const Vec2&) = default;
};

/// An axis-aligned rectangle in the map frame, m (xmin < xmax, ymin < ymax).
struct Rect {
  double xmin = 0;
  double ymin = 0;
  double xmax = 1;
  double ymax = 1;
  double width() const { return xmax - xmin; }
  double height() const { return ymax - ymin; }
};

/// A raster image covering the world rectangle `world_m`, drawn with nearest filtering so that a
/// cell spanning several output pixels stays a sharp block.
///
/// Row order: row 0 of `pixels` is the BOTTOM of the map (y = world_m.ymin), as in the ROS map
/// convention and `cmcl::world::OccupancyGrid`. This is upside down with respect to an image read
/// from disk; `map_from_top_down` flips such an image.
struct MapImage {
  cv::Mat pixels;  ///< CV_8UC1 grey or CV_8UC3 BGR, row 0 at the bottom, column 0 at xmin
  Rect world_m;    ///< world rectangle the whole image covers, m
};

/// Map image from grey bytes, row-major, `width * height` of them, row 0 at the bottom
/// (the `OccupancyGrid::cells` order). The bytes are copied.
MapImage map_from_bottom_up(int width, int height, std::span<const std::uint8_t> grey, Rect world_m);
/// Map image from a picture whose row 0 is the TOP (as cv::imread gives a PGM/PNG map); flipped
/// into the bottom-up order. Accepts CV_8UC1 or CV_8UC3 (BGR).
MapImage map_from_top_down(const cv::Mat& image, Rect world_m);

/// A closed polygon, e.g. a robot footprint. The fill is a triangle fan from the first vertex: it
/// is correct for convex polygons (and star-shaped ones seen from vertex 0) only; the outline is
/// correct for any polygon.
struct Polygon {
  std::vector<Vec2> vertices_m;
  std::optional<Color> fill;
  std::optional<Color> outline;
  float outline_px = 1;
};

/// An open (or, with `closed`, closed) polyline: a path or a trajectory.
struct Polyline {
  std::vector<Vec2> points_m;
  Color color;
  float width_px = 1;
  bool closed = false;
};

/// A segment from `a_m` to `b_m`.
struct Segment {
  Vec2 a_m;
  Vec2 b_m;
};

/// Independent segments of one colour, e.g. LiDAR beams (subsampled by the caller).
struct Segments {
  std::vector<Segment> segments;
  Color color;
  float width_px = 1;
};

/// Points of one colour drawn as squares of `size_px` pixels, e.g. a particle set.
/// One draw call for the whole cloud.
struct PointCloud {
  std::vector<Vec2> points_m;
  Color color;
  float size_px = 1;
};

/// A circular sector, e.g. a camera field of view: apex, heading (rad, from +x towards +y),
/// half-angle (rad) and radius (m).
struct Wedge {
  Vec2 apex_m;
  double heading_rad = 0;
  double half_angle_rad = 0.5;
  double radius_m = 1;
  std::optional<Color> fill;
  std::optional<Color> outline;
  float outline_px = 1;
};

/// Shapes of `Markers`.
enum class MarkerShape { kCircle, kCross, kSquare };

/// Markers of one shape, size and colour at world positions, e.g. detections or coreset points.
/// `size_px` is the diameter (circle), the side (square) or the arm-to-arm span (cross), pixels.
struct Markers {
  std::vector<Vec2> positions_m;
  MarkerShape shape = MarkerShape::kCircle;
  Color color;
  float size_px = 8;
  bool filled = true;  ///< circle and square: filled, or outlined with `line_px`; a cross is lines
  float line_px = 1;
};

/// The `n_sigma` contour of a 2-D Gaussian, e.g. a cluster summary. `cov_m2` is the symmetric
/// covariance [[xx, xy], [xy, yy]] in m^2.
struct Ellipse {
  Vec2 center_m;
  double cov_xx_m2 = 1;
  double cov_xy_m2 = 0;
  double cov_yy_m2 = 1;
  double n_sigma = 1;
  std::optional<Color> fill;
  std::optional<Color> outline;
  float outline_px = 1;
};

/// Axis-aligned boxes of one style, e.g. the leaves of a density estimation tree.
struct Boxes {
  std::vector<Rect> boxes_m;
  std::optional<Color> fill;
  std::optional<Color> outline;
  float outline_px = 1;
};

/// One drawable layer. Copies of a layer holding a cv::Mat share its pixels (cv::Mat semantics).
using Layer = std::variant<MapImage, Polygon, Polyline, Segments, PointCloud, Wedge, Markers, Ellipse, Boxes>;

/// One line of HUD text at a pixel position, anchored at the top-left corner of its box.
/// Drawn with cv::putText (FONT_HERSHEY_SIMPLEX, anti-aliased) on the final image; the alpha of
/// `color` is ignored (text is opaque).
struct Text {
  std::string text;
  int x_px = 0;  ///< left edge, pixels from the left of the image
  int y_px = 0;  ///< top edge, pixels from the top of the image
  Color color;
  double scale = 0.5;  ///< FONT_HERSHEY_SIMPLEX scale; 0.5 is about 11 px of cap height
  int thickness = 1;   ///< stroke, pixels
};

/// The draw list of one frame.
///
/// The output is `width_px` x `height_px`. World metres stay square: when the aspect of `view_m`
/// differs from the image's, the view is widened about its centre along one axis (see
/// `PixelMapping`).
struct Scene {
  Rect view_m{0, 0, 10, 10};  ///< world rectangle to show, m
  int width_px = 800;
  int height_px = 800;
  Color background{1, 1, 1, 1};
  bool smooth_lines = false;  ///< GL_LINE_SMOOTH for lines and outlines (anti-aliased, not pixel-exact)
  std::vector<Layer> layers;  ///< drawn in this order
  std::vector<Text> hud;      ///< drawn last, in this order

  /// Appends a layer; returns the scene for chaining.
  Scene& add(Layer layer) {
    layers.push_back(std::move(layer));
    return *this;
  }
  /// Appends one line of HUD text.
  Scene& text(std::string line, int x_px, int y_px, Color color = {0, 0, 0, 1}, double scale = 0.5) {
    hud.push_back({std::move(line), x_px, y_px, color, scale, 1});
    return *this;
  }
};

/// Output pixel size whose aspect matches the world rectangle `view_m`, for a given width.
int height_for_width(const Rect& view_m, int width_px);

/// The world rectangle actually shown and the world-to-pixel map of a scene.
struct PixelMapping {
  Rect shown_m;  ///< `view_m` widened along one axis so that pixels are square in metres
  int width_px = 0;
  int height_px = 0;

  explicit PixelMapping(const Scene& scene);
  /// Metres per output pixel (the same along x and y).
  double m_per_px() const { return shown_m.width() / width_px; }
  /// Output pixel (column from the left, row from the TOP) containing the world point `p_m`;
  /// may lie outside the image.
  cv::Point pixel_of(Vec2 p_m) const;
  /// World point at the centre of the output pixel (column, row from the top).
  Vec2 center_of(cv::Point pixel) const;
};

}  // namespace cmcl::render
