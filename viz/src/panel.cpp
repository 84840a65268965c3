#include "panel.hpp"
#include "style.hpp"

#include <cmath>
#include <cstdio>

namespace cmcl::viz {
namespace {

using namespace style;

/// Where the panel puts things: px right of the map's edge (x) and down from the top (y).
struct PanelGeometry {
  int left = 16;  ///< the panel's text starts this far right of the map
  int top = 14;
  int title_gap = 4;                     ///< below the title
  int header_gap = 8;                    ///< below the time and method
  int table_gap = 6;                     ///< below the robot table
  int legend_gap = 14;                   ///< above the legend
  int robot_swatch = 6;                  ///< centre of a robot's colour square in its row: right of `left`, below the row's top
  int table_columns[3] = {22, 92, 182};  ///< name, position error (or x, y), heading error
  int legend_picture = 4;                ///< left end of a legend entry's picture, from `left`
  int legend_text = 44;                  ///< a legend entry's text, from `left`
  int picture_width = 32;                ///< of a legend entry's picture
  int picture_middle = 6;                ///< the picture's middle line, below the entry's top
};
constexpr PanelGeometry kPanel;

std::string printed(const char* pattern, double a) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, pattern, a);
  return buffer;
}

/// Writes the panel top down: HUD text lines at `y`, legend pictures in the panel's world rectangle.
struct PanelWriter {
  render::Scene& scene;
  const PictureLayout& layout;
  const RunView& run;
  const bool frame = run.kind == PictureKind::kFrame;
  const bool filters = !run.method.empty();
  const int x0 = layout.map_width_px + kPanel.left;
  int y = kPanel.top;

  void line(const std::string& text, Color color = kText, double scale = 0.5, int thickness = 1) {
    scene.hud.push_back({text, x0, y, color, scale, thickness});
    y += kLine;
  }

  /// Title, time and method, then per robot: colour, name, and the errors of its estimate (or
  /// its position without filters).
  void robots() {
    line(run.title.empty() ? std::string(run.scenario) : run.title, kText, 0.65, 2);
    y += kPanel.title_gap;
    line(printed("t = %.1f s", run.t_s));
    if (filters) line("method: " + std::string(run.method));
    y += kPanel.header_gap;
    const int c1 = x0 + kPanel.table_columns[0], c2 = x0 + kPanel.table_columns[1], c3 = x0 + kPanel.table_columns[2];
    scene.hud.push_back({"robot", c1, y, kGreyText, 0.45, 1});
    if (filters) {
      scene.hud.push_back({"pos. error", c2, y, kGreyText, 0.45, 1});
      scene.hud.push_back({"heading err.", c3, y, kGreyText, 0.45, 1});
    } else {
      scene.hud.push_back({"x, y (m)", c2, y, kGreyText, 0.45, 1});
    }
    y += kLine;
    for (std::size_t i = 0; i < run.robots.size(); ++i) {
      const RobotView& r = run.robots[i];
      const int swatch = x0 + kPanel.robot_swatch;
      scene.add(
          render::Markers{{layout.at_px(swatch, y + kPanel.robot_swatch)}, render::MarkerShape::kSquare, robot_color(i), 12, true, 1});
      scene.hud.push_back({std::string(r.name), c1, y, kText, 0.5, 1});
      if (r.estimate) {
        const double position = std::hypot(r.estimate->x - r.map_T_robot.x, r.estimate->y - r.map_T_robot.y);
        const double heading = std::abs(wrap_angle(r.estimate->theta - r.map_T_robot.theta));
        scene.hud.push_back({printed("%.2f m", position), c2, y, kText, 0.5, 1});
        scene.hud.push_back({printed("%.3f rad", heading), c3, y, kText, 0.5, 1});
      } else {
        scene.hud.push_back({printed("%.2f, ", r.map_T_robot.x) + printed("%.2f", r.map_T_robot.y), c2, y, kText, 0.5, 1});
      }
      y += kLine;
    }
    y += kPanel.table_gap;
  }

  /// Messages and bytes sent, the network (frames), the last message; or the detections.
  void traffic() {
    if (!filters) {
      line((frame ? "detections so far: " : "detections: ") + std::to_string(run.detection_count));
      return;
    }
    line("sent: " + std::to_string(run.messages) + (run.messages == 1 ? " message, " : " messages, ") + std::to_string(run.bytes) +
         " bytes");
    if (frame) {
      line("network: " + printed("%.1f kbit/s", run.network_load_bps / 1000.0) + " last second");
      line("  " + std::to_string(run.queued) + " queued, " + std::to_string(run.dropped) + " dropped so far");
    }
    if (run.message) {
      const auto& m = *run.message;
      line("last: " + std::string(run.robots[m.sender].name) + " -> " + std::string(run.robots[m.receiver].name) +
               printed(" at %.1f s", run.message_sent_s),
           kMessage);
      line("  " + std::to_string(m.size()) + " " + std::string(m.method().info()->element) + ", " + std::to_string(run.message_bytes) +
               " bytes",
           kMessage);
    }
  }

