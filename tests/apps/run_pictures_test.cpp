// The pictures of `cmcl run` and `cmcl sim`: the two stills, PNG frames, the video, and the frame
// rule (frame n at n / F simulated seconds: a run of T s gives floor(T * F) + 1 frames).

#include "run_binary.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace cmcl::apps {
namespace {

using testing::run_cmcl;
using testing::TempDir;

// 4 s in Env1's hall: A (tracking, camera on) looks east at B (delocalized, camera off), about
// 7 m ahead, from the first step. Neither reaches its goal within the 4 s.
constexpr const char* kScenario = R"(format: cmcl-scenario
version: 1
name: pictures
environment: env1
seed: 7
duration_s: 4
robots:
  - name: A
    start: [-6, 2, 0]
    goals: [[2, 2]]
    filter: tracking
  - name: B
    start: [0.5, -1, 1.5707963267948966]
    goals: [[0.5, 5.5]]
    filter: delocalized
    camera: {enabled: false}
)";
constexpr int kFramesAt10Fps = 41;  // floor(4 s * 10) + 1
constexpr int kPanelPx = 320;       // the text panel right of the map
constexpr int kMapPx = 800;         // the longer side of the map's part of a picture

int png_count(const std::filesystem::path& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) n += e.path().extension() == ".png";
  return n;
}

std::string frame_name(int n) {
  char name[32];
  std::snprintf(name, sizeof name, "%06d.png", n);
  return name;
}

// What OpenCV's VideoCapture reads back from a video file: frame count, frame size, frames per second.
struct VideoInfo {
  int frames = 0;
  int width = 0;
  int height = 0;
  double fps = 0;
};

std::optional<VideoInfo> video_info(const std::filesystem::path& path) {
  cv::VideoCapture capture(path.string());
  if (!capture.isOpened()) return std::nullopt;
  VideoInfo info;
  info.width = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH));
  info.height = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT));
  info.fps = capture.get(cv::CAP_PROP_FPS);
  // Count by decoding, not from the container's claim.
  for (cv::Mat frame; capture.read(frame);) ++info.frames;
  return info;
}

class RunPicturesTest : public ::testing::Test {
 protected:
  void SetUp() override { scenario_ = scenario_dir_.write("pictures.yaml", kScenario); }
  // `cmcl run` of the scenario with compresspp and 500 particles into `out`, plus `extra` options.
  testing::CommandResult run(const TempDir& out, const std::string& extra = "") const {
    return run_cmcl("run " + scenario_ + " --method compresspp --particles 500 -o " + out.path().string() + " " + extra);
  }
  TempDir scenario_dir_;
  std::string scenario_;
};

using RunPictures = RunPicturesTest;

