#include "cmcl/render/renderer.hpp"

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <thread>
#include <vector>

namespace cmcl::render {
namespace {

// 10 m x 10 m on 100 x 100 pixels: 0.1 m per pixel, pixel (col, row) centred at
// x = 0.1 col + 0.05, y = 10 - 0.1 row - 0.05.
Scene square_scene() {
  Scene s;
  s.view_m = {0, 0, 10, 10};
  s.width_px = 100;
  s.height_px = 100;
  s.background = rgba8(10, 20, 30);
  return s;
}

cv::Vec3b bgr(Color c) {
  return {static_cast<uchar>(std::lround(255 * c.b)), static_cast<uchar>(std::lround(255 * c.g)),
          static_cast<uchar>(std::lround(255 * c.r))};
}

OffscreenRenderer& renderer() {
  static OffscreenRenderer r;
  return r;
}

TEST(OffscreenRenderer, ClearsToTheBackgroundAndReturnsTopRowFirstBgr) {
  const Scene s = square_scene();
  const cv::Mat img = renderer().render(s);
  ASSERT_EQ(img.type(), CV_8UC3);
  ASSERT_EQ(img.rows, 100);
  ASSERT_EQ(img.cols, 100);
  EXPECT_EQ(img.at<cv::Vec3b>(0, 0), cv::Vec3b(30, 20, 10));
  EXPECT_EQ(img.at<cv::Vec3b>(99, 99), cv::Vec3b(30, 20, 10));
  EXPECT_EQ(cv::countNonZero(img.reshape(1) != 0), 100 * 100 * 3);
}

TEST(OffscreenRenderer, YIsUp) {
  Scene s = square_scene();
  const Color c = rgba8(250, 0, 0);
  s.add(PointCloud{{{5.05, 9.95}, {0.05, 0.05}}, c, 1});
  const cv::Mat img = renderer().render(s);
  EXPECT_EQ(img.at<cv::Vec3b>(0, 50), bgr(c));  // high y: top row
  EXPECT_EQ(img.at<cv::Vec3b>(99, 0), bgr(c));  // low y: bottom row
  EXPECT_EQ(img.at<cv::Vec3b>(99, 50), bgr(s.background));
  EXPECT_EQ(img.at<cv::Vec3b>(0, 0), bgr(s.background));
}

TEST(OffscreenRenderer, MapCellsArePixelExactBlocks) {
  // 10 x 10 cells of 1 m: each cell covers 10 x 10 pixels. Cell (col 2, row 7), counted from the
  // bottom, is occupied: x in [2, 3), y in [7, 8), i.e. pixel columns 20..29 and rows 20..29.
  std::vector<std::uint8_t> cells(100, 254);
  cells[7 * 10 + 2] = 0;
  Scene s = square_scene();
  s.add(map_from_bottom_up(10, 10, cells, {0, 0, 10, 10}));
  const cv::Mat img = renderer().render(s);
  for (int row = 0; row < 100; ++row) {
    for (int col = 0; col < 100; ++col) {
      const bool occupied = col >= 20 && col < 30 && row >= 20 && row < 30;
      const uchar v = occupied ? 0 : 254;
      ASSERT_EQ(img.at<cv::Vec3b>(row, col), cv::Vec3b(v, v, v)) << "pixel col " << col << " row " << row;
    }
  }
}

TEST(OffscreenRenderer, ColourMapImagesKeepTheirColourAndTopDownImagesAreFlipped) {
  // A 2 x 2 BGR picture as read from disk: its top-left pixel is red, so the map's upper-left
  // quarter must be red.
  cv::Mat picture(2, 2, CV_8UC3, cv::Scalar(200, 200, 200));
  picture.at<cv::Vec3b>(0, 0) = {0, 0, 255};
  Scene s = square_scene();
  s.add(map_from_top_down(picture, {0, 0, 10, 10}));
  const cv::Mat img = renderer().render(s);
  EXPECT_EQ(img.at<cv::Vec3b>(10, 10), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(img.at<cv::Vec3b>(90, 10), cv::Vec3b(200, 200, 200));
  EXPECT_EQ(img.at<cv::Vec3b>(10, 90), cv::Vec3b(200, 200, 200));
}

TEST(OffscreenRenderer, MapImageCoversOnlyItsWorldRectangle) {
  std::vector<std::uint8_t> cells(4, 0);
  Scene s = square_scene();
  s.add(map_from_bottom_up(2, 2, cells, {2, 2, 4, 4}));  // pixels cols 20..39, rows 60..79
  const cv::Mat img = renderer().render(s);
  EXPECT_EQ(img.at<cv::Vec3b>(60, 20), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(img.at<cv::Vec3b>(79, 39), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(img.at<cv::Vec3b>(59, 20), bgr(s.background));
  EXPECT_EQ(img.at<cv::Vec3b>(80, 39), bgr(s.background));
  EXPECT_EQ(img.at<cv::Vec3b>(70, 40), bgr(s.background));
}

TEST(OffscreenRenderer, FilledPolygonAndAlphaBlending) {
  Scene s = square_scene();
  s.background = {1, 1, 1, 1};
  const Color robot = rgba8(0, 128, 255);
  // A rotated square footprint around (5, 5) and a half-transparent red one around (2, 8).
  s.add(Polygon{{{5, 4}, {6, 5}, {5, 6}, {4, 5}}, robot, std::nullopt, 1});
  s.add(Polygon{{{1.5, 7.5}, {2.5, 7.5}, {2.5, 8.5}, {1.5, 8.5}}, Color{1, 0, 0, 0.5f}, std::nullopt, 1});
  const cv::Mat img = renderer().render(s);
  const PixelMapping map(s);
  EXPECT_EQ(img.at<cv::Vec3b>(map.pixel_of({5.0, 5.0})), bgr(robot));
  EXPECT_EQ(img.at<cv::Vec3b>(map.pixel_of({5.7, 5.7})), cv::Vec3b(255, 255, 255));  // outside the diamond
  const cv::Vec3b blended = img.at<cv::Vec3b>(map.pixel_of({2.0, 8.0}));
  EXPECT_EQ(blended[2], 255);
  EXPECT_NEAR(blended[1], 127.5, 1.0);
  EXPECT_NEAR(blended[0], 127.5, 1.0);
}

TEST(OffscreenRenderer, OutlineOnlyLeavesTheInsideEmpty) {
  Scene s = square_scene();
  const Color edge = rgba8(255, 255, 0);
  s.add(Polygon{{{2.0, 2.0}, {8.0, 2.0}, {8.0, 8.0}, {2.0, 8.0}}, std::nullopt, edge, 1});
  const cv::Mat img = renderer().render(s);
  EXPECT_EQ(img.at<cv::Vec3b>(50, 50), bgr(s.background));
  // The left edge x = 2 lies on a pixel boundary: the line covers column 19 or 20.
  const cv::Vec3b left_a = img.at<cv::Vec3b>(50, 19), left_b = img.at<cv::Vec3b>(50, 20);
  EXPECT_TRUE(left_a == bgr(edge) || left_b == bgr(edge));
}

TEST(OffscreenRenderer, ParticlesLandOnTheirPixels) {
  Scene s = square_scene();
  const Color a = rgba8(255, 0, 0), b = rgba8(0, 0, 255);
  PointCloud cloud_a{{}, a, 1};
  PointCloud cloud_b{{}, b, 1};
  // Every pixel centre of column 10 (cloud A) and of row 30 from the top (cloud B, drawn later).
  for (int i = 0; i < 100; ++i) {
    cloud_a.points_m.push_back({1.05, 0.1 * i + 0.05});
    cloud_b.points_m.push_back({0.1 * i + 0.05, 10 - 3.05});
  }
  s.add(cloud_a).add(cloud_b);
  const cv::Mat img = renderer().render(s);
  for (int i = 0; i < 100; ++i) {
    ASSERT_EQ(img.at<cv::Vec3b>(30, i), bgr(b)) << i;
    if (i == 30) continue;
    ASSERT_EQ(img.at<cv::Vec3b>(i, 10), bgr(a)) << i;
    ASSERT_EQ(img.at<cv::Vec3b>(i, 11), bgr(s.background)) << i;
  }
  // 100 + 100 pixels, one shared.
  cv::Mat mask = cv::Mat::zeros(100, 100, CV_8U);
  for (int r = 0; r < 100; ++r) {
    for (int c = 0; c < 100; ++c) mask.at<uchar>(r, c) = img.at<cv::Vec3b>(r, c) != bgr(s.background);
  }
  EXPECT_EQ(cv::countNonZero(mask), 199);
}

TEST(OffscreenRenderer, PointSizeIsInPixels) {
  Scene s = square_scene();
  s.add(PointCloud{{{5.0, 5.0}}, rgba8(255, 255, 255), 4});  // on a pixel corner: a 4 x 4 square
  const cv::Mat img = renderer().render(s);
  cv::Mat grey;
  cv::extractChannel(img, grey, 0);
  EXPECT_EQ(cv::countNonZero(grey == 255), 16);
  EXPECT_EQ(img.at<cv::Vec3b>(48, 48), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(img.at<cv::Vec3b>(51, 51), cv::Vec3b(255, 255, 255));
}

TEST(OffscreenRenderer, MarkersAreSizedInPixels) {
  Scene s = square_scene();
  const Color c = rgba8(0, 255, 0), x = rgba8(255, 0, 255), q = rgba8(255, 255, 255);
  s.add(Markers{{{3.05, 3.05}}, MarkerShape::kCircle, c, 9, true, 1});
  s.add(Markers{{{7.05, 7.05}}, MarkerShape::kCross, x, 9, true, 1});
  s.add(Markers{{{7.05, 3.05}}, MarkerShape::kSquare, q, 6, true, 1});
  const cv::Mat img = renderer().render(s);
  const PixelMapping map(s);
  const cv::Point circle = map.pixel_of({3.05, 3.05});
  EXPECT_EQ(img.at<cv::Vec3b>(circle), bgr(c));
  EXPECT_EQ(img.at<cv::Vec3b>(circle + cv::Point(3, 0)), bgr(c));  // inside the 4.5 px radius
  EXPECT_EQ(img.at<cv::Vec3b>(circle + cv::Point(6, 0)), bgr(s.background));
  EXPECT_EQ(img.at<cv::Vec3b>(circle + cv::Point(4, 4)), bgr(s.background));  // outside the disc
  const cv::Point cross = map.pixel_of({7.05, 7.05});
  EXPECT_EQ(img.at<cv::Vec3b>(cross), bgr(x));
  EXPECT_EQ(img.at<cv::Vec3b>(cross + cv::Point(3, 0)), bgr(s.background));  // an "x", not a "+"
  cv::Mat white;
  cv::inRange(img, cv::Scalar(255, 255, 255), cv::Scalar(255, 255, 255), white);
  EXPECT_EQ(cv::countNonZero(white), 36);  // the 6 x 6 square
}

TEST(OffscreenRenderer, EllipseMatchesTheMahalanobisOracle) {
  Scene s = square_scene();
  const Color fill = rgba8(255, 255, 255);
  const Ellipse e{{5.0, 5.0}, 2.0, 0.9, 1.0, 2.0, fill, std::nullopt, 1};
  s.add(e);
  const cv::Mat img = renderer().render(s);
  const PixelMapping map(s);
  const double det = e.cov_xx_m2 * e.cov_yy_m2 - e.cov_xy_m2 * e.cov_xy_m2;
  int checked = 0;
  for (int row = 0; row < 100; ++row) {
    for (int col = 0; col < 100; ++col) {
      const Vec2 p = map.center_of({col, row});
      const double dx = p.x - 5.0, dy = p.y - 5.0;
      const double d = std::sqrt((e.cov_yy_m2 * dx * dx - 2 * e.cov_xy_m2 * dx * dy + e.cov_xx_m2 * dy * dy) / det);
      if (std::abs(d - e.n_sigma) < 0.05 * e.n_sigma) continue;  // the polygon's edge zone
      ++checked;
      ASSERT_EQ(img.at<cv::Vec3b>(row, col) == bgr(fill), d < e.n_sigma) << "col " << col << " row " << row;
    }
  }
  EXPECT_GT(checked, 9000);
}

TEST(OffscreenRenderer, WedgePointsAlongItsHeading) {
  Scene s = square_scene();
  const Color fov = rgba8(255, 255, 0);
  s.add(Wedge{{5.0, 5.0}, std::numbers::pi / 2, 0.3, 3.0, fov, std::nullopt, 1});
  const cv::Mat img = renderer().render(s);
  const PixelMapping map(s);
  EXPECT_EQ(img.at<cv::Vec3b>(map.pixel_of({5.02, 7.0})), bgr(fov));
  EXPECT_EQ(img.at<cv::Vec3b>(map.pixel_of({5.02, 8.2})), bgr(s.background));  // beyond the radius
  EXPECT_EQ(img.at<cv::Vec3b>(map.pixel_of({5.02, 3.0})), bgr(s.background));  // behind
  EXPECT_EQ(img.at<cv::Vec3b>(map.pixel_of({7.0, 5.02})), bgr(s.background));  // outside the angle
}

TEST(OffscreenRenderer, SegmentsBoxesAndPolylines) {
  Scene s = square_scene();
  const Color ray = rgba8(255, 0, 0), leaf = rgba8(0, 255, 0), path = rgba8(0, 0, 255);
  s.add(Segments{{{{1.0, 5.05}, {9.0, 5.05}}}, ray, 1});
  s.add(Boxes{{{1.0, 1.0, 2.0, 2.0}, {8.0, 8.0, 9.0, 9.0}}, leaf, std::nullopt, 1});
  s.add(Polyline{{{0.5, 0.55}, {9.55, 0.55}, {9.55, 9.5}}, path, 1, false});
  const cv::Mat img = renderer().render(s);
  const PixelMapping map(s);
  EXPECT_EQ(img.at<cv::Vec3b>(map.pixel_of({5.0, 5.05})), bgr(ray));
  EXPECT_EQ(img.at<cv::Vec3b>(map.pixel_of({5.0, 5.25})), bgr(s.background));
  EXPECT_EQ(img.at<cv::Vec3b>(map.pixel_of({1.5, 1.5})), bgr(leaf));
  EXPECT_EQ(img.at<cv::Vec3b>(map.pixel_of({8.5, 8.5})), bgr(leaf));
  EXPECT_EQ(img.at<cv::Vec3b>(map.pixel_of({5.0, 5.5})), bgr(s.background));
  EXPECT_EQ(img.at<cv::Vec3b>(map.pixel_of({5.0, 0.55})), bgr(path));
  EXPECT_EQ(img.at<cv::Vec3b>(map.pixel_of({9.55, 5.0})), bgr(path));
}

TEST(OffscreenRenderer, LayersAreDrawnInTheOrderAdded) {
  const Polygon red{{{3, 3}, {7, 3}, {7, 7}, {3, 7}}, rgba8(255, 0, 0), std::nullopt, 1};
  const Polygon blue{{{4, 4}, {8, 4}, {8, 8}, {4, 8}}, rgba8(0, 0, 255), std::nullopt, 1};
  Scene first = square_scene(), second = square_scene();
  first.add(red).add(blue);
  second.add(blue).add(red);
  const PixelMapping map(first);
  EXPECT_EQ(renderer().render(first).at<cv::Vec3b>(map.pixel_of({5, 5})), bgr(blue.fill.value()));
  EXPECT_EQ(renderer().render(second).at<cv::Vec3b>(map.pixel_of({5, 5})), bgr(red.fill.value()));
}

TEST(OffscreenRenderer, HudTextIsAnchoredAtItsTopLeftCorner) {
  Scene s = square_scene();
  s.width_px = 200;
  s.view_m = {0, 0, 20, 10};
  s.text("t = 12.3 s", 10, 20, {1, 1, 1, 1});
  const cv::Mat img = renderer().render(s);
  cv::Mat lit;
  cv::inRange(img, cv::Scalar(31, 21, 11), cv::Scalar(255, 255, 255), lit);
  const cv::Rect box = cv::boundingRect(lit);
  EXPECT_NEAR(box.y, 20, 1);
  EXPECT_NEAR(box.x, 10, 2);
  EXPECT_GT(box.width, 40);
  EXPECT_LT(box.y + box.height, 40);
}

TEST(OffscreenRenderer, SameSceneGivesTheSameBytes) {
  Scene s = square_scene();
  s.width_px = 320;
  s.height_px = 240;
  s.smooth_lines = true;
  std::vector<std::uint8_t> cells(64 * 48);
  for (std::size_t i = 0; i < cells.size(); ++i) cells[i] = static_cast<std::uint8_t>((i * 37) % 256);
  s.add(map_from_bottom_up(64, 48, cells, {0, 0, 10, 7.5}));
  PointCloud cloud{{}, {1, 0, 0, 0.3f}, 2};
  Segments rays{{}, {0, 1, 0, 0.5f}, 1};
  for (int i = 0; i < 5000; ++i) {
    const double t = 0.001 * i;
    cloud.points_m.push_back({5 + 3 * std::cos(7 * t) * std::sin(3 * t), 4 + 2 * std::sin(11 * t)});
    if (i % 10 == 0) rays.segments.push_back({{5, 4}, {5 + 4 * std::cos(t * 10), 4 + 4 * std::sin(t * 10)}});
  }
  s.add(cloud).add(rays);
  s.add(Wedge{{5, 4}, 0.3, 0.6, 3, Color{0, 0, 1, 0.2f}, Color{0, 0, 1, 1}, 2});
  s.add(Ellipse{{3, 3}, 1.0, 0.3, 0.5, 2, std::nullopt, Color{0, 0, 0, 1}, 2});
  s.text("frame 1", 4, 4);
  OffscreenRenderer other;
  const cv::Mat a = renderer().render(s);
  const cv::Mat b = renderer().render(s);
  const cv::Mat c = other.render(s);
  ASSERT_EQ(a.total() * a.elemSize(), b.total() * b.elemSize());
  EXPECT_EQ(std::memcmp(a.data, b.data, a.total() * a.elemSize()), 0);
  EXPECT_EQ(std::memcmp(a.data, c.data, a.total() * a.elemSize()), 0);
}

TEST(OffscreenRenderer, RenderersOnSeveralThreadsAgree) {
  Scene s = square_scene();
  PointCloud cloud{{}, {1, 1, 0, 0.4f}, 2};
  for (int i = 0; i < 3000; ++i) cloud.points_m.push_back({5 + 4 * std::sin(0.37 * i), 5 + 4 * std::cos(0.91 * i)});
  s.add(cloud).add(Wedge{{5, 5}, 1.0, 0.4, 4, Color{0, 1, 1, 0.3f}, std::nullopt, 1});
  const cv::Mat reference = renderer().render(s);
  std::vector<cv::Mat> images(2);
  std::vector<std::thread> threads;
  for (auto& image : images) {
    threads.emplace_back([&s, &image] {
      OffscreenRenderer own;
      for (int k = 0; k < 5; ++k) image = own.render(s);
    });
  }
  for (auto& t : threads) t.join();
  for (const auto& image : images) EXPECT_EQ(cv::norm(image, reference, cv::NORM_INF), 0);
}

TEST(OffscreenRenderer, ResizesBetweenFrames) {
  Scene s = square_scene();
  EXPECT_EQ(renderer().render(s).size(), cv::Size(100, 100));
  s.width_px = 64;
  s.height_px = 32;
  EXPECT_EQ(renderer().render(s).size(), cv::Size(64, 32));
}

TEST(OffscreenRenderer, RejectsBadInput) {
  Scene s = square_scene();
  s.width_px = 0;
  EXPECT_THROW(renderer().render(s), std::invalid_argument);
  s = square_scene();
  s.add(MapImage{cv::Mat(2, 2, CV_32F, cv::Scalar(0)), {0, 0, 1, 1}});
  EXPECT_THROW(renderer().render(s), std::invalid_argument);
  EXPECT_THROW(map_from_bottom_up(3, 3, std::vector<std::uint8_t>(8), {0, 0, 1, 1}), std::invalid_argument);
}

TEST(PixelMapping, KeepsMetresSquareByWideningTheView) {
  Scene s = square_scene();
  s.view_m = {0, 0, 20, 10};  // twice as wide as the square image
  const PixelMapping map(s);
  EXPECT_DOUBLE_EQ(map.m_per_px(), 0.2);
  EXPECT_DOUBLE_EQ(map.shown_m.ymin, -5);
  EXPECT_DOUBLE_EQ(map.shown_m.ymax, 15);
  EXPECT_EQ(map.pixel_of({0.1, 14.9}), cv::Point(0, 0));
  EXPECT_EQ(map.pixel_of({19.9, -4.9}), cv::Point(99, 99));
  EXPECT_EQ(height_for_width(s.view_m, 800), 400);
  // The renderer uses the same mapping: a point lands where pixel_of says.
  s.add(PointCloud{{{13.3, 2.7}}, rgba8(255, 255, 255), 1});
  const cv::Mat img = renderer().render(s);
  EXPECT_EQ(img.at<cv::Vec3b>(map.pixel_of({13.3, 2.7})), cv::Vec3b(255, 255, 255));
}

TEST(OffscreenRenderer, ReportsItsGlRenderer) { EXPECT_FALSE(renderer().gl_renderer().empty()); }

}  // namespace
}  // namespace cmcl::render
