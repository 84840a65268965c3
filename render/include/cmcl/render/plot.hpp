#pragma once
/// Small deterministic charts drawn with OpenCV only (no GL): grouped bars and lines, each with a
/// title, axis labels, ticks and a legend, on a white BGR image.

#include <opencv2/core.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace cmcl::render {

/// Grouped bars: one group per category along x, one bar per series in each group, e.g. the
/// success rate per environment (group) and method (series).
struct BarChart {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<std::string> groups;          ///< category names along x
  std::vector<std::string> series;          ///< series names, the legend
  std::vector<std::vector<double>> values;  ///< values[series][group]; NaN leaves a gap
  double y_min = 0;                         ///< bottom of the value axis
  double y_max = 1;                         ///< top of the value axis; values beyond are clipped
  bool value_labels = true;                 ///< print each value above its bar
};

/// One line of a `LineChart`: points (x[i], y[i]) joined in order; NaN values break the line.
struct LineSeries {
  std::string name;
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> y_lo, y_hi;  ///< an error bar per point from y_lo[i] to y_hi[i]; empty: none
};

/// A point drawn as a hollow circle in the colour of series `series`, e.g. a published figure.
struct MarkedPoint {
  double x = 0.0, y = 0.0;
  std::size_t series = 0;
};

/// Several lines on shared axes, e.g. the localization error over time per method. Each series
/// has its colour, dash pattern and marker shape, so that lines that coincide stay visible; the
/// axes reach a little beyond their ranges, so that nothing at a range's end is cut.
struct LineChart {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<LineSeries> series;
  std::optional<std::pair<double, double>> x_range;  ///< [min, max]; from the data, rounded to ticks, when empty
  std::optional<std::pair<double, double>> y_range;  ///< [min, max]; from the data, rounded to ticks, when empty
  bool markers = true;                               ///< the series' marker at each point
  bool x_log = false;                                ///< logarithmic x axis (x > 0; others are left out)
  bool y_log = false;                                ///< logarithmic y axis (y > 0; others are left out)
  std::vector<MarkedPoint> marks;
  std::string marks_label;  ///< what the hollow circles are, printed in the plot's bottom right corner
};

/// Draws `chart` on a `size` image, CV_8UC3 BGR. Throws std::invalid_argument when `values` does
/// not hold series x groups numbers, when y_min >= y_max, or when `size` is below 200 x 150.
cv::Mat bar_chart(const BarChart& chart, cv::Size size);
/// Draws `chart` on a `size` image, CV_8UC3 BGR. Throws std::invalid_argument when a series has
/// x and y (or error bars) of different lengths, on an empty or reversed range (or one not above
/// 0 on a log axis), or when `size` is below 200 x 150.
cv::Mat line_chart(const LineChart& chart, cv::Size size);

/// BGR colour of series `i` in both charts: a fixed palette of 10 colours, repeating.
cv::Scalar series_color(std::size_t i);

/// Tick positions for an axis over [lo, hi]: multiples of 1, 2 or 5 times a power of ten, about
/// `target` of them, all inside [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int target = 5);

}  // namespace cmcl::render