  /// The legend: one entry per kind of thing the picture shows, its picture drawn as the map draws it.
  void legend() {
    y += kPanel.legend_gap;
    line("legend", kGreyText, 0.45);
    const int sx = x0 + kPanel.legend_picture, w = kPanel.picture_width;
    const Color c = robot_color(0);
    const auto entry = [&](const std::string& text) {
      scene.hud.push_back({text, x0 + kPanel.legend_text, y, kText, 0.45, 1});
      y += kLine;
    };
    // A point of the picture's middle line, `dx` px from its left end; `at` any point of it.
    const auto mid = [&](int dx) { return layout.at_px(sx + dx, y + kPanel.picture_middle); };
    const auto at = [&](int dx, int dy) { return layout.at_px(sx + dx, y + dy); };
    scene.add(render::Polygon{{mid(4), mid(28), at(28, 14), at(4, 14)}, c, kBlack, 1});
    entry(frame ? "robot, true pose" : "robot, final pose");
    scene.add(render::Polyline{{mid(0), mid(w)}, c, 2});
    entry("ground truth");
    if (filters) {
      scene.add(render::Segments{{{mid(0), mid(9)}, {mid(14), mid(23)}}, c, 2});
      entry("estimate");
      render::PointCloud cloud{{}, render::with_alpha(c, 0.6f), 2};
      for (int k = 0; k < 24; ++k) cloud.points_m.push_back(at(2 + (k * 7) % 30, 2 + (k * 5) % 9));
      scene.add(std::move(cloud));
      entry(frame ? "particles (faint: low weight)" : "final particles");
    }
    if (frame) {
      scene.add(render::Polyline{{mid(0), mid(w)}, render::with_alpha(c, 0.5f), 1});
      entry("planned path");
      scene.add(render::Segments{{{mid(0), at(w, 0)}, {mid(0), mid(w)}, {mid(0), at(w, 12)}}, render::with_alpha(c, 0.35f), 1});
      entry("LiDAR beams (1 in 8)");
      scene.add(render::Wedge{mid(0), 0.0, 0.45, w * layout.m_per_px, render::with_alpha(c, 0.12f), render::with_alpha(c, 0.5f), 1});
      entry("camera field of view");
    }
    scene.add(render::Segments{{{mid(0), mid(26)}}, render::with_alpha(kDetection, frame ? 0.9f : 0.35f), frame ? 2.0f : 1.0f});
    scene.add(render::Markers{{mid(28)}, render::MarkerShape::kCross, kDetection, 9, true, 2});
    entry(frame ? "detection (observer to target)" : "detections (seen positions)");
    // A small square in the picture column.
    const auto swatch = [&](Color fill, Color outline, float outline_px) {
      scene.add(render::Polygon{{at(8, 12), at(24, 12), at(24, 2), at(8, 2)}, fill, outline, outline_px});
    };
    if (!run.unmapped.empty()) {
      swatch(kUnmappedColor, darker(kUnmappedColor), 1);
      entry("object not in the map");
    }
    if (!run.removed.empty()) {
      swatch(kRemovedFill, kRemovedOutline, 2);
      entry("part of the map not built");
    }
    if (!run.walkers.empty()) {
      if (frame) {
        scene.add(render::Markers{{mid(16)}, render::MarkerShape::kCircle, kWalkerColor, 11, true, 1});
      } else {
        scene.add(render::Polyline{{mid(0), mid(w)}, render::with_alpha(kWalkerColor, 0.6f), 1});
      }
      entry(frame ? "person walking (not in the map)" : "walkers' loops");
    }
    if (filters && frame) {
      scene.add(render::Markers{{mid(16)}, render::MarkerShape::kCircle, kMessage, 8, true, 1});
      scene.add(render::Markers{{mid(16)}, render::MarkerShape::kCircle, darker(kMessage, 0.5f), 9, false, 1});
      entry("last message sent (shown " + std::to_string(static_cast<int>(kMessageHoldS)) + " s)");
      scene.add(render::Polyline{{mid(0), mid(w)}, render::with_alpha(kMessage, 0.8f), 2});
      scene.add(render::Markers{{mid(20)}, render::MarkerShape::kCircle, render::with_alpha(kMessage, 0.8f), 9, true, 2});
      entry("message on its way");
    }
  }
};

}  // namespace

void add_panel(render::Scene& scene, const PictureLayout& layout, const RunView& run) {
  PanelWriter panel{scene, layout, run};
  panel.robots();
  panel.traffic();
  panel.legend();
}

}  // namespace cmcl::viz
