// PixelMapping on world points far outside the view: huge, infinite and NaN coordinates give a
// pixel far outside the image, with no integer overflow (fuzz/README.md, sanitizers).

#include "cmcl/render/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace cmcl::render {
namespace {

PixelMapping hundred_pixels() {
  Scene s;
  s.view_m = {0, 0, 10, 10};
  s.width_px = 100;
  s.height_px = 100;
  return PixelMapping(s);
}

/// Far outside the image, with room for a label's offset before the int range ends.
bool far_outside(int v) { return (v < -1000 || v > 1100) && std::abs(v) < (1 << 24); }

TEST(PixelMapping, PointsFarOutsideTheViewGiveFarOutsidePixels) {
  const PixelMapping map = hundred_pixels();
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double max = std::numeric_limits<double>::max();
  for (const double v : {1e300, -1e300, 3e9, -3e9, inf, -inf, nan, max, -max}) {
    const cv::Point x = map.pixel_of({v, 5.0});
    EXPECT_TRUE(far_outside(x.x)) << v << ": column " << x.x;
    EXPECT_EQ(x.y, 49) << v;
    const cv::Point y = map.pixel_of({5.0, v});
    EXPECT_EQ(y.x, 50) << v;
    EXPECT_TRUE(far_outside(y.y)) << v << ": row " << y.y;
  }
  // Up is up: a huge y is far above the image (row < 0), a huge negative y or NaN far below.
  EXPECT_LT(map.pixel_of({5.0, 1e300}).y, 0);
  EXPECT_GT(map.pixel_of({5.0, -1e300}).y, 100);
  EXPECT_GT(map.pixel_of({5.0, nan}).y, 100);
  EXPECT_LT(map.pixel_of({nan, 5.0}).x, 0);
  // Points near the view are unchanged by the clamp.
  EXPECT_EQ(map.pixel_of({0.05, 9.95}), cv::Point(0, 0));
  EXPECT_EQ(map.pixel_of({-100.05, -100.05}), cv::Point(-1001, 1100));
}

TEST(PixelMapping, CentresOfPixelsAtTheEndsOfTheIntRange) {
  const PixelMapping map = hundred_pixels();
  const int lo = std::numeric_limits<int>::min(), hi = std::numeric_limits<int>::max();
  for (const cv::Point p : {cv::Point(lo, lo), cv::Point(hi, hi), cv::Point(lo, hi), cv::Point(hi, lo)}) {
    const Vec2 c = map.center_of(p);
    EXPECT_TRUE(std::isfinite(c.x) && std::isfinite(c.y));
    EXPECT_NEAR(c.x, (p.x + 0.5) * 0.1, 1.0);
    EXPECT_NEAR(c.y, (99.0 - p.y + 0.5) * 0.1, 1.0);
  }
  EXPECT_EQ(map.pixel_of(map.center_of({17, 83})), cv::Point(17, 83));
}

}  // namespace
}  // namespace cmcl::render
