// Scene building in process: each method's message drawn from its geometry, and the stills of a
// short run with the robots' colours in them.

#include "cmcl/eval/run.hpp"
#include "cmcl/localization/exchange.hpp"
#include "cmcl/viz/run_pictures.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <set>
#include <tuple>

#include "scenario_fixtures.hpp"
#include "temp_dir.hpp"

namespace cmcl::viz {
namespace {

/// Layers of type T in a scene.
template <class T>
std::size_t count_layers(const render::Scene& scene) {
  std::size_t n = 0;
  for (const auto& layer : scene.layers) n += std::holds_alternative<T>(layer);
  return n;
}

localization::ExchangeMessage message_of(localization::MethodId method) {
  Rng rng(1);
  localization::ParticleSet observer(2000);
  for (std::size_t i = 0; i < observer.size(); ++i) {
    observer.set(i, {(i % 2 ? -1.0 : 1.0) + 0.3 * rng.normal(), 0.3 * rng.normal(), 0.1 * rng.normal()});
  }
  return localization::compress_belief(method, observer, 2.0, 0.0, 0, 1, 1.0, {}, rng);
}

/// The scene of a frame that shows `message`, and the same frame without it.
std::pair<render::Scene, render::Scene> frames_with_and_without(const localization::ExchangeMessage& message) {
  const world::OccupancyGrid grid(100, 100, 0.1, {-5.0, -5.0}, world::Cell::kFree);
  const auto layout = PictureLayout::of(grid);
  const auto map = map_image(grid, layout.map_m);
  static const robots::BodyConfig body;
  RunView view;
  view.method = message.method().name();
  for (const char* name : {"A", "B"}) {
    RobotView robot;
    robot.name = name;
    robot.body = &body;
    view.robots.push_back(robot);
  }
  view.message = &message;
  const render::Scene with = build_scene(layout, map, view);
  view.message = nullptr;
  return {with, build_scene(layout, map, view)};
}

TEST(BuildScene, EveryMethodsMessageIsDrawnFromItsGeometry) {
  for (const auto method : localization::MethodId::all()) {
    if (method.is_mcl()) continue;
    const auto message = message_of(method);
    const auto geometry = localization::message_geometry(message);
    const auto [with, without] = frames_with_and_without(message);
    EXPECT_GT(with.layers.size(), without.layers.size()) << method.name();
    if (!geometry.boxes.empty()) {
      EXPECT_EQ(count_layers<render::Boxes>(with) - count_layers<render::Boxes>(without), geometry.boxes.size()) << method.name();
    } else if (!geometry.gaussians.empty()) {
      EXPECT_EQ(count_layers<render::Ellipse>(with) - count_layers<render::Ellipse>(without), geometry.gaussians.size()) << method.name();
    } else {
      EXPECT_GT(count_layers<render::Markers>(with), count_layers<render::Markers>(without)) << method.name();
    }
    // The panel names the elements as the registry does.
    bool named = false;
    for (const auto& t : with.hud) named = named || t.text.find(std::string(method.info()->element)) != std::string::npos;
    EXPECT_TRUE(named) << method.name();
  }
}

TEST(BuildScene, MessagesOnTheirWayAreDrawnAndTheNetworkIsInThePanel) {
  const world::OccupancyGrid grid(100, 100, 0.1, {-5.0, -5.0}, world::Cell::kFree);
  const auto layout = PictureLayout::of(grid);
  RunView view;
  view.method = "thinning";
  static const robots::BodyConfig body;
  for (const char* name : {"A", "B"}) {
    RobotView robot;
    robot.name = name;
    robot.body = &body;
    view.robots.push_back(robot);
  }
  view.flights = {{{-2.0, 0.0}, {2.0, 0.0}, 0.5, false}, {{0.0, -2.0}, {0.0, 2.0}, 1.0, true}};
  view.network_load_bps = 12345.0;
  view.queued = 2;
  view.dropped = 1;
  const render::Scene with = build_scene(layout, map_image(grid, layout.map_m), view);
  view.flights.clear();
  const render::Scene none = build_scene(layout, map_image(grid, layout.map_m), view);
  EXPECT_EQ(count_layers<render::Polyline>(with) - count_layers<render::Polyline>(none), 2u);  // one line per message
  bool found = false;
  for (const auto& t : with.hud) found = found || t.text == "network: 12.3 kbit/s last second";
  EXPECT_TRUE(found);
  // Sixteen robots, sixteen colours.
  std::set<std::tuple<float, float, float>> colours;
  for (std::size_t i = 0; i < 16; ++i) colours.insert({robot_color(i).r, robot_color(i).g, robot_color(i).b});
  EXPECT_EQ(colours.size(), 16u);
}

/// Forwards every event but robot `robot`'s ground truth: a recording that lacks it.
class WithoutTruthOf final : public sim::EventSink {
 public:
  WithoutTruthOf(int robot, sim::EventSink& to) : robot_(robot), to_(to) {}
  void on_ground_truth(std::int64_t step, int robot, const Pose2& p) override {
    if (robot != robot_) to_.on_ground_truth(step, robot, p);
  }
  void on_odometry(std::int64_t step, int robot, const Pose2& p) override { to_.on_odometry(step, robot, p); }
  void on_scan(std::int64_t step, int robot, const robots::Scan& scan) override { to_.on_scan(step, robot, scan); }
  void on_detection(std::int64_t step, const sim::Detection& d) override { to_.on_detection(step, d); }
  void on_step_end(std::int64_t step) override { to_.on_step_end(step); }

