#pragma once
/// The heavy half of drawing, as a plugin loaded at first use: the OSMesa OpenGL context (it
/// brings LLVM), OpenCV's image codecs (GDAL, libtiff, ...) and its video encoders (GStreamer,
/// FFmpeg). They load about 230 shared libraries; a command that draws, encodes or decodes no
/// image never loads them and starts in a few milliseconds (docs/benchmarks.md, start-up).
///
/// The plugin is `cmcl_media.so` in the folder of the running executable, built with it. Its
/// interface is the abstract classes below; the project's classes (OffscreenRenderer,
/// VideoWriter, save_png, the map image reader) are the way to use it.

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
  /// Encodes `image` in the format of `extension` (".png", ".pgm"); throws std::runtime_error
  /// with the codec's reason.
  virtual std::vector<std::uint8_t> encode(const std::string& extension, const cv::Mat& image) const = 0;
  /// Decodes the image file at `path` as it is stored (depth and channels unchanged); an empty
  /// image when it cannot be decoded.
  virtual cv::Mat read(const std::string& path) const = 0;
};

/// The plugin, loaded once per process; thread-safe. Throws std::runtime_error naming the file
/// and the loader's reason when it cannot be loaded.
const Backend& backend();

}  // namespace cmcl::render::media

/// The plugin's one exported symbol.
extern "C" const cmcl::render::media::Backend* cmcl_media_backend();
