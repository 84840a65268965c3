#include "cmcl/render/video.hpp"
#include "temp_dir.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <gtest/gtest.h>

#include <filesystem>

namespace cmcl::render {
namespace {

// A frame whose content changes with `i`: a moving bright square on a gradient.
cv::Mat frame(cv::Size size, int i) {
  cv::Mat img(size, CV_8UC3);
  for (int r = 0; r < size.height; ++r) {
    for (int c = 0; c < size.width; ++c) img.at<cv::Vec3b>(r, c) = {uchar(c % 256), uchar(r % 256), uchar(64)};
  }
  cv::rectangle(img, cv::Rect(4 * i % (size.width - 20), 10, 20, 20), cv::Scalar(255, 255, 255), cv::FILLED);
  return img;
}

int count_frames(const std::string& path) {
  cv::VideoCapture capture(path);
  int n = 0;
  cv::Mat f;
  while (capture.read(f)) ++n;
  return n;
}

TEST(VideoWriter, WritesFramesThatReadBackWithTheirSizeAndCount) {
  testing::TempDir dir;
  VideoWriter writer;
  const cv::Size size(160, 120);
  const std::string path = writer.open(dir.file("run.mp4"), 10, size);
  EXPECT_TRUE(writer.is_open());
  EXPECT_TRUE(path == dir.file("run.mp4") || path == dir.file("run.avi")) << path;
  for (int i = 0; i < 12; ++i) writer.write(frame(size, i));
  EXPECT_EQ(writer.frames_written(), 12);
  writer.close();
  writer.close();
  ASSERT_TRUE(std::filesystem::exists(path));

  cv::VideoCapture capture(path);
  ASSERT_TRUE(capture.isOpened());
  EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_WIDTH), 160);
  EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_HEIGHT), 120);
  EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_COUNT), 12);
  EXPECT_EQ(count_frames(path), 12);
}

// Debian's libopencv-videoio links FFmpeg, whose MPEG-4 encoder serves 'mp4v': no fallback there.
TEST(VideoWriter, ThisMachineWritesMp4) {
  testing::TempDir dir;
  VideoWriter writer;
  EXPECT_EQ(writer.open(dir.file("clip"), 5, {64, 48}), dir.file("clip.mp4"));
}

TEST(VideoWriter, PadsOddSizesToEvenOnes) {
  testing::TempDir dir;
  VideoWriter writer;
  const cv::Size size(161, 121);
  const std::string path = writer.open(dir.file("odd.mp4"), 10, size);
  EXPECT_EQ(writer.encoded_size(), cv::Size(162, 122));
  for (int i = 0; i < 3; ++i) writer.write(frame(size, i));
  cv::Mat grey(size, CV_8UC1, cv::Scalar(128));
  writer.write(grey);
  writer.close();
  cv::VideoCapture capture(path);
  cv::Mat first;
  ASSERT_TRUE(capture.read(first));
  EXPECT_EQ(first.size(), cv::Size(162, 122));
  EXPECT_EQ(count_frames(path), 4);
}

TEST(VideoWriter, RejectsMisuse) {
  testing::TempDir dir;
  VideoWriter writer;
  EXPECT_THROW(writer.write(frame({64, 48}, 0)), std::logic_error);
  writer.open(dir.file("v.mp4"), 10, {64, 48});
  EXPECT_THROW(writer.write(frame({64, 50}, 0)), std::invalid_argument);
  EXPECT_THROW(writer.open(dir.file("v.mp4"), 0, {64, 48}), std::invalid_argument);
}

TEST(VideoWriter, ThrowsWhenTheFolderIsMissing) {
  testing::TempDir dir;
  VideoWriter writer;
  EXPECT_THROW(writer.open(dir.file("missing/run.mp4"), 10, {64, 48}), std::runtime_error);
  EXPECT_FALSE(writer.is_open());
}

TEST(SavePng, RoundTripsExactly) {
  testing::TempDir dir;
  const cv::Mat img = frame({90, 70}, 3);
  save_png(dir.file("f.png"), img);
  const cv::Mat back = cv::imread(dir.file("f.png"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.type(), CV_8UC3);
  ASSERT_EQ(back.size(), img.size());
  EXPECT_EQ(cv::norm(img, back, cv::NORM_INF), 0);
}

TEST(SavePng, ThrowsNamingThePath) {
  testing::TempDir dir;
  const std::string bad = dir.file("missing/sub/f.png");
  try {
    save_png(bad, frame({32, 32}, 0));
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  EXPECT_THROW(save_png(dir.file("empty.png"), cv::Mat()), std::runtime_error);
}

}  // namespace
}  // namespace cmcl::render