 private:
  int robot_;
  sim::EventSink& to_;
};

TEST(RunPictures, ARobotWithoutGroundTruthIsDrawnWhereItsFilterPutsIt) {
  testing::TempDir dir;
  eval::RunSpec spec;
  spec.scenario = testing::two_robots_env1(2, 8.0);
  spec.localize = false;
  sim::EventRecording live;
  eval::Run(spec).execute({&live});
  auto without = std::make_shared<sim::EventRecording>();
  WithoutTruthOf filter(1, *without);
  live.replay(filter);
  spec.localize = true;
  spec.particles = 300;
  spec.replay_events = without;
  spec.methods = {localization::MethodId::of<localization::KMeans>()};
  eval::Run run(spec);
  RunPictures pictures(run.world(), run.runner(), spec.methods.front(), dir.path(), {}, true);
  const auto out = run.execute({&pictures}).front();
  pictures.finish();
  EXPECT_FALSE(out.robots[1].truth_known);
  EXPECT_FALSE(cv::imread((dir.path() / "summary.png").string()).empty());
  EXPECT_FALSE(cv::imread((dir.path() / "first_detection.png").string()).empty());
}

TEST(RunPictures, StillsOfAShortRunShowEveryRobotsColour) {
  testing::TempDir dir;
  eval::RunSpec spec;
  spec.scenario = testing::two_robots_env1(2, 12.0);
  spec.scenario.world.objects = {{{-4.0, -3.0}, {-3.0, -3.0}, {-3.0, -2.4}, {-4.0, -2.4}}};  // not in the map
  spec.methods = {localization::MethodId::of<localization::Gmm>()};
  spec.particles = 500;
  eval::Run run(spec);
  RunPictures pictures(run.world(), run.runner(), spec.methods.front(), dir.path(), {}, true);
  run.execute({&pictures});
  pictures.finish();
  for (const char* still : {"summary.png", "first_detection.png"}) {
    const cv::Mat image = cv::imread((dir.path() / still).string());
    ASSERT_FALSE(image.empty()) << still;
    for (std::size_t robot = 0; robot < 3; ++robot) {  // and the unmapped object's colour
      const render::Color c = robot < 2 ? robot_color(robot) : kUnmappedColor;
      const cv::Vec3b bgr(static_cast<std::uint8_t>(c.b * 255 + 0.5), static_cast<std::uint8_t>(c.g * 255 + 0.5),
                          static_cast<std::uint8_t>(c.r * 255 + 0.5));
      int pixels = 0;
      for (int y = 0; y < image.rows; ++y) {
        for (int x = 0; x < image.cols; ++x) pixels += cv::norm(image.at<cv::Vec3b>(y, x), bgr, cv::NORM_INF) <= 3;
      }
      EXPECT_GT(pixels, 50) << still << " robot " << robot;
    }
  }
}

}  // namespace
}  // namespace cmcl::viz
