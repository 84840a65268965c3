/// The OSMesa context of the media plugin: legacy fixed-function GL with glOrtho in world
/// coordinates and alpha blending (OffscreenRenderer in cmcl/render/renderer.hpp).
#include "gl_context.hpp"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace cmcl::render {
namespace {

// Vec2 arrays go to glVertexPointer as they are: two doubles per vertex, no padding.
static_assert(sizeof(Vec2) == 2 * sizeof(double) && std::is_standard_layout_v<Vec2>);

void set_color(const Color& c) { glColor4f(c.r, c.g, c.b, c.a); }

// One glDrawArrays over a client array of `count` vertices of two doubles each.
void draw_array(GLenum mode, const void* vertices, std::size_t count) {
  if (count == 0) return;
  glVertexPointer(2, GL_DOUBLE, 0, vertices);
  glDrawArrays(mode, 0, static_cast<GLsizei>(count));
}
void draw_array(GLenum mode, const std::vector<Vec2>& vertices) { draw_array(mode, vertices.data(), vertices.size()); }

// Segments per full turn for a circle of `radius_px` pixels: about one per 2 px of perimeter.
int circle_segments(double radius_px) { return std::clamp(static_cast<int>(std::ceil(std::numbers::pi * radius_px)), 12, 128); }

// Draws one layer; `m_per_px` converts pixel sizes to metres. `scratch` is reused between layers.
class LayerDrawer {
 public:
  LayerDrawer(double m_per_px, GLuint texture, std::vector<Vec2>& scratch) : m_per_px_(m_per_px), texture_(texture), v_(scratch) {}

  void operator()(const MapImage& map) const {
    const cv::Mat& img = map.pixels;
    if (img.empty()) return;
    if (img.depth() != CV_8U || (img.channels() != 1 && img.channels() != 3)) {
      throw std::invalid_argument("OffscreenRenderer: map image must be CV_8UC1 or CV_8UC3, got type " + std::to_string(img.type()));
    }
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    if (img.cols > max_size || img.rows > max_size) {
      throw std::invalid_argument("OffscreenRenderer: map image " + std::to_string(img.cols) + " x " + std::to_string(img.rows) +
                                  " exceeds the GL texture limit " + std::to_string(max_size));
    }
    // Row 0 of the image is the bottom of the map, which is also GL's first texture row (t = 0).
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, static_cast<GLint>(img.step1() / img.channels()));
    const bool grey = img.channels() == 1;
    glTexImage2D(GL_TEXTURE_2D, 0, grey ? GL_LUMINANCE8 : GL_RGB8, img.cols, img.rows, 0, grey ? GL_LUMINANCE : GL_BGR, GL_UNSIGNED_BYTE,
                 img.data);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glDisable(GL_BLEND);  // the image is opaque: no need to read the destination
    const Rect& r = map.world_m;
    glBegin(GL_QUADS);
    glTexCoord2d(0, 0);
    glVertex2d(r.xmin, r.ymin);
    glTexCoord2d(1, 0);
    glVertex2d(r.xmax, r.ymin);
    glTexCoord2d(1, 1);
    glVertex2d(r.xmax, r.ymax);
    glTexCoord2d(0, 1);
    glVertex2d(r.xmin, r.ymax);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
  }

  void operator()(const Polygon& p) const {
    if (p.fill) {
      set_color(*p.fill);
      draw_array(GL_TRIANGLE_FAN, p.vertices_m);
    }
    if (p.outline) outline(p.vertices_m, *p.outline, p.outline_px);
  }

  void operator()(const Polyline& p) const {
    set_color(p.color);
    glLineWidth(p.width_px);
    draw_array(p.closed ? GL_LINE_LOOP : GL_LINE_STRIP, p.points_m);
  }

  void operator()(const Segments& s) const {
    static_assert(sizeof(Segment) == 2 * sizeof(Vec2));
    set_color(s.color);
    glLineWidth(s.width_px);
    draw_array(GL_LINES, s.segments.data(), 2 * s.segments.size());
  }

  void operator()(const PointCloud& c) const {
    set_color(c.color);
    glPointSize(c.size_px);
    draw_array(GL_POINTS, c.points_m);
  }

  void operator()(const Wedge& w) const {
    const double span = 2 * w.half_angle_rad;
    const int n = std::max(2, static_cast<int>(std::ceil(circle_segments(w.radius_m / m_per_px_) * span / (2 * std::numbers::pi))));
    v_.clear();
    v_.push_back(w.apex_m);
    for (int i = 0; i <= n; ++i) {
      const double a = w.heading_rad - w.half_angle_rad + span * i / n;
      v_.push_back({w.apex_m.x + w.radius_m * std::cos(a), w.apex_m.y + w.radius_m * std::sin(a)});
    }
    if (w.fill) {
      set_color(*w.fill);
      draw_array(GL_TRIANGLE_FAN, v_);
    }
    if (w.outline) outline(v_, *w.outline, w.outline_px);
  }

