#pragma once
/// Offscreen rendering of a `Scene` through an OSMesa (software) OpenGL context: no display and
/// no GPU needed. Legacy fixed-function GL with glOrtho in world coordinates and alpha blending.

#include "cmcl/render/scene.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>
#include <string>

namespace cmcl::render {

/// Owns one OSMesa context (RGBA, 8 bits per channel) and its colour buffer.
///
/// A renderer is used by one thread at a time; `render` makes its context current on the calling
/// thread. Several renderers may live in one process. The same scene always gives the same bytes.
class OffscreenRenderer {
 public:
  /// Creates the context. Throws std::runtime_error when OSMesa cannot create or bind it.
  OffscreenRenderer();
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Draws `scene` and returns the image: CV_8UC3 BGR, scene.height_px rows, row 0 at the TOP.
  /// The GL layers are drawn first, in order; the HUD text is drawn afterwards with cv::putText on
  /// the read-back image (OpenGL has no fonts). Throws std::invalid_argument on a size that is not
  /// positive or above the GL limit, or on a map image of an unsupported type.
  cv::Mat render(const Scene& scene);
  /// The same into `image`, whose buffer is reused when it already has the right size and type
  /// (saves allocating and faulting in a fresh frame each time: BM_RenderFrame_800).
  void render(const Scene& scene, cv::Mat& image);

  /// The GL renderer string of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string gl_renderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cmcl::render