TEST_F(RunPictures, EveryRunWritesSummaryAndFirstDetection) {
  TempDir out;
  const auto r = run(out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat summary = cv::imread(out.file("summary.png"), cv::IMREAD_UNCHANGED);
  const cv::Mat first = cv::imread(out.file("first_detection.png"), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(summary.empty());
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(summary.type(), CV_8UC3);
  EXPECT_EQ(first.size(), summary.size());
  // The map's part, left of the panel, has its longer side at 800 px; both sizes are even.
  EXPECT_EQ(std::max(summary.cols - kPanelPx, summary.rows), kMapPx) << summary.cols << " x " << summary.rows;
  EXPECT_GT(summary.cols - kPanelPx, summary.rows);  // the hall is 30 x 18 m
  EXPECT_EQ(summary.cols % 2, 0);
  EXPECT_EQ(summary.rows % 2, 0);
  // Without --frames or --video, no film.
  EXPECT_FALSE(std::filesystem::exists(out.path() / "frames"));
  EXPECT_FALSE(std::filesystem::exists(out.path() / "run.mp4"));
  EXPECT_FALSE(std::filesystem::exists(out.path() / "run.avi"));
}

TEST_F(RunPictures, MclRunsToo) {
  TempDir out;
  const auto r = run_cmcl("run " + scenario_ + " --method mcl --particles 500 -o " + out.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(cv::imread(out.file("summary.png")).empty());
  EXPECT_FALSE(cv::imread(out.file("first_detection.png")).empty());
}

TEST_F(RunPictures, VideoHasOneFramePerTenthOfASimulatedSecond) {
  TempDir out;
  const auto r = run(out, "--video --speed 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::filesystem::path video = out.path() / "run.mp4";
  if (!std::filesystem::exists(video)) video = out.path() / "run.avi";  // the codec fallback
  ASSERT_TRUE(std::filesystem::exists(video));
  EXPECT_NE(r.out.find("wrote " + video.string() + " (41 frames)"), std::string::npos) << r.out;
  const auto info = video_info(video);
  ASSERT_TRUE(info.has_value()) << video;
  const cv::Mat summary = cv::imread(out.file("summary.png"));
  EXPECT_EQ(info->frames, kFramesAt10Fps);
  EXPECT_EQ(info->width, summary.cols);
  EXPECT_EQ(info->height, summary.rows);
  EXPECT_NEAR(info->fps, 20.0, 1e-6);  // 10 frames per simulated second, played twice as fast
  EXPECT_FALSE(std::filesystem::exists(out.path() / "frames"));
}

TEST_F(RunPictures, FpsSetsTheFrameCount) {
  TempDir out;
  ASSERT_EQ(run(out, "--frames --fps 2.5").exit_code, 0);
  EXPECT_EQ(png_count(out.path() / "frames"), 11);  // floor(4 s * 2.5) + 1
}

TEST_F(RunPictures, FramesRepeatByteForByteLiveAndReplayed) {
  TempDir one, two, replay;
  ASSERT_EQ(run(one, "--frames").exit_code, 0);
  ASSERT_EQ(run(two, "--frames").exit_code, 0);
  ASSERT_EQ(run(replay, "--frames --from-log " + one.file("events.log")).exit_code, 0);
  EXPECT_EQ(png_count(one.path() / "frames"), kFramesAt10Fps);
  EXPECT_EQ(png_count(two.path() / "frames"), kFramesAt10Fps);
  EXPECT_EQ(png_count(replay.path() / "frames"), kFramesAt10Fps);
  const cv::Mat summary = cv::imread(one.file("summary.png"));
  for (int n : {0, 1, 17, kFramesAt10Fps - 1}) {
    SCOPED_TRACE(frame_name(n));
    const std::string bytes = testing::file_bytes(one.path() / "frames" / frame_name(n));
    ASSERT_FALSE(bytes.empty());
    EXPECT_EQ(bytes, testing::file_bytes(two.path() / "frames" / frame_name(n)));
    EXPECT_EQ(bytes, testing::file_bytes(replay.path() / "frames" / frame_name(n)));
    EXPECT_EQ(cv::imread((one.path() / "frames" / frame_name(n)).string()).size(), summary.size());
  }
  EXPECT_NE(testing::file_bytes(one.path() / "frames" / frame_name(0)), testing::file_bytes(one.path() / "frames" / frame_name(30)));
  EXPECT_EQ(testing::file_bytes(one.file("summary.png")), testing::file_bytes(two.file("summary.png")));
  EXPECT_EQ(testing::file_bytes(one.file("first_detection.png")), testing::file_bytes(replay.file("first_detection.png")));
}

// Centre of the pixels of exactly `rgb` in the map's part of `image` (the robot's footprint and
// ring are its only opaque pixels there); nothing when there are fewer than `min_pixels`.
std::optional<cv::Point2d> centre_of_colour(const cv::Mat& image, cv::Vec3b rgb, int min_pixels) {
  const cv::Vec3b bgr(rgb[2], rgb[1], rgb[0]);
  double sx = 0, sy = 0;
  int n = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols - kPanelPx; ++x) {
      if (image.at<cv::Vec3b>(y, x) == bgr) sx += x, sy += y, ++n;
    }
  }
  if (n < min_pixels) return std::nullopt;
  return cv::Point2d(sx / n, sy / n);
}

TEST_F(RunPictures, RobotsAreDrawnInTheirColoursAtTheirPoses) {
  TempDir out;
  ASSERT_EQ(run(out, "--frames").exit_code, 0);
  const cv::Mat frame = cv::imread((out.path() / "frames" / frame_name(0)).string());
  ASSERT_FALSE(frame.empty());
  const auto a = centre_of_colour(frame, {31, 119, 180}, 30);  // A blue
  const auto b = centre_of_colour(frame, {255, 127, 14}, 30);  // B orange
  ASSERT_TRUE(a && b);
  // World (-6, 2) to (0.5, -1): 6.5 m right and 3 m down, at about 800 px for the hall's 30 m
  // (the known part of Env1 with its margin is between 30 and 32 m wide).
  const double dx = b->x - a->x, dy = b->y - a->y;
  EXPECT_NEAR(std::atan2(-dy, dx), std::atan2(-3.0, 6.5), 0.03);
  const double px_per_m = std::hypot(dx, dy) / std::hypot(6.5, 3.0);
  EXPECT_GT(px_per_m, kMapPx / 32.0 - 0.5);
  EXPECT_LT(px_per_m, kMapPx / 30.0 + 0.5);
  // The footprint's fill is at the robot's centre.
  bool blue_at_centre = false;
  for (int y = -2; y <= 2; ++y) {
    for (int x = -2; x <= 2; ++x) {
      blue_at_centre |= frame.at<cv::Vec3b>(int(std::lround(a->y)) + y, int(std::lround(a->x)) + x) == cv::Vec3b(180, 119, 31);
    }
  }
  EXPECT_TRUE(blue_at_centre);
}

TEST_F(RunPictures, SimWritesSummaryAndFilms) {
  TempDir out;
  const auto r = run_cmcl("sim " + scenario_ + " -o " + out.path().string() + " --frames --video --fps 5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat summary = cv::imread(out.file("summary.png"));
  ASSERT_FALSE(summary.empty());
  EXPECT_FALSE(std::filesystem::exists(out.path() / "first_detection.png"));
  EXPECT_EQ(png_count(out.path() / "frames"), 21);  // floor(4 s * 5) + 1
  const auto info = video_info(std::filesystem::exists(out.path() / "run.mp4") ? out.path() / "run.mp4" : out.path() / "run.avi");
  ASSERT_TRUE(info.has_value());
  EXPECT_EQ(info->frames, 21);
  EXPECT_EQ(info->width, summary.cols);
  EXPECT_NEAR(info->fps, 5.0, 1e-6);
  // stdout stays the JSON summary alone.
  EXPECT_EQ(r.out.find("wrote"), std::string::npos) << r.out;
}

TEST_F(RunPictures, HelpListsTheFilmOptionsAndBadValuesExitTwo) {
  for (const char* command : {"run --help", "sim --help"}) {
    const auto help = run_cmcl(command);
    EXPECT_EQ(help.exit_code, 0);
    for (const char* option : {"--frames", "--video", "--fps F", "--speed X", "summary.png"}) {
      EXPECT_NE(help.out.find(option), std::string::npos) << command << " " << option;
    }
  }
  TempDir out;
  for (const char* bad : {"--fps 0", "--fps 61", "--fps x", "--speed 0", "--speed -2", "--frames=1"}) {
    const auto r = run(out, bad);
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("usage: cmcl run"), std::string::npos) << bad << ": " << r.err;
  }
}

}  // namespace
}  // namespace cmcl::apps