  void operator()(const Markers& m) const {
    const double half = 0.5 * m.size_px * m_per_px_;
    set_color(m.color);
    glLineWidth(m.line_px);
    v_.clear();
    switch (m.shape) {
      case MarkerShape::kCross:
        // Two diagonals through the position, an "x".
        for (const Vec2& p : m.positions_m) {
          v_.insert(v_.end(), {{p.x - half, p.y - half}, {p.x + half, p.y + half}, {p.x - half, p.y + half}, {p.x + half, p.y - half}});
        }
        draw_array(GL_LINES, v_);
        break;
      case MarkerShape::kSquare:
        for (const Vec2& p : m.positions_m) {
          const Vec2 a{p.x - half, p.y - half}, b{p.x + half, p.y - half}, c{p.x + half, p.y + half}, d{p.x - half, p.y + half};
          if (m.filled) {
            v_.insert(v_.end(), {a, b, c, a, c, d});
          } else {
            v_.insert(v_.end(), {a, b, b, c, c, d, d, a});
          }
        }
        draw_array(m.filled ? GL_TRIANGLES : GL_LINES, v_);
        break;
      case MarkerShape::kCircle: {
        const int n = circle_segments(0.5 * m.size_px);
        for (const Vec2& p : m.positions_m) {
          for (int i = 0; i < n; ++i) {
            const double a0 = 2 * std::numbers::pi * i / n, a1 = 2 * std::numbers::pi * (i + 1) / n;
            const Vec2 q0{p.x + half * std::cos(a0), p.y + half * std::sin(a0)};
            const Vec2 q1{p.x + half * std::cos(a1), p.y + half * std::sin(a1)};
            if (m.filled) {
              v_.insert(v_.end(), {p, q0, q1});
            } else {
              v_.insert(v_.end(), {q0, q1});
            }
          }
        }
        draw_array(m.filled ? GL_TRIANGLES : GL_LINES, v_);
        break;
      }
    }
  }

  void operator()(const Ellipse& e) const {
    // Principal axes of the symmetric 2x2 covariance: eigenvalues and the angle of the first axis.
    const double mean = 0.5 * (e.cov_xx_m2 + e.cov_yy_m2);
    const double diff = 0.5 * (e.cov_xx_m2 - e.cov_yy_m2);
    const double root = std::hypot(diff, e.cov_xy_m2);
    const double r1 = e.n_sigma * std::sqrt(std::max(0.0, mean + root));
    const double r2 = e.n_sigma * std::sqrt(std::max(0.0, mean - root));
    const double theta = 0.5 * std::atan2(2 * e.cov_xy_m2, e.cov_xx_m2 - e.cov_yy_m2);
    const double c = std::cos(theta), s = std::sin(theta);
    const int n = circle_segments(r1 / m_per_px_);
    v_.clear();
    v_.push_back(e.center_m);
    for (int i = 0; i <= n; ++i) {
      const double t = 2 * std::numbers::pi * i / n;
      const double u = r1 * std::cos(t), w = r2 * std::sin(t);
      v_.push_back({e.center_m.x + c * u - s * w, e.center_m.y + s * u + c * w});
    }
    if (e.fill) {
      set_color(*e.fill);
      draw_array(GL_TRIANGLE_FAN, v_);
    }
    if (e.outline) {
      // The contour only: skip the centre and the repeated last point.
      set_color(*e.outline);
      glLineWidth(e.outline_px);
      draw_array(GL_LINE_LOOP, v_.data() + 1, v_.size() - 2);
    }
  }

  void operator()(const Boxes& b) const {
    if (b.fill) {
      v_.clear();
      for (const Rect& r : b.boxes_m) {
        v_.insert(v_.end(), {{r.xmin, r.ymin}, {r.xmax, r.ymin}, {r.xmax, r.ymax}, {r.xmin, r.ymin}, {r.xmax, r.ymax}, {r.xmin, r.ymax}});
      }
      set_color(*b.fill);
      draw_array(GL_TRIANGLES, v_);
    }
    if (b.outline) {
      v_.clear();
      for (const Rect& r : b.boxes_m) {
        const Vec2 a{r.xmin, r.ymin}, p{r.xmax, r.ymin}, c{r.xmax, r.ymax}, d{r.xmin, r.ymax};
        v_.insert(v_.end(), {a, p, p, c, c, d, d, a});
      }
      set_color(*b.outline);
      glLineWidth(b.outline_px);
      draw_array(GL_LINES, v_);
    }
  }

 private:
  static void outline(const std::vector<Vec2>& loop, const Color& color, float width_px) {
    set_color(color);
    glLineWidth(width_px);
    draw_array(GL_LINE_LOOP, loop);
  }

  double m_per_px_;
  GLuint texture_;
  std::vector<Vec2>& v_;
};

