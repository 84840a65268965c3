#pragma once
/// PNG frames and video files through OpenCV (imgcodecs, videoio) in the media plugin
/// (cmcl/render/media.hpp).

#include "cmcl/core/output_file.hpp"

#include <opencv2/core.hpp>

#include <memory>
#include <string>

namespace cmcl::render {
namespace media {
class VideoEncoder;
}

/// Writes `image` (CV_8UC1, CV_8UC3 BGR or CV_8UC4 BGRA) as a PNG file, atomically
/// (cmcl/output_file.hpp). Throws std::runtime_error naming the path when the image cannot be
/// encoded, cmcl::WriteError when the file cannot be written.
void save_png(const std::string& path, const cv::Mat& image);

/// A video file of BGR frames, all of the size given to `open`.
///
/// MP4 ('mp4v', MPEG-4 part 2) is tried first; where that codec is missing, one message goes to
/// stderr and the video is written as Motion-JPEG in an .avi file next to the requested path.
/// Codecs want even sizes: frames of odd width or height are padded with one black column or row
/// on the right or at the bottom.
class VideoWriter {
 public:
  VideoWriter();
  /// Without a close(), the partial file is removed: no video appears under the path.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Opens `path` (its extension is replaced by .mp4, or by .avi on the fallback) for frames of
  /// `frame_size` pixels at `fps` frames per second. Returns the path actually written. Throws
  /// std::runtime_error when the folder does not exist or no codec can open the file, std::invalid_argument on a size or rate
  /// that is not positive. Closes a video already open.
  std::string open(const std::string& path, double fps, cv::Size frame_size);
  /// Appends one frame: CV_8UC3 BGR (or CV_8UC1 grey) of exactly the size given to `open`.
  /// Throws std::logic_error when not open and std::invalid_argument on another size or type.
  void write(const cv::Mat& frame);
  /// Finishes the file and renames it into place (it is encoded under a hidden name until
  /// then). Throws cmcl::WriteError when the encoder wrote nothing or the rename fails. Safe to
  /// call twice.
  void close();

  bool is_open() const;
  /// The path being written, empty when never opened.
  const std::string& path() const { return path_; }
  /// Size of the frames in the file, the requested size padded to even dimensions.
  cv::Size encoded_size() const { return encoded_size_; }
  /// Frames written since `open`.
  int frames_written() const { return frames_; }

 private:
  std::unique_ptr<media::VideoEncoder> encoder_;  ///< made at the first open
  std::string path_;
  std::unique_ptr<RemovedOnSignal> partial_guard_;  ///< of the hidden file being encoded
  cv::Size frame_size_;
  cv::Size encoded_size_;
  int frames_ = 0;
  cv::Mat padded_;
};

}  // namespace cmcl::render
