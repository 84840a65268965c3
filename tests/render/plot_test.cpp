#include "cmcl/render/plot.hpp"

#include <opencv2/core.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace cmcl::render {
namespace {

int pixels_of(const cv::Mat& img, const cv::Scalar& bgr) {
  cv::Mat mask;
  cv::inRange(img, bgr, bgr, mask);
  return cv::countNonZero(mask);
}

BarChart one_bar(double value) {
  BarChart c;
  c.title = "Success rate";
  c.x_label = "environment";
  c.y_label = "success";
  c.groups = {"env1"};
  c.series = {"naive"};
  c.values = {{value}};
  c.value_labels = false;
  return c;
}

TEST(BarChart, HasTheRequestedSizeAndBarsProportionalToTheirValues) {
  const cv::Size size(640, 400);
  const cv::Mat full = bar_chart(one_bar(1.0), size);
  const cv::Mat half = bar_chart(one_bar(0.5), size);
  const cv::Mat none = bar_chart(one_bar(std::numeric_limits<double>::quiet_NaN()), size);
  ASSERT_EQ(full.size(), size);
  ASSERT_EQ(full.type(), CV_8UC3);
  const int legend = pixels_of(none, series_color(0));  // the legend swatch alone
  EXPECT_GT(legend, 0);
  const double full_bar = pixels_of(full, series_color(0)) - legend;
  const double half_bar = pixels_of(half, series_color(0)) - legend;
  EXPECT_GT(full_bar, 0.2 * size.area());  // one bar filling most of the plot height
  EXPECT_NEAR(half_bar / full_bar, 0.5, 0.02);
}

TEST(BarChart, DrawsEveryGroupAndSeries) {
  BarChart c;
  c.groups = {"env1", "env2", "env3"};
  c.series = {"mcl", "naive", "thinning", "fox", "prorok", "kmeans", "compresspp"};
  for (std::size_t s = 0; s < c.series.size(); ++s) {
    const double v = 0.1 * static_cast<double>(s);
    c.values.push_back({0.3 + v, 0.5, 0.9 - v});
  }
  const cv::Mat img = bar_chart(c, {900, 500});
  ASSERT_EQ(img.size(), cv::Size(900, 500));
  for (std::size_t s = 0; s < c.series.size(); ++s) {
    EXPECT_GT(pixels_of(img, series_color(s)), 3 * 200) << c.series[s];
  }
  EXPECT_EQ(cv::norm(img, bar_chart(c, {900, 500}), cv::NORM_INF), 0);  // deterministic
}

TEST(BarChart, RejectsValuesThatDoNotMatchTheLabels) {
  BarChart c = one_bar(0.5);
  c.values = {{0.5, 0.6}};
  EXPECT_THROW(bar_chart(c, {640, 400}), std::invalid_argument);
  c = one_bar(0.5);
  c.y_max = 0;
  EXPECT_THROW(bar_chart(c, {640, 400}), std::invalid_argument);
  EXPECT_THROW(bar_chart(one_bar(0.5), {100, 100}), std::invalid_argument);
}

TEST(LineChart, DrawsEachSeriesInItsColour) {
  LineChart c;
  c.title = "Error over time";
  c.x_label = "t [s]";
  c.y_label = "error [m]";
  for (int s = 0; s < 3; ++s) {
    LineSeries line{"method " + std::to_string(s), {}, {}, {}, {}};
    for (int i = 0; i <= 50; ++i) {
      line.x.push_back(0.5 * i);
      line.y.push_back((s + 1) * std::exp(-0.1 * i));
    }
    c.series.push_back(line);
  }
  const cv::Mat img = line_chart(c, {640, 400});
  ASSERT_EQ(img.size(), cv::Size(640, 400));
  for (int s = 0; s < 3; ++s) EXPECT_GT(pixels_of(img, series_color(s)), 400) << s;
  EXPECT_EQ(cv::norm(img, line_chart(c, {640, 400}), cv::NORM_INF), 0);
  c.series[0].y.pop_back();
  EXPECT_THROW(line_chart(c, {640, 400}), std::invalid_argument);
}

// A point with its error bar in the top right corner of fixed ranges and one in the middle: both
// drawn whole.
TEST(LineChart, PointsAndErrorBarsAtTheRangesEndsAreNotCut) {
  const auto drawn = [](double x, double y) {
    LineChart c;
    c.y_range = std::pair{0.0, 1.0};
    c.x_range = std::pair{0.0, 2.0};
    c.series.push_back({"m", {x}, {y}, {y - 0.05}, {y}});
    return pixels_of(line_chart(c, {400, 300}), series_color(0));
  };
  EXPECT_GT(drawn(1.0, 0.5), 10);
  EXPECT_NEAR(drawn(2.0, 1.0), drawn(1.0, 0.5), 0.1 * drawn(1.0, 0.5));  // anti-aliased edges fall on other pixels
}

// Series drawn over each other stay apart: each has its own dash pattern and marker.
TEST(LineChart, CoincidingSeriesDifferInDashesAndMarkers) {
  LineChart c;
  c.x_range = std::pair{0.0, 10.0};
  c.y_range = std::pair{0.0, 1.0};
  for (int s = 0; s < 2; ++s) c.series.push_back({"m" + std::to_string(s), {0, 5, 10}, {0.5, 0.5, 0.5}, {}, {}});
  c.series[1].name = "m1";
  LineChart solid_only = c;
  solid_only.series.resize(1);
  // The second series, dashed, leaves gaps through which the first shows.
  EXPECT_GT(pixels_of(line_chart(c, {400, 300}), series_color(0)), 20);
  const cv::Mat one = line_chart(solid_only, {400, 300});
  const cv::Mat both = line_chart(c, {400, 300});
  EXPECT_GT(pixels_of(both, series_color(1)), 20);
  EXPECT_LT(pixels_of(both, series_color(0)), pixels_of(one, series_color(0)));
}

TEST(LineChart, LogAxisErrorBarsAndMarks) {
  LineChart log;
  log.x_log = true;
  log.x_range = std::pair{100.0, 10000.0};
  log.y_range = std::pair{0.0, 1.0};
  log.series.push_back({"a", {100, 1000, 10000}, {0.2, 0.5, 0.8}, {0.1, 0.4, 0.7}, {0.3, 0.6, 0.9}});
  log.marks.push_back({500, 0.9, 1});
  log.marks_label = "published";
  const cv::Mat img = line_chart(log, {640, 400});
  EXPECT_GT(pixels_of(img, series_color(0)), 300);
  EXPECT_GT(pixels_of(img, series_color(1)), 20);  // the hollow circle of the mark
  // A log axis draws x where a linear one draws log10(x): the line and its bars cover the same pixels.
  LineChart linear = log;
  linear.x_log = false;
  linear.x_range = std::pair{2.0, 4.0};
  linear.series[0].x = {2, 3, 4};
  linear.marks.clear();
  cv::Mat a, b;
  cv::inRange(img, series_color(0), series_color(0), a);
  cv::inRange(line_chart(linear, {640, 400}), series_color(0), series_color(0), b);
  EXPECT_EQ(cv::countNonZero(a != b), 0);
  log.series[0].y_lo.pop_back();
  EXPECT_THROW(line_chart(log, {640, 400}), std::invalid_argument);
  log.series[0].y_lo.push_back(0.7);
  log.x_range = std::pair{0.0, 10.0};  // a log axis cannot reach 0
  EXPECT_THROW(line_chart(log, {640, 400}), std::invalid_argument);
}

TEST(LineChart, OneValueOnALogAxisGetsTheStepsEitherSide) {
  LineChart one;
  one.x_log = true;
  one.series.push_back({"a", {100, 100}, {0.2, 0.6}, {}, {}});  // 100 is a 1-2-5 step itself
  EXPECT_GT(pixels_of(line_chart(one, {640, 400}), series_color(0)), 50);
}

TEST(LineChart, LogValueAxisSpansDecadesAndLeavesOutWhatIsNotPositive) {
  LineChart log;
  log.y_log = true;
  log.series.push_back({"load", {2, 4, 8}, {0.9, 2.0, 9.5}, {}, {}});
  log.series.push_back({"naive", {2, 4, 8}, {135, 294, 1391}, {}, {}});
  log.series.push_back({"mcl", {2, 4, 8}, {0, 0, 0}, {}, {}});  // nothing on a log axis
  const cv::Mat img = line_chart(log, {640, 400});
  EXPECT_GT(pixels_of(img, series_color(0)), 300);
  EXPECT_GT(pixels_of(img, series_color(1)), 300);
  EXPECT_LT(pixels_of(img, series_color(2)), 200);  // its legend swatch only
  // The lower line sits in the lower part of the plot, though its values are below 1 % of the top.
  cv::Mat low;
  cv::inRange(img, series_color(0), series_color(0), low);
  const cv::Rect bottom_half(0, img.rows / 2, img.cols, img.rows / 2);
  EXPECT_GT(cv::countNonZero(low(bottom_half)), 200);
  log.y_range = std::pair{0.0, 10.0};  // a log axis cannot reach 0
  EXPECT_THROW(line_chart(log, {640, 400}), std::invalid_argument);
}

TEST(LineChart, EmptyChartStillDrawsAxes) {
  const cv::Mat img = line_chart(LineChart{}, {300, 200});
  ASSERT_EQ(img.size(), cv::Size(300, 200));
  EXPECT_GT(pixels_of(img, cv::Scalar(0, 0, 0)), 500);  // the frame
}

TEST(NiceTicks, AreRoundNumbersInsideTheRange) {
  const std::vector<double> unit = nice_ticks(0, 1);
  ASSERT_EQ(unit.size(), 6u);
  for (std::size_t i = 0; i < unit.size(); ++i) EXPECT_NEAR(unit[i], 0.2 * static_cast<double>(i), 1e-12);
  const std::vector<double> t = nice_ticks(3, 117);
  ASSERT_FALSE(t.empty());
  EXPECT_GE(t.front(), 3);
  EXPECT_LE(t.back(), 117);
  EXPECT_DOUBLE_EQ(t[1] - t[0], 20);
  EXPECT_TRUE(nice_ticks(1, 1).empty());
}

}  // namespace
}  // namespace cmcl::render