// HUD text on the final BGR image: anchored at the top-left corner of the text box.
void draw_hud(cv::Mat& image, const std::vector<Text>& hud) {
  for (const Text& t : hud) {
    int baseline = 0;
    const cv::Size size = cv::getTextSize(t.text, cv::FONT_HERSHEY_SIMPLEX, t.scale, t.thickness, &baseline);
    const cv::Scalar bgr(std::round(255.0 * t.color.b), std::round(255.0 * t.color.g), std::round(255.0 * t.color.r));
    cv::putText(image, t.text, {t.x_px, t.y_px + size.height}, cv::FONT_HERSHEY_SIMPLEX, t.scale, bgr, t.thickness, cv::LINE_AA);
  }
}

}  // namespace

namespace {

class OsMesaContext final : public media::GlContext {
 public:
  OsMesaContext() {
    // RGBA, 8 bits per channel; no depth, stencil or accumulation buffer (layers are drawn in order).
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    if (context_ == nullptr) {
      throw std::runtime_error(
          "OffscreenRenderer: OSMesaCreateContextExt(OSMESA_RGBA, 8-bit) failed: no software OpenGL context "
          "(is libosmesa6 installed and working?)");
    }
    bind(1, 1);
    glGenTextures(1, &texture_);
  }
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  std::string renderer_name() override {
    bind(std::max(width_, 1), std::max(height_, 1));
    const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return name != nullptr ? name : "";
  }

  void render(const Scene& scene, cv::Mat& image) override;

 private:
  // Makes the context current on this thread with a buffer of the given size.
  void bind(int w, int h) {
    if (w != width_ || h != height_) {
      rgba_.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0);
      width_ = w;
      height_ = h;
    }
    if (!OSMesaMakeCurrent(context_, rgba_.data(), GL_UNSIGNED_BYTE, w, h)) {
      throw std::runtime_error("OffscreenRenderer: OSMesaMakeCurrent failed for a " + std::to_string(w) + " x " + std::to_string(h) +
                               " RGBA buffer");
    }
  }

  OSMesaContext context_ = nullptr;
  std::vector<std::uint8_t> rgba_;  // OSMesa's colour buffer, bottom row first
  int width_ = 0;
  int height_ = 0;
  GLuint texture_ = 0;
  std::vector<Vec2> scratch_;
};

void OsMesaContext::render(const Scene& scene, cv::Mat& image) {
  GLint max_width = 0, max_height = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_width);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_height);
  if (scene.width_px <= 0 || scene.height_px <= 0 || (max_width > 0 && scene.width_px > max_width) ||
      (max_height > 0 && scene.height_px > max_height)) {
    throw std::invalid_argument("OffscreenRenderer: output size " + std::to_string(scene.width_px) + " x " +
                                std::to_string(scene.height_px) + " is not positive or exceeds the OSMesa limit");
  }
  if (!(scene.view_m.width() > 0) || !(scene.view_m.height() > 0)) {
    throw std::invalid_argument("OffscreenRenderer: the view rectangle must have a positive width and height");
  }
  bind(scene.width_px, scene.height_px);
  const PixelMapping mapping(scene);

  // World coordinates straight into the viewport, y up.
  glViewport(0, 0, scene.width_px, scene.height_px);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(mapping.shown_m.xmin, mapping.shown_m.xmax, mapping.shown_m.ymin, mapping.shown_m.ymax, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_POINT_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  if (scene.smooth_lines) {
    glEnable(GL_LINE_SMOOTH);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
  } else {
    glDisable(GL_LINE_SMOOTH);
  }
  glEnableClientState(GL_VERTEX_ARRAY);

  const Color& bg = scene.background;
  glClearColor(bg.r, bg.g, bg.b, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  const LayerDrawer drawer(mapping.m_per_px(), texture_, scratch_);
  for (const Layer& layer : scene.layers) std::visit(drawer, layer);
  glFinish();
  if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", error);
    throw std::runtime_error(std::string("OffscreenRenderer: OpenGL error ") + code + " while drawing the scene");
  }

  // OSMesa's buffer has the bottom row first: flip to top row first and RGBA to BGR in one pass,
  // row by row into the caller's image (no temporary image: fresh pages cost more than the copy).
  const cv::Mat rgba(scene.height_px, scene.width_px, CV_8UC4, rgba_.data());
  image.create(scene.height_px, scene.width_px, CV_8UC3);
  for (int row = 0; row < scene.height_px; ++row) {
    cv::Mat out_row = image.row(row);
    cv::cvtColor(rgba.row(scene.height_px - 1 - row), out_row, cv::COLOR_RGBA2BGR);
  }
  draw_hud(image, scene.hud);
}

}  // namespace

std::unique_ptr<media::GlContext> make_gl_context() { return std::make_unique<OsMesaContext>(); }

}  // namespace cmcl::render
