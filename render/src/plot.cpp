#include "cmcl/render/plot.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace cmcl::render {
namespace {

const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kGrid(225, 225, 225);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTitleScale = 0.6;
constexpr double kLabelScale = 0.45;
constexpr double kTickScale = 0.4;
constexpr int kPad = 8;

enum class HAlign { kLeft, kCenter, kRight };
enum class VAlign { kTop, kMiddle, kBottom };

cv::Size text_size(const std::string& s, double scale) {
  int baseline = 0;
  return cv::getTextSize(s, kFont, scale, 1, &baseline);
}

// Text anchored at `at` by the given alignment of its box (the box excludes descenders).
void put(cv::Mat& img, const std::string& s, cv::Point at, double scale, HAlign h, VAlign v, const cv::Scalar& color = kBlack) {
  if (s.empty()) return;
  const cv::Size ts = text_size(s, scale);
  int x = at.x;
  if (h == HAlign::kCenter) x -= ts.width / 2;
  if (h == HAlign::kRight) x -= ts.width;
  int y = at.y;  // putText wants the baseline
  if (v == VAlign::kTop) y += ts.height;
  if (v == VAlign::kMiddle) y += ts.height / 2;
  cv::putText(img, s, {x, y}, kFont, scale, color, 1, cv::LINE_AA);
}

// The y-axis label, rotated a quarter turn anticlockwise, centred on `center`.
void put_vertical(cv::Mat& img, const std::string& s, cv::Point center, double scale) {
  if (s.empty()) return;
  int baseline = 0;
  const cv::Size ts = cv::getTextSize(s, kFont, scale, 1, &baseline);
  cv::Mat strip(ts.height + baseline + 4, ts.width + 4, CV_8UC3, kWhite);
  cv::putText(strip, s, {2, ts.height + 2}, kFont, scale, kBlack, 1, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  cv::Rect target(center.x - turned.cols / 2, center.y - turned.rows / 2, turned.cols, turned.rows);
  const cv::Rect clipped = target & cv::Rect(0, 0, img.cols, img.rows);
  if (clipped.empty()) return;
  turned(cv::Rect(clipped.x - target.x, clipped.y - target.y, clipped.width, clipped.height)).copyTo(img(clipped));
}

double nice_step(double lo, double hi, int target) {
  const double raw = (hi - lo) / std::max(1, target);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / decade;
  const double nice = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
  return nice * decade;
}

std::string tick_label(double value, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

void check_size(cv::Size size, const char* what) {
  if (size.width < 200 || size.height < 150) {
    throw std::invalid_argument(std::string(what) + ": image size " + std::to_string(size.width) + " x " + std::to_string(size.height) +
                                " is below 200 x 150");
  }
}

constexpr int kShift = 4;  // bits of subpixel of the lines of a line chart
/// Half the height of a legend entry's swatch.
constexpr int swatch_h_half() { return 6; }

/// The dash pattern of line series `i` (lengths in pixels, on and off in turn; empty: solid), so
/// that series that coincide stay apart by their look as well as their colour.
const std::vector<double>& series_dashes(std::size_t i) {
  static const std::vector<double> kDashes[4] = {{}, {10, 5}, {3, 4}, {10, 4, 3, 4}};
  return kDashes[i % 4];
}

/// Draws the marker of line series `i` at `p` (subpixel, kShift bits): a disc, a square, a
/// diamond, an up or down triangle, a cross or a diagonal cross, in turn.
void draw_series_marker(cv::Mat& img, cv::Point p, std::size_t i, const cv::Scalar& color) {
  const int r = 4 << kShift;
  const auto polygon = [&](std::initializer_list<cv::Point> offsets) {
    std::vector<cv::Point> corners;
    for (const cv::Point& o : offsets) corners.push_back(p + o);
    cv::fillConvexPoly(img, corners, color, cv::LINE_AA, kShift);
  };
  switch (i % 7) {
    case 0: cv::circle(img, p, 3 << kShift, color, cv::FILLED, cv::LINE_AA, kShift); break;
    case 1: polygon({{-r * 3 / 4, -r * 3 / 4}, {r * 3 / 4, -r * 3 / 4}, {r * 3 / 4, r * 3 / 4}, {-r * 3 / 4, r * 3 / 4}}); break;
    case 2: polygon({{0, -r}, {r, 0}, {0, r}, {-r, 0}}); break;
    case 3: polygon({{0, -r}, {r, r * 3 / 4}, {-r, r * 3 / 4}}); break;
    case 4: polygon({{0, r}, {r, -r * 3 / 4}, {-r, -r * 3 / 4}}); break;
    case 5:
      cv::line(img, p - cv::Point(r, 0), p + cv::Point(r, 0), color, 2, cv::LINE_AA, kShift);
      cv::line(img, p - cv::Point(0, r), p + cv::Point(0, r), color, 2, cv::LINE_AA, kShift);
      break;
    default:
      cv::line(img, p - cv::Point(r, r), p + cv::Point(r, r), color, 2, cv::LINE_AA, kShift);
      cv::line(img, p - cv::Point(r, -r), p + cv::Point(r, -r), color, 2, cv::LINE_AA, kShift);
  }
}

/// Draws a -> b (subpixel, kShift bits) in `dashes`, going on from `phase` (pixels along the
/// pattern), which it advances: a polyline's dashes run on across its corners.
void draw_dashed(cv::Mat& img, cv::Point a, cv::Point b, const std::vector<double>& dashes, const cv::Scalar& color, double& phase) {
  if (dashes.empty()) return cv::line(img, a, b, color, 2, cv::LINE_AA, kShift);
  const cv::Point2d d = cv::Point2d(b - a) / static_cast<double>(1 << kShift);
  const double length = std::hypot(d.x, d.y);
  double period = 0;
  for (const double v : dashes) period += v;
  double at = 0;
  while (at < length) {
    double within = std::fmod(phase + at, period), start = 0;
    std::size_t k = 0;
    while (within >= start + dashes[k]) start += dashes[k], k = (k + 1) % dashes.size();
    const double end = std::min(length, at + (start + dashes[k] - within));
    if (k % 2 == 0) {
      const auto point = [&](double t) { return a + cv::Point(cv::Point2d(b - a) * (t / length)); };
      cv::line(img, point(at), point(end), color, 2, cv::LINE_AA, kShift);
    }
    at = end + 1e-9;
  }
  phase = std::fmod(phase + length, period);
}

/// How the legend shows a series: a filled swatch (bars) or a short line in its dashes and marker.
enum class Swatch { kBar, kLine, kLineWithMarker };

// Title, legend, y axis with ticks and grid, the plot frame. Returns the plot area.
cv::Rect draw_frame(cv::Mat& img, const std::string& title, const std::string& x_label, const std::string& y_label,
                    const std::vector<std::string>& legend, const std::vector<std::pair<double, std::string>>& y_ticks, double y_lo,
                    double y_hi, Swatch swatch_kind = Swatch::kBar) {
  const int w = img.cols, h = img.rows;
  int top = kPad;
  if (!title.empty()) {
    put(img, title, {w / 2, top}, kTitleScale, HAlign::kCenter, VAlign::kTop);
    top += text_size(title, kTitleScale).height + kPad + 2;
  }
  // Legend entries in rows that wrap at the image width: a swatch, then the name.
  const int swatch = swatch_kind == Swatch::kBar ? 12 : 26, row_h = 18;
  int x = kPad;
  bool row_used = false;
  for (std::size_t i = 0; i < legend.size(); ++i) {
    const int entry_w = swatch + 4 + text_size(legend[i], kLabelScale).width + 16;
    if (row_used && x + entry_w > w - kPad) {
      x = kPad;
      top += row_h;
    }
    if (swatch_kind == Swatch::kBar) {
      cv::rectangle(img, cv::Rect(x, top + 1, swatch, swatch), series_color(i), cv::FILLED);
    } else {
      const int y = (top + 1 + swatch_h_half()) << kShift;
      double phase = 0;
      draw_dashed(img, {x << kShift, y}, {(x + swatch) << kShift, y}, series_dashes(i), series_color(i), phase);
      if (swatch_kind == Swatch::kLineWithMarker) draw_series_marker(img, {(x + swatch / 2) << kShift, y}, i, series_color(i));
    }
    put(img, legend[i], {x + swatch + 4, top + 1 + swatch_h_half()}, kLabelScale, HAlign::kLeft, VAlign::kMiddle);
    x += entry_w;
    row_used = true;
  }
  if (row_used) top += row_h + 4;

  int tick_w = 0;
  for (const auto& [t, label] : y_ticks) tick_w = std::max(tick_w, text_size(label, kTickScale).width);
  const int label_h = text_size("Ay", kLabelScale).height;
  const int tick_h = text_size("0", kTickScale).height;
  const int left = kPad + (y_label.empty() ? 0 : label_h + 10) + tick_w + 8;
  const int bottom = kPad + tick_h + 10 + (x_label.empty() ? 0 : label_h + 8);
  const int right = 16;
  const cv::Rect plot(left, top + 4, std::max(20, w - left - right), std::max(20, h - bottom - top - 4));

  // Horizontal grid and tick labels of the value axis.
  for (const auto& [t, label] : y_ticks) {
    const int py = plot.y + plot.height - 1 - static_cast<int>(std::lround((t - y_lo) / (y_hi - y_lo) * (plot.height - 1)));
    cv::line(img, {plot.x, py}, {plot.x + plot.width - 1, py}, kGrid, 1);
    cv::line(img, {plot.x - 4, py}, {plot.x, py}, kBlack, 1);
    put(img, label, {plot.x - 7, py}, kTickScale, HAlign::kRight, VAlign::kMiddle);
  }
  cv::rectangle(img, plot, kBlack, 1);
  put_vertical(img, y_label, {kPad + label_h / 2 + 2, plot.y + plot.height / 2}, kLabelScale);
  put(img, x_label, {plot.x + plot.width / 2, h - kPad}, kLabelScale, HAlign::kCenter, VAlign::kBottom);
  return plot;
}

/// Ticks of a linear axis over [lo, hi] with their labels.
std::vector<std::pair<double, std::string>> linear_ticks(double lo, double hi) {
  const std::vector<double> ticks = nice_ticks(lo, hi);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : hi - lo;
  std::vector<std::pair<double, std::string>> out;
  for (const double t : ticks) out.emplace_back(t, tick_label(t, step));
  return out;
}

// Pixel row of value v in the plot (the top row is hi).
double row_of(double v, double lo, double hi, const cv::Rect& plot) { return plot.y + (plot.height - 1) * (1 - (v - lo) / (hi - lo)); }
double col_of(double v, double lo, double hi, const cv::Rect& plot) { return plot.x + (plot.width - 1) * (v - lo) / (hi - lo); }

// A data range rounded out to whole tick steps; a flat range is widened by one half each side.
std::pair<double, double> auto_range(double lo, double hi) {
  if (!(lo <= hi)) return {0, 1};
  if (lo == hi) {
    lo -= 0.5;
    hi += 0.5;
  }
  const double step = nice_step(lo, hi, 5);
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

}  // namespace

cv::Scalar series_color(std::size_t i) {
  // A 10-colour qualitative palette (BGR): blue, orange, green, red, purple, brown, pink, grey, olive, cyan.
  static const cv::Scalar kPalette[10] = {{180, 119, 31}, {14, 127, 255},  {44, 160, 44},   {40, 39, 214},  {189, 103, 148},
                                          {75, 86, 140},  {194, 119, 227}, {127, 127, 127}, {34, 189, 188}, {207, 190, 23}};
  return kPalette[i % 10];
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double step = nice_step(lo, hi, target);
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1) {
    ticks.push_back(k == 0 ? 0.0 : k * step);
  }
  return ticks;
}

cv::Mat bar_chart(const BarChart& chart, cv::Size size) {
  check_size(size, "bar_chart");
  if (!(chart.y_min < chart.y_max)) throw std::invalid_argument("bar_chart: y_min must be below y_max");
  if (chart.values.size() != chart.series.size()) {
    throw std::invalid_argument("bar_chart: " + std::to_string(chart.values.size()) + " value rows for " +
                                std::to_string(chart.series.size()) + " series");
  }
  for (std::size_t s = 0; s < chart.values.size(); ++s) {
    if (chart.values[s].size() != chart.groups.size()) {
      throw std::invalid_argument("bar_chart: series '" + chart.series[s] + "' has " + std::to_string(chart.values[s].size()) +
                                  " values for " + std::to_string(chart.groups.size()) + " groups");
    }
  }
  cv::Mat img(size, CV_8UC3, kWhite);
  const double lo = chart.y_min, hi = chart.y_max;
  const cv::Rect plot = draw_frame(img, chart.title, chart.x_label, chart.y_label, chart.series, linear_ticks(lo, hi), lo, hi);
  if (chart.groups.empty()) return img;

  // Each group takes an equal slot; its bars fill the middle 80 % side by side.
  const double slot = static_cast<double>(plot.width) / static_cast<double>(chart.groups.size());
  const double bar_w = chart.series.empty() ? 0 : 0.8 * slot / static_cast<double>(chart.series.size());
  const int base = static_cast<int>(std::lround(row_of(lo, lo, hi, plot)));
  for (std::size_t g = 0; g < chart.groups.size(); ++g) {
    const double slot_x = plot.x + slot * static_cast<double>(g);
    for (std::size_t s = 0; s < chart.series.size(); ++s) {
      const double v = chart.values[s][g];
      if (!std::isfinite(v)) continue;
      const int x0 = static_cast<int>(std::lround(slot_x + 0.1 * slot + bar_w * static_cast<double>(s)));
      const int x1 = std::max(x0 + 1, static_cast<int>(std::lround(slot_x + 0.1 * slot + bar_w * static_cast<double>(s + 1))));
      const int top = static_cast<int>(std::lround(row_of(std::clamp(v, lo, hi), lo, hi, plot)));
      if (top < base) cv::rectangle(img, cv::Rect(x0, top, x1 - x0, base - top), series_color(s), cv::FILLED);
      if (chart.value_labels) {
        char text[32];
        std::snprintf(text, sizeof text, "%.2f", v);
        if (text_size(text, kTickScale * 0.8).width <= x1 - x0 + 4) {
          put(img, text, {(x0 + x1) / 2, top - 3}, kTickScale * 0.8, HAlign::kCenter, VAlign::kBottom);
        }
      }
    }
    const int cx = static_cast<int>(std::lround(slot_x + 0.5 * slot));
    put(img, chart.groups[g], {cx, plot.y + plot.height + 6}, kTickScale, HAlign::kCenter, VAlign::kTop);
  }
  cv::rectangle(img, plot, kBlack, 1);
  return img;
}

namespace {

/// Ticks of a log axis over [lo, hi] (lo > 0): 1, 2 and 5 times the powers of ten inside it,
/// labelled "20", "500", "2k", "10k", "1M".
std::vector<std::pair<double, std::string>> log_ticks(double lo, double hi) {
  std::vector<std::pair<double, std::string>> ticks;
  for (int e = static_cast<int>(std::floor(std::log10(lo))); e <= static_cast<int>(std::ceil(std::log10(hi))); ++e) {
    for (const double f : {1.0, 2.0, 5.0}) {
      const double v = f * std::pow(10.0, e);
      if (v < lo * (1 - 1e-9) || v > hi * (1 + 1e-9)) continue;
      char text[32];
      if (v >= 1e9)
        std::snprintf(text, sizeof text, "%gG", v / 1e9);
      else if (v >= 1e6)
        std::snprintf(text, sizeof text, "%gM", v / 1e6);
      else if (v >= 1000)
        std::snprintf(text, sizeof text, "%gk", v / 1000);
      else
        std::snprintf(text, sizeof text, "%g", v);
      ticks.emplace_back(v, text);
    }
  }
  return ticks;
}

/// The nearest of 1, 2 and 5 times a power of ten below (or with `up`, above) v > 0.
double log_round(double v, bool up) {
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  if (up) {
    for (const double f : {1.0, 2.0, 5.0, 10.0}) {
      if (f * decade >= v * (1 - 1e-9)) return f * decade;
    }
  }
  for (const double f : {5.0, 2.0, 1.0}) {
    if (f * decade <= v * (1 + 1e-9)) return f * decade;
  }
  return decade;
}

}  // namespace

cv::Mat line_chart(const LineChart& chart, cv::Size size) {
  check_size(size, "line_chart");
  // Positions along x: the value, or its logarithm on a log axis.
  const auto along = [&](double x) { return chart.x_log ? (x > 0 ? std::log10(x) : NAN) : x; };
  const auto up = [&](double y) { return chart.y_log ? (y > 0 ? std::log10(y) : NAN) : y; };
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  std::vector<std::string> names;
  const auto include = [&](double x, double y) {
    if (!std::isfinite(along(x)) || !std::isfinite(up(y))) return;
    x_lo = std::min(x_lo, x);
    x_hi = std::max(x_hi, x);
    y_lo = std::min(y_lo, y);
    y_hi = std::max(y_hi, y);
  };
  for (const LineSeries& s : chart.series) {
    if (s.x.size() != s.y.size() || s.y_lo.size() != s.y_hi.size() || (!s.y_lo.empty() && s.y_lo.size() != s.y.size())) {
      throw std::invalid_argument("line_chart: series '" + s.name + "' has " + std::to_string(s.x.size()) + " x, " +
                                  std::to_string(s.y.size()) + " y and " + std::to_string(s.y_lo.size()) + " / " +
                                  std::to_string(s.y_hi.size()) + " error bar values");
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      include(s.x[i], s.y[i]);
      if (!s.y_lo.empty()) include(s.x[i], s.y_lo[i]), include(s.x[i], s.y_hi[i]);
    }
    names.push_back(s.name);
  }
  for (const MarkedPoint& m : chart.marks) include(m.x, m.y);
  // A range given, or from the data: rounded to ticks, or on a log axis to 1-2-5 steps (with one
  // value on such a step, the steps either side of it).
  const auto range_of = [](const std::optional<std::pair<double, double>>& given, double lo, double hi, bool log) {
    if (given) return *given;
    if (!log) return auto_range(lo, hi);
    if (!(lo <= hi)) return std::pair{1.0, 10.0};
    std::pair r{log_round(lo, false), log_round(hi, true)};
    if (r.first == r.second) r = {log_round(lo * (1 - 1e-6), false), log_round(hi * (1 + 1e-6), true)};
    return r;
  };
  const auto [xl, xh] = range_of(chart.x_range, x_lo, x_hi, chart.x_log);
  const auto [yl, yh] = range_of(chart.y_range, y_lo, y_hi, chart.y_log);
  if (!(xl < xh) || !(yl < yh) || (chart.x_log && !(xl > 0)) || (chart.y_log && !(yl > 0))) {
    throw std::invalid_argument("line_chart: an axis range is empty or reversed");
  }

  cv::Mat img(size, CV_8UC3, kWhite);
  std::vector<std::pair<double, std::string>> y_ticks = chart.y_log ? log_ticks(yl, yh) : linear_ticks(yl, yh);
  for (auto& tick : y_ticks) tick.first = up(tick.first);
  // The axes reach 3 % beyond the range each side, so that points, markers and error bars at its
  // ends are drawn whole inside the frame.
  constexpr double kMargin = 0.03;
  const double bl = up(yl) - kMargin * (up(yh) - up(yl)), bh = up(yh) + kMargin * (up(yh) - up(yl));
  const cv::Rect plot = draw_frame(img, chart.title, chart.x_label, chart.y_label, names, y_ticks, bl, bh,
                                   chart.markers ? Swatch::kLineWithMarker : Swatch::kLine);
  const double al = along(xl) - kMargin * (along(xh) - along(xl)), ah = along(xh) + kMargin * (along(xh) - along(xl));
  const auto x_ticks = chart.x_log ? log_ticks(xl, xh) : linear_ticks(xl, xh);
  for (const auto& [t, label] : x_ticks) {
    const int px = static_cast<int>(std::lround(col_of(along(t), al, ah, plot)));
    cv::line(img, {px, plot.y}, {px, plot.y + plot.height - 1}, kGrid, 1);
    cv::line(img, {px, plot.y + plot.height - 1}, {px, plot.y + plot.height + 3}, kBlack, 1);
    put(img, label, {px, plot.y + plot.height + 6}, kTickScale, HAlign::kCenter, VAlign::kTop);
  }

  // Lines drawn inside the plot area only (a view into the image clips them), 4 bits of subpixel.
  cv::Mat area = img(plot);
  const auto to_area = [&](double x, double y) {
    return cv::Point(static_cast<int>(std::lround((col_of(along(x), al, ah, plot) - plot.x) * (1 << kShift))),
                     static_cast<int>(std::lround((row_of(up(y), bl, bh, plot) - plot.y) * (1 << kShift))));
  };
  for (std::size_t s = 0; s < chart.series.size(); ++s) {
    const LineSeries& line = chart.series[s];
    const cv::Scalar color = series_color(s);
    bool have_previous = false;
    cv::Point previous;
    double phase = 0;
    for (std::size_t i = 0; i < line.x.size(); ++i) {
      if (!std::isfinite(along(line.x[i])) || !std::isfinite(up(line.y[i]))) {
        have_previous = false;
        continue;
      }
      const cv::Point p = to_area(line.x[i], line.y[i]);
      if (have_previous) draw_dashed(area, previous, p, series_dashes(s), color, phase);
      if (chart.markers) draw_series_marker(area, p, s, color);
      if (!line.y_lo.empty() && std::isfinite(up(line.y_lo[i])) && std::isfinite(up(line.y_hi[i]))) {
        const cv::Point lo = to_area(line.x[i], line.y_lo[i]), hi = to_area(line.x[i], line.y_hi[i]);
        const cv::Point cap(4 << kShift, 0);
        cv::line(area, lo, hi, color, 1, cv::LINE_AA, kShift);
        cv::line(area, lo - cap, lo + cap, color, 1, cv::LINE_AA, kShift);
        cv::line(area, hi - cap, hi + cap, color, 1, cv::LINE_AA, kShift);
      }
      previous = p;
      have_previous = true;
    }
  }
  for (const MarkedPoint& m : chart.marks) {
    if (!std::isfinite(along(m.x)) || !std::isfinite(up(m.y))) continue;
    cv::circle(area, to_area(m.x, m.y), 7 << kShift, series_color(m.series), 2, cv::LINE_AA, kShift);
  }
  if (!chart.marks.empty() && !chart.marks_label.empty()) {
    // In the bottom right corner, where a success-against-cost chart has the fewest points.
    const int label_w = text_size(chart.marks_label, kLabelScale).width;
    const cv::Point corner(plot.x + plot.width - label_w - 26, plot.y + plot.height - 14);
    cv::circle(img, corner, 7, kBlack, 2, cv::LINE_AA);
    put(img, chart.marks_label, {corner.x + 12, corner.y}, kLabelScale, HAlign::kLeft, VAlign::kMiddle);
  }
  cv::rectangle(img, plot, kBlack, 1);
  return img;
}

}  // namespace cmcl::render
