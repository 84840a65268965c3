#pragma once
/// Pictures of a run: the conversion of a run's state (simulator events, filters, messages) into a
/// `render::Scene`, and the event sink that draws a run's stills, PNG frames and video.
///
/// The renderer knows nothing of the simulator; this is the one place that knows both.

#include "cmcl/localization/exchange_message.hpp"
#include "cmcl/localization/particles.hpp"
#include "cmcl/render/renderer.hpp"
#include "cmcl/render/scene.hpp"
#include "cmcl/render/video.hpp"
#include "cmcl/scenarios/scenario.hpp"
#include "cmcl/sim/localization_runner.hpp"
#include "cmcl/sim/recorder.hpp"
#include "cmcl/sim/simulation.hpp"
#include "cmcl/world/occupancy_grid.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace cmcl::viz {

/// Colour of robot `i` in every picture: A blue, B orange, then purple, brown, pink, cyan, olive,
/// grey, then the same eight lighter, repeating after 16 (green is kept for messages, red for
/// detections).
render::Color robot_color(std::size_t i);

/// Fill of the objects the simulator has and the map lacks (amber, apart from every robot colour).
inline constexpr render::Color kUnmappedColor = render::rgba8(240, 180, 0);
/// Walkers, not in the map either.
inline constexpr render::Color kWalkerColor = render::rgba8(214, 39, 40);

/// The cells of `grid` inside `shown_m` (a rectangle whose edges lie on cell edges, e.g. a
/// `PictureLayout::map_m`) as an image layer: free white, occupied black, unknown grey, values 1 to
/// 99 shades in between; row 0 of the grid is the bottom, as the layer expects.
render::MapImage map_image(const world::OccupancyGrid& grid, const render::Rect& shown_m);

/// Where things go in a picture: the known part of the map (its cells that are not unknown, with
/// a 0.5 m margin) on the left, a white panel on the right for the text and the legend. Both sizes
/// are even (video codecs want that).
struct PictureLayout {
  render::Rect map_m;    ///< the part of the map shown, on cell edges, m
  render::Rect view_m;   ///< map_m widened to the right by the panel (and vertically for a low map), m
  int map_width_px = 0;  ///< pixels of the map area, from the left edge
  int width_px = 0;      ///< whole picture
  int height_px = 0;
  double m_per_px = 0.05;  ///< the same along x and y

  /// Lays out `grid` with the longer side of its known part at `map_px` pixels beside a panel of
  /// `panel_px` pixels; the picture is at least `min_height_px` high (a low map is centred vertically).
  static PictureLayout of(const world::OccupancyGrid& grid, int map_px = 800, int panel_px = 320, int min_height_px = 480);
  /// An empty scene of this layout: view, size, white background.
  render::Scene scene() const;
  /// World point at the centre of picture pixel (column, row from the top).
  render::Vec2 at_px(double x_px, double y_px) const;
};

/// One robot as a picture shows it. Views into the run's state; nothing is owned or copied.
struct RobotView {
  std::string_view name;
  Pose2 map_T_robot;                                     ///< true pose
  const robots::BodyConfig* body = nullptr;              ///< footprint size
  std::span<const Eigen::Vector2d> path_m;               ///< planned path
  std::span<const sim::TimedPose> truth;                 ///< ground truth so far (or the whole run)
  std::span<const sim::TimedPose> estimates;             ///< estimates so far; empty without a filter
  std::optional<Pose2> estimate;                         ///< current estimate, for the HUD errors
  const robots::Scan* scan = nullptr;                    ///< latest scan, or null
  Pose2 map_T_scan;                                      ///< true pose when `scan` was taken
  const localization::ParticleSet* particles = nullptr;  ///< or null
  const robots::CameraConfig* camera = nullptr;          ///< null when the camera is disabled
};

/// A detection as drawn: from the observer's true position to where it saw the target.
struct DetectionMark {
  double t_s = 0.0;
  int observer = 0;
  int target = 0;
  Eigen::Vector2d observer_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d seen_m = Eigen::Vector2d::Zero();  ///< observer pose composed with the measured range and bearing
};

/// A message on its way, drawn from the sender's true position towards the receiver's, with a dot
/// `progress` of the way along.
struct MessageFlight {
  Eigen::Vector2d from_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d to_m = Eigen::Vector2d::Zero();
  double progress = 0.0;  ///< in [0, 1]
  bool lost = false;      ///< the channel lost it: drawn faded, ending in a cross
};

/// What a picture shows.
enum class PictureKind {
  kFrame,    ///< one moment: paths, beams, FoV, current detections, particles, last message
  kSummary,  ///< the whole run: trajectories, every detection as a marker, final particles
};

/// A person of the simulated world: a disc where it is (frames), its loop (summary).
struct WalkerView {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
  std::span<const Eigen::Vector2d> loop_m;
};

