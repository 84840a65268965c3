#include "cmcl/viz/run_pictures.hpp"
#include "message_drawing.hpp"
#include "panel.hpp"
#include "style.hpp"

#include "cmcl/localization/exchange.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <type_traits>
#include <variant>

namespace cmcl::viz {
namespace {

using render::Color;
using render::Vec2;
using namespace style;
using style::vec;

constexpr int kBeamStride = 8;           ///< every 8th LiDAR beam is drawn
constexpr double kFlightS = 1.0;         ///< a message is drawn on its way at least this long
constexpr double kEstimateBreakM = 1.0;  ///< the estimate line breaks at jumps longer than this between samples
constexpr double kMapMarginM = 0.5;      ///< shown around the known part of the map

Vec2 vec(const Pose2& p) { return {p.x, p.y}; }
std::vector<Vec2> vecs(std::span<const Eigen::Vector2d> points) {
  std::vector<Vec2> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(vec(p));
  return out;
}

int even_up(long v) { return static_cast<int>(v + (v % 2)); }

// Footprint corners of a body at a pose, counter-clockwise.
std::vector<Vec2> footprint(const Pose2& map_T_robot, const robots::BodyConfig& body) {
  const double hx = 0.5 * body.length_m, hy = 0.5 * body.width_m;
  std::vector<Vec2> corners;
  for (const auto& [u, v] : std::array<std::pair<double, double>, 4>{{{hx, -hy}, {hx, hy}, {-hx, hy}, {-hx, -hy}}}) {
    corners.push_back(vec(map_T_robot.transform({u, v})));
  }
  return corners;
}

std::vector<Vec2> points_of(std::span<const sim::TimedPose> poses) {
  std::vector<Vec2> out;
  out.reserve(poses.size() + 1);
  for (const auto& p : poses) out.push_back(vec(p.pose));
  return out;
}

// A dashed line along `points`: dashes of `on_m`, gaps of `off_m`; no line across a jump longer
// than `break_m` between two points (a filter that re-localizes jumps).
render::Segments dashed(const std::vector<Vec2>& points, double on_m, double off_m, double break_m, Color color, float width_px) {
  render::Segments out{{}, color, width_px};
  bool on = true;
  double left_m = on_m;  // of the current dash or gap
  for (std::size_t k = 1; k < points.size(); ++k) {
    const Vec2 a = points[k - 1], b = points[k];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    if (length > break_m) {
      on = true;
      left_m = on_m;
      continue;
    }
    double s = 0.0;
    while (length - s > 1e-9) {
      const double step = std::min(left_m, length - s);
      if (on) {
        const double t0 = s / length, t1 = (s + step) / length;
        out.segments.push_back({{a.x + t0 * (b.x - a.x), a.y + t0 * (b.y - a.y)}, {a.x + t1 * (b.x - a.x), a.y + t1 * (b.y - a.y)}});
      }
      s += step;
      left_m -= step;
      if (left_m <= 1e-9) {
        on = !on;
        left_m = on ? on_m : off_m;
      }
    }
  }
  return out;
}

// Text with a white halo, readable over the map.
void label(render::Scene& scene, const std::string& text, int x_px, int y_px, Color color, double scale) {
  scene.hud.push_back({text, x_px, y_px, {1, 1, 1, 1}, scale, 4});
  scene.hud.push_back({text, x_px, y_px, color, scale, 2});
}

}  // namespace

render::Color robot_color(std::size_t i) {
  static constexpr std::array<Color, 16> kPalette{
      render::rgba8(31, 119, 180),  render::rgba8(255, 127, 14),  render::rgba8(148, 103, 189), render::rgba8(140, 86, 75),
      render::rgba8(227, 119, 194), render::rgba8(23, 190, 207),  render::rgba8(188, 189, 34),  render::rgba8(127, 127, 127),
      render::rgba8(120, 170, 225), render::rgba8(255, 175, 100), render::rgba8(190, 165, 215), render::rgba8(190, 145, 135),
      render::rgba8(245, 170, 205), render::rgba8(140, 215, 228), render::rgba8(215, 215, 125), render::rgba8(185, 185, 185)};
  return kPalette[i % kPalette.size()];
}

render::MapImage map_image(const world::OccupancyGrid& grid, const render::Rect& shown_m) {
  // The cells of `shown_m` (whose edges lie on cell edges), clamped to the grid.
  const double r = grid.resolution_m;
  const auto cell = [&](double v, double origin, int limit) {
    return std::clamp(static_cast<int>(std::lround((v - origin) / r)), 0, limit);
  };
  const int c0 = cell(shown_m.xmin, grid.origin_m.x(), grid.width), c1 = cell(shown_m.xmax, grid.origin_m.x(), grid.width);
  const int r0 = cell(shown_m.ymin, grid.origin_m.y(), grid.height), r1 = cell(shown_m.ymax, grid.origin_m.y(), grid.height);
  if (c1 <= c0 || r1 <= r0) throw std::invalid_argument("map_image: the rectangle to show holds no cell of the grid");
  std::vector<std::uint8_t> grey(static_cast<std::size_t>(c1 - c0) * static_cast<std::size_t>(r1 - r0));
  std::size_t k = 0;
  for (int row = r0; row < r1; ++row) {
    for (int col = c0; col < c1; ++col) {
      const auto v = static_cast<int>(grid.at({col, row}));
      // ROS conventions: 0 free (white), 100 occupied (black), -1 unknown (grey); shades in between.
      grey[k++] = v < 0 ? std::uint8_t{200} : static_cast<std::uint8_t>(255 - (255 * std::min(v, 100)) / 100);
    }
  }
  const Eigen::Vector2d lo = grid.origin_m + r * Eigen::Vector2d(c0, r0), hi = grid.origin_m + r * Eigen::Vector2d(c1, r1);
  return render::map_from_bottom_up(c1 - c0, r1 - r0, grey, {lo.x(), lo.y(), hi.x(), hi.y()});
}

PictureLayout PictureLayout::of(const world::OccupancyGrid& grid, int map_px, int panel_px, int min_height_px) {
  // The known part of the grid (any cell not unknown), with a margin, inside the grid.
  int col_lo = grid.width, col_hi = -1, row_lo = grid.height, row_hi = -1;
  for (int row = 0; row < grid.height; ++row) {
    for (int col = 0; col < grid.width; ++col) {
      if (grid.at({col, row}) == world::Cell::kUnknown) continue;
      col_lo = std::min(col_lo, col), col_hi = std::max(col_hi, col);
      row_lo = std::min(row_lo, row), row_hi = std::max(row_hi, row);
    }
  }
  const Eigen::Vector2d lo = grid.origin_m, hi = grid.max_corner_m();
  PictureLayout l;
  l.map_m = {lo.x(), lo.y(), hi.x(), hi.y()};
  if (col_hi >= 0) {
    const double r = grid.resolution_m;
    const int margin = static_cast<int>(std::ceil(kMapMarginM / r - 1e-9));
    col_lo = std::max(0, col_lo - margin), row_lo = std::max(0, row_lo - margin);
    col_hi = std::min(grid.width, col_hi + 1 + margin), row_hi = std::min(grid.height, row_hi + 1 + margin);
    l.map_m = {lo.x() + col_lo * r, lo.y() + row_lo * r, lo.x() + col_hi * r, lo.y() + row_hi * r};
  }
  l.m_per_px = std::max(l.map_m.width(), l.map_m.height()) / map_px;
  l.map_width_px = even_up(std::lround(l.map_m.width() / l.m_per_px));
  const int map_height_px = even_up(std::lround(l.map_m.height() / l.m_per_px));
  l.width_px = l.map_width_px + even_up(panel_px);
  l.height_px = std::max(map_height_px, even_up(min_height_px));
  const double extra_m = l.height_px * l.m_per_px - l.map_m.height();
  l.view_m = {l.map_m.xmin, l.map_m.ymin - 0.5 * extra_m, l.map_m.xmin + l.width_px * l.m_per_px,
              l.map_m.ymin - 0.5 * extra_m + l.height_px * l.m_per_px};
  return l;
}

render::Scene PictureLayout::scene() const {
  render::Scene s;
  s.view_m = view_m;
  s.width_px = width_px;
  s.height_px = height_px;
  return s;
}

render::Vec2 PictureLayout::at_px(double x_px, double y_px) const {
  return {view_m.xmin + (x_px + 0.5) * m_per_px, view_m.ymax - (y_px + 0.5) * m_per_px};
}

render::Scene build_scene(const PictureLayout& layout, const render::MapImage& map, const RunView& run) {
  const bool frame = run.kind == PictureKind::kFrame;
  render::Scene scene = layout.scene();
  scene.add(map);
  for (const auto& object : run.unmapped) scene.add(render::Polygon{vecs(object), kUnmappedColor, darker(kUnmappedColor, 0.7f), 1});
  for (const auto& area : run.removed) scene.add(render::Polygon{vecs(area), kRemovedFill, kRemovedOutline, 2});
  for (const WalkerView& w : run.walkers) {
    if (frame) {
      const double r2 = w.radius_m * w.radius_m;
      scene.add(render::Ellipse{vec(w.position_m), r2, 0.0, r2, 1.0, kWalkerColor, darker(kWalkerColor, 0.6f), 1});
    } else {
      scene.add(render::Polyline{vecs(w.loop_m), render::with_alpha(kWalkerColor, 0.6f), 1, true});
    }
  }

  // Under everything else: camera fields of view, planned paths, LiDAR beams.
  if (frame) {
    for (std::size_t i = 0; i < run.robots.size(); ++i) {
      const RobotView& r = run.robots[i];
      if (r.camera == nullptr) continue;
      const Color c = robot_color(i);
      scene.add(render::Wedge{vec(r.map_T_robot), r.map_T_robot.theta, 0.5 * r.camera->fov_rad, r.camera->range_max_m,
                              render::with_alpha(c, 0.10f), render::with_alpha(c, 0.45f), 1});
    }
    for (std::size_t i = 0; i < run.robots.size(); ++i) {
      scene.add(render::Polyline{vecs(run.robots[i].path_m), render::with_alpha(robot_color(i), 0.55f), 1});
    }
    for (std::size_t i = 0; i < run.robots.size(); ++i) {
      const RobotView& r = run.robots[i];
      if (r.scan == nullptr) continue;
      render::Segments beams{{}, render::with_alpha(robot_color(i), 0.35f), 1};
      const Vec2 origin = vec(r.map_T_scan);
      for (std::size_t b = 0; b < r.scan->ranges_m.size(); b += kBeamStride) {
        if (!r.scan->hit[b]) continue;
        const double a = r.scan->angle_min_rad + static_cast<double>(b) * r.scan->angle_increment_rad;
        const double range = r.scan->ranges_m[b];
        beams.segments.push_back({origin, vec(r.map_T_scan.transform({range * std::cos(a), range * std::sin(a)}))});
      }
      scene.add(std::move(beams));
    }
  }

  // Particles, two clouds per robot: those of negligible weight (below 1 / (10 N), e.g. just
  // re-drawn out of an obstacle) faint, the others over them.
  std::vector<render::PointCloud> strong;
  for (std::size_t i = 0; i < run.robots.size(); ++i) {
    const localization::ParticleSet* particles = run.robots[i].particles;
    if (particles == nullptr) continue;
    const double negligible = 0.1 / static_cast<double>(particles->size());
    render::PointCloud faint{{}, render::with_alpha(robot_color(i), 0.15f), 1};
    strong.push_back({{}, render::with_alpha(robot_color(i), 0.4f), 2});
    strong.back().points_m.reserve(particles->size());
    for (std::size_t k = 0; k < particles->size(); ++k) {
      (particles->weight[k] < negligible ? faint : strong.back()).points_m.push_back({particles->x[k], particles->y[k]});
    }
    scene.add(std::move(faint));
  }
  for (auto& cloud : strong) scene.add(std::move(cloud));

  // Trajectories: ground truth solid, estimate dashed and darker.
  for (std::size_t i = 0; i < run.robots.size(); ++i) {
    const RobotView& r = run.robots[i];
    const Color c = robot_color(i);
    std::vector<Vec2> truth = points_of(r.truth);
    if (frame) truth.push_back(vec(r.map_T_robot));
    scene.add(render::Polyline{std::move(truth), c, 2});
    if (!r.estimates.empty()) {
      std::vector<Vec2> estimate = points_of(r.estimates);
      if (frame && r.estimate) estimate.push_back(vec(*r.estimate));
      scene.add(dashed(estimate, 0.30, 0.20, kEstimateBreakM, darker(c, 0.6f), 2));
    }
  }

  if (frame && run.message) add_message(scene, *run.message);
  // Messages on their way: a line from sender to receiver, a dot where the message is.
  for (const MessageFlight& f : run.flights) {
    const Color c = render::with_alpha(kMessage, f.lost ? 0.35f : 0.8f);
    const Eigen::Vector2d at = f.from_m + f.progress * (f.to_m - f.from_m);
    scene.add(render::Polyline{{vec(f.from_m), vec(f.to_m)}, c, 2});
    scene.add(render::Markers{{vec(at)}, f.lost ? render::MarkerShape::kCross : render::MarkerShape::kCircle, c, 11, true, 2});
  }

  // Detections: the ray from the observer to the seen position (frame), or every seen position (summary).
  if (!run.detections.empty()) {
    render::Segments rays{{}, render::with_alpha(kDetection, frame ? 0.9f : 0.25f), frame ? 2.0f : 1.0f};
    render::Markers seen{{}, render::MarkerShape::kCross, kDetection, frame ? 10.0f : 7.0f, true, frame ? 2.0f : 1.5f};
    for (const auto& d : run.detections) {
      rays.segments.push_back({vec(d.observer_m), vec(d.seen_m)});
      seen.positions_m.push_back(vec(d.seen_m));
    }
    scene.add(std::move(rays));
    scene.add(std::move(seen));
  }

  // Robots on top: footprint at the true pose, a nose line showing the heading, a ring to find it.
  for (std::size_t i = 0; i < run.robots.size(); ++i) {
    const RobotView& r = run.robots[i];
    const Color c = robot_color(i);
    scene.add(render::Markers{{vec(r.map_T_robot)}, render::MarkerShape::kCircle, c, 22, false, 2});
    if (r.body != nullptr) {
      scene.add(render::Polygon{footprint(r.map_T_robot, *r.body), c, kBlack, 1});
      const double front = 0.5 * r.body->length_m;
      scene.add(render::Polyline{{vec(r.map_T_robot.transform({front, 0})), vec(r.map_T_robot.transform({front + 0.35, 0}))}, kBlack, 2});
    }
    const cv::Point px = render::PixelMapping(scene).pixel_of(vec(r.map_T_robot));
    label(scene, std::string(r.name), px.x + 12, px.y - 24, darker(c, 0.8f), 0.55);
  }

  add_panel(scene, layout, run);
  return scene;
}

RunPictures::RunPictures(const sim::SimWorld& world, const sim::LocalizationRunner* runner, localization::MethodId method,
                         std::filesystem::path dir, const FilmOptions& film, bool first_detection)
    : world_(world),
      scenario_(world.scenario()),
      paths_(world.planned_paths()),
      runner_(runner),
      method_(method),
      dir_(std::move(dir)),
      film_(film),
      first_detection_pending_(first_detection),
      // Room in the panel for a line per robot beyond two and, with filters, two of network.
      layout_(PictureLayout::of(world.map().grid, 800, 320,
                                480 + kLine * (std::max<int>(0, static_cast<int>(world.scenario().robots.size()) - 2) + (runner ? 2 : 0)))),
      map_(map_image(world.map().grid, layout_.map_m)),
      truth_(scenario_.robots.size(), scenario_.steps_per_second),
      pose_(scenario_.robots.size()),
      scan_(scenario_.robots.size()),
      scan_pose_(scenario_.robots.size()),
      has_scan_(scenario_.robots.size(), false),
      has_truth_(scenario_.robots.size(), false),
      walker_s_m_(scenario_.world.walkers.size(), 0.0) {
  paths_.resize(scenario_.robots.size());
  if (film_.frames) {
    std::error_code error;
    std::filesystem::create_directories(dir_ / "frames", error);
    if (error) throw std::runtime_error((dir_ / "frames").string() + ": cannot create the folder: " + error.message());
  }
  if (film_.video) video_path_ = video_.open((dir_ / "run.mp4").string(), film_.fps * film_.speed, {layout_.width_px, layout_.height_px});
}

RunPictures::~RunPictures() = default;

void RunPictures::on_ground_truth(std::int64_t step, int robot, const Pose2& map_T_robot) {
  truth_.on_ground_truth(step, robot, map_T_robot);
  pose_[static_cast<std::size_t>(robot)] = map_T_robot;
  has_truth_[static_cast<std::size_t>(robot)] = true;
}

void RunPictures::on_scan(std::int64_t, int robot, const robots::Scan& scan) {
  const auto r = static_cast<std::size_t>(robot);
  if (!has_truth_[r] && runner_ != nullptr) pose_[r] = runner_->filter(robot).estimate().pose;
  scan_[r] = scan;
  scan_pose_[r] = pose_[r];  // the ground truth of a robot comes before its scan in a step
  has_scan_[r] = true;
}

void RunPictures::on_detection(std::int64_t step, const sim::Detection& d) {
  truth_.on_detection(step, d);
  const Pose2& observer = pose_[static_cast<std::size_t>(d.observer)];
  const double r = d.measurement.range_m, b = d.measurement.bearing_rad;
  detections_.push_back({sim::step_time_s(step, scenario_.steps_per_second), d.observer, d.target, observer.translation(),
                         observer.transform({r * std::cos(b), r * std::sin(b)})});
}

void RunPictures::on_step_end(std::int64_t step) {
  truth_.on_step_end(step);
  step_ = step;
  if (first_detection_pending_) {
    const bool sends = runner_ != nullptr && !method_.is_mcl();
    if (sends ? !runner_->exchanges().empty() : !detections_.empty()) {
      first_detection_pending_ = false;
      draw_still("first_detection.png", PictureKind::kFrame, sends ? "first exchange" : "first detection");
    }
  }
  if ((film_.frames || film_.video) && step >= next_frame_step_) {
    take_frame();
    // Frame n at the first step at or after n / fps seconds.
    next_frame_step_ = static_cast<std::int64_t>(std::ceil(frames_ * scenario_.steps_per_second / film_.fps - 1e-9));
  }
  // The walkers move as in the simulator, from the robots' true positions of this step.
  std::vector<Eigen::Vector2d> robots_m;
  for (const auto& pose : pose_) robots_m.push_back(pose.translation());
  world_.advance_walkers(walker_s_m_, robots_m);
}

void RunPictures::finish() {
  video_.close();
  if (first_detection_pending_) {
    first_detection_pending_ = false;
    draw_still("first_detection.png", PictureKind::kFrame, runner_ != nullptr && !method_.is_mcl() ? "no exchange" : "no detection");
  }
  draw_still("summary.png", PictureKind::kSummary, "summary");
}

double RunPictures::now_s() const { return sim::step_time_s(step_, scenario_.steps_per_second); }

RunView RunPictures::view(PictureKind kind, std::string title) {
  RunView v;
  v.kind = kind;
  v.scenario = scenario_.name;
  v.method = runner_ != nullptr ? method_.name() : std::string_view();
  v.title = std::move(title);
  v.t_s = now_s();
  v.unmapped = world_.unmapped_objects();
  v.removed = scenario_.world.removed;
  for (std::size_t w = 0; w < scenario_.world.walkers.size(); ++w) {
    const auto& walker = scenario_.world.walkers[w];
    v.walkers.push_back({world_.walker_routes()[w].at(walker_s_m_[w]), walker.radius_m, walker.path});
  }
  for (std::size_t i = 0; i < scenario_.robots.size(); ++i) {
    const auto& spec = scenario_.robots[i];
    const int r = static_cast<int>(i);
    RobotView robot;
    robot.name = spec.name;
    robot.map_T_robot = pose_[i];
    robot.body = &spec.body;
    robot.path_m = paths_[i];
    if (has_truth_[i]) robot.truth = truth_.trajectory(r);
    if (runner_ != nullptr) {
      robot.estimates = runner_->estimates(r);
      if (has_truth_[i]) robot.estimate = runner_->filter(r).estimate().pose;
      robot.particles = &runner_->filter(r).particles();
    }
    if (has_scan_[i]) {
      robot.scan = &scan_[i];
      robot.map_T_scan = scan_pose_[i];
    }
    if (spec.camera_enabled) robot.camera = &spec.camera;
    v.robots.push_back(robot);
  }
  v.detection_count = detections_.size();
  if (kind == PictureKind::kSummary) {
    v.detections = detections_;
  } else {
    // Each observer's detections of its latest camera frame with any, until its next camera frame.
    recent_.clear();
    for (std::size_t o = 0; o < scenario_.robots.size(); ++o) {
      const double period_s = 1.0 / scenario_.robots[o].camera.rate_hz;
      double latest = -1.0;
      for (auto it = detections_.rbegin(); it != detections_.rend() && latest < 0.0; ++it) {
        if (it->observer == static_cast<int>(o)) latest = it->t_s;
      }
      if (latest < 0.0 || v.t_s - latest >= period_s - 1e-9) continue;
      for (auto it = detections_.rbegin(); it != detections_.rend() && it->t_s >= latest; ++it) {
        if (it->observer == static_cast<int>(o)) recent_.push_back(*it);
      }
    }
    v.detections = recent_;
  }
  if (runner_ != nullptr) {
    const double bandwidth_bps = scenario_.channel.bandwidth_bps;
    for (const auto& e : runner_->exchanges()) {
      v.bytes += e.bytes;
      v.dropped += e.fate != sim::Fate::kDelivered;
      if (kind != PictureKind::kFrame) continue;
      v.queued += e.fate != sim::Fate::kStale && e.transmit_start_s > v.t_s;
      v.network_load_bps += sim::bits_on_link(e, bandwidth_bps, v.t_s - 1.0, v.t_s);
      // On its way from sending to delivery (or, when lost, to when it would have arrived),
      // shown at least kFlightS so that a fast link's messages are seen.
      if (e.fate == sim::Fate::kStale) continue;
      const double arrival = e.delivered_s.value_or(e.transmit_start_s);
      const double shown = std::max(arrival - e.sent_s, kFlightS);
      if (v.t_s < e.sent_s || v.t_s > e.sent_s + shown) continue;
      v.flights.push_back({pose_[static_cast<std::size_t>(e.sender)].translation(),
                           pose_[static_cast<std::size_t>(e.receiver)].translation(), std::clamp((v.t_s - e.sent_s) / shown, 0.0, 1.0),
                           e.fate == sim::Fate::kLost});
    }
    v.messages = runner_->exchanges().size();
    if (!runner_->exchanges().empty() && kind == PictureKind::kFrame) {
      const auto& last = runner_->exchanges().back();
      if (v.t_s - last.sent_s <= kMessageHoldS) {
        v.message = &last.message;
        v.message_sent_s = last.sent_s;
        v.message_bytes = last.bytes;
      }
    }
  }
  return v;
}

void RunPictures::draw_still(const std::string& file, PictureKind kind, std::string title) {
  if (!renderer_) renderer_.emplace();
  renderer_->render(build_scene(layout_, map_, view(kind, std::move(title))), image_);
  render::save_png((dir_ / file).string(), image_);
}

void RunPictures::take_frame() {
  if (!renderer_) renderer_.emplace();
  renderer_->render(build_scene(layout_, map_, view(PictureKind::kFrame, "")), image_);
  if (film_.frames) {
    char name[32];
    std::snprintf(name, sizeof name, "%06d.png", frames_);
    render::save_png((dir_ / "frames" / name).string(), image_);
  }
  if (film_.video) video_.write(image_);
  ++frames_;
}

}  // namespace cmcl::viz
