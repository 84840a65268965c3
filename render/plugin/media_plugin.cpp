/// The media plugin (cmcl/render/media.hpp): OSMesa, OpenCV's image codecs and video encoders
/// behind the Backend interface. Only cmcl_media_backend is exported.

#include "gl_context.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <stdexcept>

namespace cmcl::render {
namespace {

class OpenCvVideoEncoder final : public media::VideoEncoder {
 public:
  bool open(const std::string& path, media::Codec codec, double fps, cv::Size size) override {
    if (codec == media::Codec::kMp4v) return writer_.open(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, size, true);
    // OpenCV's own Motion-JPEG encoder, present whatever the system's codecs.
    return writer_.open(path, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, size, true);
  }
  void write(const cv::Mat& frame) override { writer_.write(frame); }
  void release() override { writer_.release(); }
  bool is_open() const override { return writer_.isOpened(); }

 private:
  cv::VideoWriter writer_;
};

class OpenCvBackend final : public media::Backend {
 public:
  std::unique_ptr<media::GlContext> gl_context() const override { return make_gl_context(); }
  std::unique_ptr<media::VideoEncoder> video_encoder() const override { return std::make_unique<OpenCvVideoEncoder>(); }

  std::vector<std::uint8_t> encode(const std::string& extension, const cv::Mat& image) const override {
    std::vector<std::uint8_t> bytes;
    try {
      if (!cv::imencode(extension, image, bytes)) throw std::runtime_error("cannot encode the image as " + extension);
    } catch (const cv::Exception& e) {
      throw std::runtime_error(e.what());
    }
    return bytes;
  }

  cv::Mat read(const std::string& path) const override {
    try {
      return cv::imread(path, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception&) {
      return {};
    }
  }
};

}  // namespace
}  // namespace cmcl::render

extern "C" __attribute__((visibility("default"))) const cmcl::render::media::Backend* cmcl_media_backend() {
  static const cmcl::render::OpenCvBackend backend;
  return &backend;
}
