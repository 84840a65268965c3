#pragma once
/// The drawing half of the media plugin (cmcl/core/media_plugin.hpp): the OSMesa OpenGL context,
/// the PNG encoder of pictures and the video encoders. Its interface is the abstract classes
/// below; the project's classes (OffscreenRenderer, VideoWriter, save_png) are the way to use it.
/// Map images go through the plugin's other half, cmcl/core/image_codec.hpp.

#include "cmcl/render/scene.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace cmcl::render::media {

/// One OSMesa context with its colour buffer (OffscreenRenderer's implementation).
class GlContext {
 public:
  virtual ~GlContext() = default;
  /// Draws `scene` into `image` (CV_8UC3 BGR, row 0 at the top), as OffscreenRenderer::render.
  virtual void render(const Scene& scene, cv::Mat& image) = 0;
  /// The GL renderer string, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  virtual std::string renderer_name() = 0;
};

/// The video codecs VideoWriter tries.
enum class Codec { kMp4v, kMotionJpeg };

/// An OpenCV video writer (VideoWriter's implementation).
class VideoEncoder {
 public:
  virtual ~VideoEncoder() = default;
  /// Opens `path` for BGR frames of `size`; false when the codec or container is unavailable.
  virtual bool open(const std::string& path, Codec codec, double fps, cv::Size size) = 0;
  virtual void write(const cv::Mat& frame) = 0;
  virtual void release() = 0;
  virtual bool is_open() const = 0;
};

/// What the plugin offers.
class Backend {
 public:
  virtual ~Backend() = default;
  /// Throws std::runtime_error when no context can be created.
  virtual std::unique_ptr<GlContext> gl_context() const = 0;
  virtual std::unique_ptr<VideoEncoder> video_encoder() const = 0;
  /// Encodes `image` in the format of `extension` (".png"); throws std::runtime_error with the
  /// codec's reason.
  virtual std::vector<std::uint8_t> encode(const std::string& extension, const cv::Mat& image) const = 0;
};

/// The plugin, loaded once per process; thread-safe. Throws std::runtime_error naming the file
/// and the loader's reason when it cannot be loaded.
const Backend& backend();

}  // namespace cmcl::render::media

/// The plugin's one exported symbol.
extern "C" const cmcl::render::media::Backend* cmcl_media_backend();