/// A run's state at one moment, as the scene builder reads it.
struct RunView {
  PictureKind kind = PictureKind::kFrame;
  std::string_view scenario;  ///< its name, the panel's title for frames
  std::string_view method;    ///< empty in `cmcl sim`
  std::string title;          ///< first line of the panel, e.g. "first exchange"
  double t_s = 0.0;
  std::vector<RobotView> robots;
  std::span<const std::vector<Eigen::Vector2d>> unmapped;  ///< objects not in the map, in their own colour
  std::span<const std::vector<Eigen::Vector2d>> removed;   ///< parts of the map not built, outlined in that colour
  std::vector<WalkerView> walkers;
  std::span<const DetectionMark> detections;               ///< drawn as rays (frame) or markers (summary)
  std::size_t detection_count = 0;                         ///< detections so far, for the HUD
  const localization::ExchangeMessage* message = nullptr;  ///< drawn with its sending time `message_sent_s`
  double message_sent_s = 0.0;
  std::size_t message_bytes = 0;
  std::size_t messages = 0;            ///< sent so far
  std::size_t bytes = 0;               ///< sent so far
  std::vector<MessageFlight> flights;  ///< messages on their way (frames)
  double network_load_bps = 0.0;       ///< bits on the shared link over the last second
  std::size_t queued = 0;              ///< messages waiting for the link
  std::size_t dropped = 0;             ///< lost or stale so far
};

/// The scene of `run` on `layout`; `map` is shared, not copied (cv::Mat semantics).
render::Scene build_scene(const PictureLayout& layout, const render::MapImage& map, const RunView& run);

/// How a run is filmed.
struct FilmOptions {
  bool frames = false;  ///< DIR/frames/NNNNNN.png
  bool video = false;   ///< DIR/run.mp4 (or .avi when MP4 cannot be written)
  double fps = 10.0;    ///< frames per simulated second
  double speed = 1.0;   ///< the video plays this many times faster than real time
};

/// Builds pictures of a run from its event stream; add it to the run's FanOut AFTER the
/// LocalizationRunner, if any, so that it sees every step's filters updated.
///
/// Frame n is taken at the end of the first step at or after n / fps simulated seconds, so a run
/// that ends at T s gives floor(T * fps) + 1 frames, the first at t = 0. The video has fps * speed
/// frames per second of video. With neither frames nor video, nothing is drawn during the run
/// beyond the one first_detection still.
class RunPictures final : public sim::EventSink {
 public:
  /// `world` gives the scenario, the map, the robots' planned paths, the unmapped objects and the
  /// walkers; `runner` gives particles, estimates and messages (null in `cmcl sim`); `method` is
  /// the exchange method (unused in `cmcl sim`). With
  /// `first_detection`, DIR/first_detection.png is drawn at the first message sent (for mcl, at the
  /// first detection). Throws std::runtime_error when the video or the frames folder cannot be made.
  RunPictures(const sim::SimWorld& world, const sim::LocalizationRunner* runner, localization::MethodId method, std::filesystem::path dir,
              const FilmOptions& film, bool first_detection);
  ~RunPictures() override;
  RunPictures(const RunPictures&) = delete;
  RunPictures& operator=(const RunPictures&) = delete;

  void on_ground_truth(std::int64_t step, int robot, const Pose2& map_T_robot) override;
  void on_scan(std::int64_t step, int robot, const robots::Scan& scan) override;
  void on_detection(std::int64_t step, const sim::Detection& detection) override;
  void on_step_end(std::int64_t step) override;

  /// After the run: closes the video, writes DIR/summary.png and, when still missing,
  /// DIR/first_detection.png (the last moment, titled as having no detection).
  void finish();

  /// The video file written (its extension tells MP4 from the AVI fallback); empty without video.
  const std::string& video_path() const { return video_path_; }
  /// Frames taken so far (each one a PNG, a video frame, or both).
  int frames() const { return frames_; }

 private:
  RunView view(PictureKind kind, std::string title);
  void draw_still(const std::string& file, PictureKind kind, std::string title);
  void take_frame();
  double now_s() const;

  const sim::SimWorld& world_;
  const scenarios::Scenario& scenario_;
  std::vector<std::vector<Eigen::Vector2d>> paths_;
  const sim::LocalizationRunner* runner_;
  localization::MethodId method_;
  std::filesystem::path dir_;
  FilmOptions film_;
  bool first_detection_pending_;
  PictureLayout layout_;
  render::MapImage map_;
  std::optional<render::OffscreenRenderer> renderer_;  ///< made at the first picture
  render::VideoWriter video_;
  std::string video_path_;
  cv::Mat image_;

  sim::GroundTruthRecorder truth_;
  std::vector<Pose2> pose_;         ///< latest true pose per robot
  std::vector<robots::Scan> scan_;  ///< latest scan per robot
  std::vector<Pose2> scan_pose_;    ///< true pose at that scan
  std::vector<bool> has_scan_;
  std::vector<bool> has_truth_;            ///< a recording may lack a robot's ground truth: it is then drawn where its filter puts it
  std::vector<double> walker_s_m_;         ///< each walker's arc length, advanced as sim::Simulation does
  std::vector<DetectionMark> detections_;  ///< every detection so far
  std::vector<DetectionMark> recent_;      ///< those a frame shows
  std::int64_t step_ = 0;
  std::int64_t next_frame_step_ = 0;
  int frames_ = 0;
};

}  // namespace cmcl::viz
