/// The media plugin (cmcl/core/media_plugin.hpp): OSMesa, OpenCV's image codecs and video
/// encoders behind the render::media::Backend and ImageCodec interfaces. Only cmcl_media_backend
/// and cmcl_image_codec are exported.

#include "gl_context.hpp"
#include "cmcl/core/image_codec.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <cstring>
#include <stdexcept>

namespace cmcl::render {
namespace {

/// `image` in the format of `extension`; std::runtime_error with the codec's reason.
std::vector<std::uint8_t> encoded(const std::string& extension, const cv::Mat& image) {
  std::vector<std::uint8_t> bytes;
  try {
    if (!cv::imencode(extension, image, bytes)) throw std::runtime_error("cannot encode the image as " + extension);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(e.what());
  }
  return bytes;
}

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

  std::vector<std::uint8_t> encode(const std::string& extension, const cv::Mat& image) const override { return encoded(extension, image); }
};

/// ImageCodec through OpenCV: files decoded as stored (depth and channels unchanged).
class OpenCvImageCodec final : public ImageCodec {
 public:
  Image read(const std::string& path) const override {
    cv::Mat mat;
    try {
      mat = cv::imread(path, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception&) {
      return {};
    }
    if (mat.empty()) return {};
    Image image{mat.cols, mat.rows, mat.channels(), 0, {}};
    if (mat.depth() != CV_8U && mat.depth() != CV_16U) return image;  // its samples left out
    image.sample_bits = mat.depth() == CV_8U ? 8 : 16;
    const std::size_t row_bytes = static_cast<std::size_t>(mat.cols) * mat.elemSize();
    image.samples.resize(row_bytes * static_cast<std::size_t>(mat.rows));
    for (int r = 0; r < mat.rows; ++r) std::memcpy(image.samples.data() + row_bytes * r, mat.ptr(r), row_bytes);
    return image;
  }

  std::vector<std::uint8_t> encode(const std::string& extension, const Image& image) const override {
    if (image.sample_bits != 8) throw std::runtime_error("cannot encode an image of " + std::to_string(image.sample_bits) + "-bit samples");
    return encoded(extension,
                   cv::Mat(image.height, image.width, CV_MAKETYPE(CV_8U, image.channels), const_cast<std::uint8_t*>(image.samples.data())));
  }
};

}  // namespace
}  // namespace cmcl::render

extern "C" __attribute__((visibility("default"))) const cmcl::render::media::Backend* cmcl_media_backend() {
  static const cmcl::render::OpenCvBackend backend;
  return &backend;
}

extern "C" __attribute__((visibility("default"))) const cmcl::ImageCodec* cmcl_image_codec() {
  static const cmcl::render::OpenCvImageCodec codec;
  return &codec;
}
