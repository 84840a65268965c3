#include "cmcl/render/video.hpp"

#include "cmcl/core/output_file.hpp"
#include "cmcl/render/media.hpp"

#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace cmcl::render {
namespace {

std::string with_extension(const std::string& path, const char* extension) {
  return std::filesystem::path(path).replace_extension(extension).string();
}

/// The hidden name a video is encoded under until close(); it keeps the extension, which
/// chooses the container.
std::string partial_name(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path() / ("." + p.stem().string() + ".partial" + p.extension().string())).string();
}

std::string size_text(cv::Size s) { return std::to_string(s.width) + " x " + std::to_string(s.height); }

}  // namespace

void save_png(const std::string& path, const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U) {
    throw std::runtime_error("save_png: " + path + ": expected a non-empty 8-bit image");
  }
  std::vector<std::uint8_t> bytes;
  try {
    bytes = media::backend().encode(".png", image);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("save_png: " + path + ": " + e.what());
  }
  write_file(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), Durability::kAtomic);
}

VideoWriter::VideoWriter() = default;

bool VideoWriter::is_open() const { return encoder_ && encoder_->is_open(); }

std::string VideoWriter::open(const std::string& path, double fps, cv::Size frame_size) {
  if (!(fps > 0) || frame_size.width <= 0 || frame_size.height <= 0) {
    throw std::invalid_argument("VideoWriter: " + path + ": frame rate " + std::to_string(fps) + " and size " + size_text(frame_size) +
                                " must be positive");
  }
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent)) {
    throw std::runtime_error("VideoWriter: " + path + ": the folder " + parent.string() + " does not exist");
  }
  close();
  if (!encoder_) encoder_ = media::backend().video_encoder();
  frame_size_ = frame_size;
  encoded_size_ = {frame_size.width + frame_size.width % 2, frame_size.height + frame_size.height % 2};
  frames_ = 0;

  // MPEG-4 part 2 in an MP4 container first, Motion-JPEG in AVI (OpenCV's own encoder) second.
  // Both are written under a hidden name and renamed into place by close().
  const std::string mp4 = with_extension(path, ".mp4");
  partial_guard_ = std::make_unique<RemovedOnSignal>(partial_name(mp4));
  if (encoder_->open(partial_name(mp4), media::Codec::kMp4v, fps, encoded_size_)) {
    path_ = mp4;
    return path_;
  }
  const std::string avi = with_extension(path, ".avi");
  std::cerr << "VideoWriter: cannot encode MP4 ('mp4v') to " << mp4 << ", the codec is probably missing; writing Motion-JPEG to " << avi
            << " instead\n";
  partial_guard_ = std::make_unique<RemovedOnSignal>(partial_name(avi));
  if (encoder_->open(partial_name(avi), media::Codec::kMotionJpeg, fps, encoded_size_)) {
    path_ = avi;
    return path_;
  }
  partial_guard_.reset();
  throw std::runtime_error("VideoWriter: cannot open " + mp4 + " (mp4v) nor " + avi + " (MJPG) for writing");
}

void VideoWriter::write(const cv::Mat& frame) {
  if (!is_open()) throw std::logic_error("VideoWriter::write: no video is open");
  if (frame.size() != frame_size_ || (frame.type() != CV_8UC3 && frame.type() != CV_8UC1)) {
    throw std::invalid_argument("VideoWriter: " + path_ + ": frame " + size_text(frame.size()) + " of type " +
                                std::to_string(frame.type()) + ", expected " + size_text(frame_size_) + " CV_8UC3 or CV_8UC1");
  }
  const cv::Mat* out = &frame;
  if (frame.type() == CV_8UC1) {
    cv::cvtColor(frame, padded_, cv::COLOR_GRAY2BGR);
    out = &padded_;
  }
  if (encoded_size_ != frame_size_) {
    cv::Mat bordered;
    cv::copyMakeBorder(*out, bordered, 0, encoded_size_.height - frame_size_.height, 0, encoded_size_.width - frame_size_.width,
                       cv::BORDER_CONSTANT, cv::Scalar::all(0));
    padded_ = bordered;
    out = &padded_;
  }
  encoder_->write(*out);
  ++frames_;
}

void VideoWriter::close() {
  if (!is_open()) return;
  encoder_->release();
  const std::string partial = partial_name(path_);
  std::error_code error;
  const auto bytes = std::filesystem::file_size(partial, error);
  if (error || bytes == 0) {
    std::filesystem::remove(partial, error);
    partial_guard_.reset();
    throw WriteError(path_, error ? error.message() : "the encoder wrote nothing (is the disk full?)");
  }
  std::filesystem::rename(partial, path_, error);
  partial_guard_.reset();
  if (error) throw WriteError(path_, error.message());
}

VideoWriter::~VideoWriter() {
  // Closing can fail; here it must not throw, so the partial file is removed instead.
  if (!is_open()) return;
  encoder_->release();
  std::error_code ignored;
  std::filesystem::remove(partial_name(path_), ignored);
  partial_guard_.reset();
}

}  // namespace cmcl::render
